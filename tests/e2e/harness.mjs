// Shared pieces of the end-to-end tests: a static server for www/ on a free
// loopback port (with the page's Content-Security-Policy as a header), and
// Debian's headless Chromium driven by playwright-core.
import http from "node:http";
import { gzipSync } from "node:zlib";
import { readFileSync } from "node:fs";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

export const WWW = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../www");
export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:";
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".wasm": "application/wasm", ".json": "application/json", ".png": "image/png", ".svg": "image/svg+xml" };

export async function startServer(root = WWW) {
  const server = http.createServer(async (req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith("/")) rel += "index.html";
    const file = path.join(root, path.normalize(rel));
    if (!file.startsWith(root)) { res.writeHead(403).end(); return; }
    try {
      const body = await readFile(file);
      res.writeHead(200, { "Content-Type": TYPES[path.extname(file)] ?? "application/octet-stream", "Content-Security-Policy": CSP });
      res.end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  const { port } = server.address();
  return { server, url: `http://127.0.0.1:${port}/`, close: () => new Promise((r) => server.close(r)) };
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
}

// Opens the page and records console errors, page errors, failed requests
// and any request to another origin.
export async function openPage(browser, url, options = {}) {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  await page.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener("securitypolicyviolation", (e) => window.__cspViolations.push(`${e.violatedDirective}: ${e.blockedURI}`));
  });
  const problems = [];
  const origin = new URL(url).origin;
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`failed request: ${r.url()}`));
  page.on("request", (r) => { if (!r.url().startsWith(origin) && !r.url().startsWith("data:") && !r.url().startsWith("blob:")) problems.push(`foreign request: ${r.url()}`); });
  page.on("response", (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(url);
  await page.waitForSelector("body[data-ready=true]", { timeout: 15000 });
  return { page, context, problems };
}

// Waits two animation frames: whatever an input started has been painted.
export const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Drags the slider `id` with the pointer over `moves` frames and returns,
// for each input event, the time from its dispatch and from its timestamp
// to just after the frame that shows its update [ms].
export async function dragLatency(page, id, moves) {
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  await page.evaluate((id) => {
    window.__latency = [];
    // Capture on the window: before the page's own listener (and its
    // update) runs.
    window.addEventListener("input", (ev) => {
      if (ev.target.id !== id) return;
      const dispatched = performance.now();
      const stamp = ev.timeStamp;
      requestAnimationFrame(() => {
        const ch = new MessageChannel();
        ch.port1.onmessage = () => {
          const t = performance.now();
          window.__latency.push({ fromDispatch: t - dispatched, fromStamp: t - stamp });
        };
        ch.port2.postMessage(0);
      });
    }, true);
  }, id);
  const box = await page.locator(`#${id}`).boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 2, y);
  await page.mouse.down();
  for (let i = 1; i <= moves; i++) {
    await page.mouse.move(box.x + 2 + 0.8 * (box.width - 4) * (i / moves), y);
    await frames(page);
  }
  await page.mouse.up();
  await frames(page);
  return page.evaluate(() => window.__latency);
}

// What the page loads, gzip -9, in bytes: HTML, JS, the workers, CSS and
// the module (the page's weight as the tests and `make bench` print it).
export function pageWeight(root = WWW) {
  const files = ["index.html", "boot.js", "app.js", "exact-worker.js", "depth-worker.js", "style.css", "pkg/railcontact.js", "pkg/railcontact_bg.wasm"];
  return files.reduce((sum, f) => sum + gzipSync(readFileSync(path.join(root, f)), { level: 9 }).length, 0);
}
