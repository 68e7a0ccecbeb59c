// The page's and the CLI's figures of issue 14 for `make bench` (never
// part of `make test`): one line `FIGURE <key> <value>` each, read by
// benches/figures/report.py. Needs the built page (www/pkg) and the
// release CLI (target/release/railcontact).
//
// - page_update_xi, page_update_load (median and p90 [ms]): the page's own
//   update time per slider move, 40 moves of the longitudinal creepage
//   and of the load, default case (every law, 100 points per curve, 40 x
//   40 FASTSIM, every panel).
// - input_to_paint (median and p90 [ms]): the load slider dragged with the
//   pointer, from the input event to the end of the frame that shows it.
// - first_render (median of 5 fresh browser contexts [ms]): until every
//   canvas is drawn (the page's `railcontact-ready` mark), when the
//   module is instantiated and the document parsed (`railcontact-init`)
//   and when the form is built (`railcontact-form`, before the first
//   update).
// - page_weight [KiB]: gzip -9 of every file the page loads.
// - cli_fastsim_1000 [ns per element]: the marginal cost of FASTSIM
//   1000 x 1000 in a whole `railcontact eval` process, over a 10 x 10
//   case, medians of 15 runs of each, interleaved.
import { spawnSync } from "node:child_process";
import { writeFileSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { startServer, launchBrowser, openPage, frames, dragLatency, pageWeight } from "../tests/e2e/harness.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const p90 = (v) => [...v].sort((a, b) => a - b)[Math.min(v.length - 1, Math.floor(v.length * 0.9))];
const figure = (key, value) => console.log(`FIGURE ${key} ${value.toFixed(3)}`);

const srv = await startServer();
const browser = await launchBrowser();
try {
  const renders = [], inits = [], forms = [];
  for (let i = 0; i < 5; i++) {
    const { page, context } = await openPage(browser, srv.url);
    const [init, form, ready] = await page.evaluate(() => ["railcontact-init", "railcontact-form", "railcontact-ready"].map((n) => performance.getEntriesByName(n)[0].startTime));
    inits.push(init);
    forms.push(form);
    renders.push(ready);
    await context.close();
  }
  figure("first_render", median(renders));
  figure("first_render_instantiated", median(inits));
  figure("first_render_form_built", median(forms));

  const { page, context } = await openPage(browser, srv.url);
  for (const [key, id, value] of [["page_update_xi", "range-xi", (i) => 0.2 + 0.25 * i], ["page_update_load", "range-load", (i) => 60 + 2 * i]]) {
    await page.evaluate(() => { window.railcontactTimings.length = 0; });
    for (let i = 0; i < 40; i++) {
      await page.locator(`#${id}`).fill(String(value(i)));
      await frames(page);
    }
    const t = await page.evaluate(() => [...window.railcontactTimings]);
    figure(`${key}_median`, median(t));
    figure(`${key}_p90`, p90(t));
  }
  const drag = (await dragLatency(page, "range-load", 40)).map((d) => d.fromDispatch);
  figure("input_to_paint_median", median(drag));
  figure("input_to_paint_p90", p90(drag));
  await context.close();
} finally {
  await browser.close();
  await srv.close();
}

figure("page_weight", pageWeight() / 1024);

// The CLI: the partial-slip case of benches/figures/cases.rs on two grids.
const dir = mkdtempSync(path.join(tmpdir(), "railcontact-bench-"));
const caseFile = (n) => {
  const file = path.join(dir, `fastsim-${n}.json`);
  writeFileSync(file, JSON.stringify({
    material: { shear_modulus: 8.2e10, poisson_ratio: 0.25 },
    normal_load: 1e5, friction: 0.3,
    contact: { semi_axes: { a: 0.006, b: 0.006 } },
    creepage: { longitudinal: 1e-3, lateral: 5e-4, spin: 0.3 },
    fastsim: { nx: n, ny: n },
  }));
  return file;
};
const cli = path.join(ROOT, "target/release/railcontact");
const files = { 10: caseFile(10), 1000: caseFile(1000) };
const times = { 10: [], 1000: [] };
for (let r = 0; r < 15; r++) {
  for (const n of [10, 1000]) {
    const t0 = process.hrtime.bigint();
    const run = spawnSync(cli, ["eval", files[n]], { encoding: "utf8" });
    const ms = Number(process.hrtime.bigint() - t0) / 1e6;
    if (run.status !== 0) throw new Error(`railcontact eval failed: ${run.stderr}`);
    times[n].push(ms);
  }
}
figure("cli_fastsim_1000", ((median(times[1000]) - median(times[10])) * 1e6) / (1000 * 1000 - 10 * 10));
figure("cli_eval_10", median(times[10]));
