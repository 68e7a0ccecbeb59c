// The faces agree: the CLI, the page and the JS API give the same numbers
// for the same case file, and the same message for the same bad value.
//
// - Every case file of cases/ (each accepted by `railcontact eval`):
//   imported into the page, the page's report (window.railcontactState)
//   deep-equals the CLI's report, every number to the last bit; the forces
//   table shows those numbers; the page's exported case evaluates (CLI) to
//   the same report again.
// - An out-of-range value typed into each page input: the message beside
//   the input and the CLI's error for the same case in SI name the same
//   field, value and allowed range.
// - The module for documentation pages (dist/example.html, the README's
//   code, evaluate / sweepCsv / elementMapCsv and their errors) against the
//   CLI's eval, sweep and map.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { readFile, readdir } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { startServer, launchBrowser, openPage, frames } from "./harness.mjs";

const HERE = path.dirname(fileURLToPath(import.meta.url));
const ROOT = path.resolve(HERE, "../..");
const CLI = path.join(ROOT, "target/debug/railcontact");
const CASES = path.join(HERE, "cases");

function cli(args, input) {
  const r = spawnSync(CLI, args, { input, encoding: "utf8" });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr.trim() };
}

function cliReport(text) {
  const r = cli(["eval", "-"], text);
  assert.equal(r.status, 0, `railcontact eval: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

// Every difference between two JSON values: [path, left, right], numbers
// compared with Object.is (to the last bit).
function differences(a, b, at = "", out = []) {
  if (typeof a === "number" && typeof b === "number") {
    if (!Object.is(a, b)) out.push([at, a, b]);
  } else if (a === null || b === null || typeof a !== "object" || typeof b !== "object") {
    if (a !== b) out.push([at, a, b]);
  } else {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const p = Array.isArray(a) ? `${at}[${k}]` : `${at}.${k}`;
      if (!(k in a) || !(k in b)) out.push([p, a[k], b[k]]);
      else differences(a[k], b[k], p, out);
    }
  }
  return out;
}

// One line on the differences of two reports (undefined when equal): how
// many numbers differ, the largest relative difference, the first paths.
function describe(a, b) {
  const d = differences(a, b);
  if (d.length === 0) return undefined;
  const rel = d.filter(([, x, y]) => typeof x === "number" && typeof y === "number")
    .map(([, x, y]) => Math.abs(x - y) / Math.max(Math.abs(x), Math.abs(y)));
  const first = d.slice(0, 3).map(([p, x, y]) => `${p}: ${JSON.stringify(x)} vs ${JSON.stringify(y)}`).join("; ");
  return `${d.length} values differ (largest relative difference ${rel.length ? Math.max(...rel).toExponential(1) : "–"}): ${first}`;
}

// page::fmt: `digits` significant figures, round-off below 1e-12 as 0,
// shortest text (plain between 1e-6 and 1e21, else with an exponent).
function fmt(v, digits) {
  if (!Number.isFinite(v)) return "–";
  if (Math.abs(v) < 1e-12) return "0";
  const r = Number(v.toExponential(digits - 1));
  const a = Math.abs(r);
  if (a >= 1e-6 && a < 1e21) return String(r);
  return r.toExponential().replace("e+", "e");
}


let srv, dist, browser;
before(async () => {
  srv = await startServer();
  dist = await startServer(path.join(ROOT, "dist"));
  browser = await launchBrowser();
});
after(async () => { await browser?.close(); await srv?.close(); await dist?.close(); });

// Imports a case file through the page's file input and returns the
// state of the update it caused.
async function importCase(page, name, text) {
  await page.evaluate(() => { window.railcontactState = undefined; });
  await page.setInputFiles("#import-json", { name, mimeType: "application/json", buffer: Buffer.from(text) });
  await page.waitForFunction(() => window.railcontactState !== undefined, null, { timeout: 15000 });
  await frames(page);
  // (Playwright's transfer keeps -0, which a JSON round trip would not.)
  return page.evaluate(() => window.railcontactState);
}

async function exportCase(page) {
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  return readFile(await dl.path(), "utf8");
}

// The forces table as {heading: [cell texts]}.
function forcesTable(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll("#forces-table tbody tr")].map((tr) => {
    // The cell's own number (a note under it, such as the difference from
    // the exact theory, is a separate element).
    const cells = [...tr.querySelectorAll("td")].map((td) => (td.childNodes[0]?.textContent ?? "").trim());
    return [tr.querySelector("th").textContent.trim(), cells];
  })));
}

// The rows the page's view makes of a report (page::view): model key ->
// [Fx kN, Fy kN, Mz N m, F/μN], formatted as the page formats them.
function expectedForces(report) {
  const rows = { linear: [report.linear.fx, report.linear.fy, report.linear.mz, Math.hypot(report.linear.fx, report.linear.fy) / report.coulomb_limit] };
  for (const [k, l] of Object.entries(report.laws)) rows[k] = [l.fx, l.fy, null, l.f_over_mu_n];
  rows.fastsim = [report.fastsim.fx, report.fastsim.fy, report.fastsim.mz, report.fastsim.f_over_mu_n];
  if (report.fastrip) rows.fastrip = [report.fastrip.fx, report.fastrip.fy, report.fastrip.mz, report.fastrip.f_over_mu_n];
  if (report.exact) {
    // The page shows a force below the solver's tolerance as 0 (page::view).
    const tol = report.exact.options.tolerance * report.coulomb_limit;
    const quiet = (v, t) => (Math.abs(v) < t ? 0 : v);
    const e = report.exact;
    rows.exact = [quiet(e.fx, tol), quiet(e.fy, tol), quiet(e.mz, tol * report.contact.c), e.f_over_mu_n];
  }
  return Object.fromEntries(Object.entries(rows).map(([k, [fx, fy, mz, f]]) => [k, [fmt(fx / 1e3, 4), fmt(fy / 1e3, 4), mz === null ? "–" : fmt(mz, 4), fmt(f, 3)]]));
}

// The module in the page's own context (same origin, within its CSP).
async function moduleModels(page) {
  return page.evaluate(async () => {
    const m = await import("./pkg/railcontact.js");
    return JSON.parse(new m.Calculator().models());
  });
}

test("every corpus case: the JS API's evaluate is the text of railcontact eval", async () => {
  const files = (await readdir(CASES)).filter((f) => f.endsWith(".json")).sort();
  const texts = await Promise.all(files.map((f) => readFile(path.join(CASES, f), "utf8")));
  const { page, context } = await openExample();
  const out = await page.evaluate(async (texts) => {
    const m = await import("./pkg/railcontact.js");
    return texts.map((t) => m.evaluate(t));
  }, texts);
  await context.close();
  const disagreements = [];
  files.forEach((file, i) => {
    const cliText = cli(["eval", "-"], texts[i]);
    assert.equal(cliText.status, 0, `${file}: ${cliText.stderr}`);
    if (out[i] + "\n" !== cliText.stdout) disagreements.push(`${file}: ${describe(JSON.parse(out[i]), JSON.parse(cliText.stdout)) ?? "same numbers, different text"}`);
  });
  assert.deepEqual(disagreements, []);
});

test("every corpus case: the page shows the CLI's report, and its export evaluates to the same report", async () => {
  const files = (await readdir(CASES)).filter((f) => f.endsWith(".json")).sort();
  assert.ok(files.length >= 15, `${files.length} case files`);
  const { page, context, problems } = await openPage(browser, srv.url, { acceptDownloads: true });
  const labels = Object.fromEntries((await moduleModels(page)).map((m) => [m.key, m.label]));
  const disagreements = [];
  for (const file of files) {
    const text = await readFile(path.join(CASES, file), "utf8");
    const report = cliReport(text);
    const state = await importCase(page, file, text);
    // The page's update leaves the exact theory to its worker (its report
    // has no `exact` and no `power.exact`); the worker's numbers join the
    // forces table when it is done, checked below.
    const expected = structuredClone(report);
    if (!("exact" in state.report)) { delete expected.exact; delete expected.power.exact; }
    // Nor does it compute the subsurface field (seconds of work it does
    // not show); the section stays in its export, checked below.
    if (!("subsurface" in state.report)) delete expected.subsurface;
    const d = describe(state.report, expected);
    if (d) disagreements.push(`${file}: page vs CLI: ${d}`);
    if (report.exact) {
      await page.waitForFunction((label) => [...document.querySelectorAll("#forces-table tbody tr th")].some((th) => th.textContent.trim() === label), labels.exact, { timeout: 30000 })
        .catch(() => disagreements.push(`${file}: the exact theory's row never appeared`));
    }
    // The forces table shows the report's numbers.
    const table = await forcesTable(page);
    for (const [key, cells] of Object.entries(expectedForces(report))) {
      const shown = table[labels[key]];
      if (!shown) { disagreements.push(`${file}: no row "${labels[key]}" in the forces table`); continue; }
      if (shown.slice(0, 4).join(" | ") !== cells.join(" | ")) disagreements.push(`${file}: forces row ${key}: page ${shown.join(" | ")} vs CLI ${cells.join(" | ")}`);
    }
    // Export, then the CLI on the exported file: the same report.
    const exported = await exportCase(page);
    const again = cliReport(exported);
    const e = describe(again, report);
    if (e) disagreements.push(`${file}: exported case vs original (CLI both): ${e}`);
  }
  assert.deepEqual(disagreements, []);
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- the same bad value: the page's message and the CLI's error ----

const FACTOR = { "": 1, kN: 1e3, mm: 1e-3, "‰": 1e-3, GPa: 1e9, MPa: 1e6, "m/s": 1, "rad/m": 1, "1/m": 1, mrad: 1e-3 };

// The base case of each input's context (its contact mode, modulus kind
// or the exact theory), as the page imports it and as the CLI reads it.
const BASE = {
  shape: { normal_load: 1e5, contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } }, creepage: { longitudinal: 0.001 } },
  radii: { normal_load: 1e5, contact: { radii: { wheel_rolling: 0.46, wheel_transverse: null, rail_transverse: 0.3, rail_longitudinal: null } } },
  semi_axes: { normal_load: 1e5, contact: { semi_axes: { a: 0.006, b: 0.0045 } } },
  curvatures: { normal_load: 1e5, contact: { curvatures: { a: 1.087, b: 1.667 } } },
  shear: { normal_load: 1e5, material: { shear_modulus: 8.2e10, poisson_ratio: 0.28 }, contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } } },
  youngs: { normal_load: 1e5, material: { youngs_modulus: 2.1e11, poisson_ratio: 0.28 }, contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } } },
  exact: { normal_load: 1e5, contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } }, creepage: { longitudinal: 0.001 }, exact: { n: 10 } },
  fastrip: { normal_load: 1e5, contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } }, creepage: { longitudinal: 0.001 }, fastrip: { nx: 20, ny: 20 } },
  profiles: { normal_load: 1e5, contact: { profiles: { lateral_shift: 0.002 } }, track: { gauge: 1.435 }, wheelset: { nominal_radius: 0.46 }, fastsim: { nx: 12, ny: 12 } },
};

function baseOf(input) {
  const w = input.when;
  if (w && typeof w === "object" && "contact" in w) return w.contact;
  if (w && typeof w === "object" && "modulus" in w) return w.modulus === "shear" ? "shear" : "youngs";
  if (w === "exact") return "exact";
  if (w === "fastrip") return "fastrip";
  return "shape";
}

// Out-of-range values in display units, per input key (each outside the
// input's own range, so that the first error of the case is this field's).
const BAD = {
  ba: ["1000", "0.001"], csum: ["0", "30000"],
  rw: ["0.1"], rwt: ["0.1", "2e7"], rrt: ["-0.1"], rrl: ["0.5"],
  ca: ["0", "2e4"], cb: ["-1"],
  sa: ["2000", "0"], sb: ["-1"],
  load: ["-1", "20000"], mu: ["3", "0"], speed: ["-1", "300"],
  E: ["3000", "0.001"], G: ["2000"], nu: ["0.6", "-0.1"], k: ["0.5", "20000"],
  xi: ["2000"], eta: ["-1500"], phi: ["2000"],
  grid: ["0", "2.5", "1001"], exactn: ["500", "1", "2.5"], fastripn: ["0", "2.5", "1001"],
  gauge: ["2000", "100"], incl: ["0.3", "-0.01"], fb: ["2000"], r0: ["50", "2000"],
  y: ["40", "-31"], yaw: ["150", "-101"],
};

// Pairs where the faces are known to disagree, key=text -> why (none
// now). A pair listed here still runs, and the test below fails while it
// disagrees.
const KNOWN = {};

function setPath(obj, dotted, value) {
  const keys = dotted.split(".");
  let o = obj;
  for (const k of keys.slice(0, -1)) { if (typeof o[k] !== "object" || o[k] === null) o[k] = {}; o = o[k]; }
  o[keys.at(-1)] = value;
}

// "field = value is out of range: allowed text" out of a message.
function parseRange(message) {
  const m = /([A-Za-z_][\w.]*) = (\S+) is out of range: allowed (.+?)\.?$/.exec(message.trim());
  return m ? { field: m[1], value: Number(m[2]), allowed: m[3] } : { message: message.trim() };
}

// The SI value of a display text, the decimal shift done on the text (as
// the page does: "0.1" mm is the double nearest 1e-4, not 0.1 * 1e-3).
function si(text, unit) {
  const f = FACTOR[unit];
  assert.ok(f !== undefined, `a factor for the unit "${unit}"`);
  const [mantissa, exponent = "0"] = text.toLowerCase().split("e");
  return Number(`${mantissa}e${Number(exponent) + Math.round(Math.log10(f))}`);
}

async function pageMessage(page, key, text) {
  await page.fill(`#in-${key}`, text);
  await page.locator(`#in-${key}`).dispatchEvent("input");
  await frames(page);
  return (await page.locator(`#msg-${key}`).textContent()).trim();
}

// What became of the KNOWN pairs (and of BAD keys the page has no input
// for), checked by the test below.
const knownOutcome = [];

const errorCases = Object.entries(BAD).flatMap(([key, texts]) => texts.map((text) => ({ key, text })));

test("an out-of-range value: the page's message and the CLI's error name the same field and range", async () => {
  const { page, context } = await openPage(browser, srv.url, { acceptDownloads: true });
  await page.waitForFunction(() => document.body.dataset.ready === "true");
  const inputs = await page.evaluate(async () => {
    const m = await import("./pkg/railcontact.js");
    return JSON.parse(new m.Calculator().inputs());
  });
  const byKey = Object.fromEntries(inputs.map((i) => [i.key, i]));
  const missing = Object.keys(BAD).filter((k) => !byKey[k]);
  const untested = inputs.map((i) => i.key).filter((k) => !BAD[k]);
  assert.deepEqual(untested, [], "every page input has bad values in BAD");
  const results = [];
  let current = null;
  for (const { key, text } of errorCases) {
    const input = byKey[key];
    if (!input) continue;
    const base = baseOf(input);
    if (current !== base) {
      await importCase(page, `${base}.json`, JSON.stringify(BASE[base]));
      current = base;
    }
    const shown = parseRange(await pageMessage(page, key, text));
    // The text of the last good value, to put back after the check.
    const good = await page.evaluate(async (field) => {
      const m = await import("./pkg/railcontact.js");
        return new m.Calculator().displayText(JSON.stringify(window.railcontactState.case), field) ?? "";
    }, input.field);
    const c = structuredClone(BASE[base]);
    const value = si(text, input.unit);
    setPath(c, input.field, value);
    if (input.field === "fastsim.nx") setPath(c, "fastsim.ny", value);
    const r = cli(["eval", "-"], JSON.stringify(c));
    const said = r.status === 2 ? parseRange(r.stderr.replace(/^error: /, "")) : { accepted: JSON.stringify(c) };
    // A grid the page caps: the page gives its own range with the CLI's,
    // the CLI the case file's (page::PAGE_GRIDS).
    if (said.allowed === input.case_allowed) said.allowed = input.allowed;
    results.push({ id: `${key}=${text}`, shown, said });
    assert.equal(await pageMessage(page, key, good), "", `${key}: the good value ${good} clears the message`);
  }
  await context.close();
  assert.ok(results.length >= 30, `${results.length} values checked`);
  const disagreements = results
    .filter(({ id, shown, said }) => !KNOWN[id] && (shown.field !== said.field || shown.allowed !== said.allowed || shown.value !== said.value))
    .map(({ id, shown, said }) => `${id}: page ${JSON.stringify(shown)} vs CLI ${JSON.stringify(said)}`);
  assert.deepEqual(disagreements, []);
  for (const { id, shown, said } of results.filter((r) => KNOWN[r.id])) {
    const agree = shown.field === said.field && shown.allowed === said.allowed;
    knownOutcome.push({ id, agree, shown, said });
  }
  if (missing.length) knownOutcome.push({ id: `inputs ${missing.join(", ")}`, agree: false, shown: "not in calc.inputs()", said: "" });
});

// No disagreement left: every KNOWN pair agrees, every BAD key is an input.
test("no known disagreement between the faces is left (every KNOWN pair agrees, every BAD key is an input)", () => {
  const open = knownOutcome.filter((k) => !k.agree);
  for (const k of open) console.log(`# disagreement ${k.id}: page ${JSON.stringify(k.shown)} vs CLI ${JSON.stringify(k.said)}`);
  assert.deepEqual(open, []);
});

// ---- the module for documentation pages ----

// Opens dist/example.html (no data-ready there: waits for its number) and
// records console errors, page errors and failed requests.
async function openExample() {
  const context = await browser.newContext();
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`failed request: ${r.url()}`));
  page.on("response", (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(`${dist.url}example.html`);
  await page.waitForFunction(() => document.getElementById("fx")?.textContent.trim() !== "…", null, { timeout: 15000 });
  return { page, context, problems };
}

const EXAMPLE_CASE = {
  normal_load: 1e5,
  contact: { shape: { b_over_a: 0.752, curvature_sum: 2.754 } },
  creepage: { longitudinal: 0.001, lateral: 0.0005, spin: 0.2 },
};

test("dist/example.html prints the CLI's number, and the README shows exactly its code", async () => {
  const { page, context, problems } = await openExample();
  const shown = (await page.locator("#fx").textContent()).trim();
  const js = await readFile(path.join(ROOT, "www/example.js"), "utf8");
  const html = await readFile(path.join(ROOT, "www/example.html"), "utf8");
  // The case the example evaluates, read from its source.
  const caseText = /evaluate\(`([^`]*)`\)/.exec(js)?.[1];
  assert.ok(caseText, "example.js evaluates a case written as a template string");
  const report = cliReport(caseText);
  assert.equal(shown, (report.fastsim.fx / 1e3).toFixed(3), "FASTSIM Fx in kN as the CLI computes it");
  assert.deepEqual(problems, []);
  await context.close();
  // The README's subsection holds the two files, verbatim.
  const readme = await readFile(path.join(ROOT, "README.md"), "utf8");
  const start = readme.indexOf("#### Using the module in a documentation page");
  assert.ok(start >= 0, "the README has the subsection");
  const section = readme.slice(start, readme.indexOf("\n## ", start));
  const blocks = [...section.matchAll(/```(\w+)\n([\s\S]*?)```/g)].map((m) => [m[1], m[2]]);
  assert.deepEqual(blocks.map(([lang]) => lang), ["html", "js"]);
  assert.equal(blocks[0][1], html, "README's html block = www/example.html");
  assert.equal(blocks[1][1], js, "README's js block = www/example.js");
  // dist ships the declarations of the documented API.
  const dts = await readFile(path.join(ROOT, "dist/pkg/railcontact.d.ts"), "utf8");
  assert.match(dts, /export function evaluate\(case_json: string\): string;/);
  assert.match(dts, /export function sweepCsv\(case_json: string, sweep_json: string\): string;/);
  assert.match(dts, /export function elementMapCsv\(case_json: string, model: string\): string;/);
  assert.match(dts, /export function elementMap\(case_json: string, model: string\): string;/);
  assert.match(dts, /export function elementMapSvg\(case_json: string, model: string\): string;/);
  assert.match(dts, /export interface RailcontactError extends Error \{\s*field: string;\s*value: number \| null;\s*allowed: string \| null;\s*\}/);
  assert.match(dts, /export default function __wbg_init/);
});

test("the JS API: evaluate, sweepCsv and elementMapCsv are the CLI's text; bad input throws the structured error", async () => {
  const { page, context } = await openExample();
  const caseText = JSON.stringify(EXAMPLE_CASE);
  const exactCase = JSON.stringify({ ...EXAMPLE_CASE, exact: { n: 10 } });
  const bad = JSON.stringify({ ...EXAMPLE_CASE, material: { poisson_ratio: 0.6 } });
  const sweep = JSON.stringify({ direction: "lateral", from: 0, to: 0.008, points: 41 });
  const out = await page.evaluate(async ({ caseText, exactCase, bad, sweep }) => {
    const m = await import("./pkg/railcontact.js");
    const thrown = (f) => { try { f(); return null; } catch (e) { return { isError: e instanceof Error, field: e.field, value: e.value, allowed: e.allowed, message: e.message }; } };
    return {
      report: m.evaluate(caseText),
      sweepCsv: m.sweepCsv(caseText, sweep),
      mapCsv: m.elementMapCsv(caseText, "fastsim"),
      exactCsv: m.elementMapCsv(exactCase, "exact"),
      error: thrown(() => m.evaluate(bad)),
      sweepError: thrown(() => m.sweepCsv(caseText, JSON.stringify({ direction: "lateral", from: 0, to: 7, points: 41 }))),
    };
  }, { caseText, exactCase, bad, sweep });
  await context.close();
  // Each face against the CLI; every disagreement listed, then asserted.
  const disagreements = [];
  const same = (what, page, cliText) => {
    if (page === cliText) return;
    const a = page.split("\n"), b = cliText.split("\n");
    const i = a.findIndex((l, k) => l !== b[k]);
    disagreements.push(`${what}: ${a.length} vs ${b.length} lines, first different line ${i + 1}: ${JSON.stringify(a[i])} vs ${JSON.stringify(b[i])}`);
  };
  same("evaluate vs railcontact eval", out.report + "\n", cli(["eval", "-"], caseText).stdout);
  const sweepOut = cli(["sweep", "-", "--direction", "lateral", "--from", "0", "--to", "0.008", "--points", "41"], caseText);
  assert.equal(sweepOut.status, 0, sweepOut.stderr);
  same("sweepCsv vs railcontact sweep", out.sweepCsv, sweepOut.stdout);
  same("elementMapCsv vs railcontact map", out.mapCsv, cli(["map", "-"], caseText).stdout);
  same("elementMapCsv(exact) vs railcontact map --model exact", out.exactCsv, cli(["map", "-", "--model", "exact"], exactCase).stdout);
  const badOut = cli(["eval", "-"], bad);
  assert.equal(badOut.status, 2);
  assert.deepEqual(out.error, {
    isError: true,
    field: "material.poisson_ratio",
    value: 0.6,
    allowed: "0 <= nu <= 0.5",
    message: badOut.stderr.replace(/^error: /, ""),
  });
  assert.equal(out.sweepError.isError, true);
  assert.equal(out.sweepError.field, "sweep.to");
  const sweepBad = cli(["sweep", "-", "--direction", "lateral", "--to", "7"], caseText);
  assert.equal(sweepBad.status, 2);
  assert.equal(parseRange(sweepBad.stderr.replace(/^error: /, "")).allowed, out.sweepError.allowed, "the same allowed range for the sweep's end");
  assert.deepEqual(disagreements, []);
});

test("the JS API: geometryCsv, conicityCsv, subsurfaceCsv, temperatureCsv and shakedownMapCsv are the CLI's text; bad arguments throw the structured error", async () => {
  const read = async (name) => readFile(path.join(CASES, name), "utf8");
  // Profiles by name and by points (EN 15302's wheel A, inline).
  const wheelA = (await readFile(path.join(ROOT, "tests/data/en15302/wheel_A.txt"), "utf8"))
    .split("\n").filter((l) => l.trim() && !l.startsWith("#")).map((l) => l.trim().split(/\s+/).slice(0, 2).map(Number));
  const named = await read("25-profiles-right-wheel-kinematics.json");
  const pointsCase = JSON.stringify({ ...JSON.parse(named), wheelset: { flange_back_distance: 1.36, right_wheel_profile: { points: wheelA } } });
  const stresses = await read("23-subsurface-and-shakedown.json");
  const heat = await read("26-temperature-and-wear.json");
  const { page, context } = await openExample();
  const out = await page.evaluate(async ({ named, pointsCase, stresses, heat }) => {
    const m = await import("./pkg/railcontact.js");
    const thrown = (f) => { try { f(); return null; } catch (e) { return { isError: e instanceof Error, field: e.field, value: e.value, allowed: e.allowed, message: e.message }; } };
    return {
      geometry: [named, pointsCase].map((c) => m.geometryCsv(c, -8, 8, 0.5)),
      conicity: [named, pointsCase].map((c) => m.conicityCsv(c, [1, 2.5, 4, 6])),
      subsurface: m.subsurfaceCsv(stresses),
      temperature: m.temperatureCsv(heat),
      shakedown: m.shakedownMapCsv(),
      badAmplitude: thrown(() => m.conicityCsv(named, [1, 1e308])),
      badSpan: thrown(() => m.geometryCsv(named, 5, -5, 0.1)),
      file: thrown(() => m.conicityCsv(JSON.stringify({ track: { rail_profile: { file: "rail.txt" } } }), [3])),
    };
  }, { named, pointsCase, stresses, heat });
  await context.close();
  const ok = (args, input) => { const r = cli(args, input); assert.equal(r.status, 0, `${args.join(" ")}: ${r.stderr}`); return r.stdout; };
  [named, pointsCase].forEach((c, k) => {
    assert.equal(out.geometry[k], ok(["geometry", "-", "--from", "-8", "--to", "8", "--step", "0.5"], c), `geometryCsv ${k}`);
    assert.equal(out.conicity[k], ok(["conicity", "-", "--amplitudes", "1,2.5,4,6"], c), `conicityCsv ${k}`);
  });
  assert.notEqual(out.conicity[0], out.conicity[1], "the inline wheel is not the default one");
  assert.equal(out.subsurface, ok(["subsurface", "-"], stresses));
  assert.equal(out.temperature, ok(["temperature", "-"], heat));
  assert.equal(out.shakedown, ok(["shakedown-map"], ""));
  // The same errors, the CLI writing the argument as its option.
  const amp = cli(["conicity", "-", "--amplitudes", "1,1e308"], named);
  assert.equal(amp.status, 2);
  assert.deepEqual(out.badAmplitude, { isError: true, field: "amplitudes", value: 1e308, allowed: "0 < a <= 15 mm", message: amp.stderr.replace(/^error: --/, "") });
  const span = cli(["geometry", "-", "--from", "5", "--to", "-5"], named);
  assert.equal(span.status, 2);
  assert.equal(out.badSpan.field, "to");
  assert.equal(out.badSpan.message, span.stderr.replace(/^error: --/, ""));
  assert.equal(out.file.field, "track.rail_profile.file");
  assert.match(out.file.message, /read by the command-line tool/);
});
