# railcontact: two commands do everything.
#   make serve   build the page and serve it on http://127.0.0.1:$(PORT)
#   make test    every check: fmt, clippy, native tests, browser tests, page e2e
# Both install what is missing on a fresh Debian machine (see README).

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
PORT ?= 8000
WASM_TARGET := wasm32-unknown-unknown
WASM := target/$(WASM_TARGET)/release/railcontact.wasm
PKG := www/pkg
# The wasm-bindgen CLI must equal the crate version pinned in Cargo.lock.
WB_VERSION := $(shell awk '/^name = "wasm-bindgen"$$/ {getline; gsub(/[^0-9.]/, "", $$0); print; exit}' Cargo.lock)
CARGO_BIN := $(HOME)/.cargo/bin
export PATH := $(CARGO_BIN):$(PATH)
export CHROMEDRIVER ?= /usr/bin/chromedriver

.PHONY: serve test setup setup-wasm setup-browser setup-node pkg check native-test wasm-test e2e bench dist clean

## ---- installs (each a no-op when already there) ----
setup-wasm:
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup target add $(WASM_TARGET)
	@if [ "$$(wasm-bindgen --version 2>/dev/null | awk '{print $$2}')" != "$(WB_VERSION)" ]; then \
	  echo "installing wasm-bindgen-cli $(WB_VERSION) (about 5 minutes, once)"; \
	  cargo install wasm-bindgen-cli --version $(WB_VERSION); \
	fi

setup-browser:
	@if [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; then \
	  echo "installing Debian's chromium and chromium-driver"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null; \
	fi

# Node tools from package-lock.json: binaryen's wasm-opt (Debian's is too
# old for the reference-types module Rust emits) and playwright-core.
setup-node:
	@[ -x node_modules/.bin/wasm-opt ] && [ -d node_modules/playwright-core ] || npm ci --no-audit --no-fund --loglevel=error

setup: setup-wasm setup-browser setup-node

## ---- the page ----
WASM_OPT := node_modules/.bin/wasm-opt

# How the shipped module is built: fat LTO, one codegen unit, for size
# (opt-level z), with a higher inlining threshold and SIMD from
# .cargo/config.toml (plain z inlines too little for the solvers' loops;
# the threshold buys their speed back for 14 KiB gzip). The
# native CLI keeps opt-level 3.
WASM_BUILD_ENV := CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 \
  CARGO_PROFILE_RELEASE_PANIC=abort CARGO_PROFILE_RELEASE_OPT_LEVEL=z

pkg: setup-wasm setup-node
	$(WASM_BUILD_ENV) cargo build --release --lib --target $(WASM_TARGET)
	wasm-bindgen --target web --out-dir $(PKG) $(WASM)
	@if [ -x $(WASM_OPT) ]; then \
	  if $(WASM_OPT) -Oz --converge --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
	       --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
	       -o $(PKG)/railcontact_bg.opt.wasm $(PKG)/railcontact_bg.wasm 2>/dev/null; then \
	    mv $(PKG)/railcontact_bg.opt.wasm $(PKG)/railcontact_bg.wasm; echo "wasm-opt: shrunk"; \
	  else rm -f $(PKG)/railcontact_bg.opt.wasm; echo "wasm-opt failed: keeping the unoptimised module"; fi; \
	else echo "wasm-opt not found: skipping"; fi
	@ls -l $(PKG)/railcontact_bg.wasm | awk '{print "module size: " $$5 " bytes"}'

serve: pkg
	@echo "railcontact: http://127.0.0.1:$(PORT)/"
	python3 -m http.server $(PORT) --bind 127.0.0.1 --directory www

## ---- tests ----
check:
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --lib --target $(WASM_TARGET) -- -D warnings

native-test:
	cargo test

wasm-test: setup-wasm setup-browser
	cargo test --target $(WASM_TARGET) --test web

e2e: dist setup-browser setup-node
	cargo build --bin railcontact
	cd tests/e2e && node --test --test-reporter=spec

test: setup
	$(MAKE) --no-print-directory check
	$(MAKE) --no-print-directory native-test
	$(MAKE) --no-print-directory wasm-test
	$(MAKE) --no-print-directory e2e

# Benchmarks (never part of make test): criterion natively, then the
# figures of issue 14 natively and in headless Chromium (the same code,
# benches/figures/cases.rs; in the browser built as the page's module is,
# WASM_BENCH_ENV) and the page's and the CLI's (benches/page.mjs: update
# per slider move, input to paint, cold first render, weight, FASTSIM
# 1000 x 1000 in a CLI process), three rounds alternating them (the
# machine's load drifts), and the tables with their goals (median of the
# rounds' medians, ratio browser / native).
# `make bench SKIP_CRITERION=1` leaves the criterion benchmarks out.
BENCH_ROUNDS ?= 3
# The browser figures are built as the page's module is, but for
# panic=abort, which a test ignores: with it cargo built the library twice
# into the same file names (cargo's "output filename collision") and rustc
# failed now and then to load a dependency's bitcode. Their own target
# folder keeps the page's build out of their way.
WASM_BENCH_ENV := CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 \
  CARGO_PROFILE_RELEASE_OPT_LEVEL=z CARGO_TARGET_DIR=target/bench-wasm
bench: setup-wasm setup-browser
	$(if $(SKIP_CRITERION),,cargo bench --bench eval --bench fastsim --bench exact --bench geometry)
	@rm -rf target/figures && mkdir -p target/figures
	$(WASM_BENCH_ENV) cargo test --release --target $(WASM_TARGET) --test web_timing --no-run
	cargo bench --bench figures --no-run
	$(MAKE) --no-print-directory pkg setup-node
	cargo build --release --bin railcontact
	@for r in $$(seq $(BENCH_ROUNDS)); do \
	  echo "round $$r: native"; cargo bench -q --bench figures | tee target/figures/native-$$r.txt; \
	  echo "round $$r: headless Chromium"; \
	  $(WASM_BENCH_ENV) cargo test --release --target $(WASM_TARGET) --test web_timing -- --nocapture 2>&1 \
	    | tee target/figures/wasm-$$r.txt | grep FIGURE; \
	  echo "round $$r: the page and the CLI"; node benches/page.mjs | tee target/figures/page-$$r.txt; \
	done
	@echo "load: $$(cat /proc/loadavg) ($$(nproc) cores)"
	python3 benches/figures/report.py target/figures

dist: pkg
	rm -rf dist && mkdir -p dist
	cp -r www/. dist/
	@echo "dist/ is self-contained: copy it to any static host"

clean:
	cargo clean
	rm -rf $(PKG) dist
