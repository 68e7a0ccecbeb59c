// The page's CSV exports: every header carries its unit, the curves CSV
// holds the curves the legend shows (the exact theory's at its own points
// when drawn), and the files are the CLI's for the same case.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { startServer, launchBrowser, openPage, frames } from "./harness.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const CLI = path.join(ROOT, "target/debug/railcontact");

let srv, browser;
before(async () => { srv = await startServer(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await srv?.close(); });


async function download(page, id) {
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click(`#${id}`)]);
  return readFile(await dl.path(), "utf8");
}

// A header with its unit: an SI or display unit, or a named ratio.
const UNIT = /_(m|pa|permille|rad_per_m|f_over_mu_n|0_1|over_v)$|^factor_on_case$/;

test("the curves CSV follows the legend toggles, carries the exact theory's points when drawn, and every header its unit", async () => {
  const { page, context, problems } = await openPage(browser, `${srv.url}?exact=1&exactn=12`, { acceptDownloads: true });
  await page.waitForFunction(() => /done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
  const models = await page.evaluate(async () => {
    const m = await import("./pkg/railcontact.js");
    return JSON.parse(new m.Calculator().models()).map((x) => x.key);
  });
  let csv = (await download(page, "export-curves-csv")).trim().split("\n");
  let header = csv[0].split(",");
  for (const h of header) assert.match(h, UNIT, `"${h}" carries its unit`);
  assert.equal(header[0], "xi_permille");
  const shown = models.filter((k) => k !== "fastrip" && k !== "exact");
  assert.deepEqual(header.slice(1, -2), shown.map((k) => `${k}_f_over_mu_n`));
  assert.deepEqual(header.slice(-2), ["exact_xi_permille", "exact_f_over_mu_n"]);
  // 100 points of the sweep to 10 per mille; the exact theory's 21.
  assert.equal(csv.length, 101);
  assert.equal(Number(csv[100].split(",")[0]), 10);
  const exact = csv.slice(1).map((l) => l.split(",").slice(-2)).filter(([x]) => x !== "");
  assert.equal(exact.length, await page.evaluate(async () => {
    const m = await import("./pkg/railcontact.js");
    return new m.Calculator().exactCurvePoints();
  }));
  assert.equal(Number(exact.at(-1)[0]), 10);
  assert.ok(exact.every(([, v]) => !v.startsWith("-0.000")), "no negative zero");
  assert.ok(csv.slice(1).every((l) => l.split(",").length === header.length), "every row has every column");
  // Hidden in the legend: out of the file.
  for (const k of ["tanh", "polach2005", "exact"]) await page.click(`#show-${k}`);
  await frames(page);
  csv = (await download(page, "export-curves-csv")).trim().split("\n");
  header = csv[0].split(",");
  assert.deepEqual(header, ["xi_permille", ...shown.filter((k) => k !== "tanh" && k !== "polach2005").map((k) => `${k}_f_over_mu_n`)]);
  // A lateral sweep and a spin sweep name their own unit.
  for (const [dir, first] of [["lateral", "eta_permille"], ["spin", "spin_rad_per_m"], ["combined", "factor_on_case"]]) {
    await page.selectOption("#sweep-direction", dir);
    await frames(page);
    assert.equal((await download(page, "export-curves-csv")).split(",")[0], first, dir);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test("the map CSV's headers carry their units, and the page's curves and map CSV are the CLI's sweep and map for its case", async () => {
  const { page, context, problems } = await openPage(browser, `${srv.url}?eta=1.5&phi=0.3&dir=lateral&max=8`, { acceptDownloads: true });
  const map = await download(page, "export-map-csv");
  const header = map.split("\n")[0].split(",");
  assert.deepEqual(header, ["x_m", "y_m", "dx_m", "dy_m", "pressure_pa", "px_pa", "py_pa", "slipping_0_1", "sx_over_v", "sy_over_v"]);
  for (const h of header) assert.match(h, UNIT, `"${h}" carries its unit`);
  const caseText = await download(page, "export-json");
  assert.equal(map, execFileSync(CLI, ["map", "-"], { input: caseText }).toString(), "map CSV as railcontact map");
  const curves = await download(page, "export-curves-csv");
  const cli = execFileSync(CLI, ["sweep", "-", "--direction", "lateral", "--to", "0.008", "--points", "100"], { input: caseText }).toString();
  assert.equal(curves, cli, "curves CSV as railcontact sweep");
  assert.deepEqual(problems, []);
  await context.close();
});
