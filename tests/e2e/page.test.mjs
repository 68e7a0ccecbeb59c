// The real page in headless Chromium (playwright-core, Debian's chromium),
// served on a free loopback port with the page's Content-Security-Policy.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import { loadavg, cpus } from "node:os";
import { readFile, writeFile, mkdtemp } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { startServer, launchBrowser, openPage, frames, dragLatency, pageWeight } from "./harness.mjs";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const CLI = path.join(ROOT, "target/debug/railcontact");

let srv, browser;
before(async () => { srv = await startServer(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await srv?.close(); });

const text = (page, sel) => page.locator(sel).textContent();
// Row headings of the forces table: the models' labels from the core.
const LINEAR = "Kalker linear theory";
const FASTSIM = "FASTSIM (Kalker 1982)";
const EXACT = "Exact theory (Kalker 1990)";

async function setInput(page, id, value) {
  await page.fill(`#in-${id}`, String(value));
  await page.locator(`#in-${id}`).dispatchEvent("input");
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

// Everything the page shows as numbers, and a fingerprint of each canvas.
async function snapshot(page) {
  return page.evaluate(() => {
    // The depth slice's summary arrives from its worker (coarse, then
    // fine) on its own time: its own test follows it.
    const numbers = [...document.querySelectorAll("#panels td, #panels .source span:not(#depth-summary)")].map((e) => e.textContent).join("|");
    const canvases = [...document.querySelectorAll("canvas")].map((c) => {
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let h = 0;
      for (let i = 0; i < d.length; i += 97) h = (h * 31 + d[i]) >>> 0;
      return h;
    });
    return { numbers, canvases };
  });
}

async function distinctColours(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 5) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
    return seen.size;
  }, id);
}

function forcesTable(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll("#forces-table tbody tr")].map((tr) => {
    const cells = [...tr.querySelectorAll("td")].map((td) => td.childNodes[0]?.textContent ?? "");
    return [tr.querySelector("th").textContent, cells];
  })));
}

test("loads without console errors, failed or foreign requests, and within its CSP", async () => {
  const { page, context, problems } = await openPage(browser, srv.url);
  const violations = await page.evaluate(() => window.__cspViolations);
  assert.deepEqual(violations, []);
  assert.notEqual(await text(page, "#out-a"), "–");
  // Preset 0 at start, with its note; the swatches take the core's colours.
  assert.equal(await page.inputValue("#preset"), "0");
  assert.match(await text(page, "#preset-note"), /^460 mm wheel on a 300 mm rail head/);
  const swatch = await page.evaluate(() => {
    const l = document.getElementById("show-fastsim").parentElement;
    return { colour: getComputedStyle(l.querySelector(".swatch")).backgroundColor, title: l.title };
  });
  assert.equal(swatch.colour, "rgb(204, 0, 102)");
  assert.match(swatch.title, /Kalker, Vehicle System Dynamics 11/);
  assert.equal(await page.locator("#show-exact").count(), 0, "no exact toggle while the exact theory is off");
  assert.deepEqual(problems, []);
  await context.close();
});

test("every canvas is drawn, not blank", async () => {
  const { page, context } = await openPage(browser, srv.url);
  for (const id of ["ellipse-canvas", "curves-canvas", "map-canvas"]) {
    assert.ok(await distinctColours(page, id) > 6, `${id} looks blank`);
  }
  await context.close();
});

const state = (page) => page.evaluate(() => window.railcontactState);

test("every input changes the outputs, through the case the core hands out", async () => {
  const { page, context, problems } = await openPage(browser, srv.url);
  const changes = { ba: 0.5, csum: 5, load: 150, mu: 0.25, speed: 40, E: 190, nu: 0.45, xi: 3, eta: 2, phi: 0.8, grid: 30 };
  for (const [id, value] of Object.entries(changes)) {
    const before = await snapshot(page);
    await setInput(page, id, value);
    const after = await snapshot(page);
    assert.notDeepEqual(after, before, `changing ${id} changed nothing`);
  }
  // The case is the CLI's JSON in SI units, converted by the core.
  const c = (await state(page)).case;
  assert.equal(c.normal_load, 150000);
  assert.equal(c.creepage.longitudinal, 0.003);
  assert.equal(c.material.youngs_modulus, 190e9);
  assert.equal(c.fastsim.nx, 30);
  assert.equal(c.fastsim.ny, 30, "the grid box sets the square grid");
  for (const [id, value] of [["contact-mode", "radii"], ["contact-mode", "semi_axes"], ["kalker-method", "handbook_fit"], ["fastsim-bound", "parabolic"], ["fastsim-flex", "one"], ["sweep-direction", "spin"]]) {
    const before = await snapshot(page);
    await page.selectOption(`#${id}`, value);
    await frames(page);
    assert.notDeepEqual(await snapshot(page), before, `choosing ${id} = ${value} changed nothing`);
  }
  // Giving the modulus as G converts it (the same steel, the same numbers).
  const beforeG = await snapshot(page);
  await page.selectOption("#modulus-kind", "shear");
  await frames(page);
  assert.deepEqual((await snapshot(page)).numbers, beforeG.numbers);
  assert.equal(await page.isVisible("#in-G"), true);
  assert.ok(Math.abs(Number(await page.inputValue("#in-G")) - 190 / 2.9) < 1e-9, "G = E / (2 (1 + nu)), E = 190 GPa, nu = 0.45");
  const s = (await state(page)).case;
  assert.deepEqual(Object.keys(s.contact), ["semi_axes"]);
  assert.equal(s.kalker.method, "handbook_fit");
  assert.equal(s.fastsim.bound, "parabolic");
  assert.equal(s.fastsim.flexibility, "one");
  assert.ok(s.material.shear_modulus > 0 && s.material.youngs_modulus === undefined);
  for (const [id, value] of [["sa", 8], ["sb", 4], ["G", 70]]) {
    const before = await snapshot(page);
    await setInput(page, id, value);
    assert.notDeepEqual(await snapshot(page), before, `changing ${id} changed nothing`);
  }
  // Only the inputs of the current contact mode and modulus are shown.
  assert.equal(await page.isVisible("#in-sa"), true);
  assert.equal(await page.isVisible("#in-ba"), false);
  assert.equal(await page.isVisible("#in-E"), false);
  // The slider moves the number box and the results.
  const before = await snapshot(page);
  await page.locator("#range-xi").fill("5");
  await frames(page);
  assert.equal(await page.inputValue("#in-xi"), "5");
  assert.equal((await state(page)).case.creepage.longitudinal, 0.005);
  assert.notDeepEqual(await snapshot(page), before);
  // The box moves the slider.
  await setInput(page, "xi", -2.5);
  assert.equal(await page.inputValue("#range-xi"), "-2.5");
  assert.deepEqual(problems, []);
  await context.close();
});

test("a bad value shows the core's message beside its input, leaves the case and keeps the last result", async () => {
  const { page, context } = await openPage(browser, srv.url);
  const good = await snapshot(page);
  const goodCase = (await state(page)).case;
  await setInput(page, "nu", 0.7);
  assert.match(await text(page, "#msg-nu"), /material\.poisson_ratio = 0\.7 is out of range: allowed 0 <= nu <= 0\.5/);
  assert.equal(await page.getAttribute("#in-nu", "aria-invalid"), "true");
  assert.equal(await page.inputValue("#in-nu"), "0.7", "the box keeps the user's text");
  assert.match(await text(page, "#status"), /Not updated: fix Poisson's ratio/);
  assert.deepEqual((await snapshot(page)).numbers, good.numbers, "the last good result stays");
  // While an input is rejected the page does not update at all.
  await setInput(page, "load", 150);
  assert.deepEqual((await snapshot(page)).numbers, good.numbers, "no update while an input is rejected");
  assert.deepEqual((await state(page)).case, goodCase);
  await setInput(page, "nu", 0.28);
  assert.equal(await page.getAttribute("#in-nu", "aria-invalid"), null);
  assert.equal(await text(page, "#msg-nu"), "");
  assert.equal((await state(page)).case.normal_load, 150000, "the fix lets the held edit through");
  await setInput(page, "load", "abc");
  assert.match(await text(page, "#msg-load"), /^normal_load: not a decimal number: enter a number in kN \(allowed 1e-3 N <= N <= 1e7 N\)$/);
  await setInput(page, "load", "0x10");
  assert.match(await text(page, "#msg-load"), /not a decimal number/);
  await setInput(page, "load", 100);
  await setInput(page, "ba", -2);
  assert.match(await text(page, "#msg-ba"), /b_over_a/);
  await setInput(page, "ba", 0.752);
  await setInput(page, "xi", 5000);
  assert.match(await text(page, "#msg-xi"), /creepage\.longitudinal = 5 is out of range/);
  await setInput(page, "xi", 1);
  await setInput(page, "grid", 2.5);
  assert.match(await text(page, "#msg-grid"), /fastsim\.nx/);
  await setInput(page, "grid", 40);
  await page.fill("#sweep-max", "0");
  await page.locator("#sweep-max").dispatchEvent("input");
  await frames(page);
  assert.match(await text(page, "#msg-sweep-max"), /sweep\.to = 0 is out of range/);
  assert.equal(await page.getAttribute("#sweep-max", "aria-invalid"), "true");
  await page.fill("#sweep-max", "12");
  await page.locator("#sweep-max").dispatchEvent("input");
  await frames(page);
  assert.equal(await text(page, "#msg-sweep-max"), "");
  assert.match(await text(page, "#status"), /Updated in/);
  const body = await page.locator("body").innerText();
  assert.ok(!/NaN|Infinity|undefined/.test(body), "no NaN, Infinity or undefined on screen");
  await context.close();
});

test("the URL holds the whole state and round-trips; rejected URL values are shown, not replaced", async () => {
  const { page, context } = await openPage(browser, srv.url);
  await setInput(page, "xi", 2.5);
  await setInput(page, "phi", 0.4);
  await page.selectOption("#sweep-direction", "lateral");
  await page.click("#show-tanh");
  await frames(page);
  const url = page.url();
  assert.match(url, /xi=2\.5/);
  assert.match(url, /hide=tanh/);
  const shown = await snapshot(page);
  const second = await openPage(browser, url);
  assert.equal(await second.page.inputValue("#in-xi"), "2.5");
  assert.equal(await second.page.inputValue("#sweep-direction"), "lateral");
  assert.equal(await second.page.isChecked("#show-tanh"), false);
  assert.deepEqual((await snapshot(second.page)).numbers, shown.numbers);
  assert.deepEqual((await state(second.page)).case, (await state(page)).case);
  await second.context.close();
  // Hostile parameters go to the core as text and into inputs' values,
  // never in as HTML; the rejected ones stay in their boxes, marked.
  const hostile = await openPage(browser, `${srv.url}?xi=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&mode=evil&mu=0.2`);
  assert.equal(await hostile.page.locator("img").count(), 0);
  assert.equal(await hostile.page.inputValue("#in-xi"), "<img src=x onerror=alert(1)>");
  assert.equal(await hostile.page.getAttribute("#in-xi", "aria-invalid"), "true");
  assert.match(await text(hostile.page, "#msg-xi"), /creepage\.longitudinal: not a decimal number/);
  assert.equal(await hostile.page.inputValue("#contact-mode"), "shape");
  assert.equal(await hostile.page.inputValue("#in-mu"), "0.2");
  assert.match(await text(hostile.page, "#status"), /^URL values rejected: mode \(contact: "evil" is not one of shape, radii, curvatures, semi_axes, profiles\); xi \(creepage\.longitudinal: not a decimal number: .*\)\. The results shown are for the case without them \(preset values\)\.$/);
  const hc = (await state(hostile.page)).case;
  assert.equal(hc.creepage.longitudinal, 0.001, "the preset's value is used");
  assert.equal(hc.friction, 0.2);
  assert.deepEqual(hostile.problems, []);
  await hostile.context.close();
  await context.close();
});

test("the CONTACT tractcurv preset: its sweep range, Modified FASTSIM's k and mu, a curve that peaks and falls", async () => {
  const { page, context, problems } = await openPage(browser, srv.url);
  const i = await page.evaluate(() => [...document.querySelectorAll("#preset option")].findIndex((o) => /tractcurv/.test(o.textContent)));
  assert.ok(i > 0, "the preset is in the menu");
  await page.selectOption("#preset", String(i));
  await page.waitForFunction(() => window.railcontactState?.case?.fastsim?.modified !== undefined);
  await frames(page);
  assert.match(await text(page, "#preset-note"), /CONTACT's example tractcurv/);
  assert.equal(await page.inputValue("#sweep-direction"), "longitudinal");
  assert.equal(await page.inputValue("#sweep-max"), "250", "the preset's own sweep range");
  const { report } = await state(page);
  assert.ok(report.fastsim.friction_used < 0.36 && report.fastsim.reduction_factor < 0.2);
  assert.match(await text(page, "#out-grid"), /Modified FASTSIM k = 0\.\d+, μ = 0\.\d+/);
  const [csvDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-curves-csv")]);
  const csv = (await readFile(await csvDl.path(), "utf8")).trim().split("\n");
  const col = csv[0].split(",").indexOf("fastsim_f_over_mu_n");
  const f = csv.slice(1).map((l) => Number(l.split(",")[col]));
  assert.equal(f.length, 100);
  const peak = Math.max(...f);
  const at = f.indexOf(peak);
  assert.ok(at > 1 && at < 20, `peak at point ${at}`);
  assert.ok(f[99] < 0.6 * peak, `falls: ${f[99]} vs ${peak}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test("presets, reset, the contact modes and the exact toggle go through the core", async () => {
  const { page, context, problems } = await openPage(browser, srv.url);
  await page.selectOption("#preset", "2");
  await frames(page);
  assert.match(await text(page, "#preset-note"), /^Flange root on the gauge corner/);
  assert.equal(await page.inputValue("#contact-mode"), "radii");
  assert.equal(await page.inputValue("#sweep-direction"), "spin");
  assert.equal(await page.inputValue("#sweep-max"), "5");
  assert.equal(await text(page, "#sweep-unit"), "rad/m");
  assert.equal(await page.inputValue("#in-rwt"), "15");
  assert.equal(await page.inputValue("#in-rrl"), "", "a flat surface is an empty box");
  assert.equal((await state(page)).case.contact.radii.rail_longitudinal, null);
  // An empty box is null where the field allows it.
  await setInput(page, "rrt", "");
  assert.equal((await state(page)).case.contact.radii.rail_transverse, null);
  assert.equal(await page.getAttribute("#in-rrt", "aria-invalid"), null);
  // Gap curvatures keep the ellipse.
  const a = await text(page, "#out-a");
  await page.selectOption("#contact-mode", "curvatures");
  await frames(page);
  assert.deepEqual(Object.keys((await state(page)).case.contact), ["curvatures"]);
  assert.equal(await text(page, "#out-a"), a);
  await page.click("#reset");
  await frames(page);
  assert.equal(await page.inputValue("#preset"), "0");
  assert.equal(await page.inputValue("#contact-mode"), "shape");
  assert.equal(await page.inputValue("#in-xi"), "1");
  // The exact theory: its input, discretisation and toggle only while on.
  assert.equal(await page.isVisible("#in-exactn"), false);
  await page.check("#exact-on");
  await frames(page);
  assert.equal(await page.isVisible("#in-exactn"), true);
  assert.equal(await page.inputValue("#in-exactn"), String((await state(page)).case.exact.n));
  assert.equal(await page.isVisible("#exact-scheme"), true);
  assert.equal(await page.locator("#show-exact").count(), 1);
  assert.equal(await page.isVisible("#panel-exact"), true);
  await page.uncheck("#exact-on");
  await frames(page);
  assert.equal((await state(page)).case.exact, undefined);
  assert.equal(await page.locator("#show-exact").count(), 0);
  assert.equal(await page.isVisible("#panel-exact"), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test("hovering the charts reads out the curves and the element under the pointer", async () => {
  const { page, context } = await openPage(browser, srv.url);
  await page.locator("#curves-canvas").scrollIntoViewIfNeeded();
  const box = await page.locator("#curves-canvas").boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  const readout = await text(page, "#curves-readout");
  assert.match(readout, /longitudinal creepage ξ = [0-9.]+ ‰/);
  assert.match(readout, /Vermeulen-Johnson [0-9.]+/);
  assert.match(readout, /FASTSIM \(Kalker 1982\) [0-9.]+/);
  assert.ok(await distinctColours(page, "curves-overlay") > 2, "the crosshair is drawn");
  await page.locator("#map-canvas").scrollIntoViewIfNeeded();
  const map = await page.locator("#map-canvas").boundingBox();
  await page.mouse.move(map.x + map.width * 0.5, map.y + map.height * 0.45);
  assert.match(await text(page, "#map-readout"), /pressure [0-9.]+ MPa, traction .* (adhesion|slip)/);
  await page.mouse.move(map.x + 3, map.y + 3);
  assert.match(await text(page, "#map-readout"), /^$|outside the contact/);
  await context.close();
});

test("charts in words and by keyboard: text alternatives from the core, arrow keys move the read-out, sliders speak their unit", async () => {
  const { page, context, problems } = await openPage(browser, srv.url);
  const alt = (id) => page.locator(`#${id}`).getAttribute("aria-label");
  assert.equal(await page.locator("#curves-canvas").getAttribute("role"), "img");
  assert.match(await alt("curves-canvas"), /^Saturation curves F\/\(mu N\) against longitudinal creepage .*at the operating point 1 ‰: .*FASTSIM \(Kalker 1982\) 0\.\d+/);
  assert.match(await alt("map-canvas"), /slip over 7\.5\d* % of the area/);
  assert.match(await alt("ellipse-canvas"), /a = 7\.193 mm/);
  await page.locator("#curves-canvas").focus();
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Shift+ArrowUp");
  assert.match(await text(page, "#curves-readout"), /pointer F\/μN = /, "the keyboard cursor reads out the curves");
  await page.locator("#map-canvas").focus();
  await page.keyboard.press("ArrowLeft");
  assert.match(await text(page, "#map-readout"), /element at|outside/);
  assert.equal(await page.locator("#range-load").getAttribute("aria-valuetext"), "100 kN");
  await setInput(page, "ba", 0.5);
  assert.equal(await page.locator("#range-ba").getAttribute("aria-valuetext"), "0.5", "the log slider speaks b/a, not its decade");
  assert.deepEqual(problems, []);
  await context.close();
});

// A canvas's fingerprint (every 97th byte hashed).
const canvasHash = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 97) h = (h * 31 + d[i]) >>> 0;
  return h;
}, id);

// The fine slice of the current case is drawn (the page marks which
// slice of its latest case it shows).
const fineSlice = (page) => page.waitForFunction(() => document.body.dataset.depth === "fine" && /fine grid/.test(document.getElementById("depth-summary").textContent), null, { timeout: 20000 });

test("below the surface: the depth slice and the shakedown map follow the sliders, with read-outs, choices and exports", async () => {
  const { page, context, problems } = await openPage(browser, srv.url, { acceptDownloads: true });
  await fineSlice(page);
  const summary = () => text(page, "#depth-summary");
  const first = await summary();
  // The default tread contact: von Mises largest at the trailing edge's
  // surface under FASTSIM's traction (mu = 0.4), in MPa, on 125 x 41 points.
  assert.match(first, /^Largest von Mises σ_vM: \d+ MPa at x = -?[\d.]+ mm, z = [\d.]+ mm \([\d.]+ a\)\. 125 × 41 points \(fine grid\)\.$/);
  assert.ok(await distinctColours(page, "depth-canvas") > 20, "the depth slice is drawn");
  assert.ok(await distinctColours(page, "shakedown-canvas") > 6, "the shakedown map is drawn");
  assert.match(await page.locator("#depth-canvas").getAttribute("aria-label"), /^Depth slice of the von Mises σ_vM: Largest/);
  const load0 = await text(page, "#out-load-factor");
  assert.equal(load0, "4.091", "p0/k = p0 / 300 MPa");
  assert.equal(await text(page, "#out-fi-surf"), "-0.107");
  // The flash temperature of FASTSIM's slip at 20 m/s, hottest at the
  // trailing edge (x = -a), and the wear number T-gamma = |Fx xi|.
  const rise0 = Number(await text(page, "#out-max-rise"));
  assert.ok(rise0 > 0 && rise0 < 100, `largest rise ${rise0} K`);
  assert.match(await text(page, "#out-max-rise-at"), /^x = -7\.\d+ mm, y = -?[\d.]+ mm$/);
  const fx = Number((await forcesTable(page))[FASTSIM][0]);
  assert.ok(Math.abs(Number(await text(page, "#out-tgamma")) - Math.abs(fx) * 1e3 * 1e-3) < 0.01, "T-gamma = |Fx xi| at xi = 1 per mille");
  assert.equal(await text(page, "#out-wear-regime"), "mild");
  assert.ok(await distinctColours(page, "temperature-canvas") > 6, "the temperature map is drawn");
  const temp0 = await canvasHash(page, "temperature-canvas");
  const map0 = await canvasHash(page, "shakedown-canvas");
  const depth0 = await canvasHash(page, "depth-canvas");
  // Drag the load slider over several steps: each step asks for a coarse
  // slice at once (from its worker) and the fine one when the drag stops.
  for (const v of [110, 125, 140, 160, 180]) {
    await page.locator("#range-load").fill(String(v));
    await page.waitForFunction((v) => window.railcontactState.case.normal_load === v * 1000, v);
  }
  const dragTimes = await page.evaluate(() => window.railcontactTimings.slice(-5));
  await page.waitForFunction(() => /coarse grid|fine grid/.test(document.getElementById("depth-summary").textContent));
  await fineSlice(page);
  const after = await summary();
  assert.notEqual(after, first, "the slice follows the load");
  assert.notEqual(await canvasHash(page, "depth-canvas"), depth0);
  assert.notEqual(await text(page, "#out-load-factor"), load0, "the load factor follows the load");
  assert.notEqual(await canvasHash(page, "shakedown-canvas"), map0, "the operating point moves");
  assert.notEqual(await canvasHash(page, "temperature-canvas"), temp0, "the temperature map follows the load");
  assert.notEqual(Number(await text(page, "#out-max-rise")), rise0);
  await page.locator("#temperature-canvas").focus();
  await page.keyboard.press("ArrowLeft");
  assert.match(await text(page, "#temperature-readout"), /^x = -?[\d.]+ mm, y = -?[\d.]+ mm: (surface temperature rise [\d.]+ K|outside the rows of the contact)$/);
  // Largest von Mises grows with the load (p0 ~ N^(1/3)).
  const mpa = (t) => Number(/: (-?[\d.]+) MPa/.exec(t)[1]);
  assert.ok(mpa(after) > mpa(first), `${after} vs ${first}`);
  // Another measure is a redraw of the same slice; another plane a new one.
  await page.selectOption("#depth-measure", "orthogonal_shear");
  assert.match(await summary(), /^Largest magnitude orthogonal shear τ_xz: -?[\d.]+ MPa/);
  await page.selectOption("#depth-plane", "yz");
  await fineSlice(page);
  assert.match(await summary(), /at y = .*fine grid/);
  assert.equal((await state(page)).case.subsurface.plane, "yz", "the plane is the case's subsurface.plane");
  await page.selectOption("#depth-traction", "normal");
  await fineSlice(page);
  assert.equal((await state(page)).case.subsurface.traction, "normal");
  // Read-outs by pointer and keyboard.
  await page.locator("#depth-canvas").scrollIntoViewIfNeeded();
  const box = await page.locator("#depth-canvas").boundingBox();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.4);
  assert.match(await text(page, "#depth-readout"), /^y = -?[\d.]+ mm, z = [\d.]+ mm: orthogonal shear τ_xz -?[\d.]+ MPa · σxx/);
  await page.locator("#shakedown-canvas").focus();
  await page.keyboard.press("ArrowUp");
  assert.match(await text(page, "#shakedown-readout"), /^f = [\d.]+, p0\/k = [\d.]+: (elastic|elastic shakedown|plastic shakedown|ratchetting), FI_surf = f − k\/p0 = -?[\d.]+$/);
  // The URL keeps the measure and the choices.
  const url = new URL(page.url());
  assert.equal(url.searchParams.get("measure"), "orthogonal_shear");
  assert.equal(url.searchParams.get("plane"), "yz");
  // The slice's CSV is railcontact subsurface's.
  const [csv] = await Promise.all([page.waitForEvent("download"), page.click("#export-depth-csv")]);
  const lines = (await readFile(await csv.path(), "utf8")).trim().split("\n");
  assert.equal(lines[0], "x_m,y_m,z_m,sxx_pa,syy_pa,szz_pa,sxy_pa,sxz_pa,syz_pa,von_mises_pa,tresca_pa");
  assert.equal(lines.length, 1 + 125 * 41);
  // A bad k names its field and range; the map keeps its last result.
  const kept = await canvasHash(page, "shakedown-canvas");
  await setInput(page, "k", "0.5");
  assert.match(await text(page, "#msg-k"), /material\.shear_yield_strength = 500000 is out of range: allowed 1e6 Pa <= k <= 1e10 Pa/);
  assert.equal(await canvasHash(page, "shakedown-canvas"), kept);
  const body = await page.evaluate(() => document.body.innerText);
  assert.doesNotMatch(body, /NaN|Infinity|undefined/);
  console.log(`# depth slice: the page's own update per load-slider step ${dragTimes.map((t) => t.toFixed(1)).join(", ")} ms (the slice itself comes from its worker)`);
  assert.deepEqual(problems, []);
  await context.close();
});

test("canvases are sharp at devicePixelRatio 2 and the page fits 360 px", async () => {
  const { page, context } = await openPage(browser, srv.url, { viewport: { width: 360, height: 800 }, deviceScaleFactor: 2 });
  const sizes = await page.evaluate(() => [...document.querySelectorAll("canvas.chart:not(.overlay)")].filter((c) => c.clientWidth > 0).map((c) => [c.width, c.clientWidth]));
  assert.ok(sizes.length >= 3);
  for (const [backing, css] of sizes) assert.ok(Math.abs(backing - 2 * css) <= 2, `backing ${backing} px for ${css} CSS px`);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  assert.ok(overflow <= 0, `the page scrolls sideways by ${overflow} px at 360 px`);
  await context.close();
});

test("the dist folder is self-contained and renders", async () => {
  const dist = await startServer(path.join(ROOT, "dist"));
  try {
    const { page, context, problems } = await openPage(browser, dist.url);
    assert.notEqual(await text(page, "#out-a"), "–");
    assert.deepEqual(problems, []);
    await context.close();
  } finally {
    await dist.close();
  }
});

test("the exact theory runs in a worker with progress, joins the table and curves, and restarts when an input changes", async () => {
  const { page, context, problems } = await openPage(browser, `${srv.url}?exact=1&exactn=20&xi=2`);
  assert.equal(await page.isVisible("#panel-exact"), true);
  await page.waitForFunction(() => /done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
  const table = await forcesTable(page);
  assert.ok(EXACT in table, "the exact theory has a row in the forces table");
  const exactFx = Number(table[EXACT][0]);
  const fastsimFx = Number(table[FASTSIM][0]);
  assert.equal(await page.evaluate(() => document.getElementById("exact-progress").value), 1);
  assert.equal(await page.isVisible("#show-exact"), true, "the exact model's toggle while the exact theory is on");
  assert.equal((await state(page)).case.exact.n, 20);
  assert.ok(exactFx < 0 && Math.abs(exactFx / fastsimFx - 1) < 0.2, `exact ${exactFx} kN vs FASTSIM ${fastsimFx} kN`);
  assert.ok(await distinctColours(page, "exact-canvas") > 6, "the exact map is drawn");
  // A change cancels the running job and starts a new one; the page keeps
  // answering while the worker computes.
  const t0 = Date.now();
  await setInput(page, "xi", 4);
  assert.ok(Date.now() - t0 < 1000, "the page did not freeze");
  await page.waitForFunction(() => /done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
  const after = Number((await forcesTable(page))[EXACT][0]);
  assert.notEqual(after, exactFx);
  // The discretisation select goes into the case and the URL. At small
  // creepage (0.5 per mille, nearly linear theory) the two schemes differ
  // by their discretisation error, 3.7 % in c11 at n = 20.
  assert.equal(await page.isVisible("#exact-scheme"), true);
  const settled = async (change) => {
    await change();
    await page.waitForFunction(() => !/done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
    await page.waitForFunction(() => /done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
    return Number((await forcesTable(page))[EXACT][0]);
  };
  const second = await settled(() => setInput(page, "xi", 0.5));
  const first = await settled(() => page.selectOption("#exact-scheme", "first_order"));
  assert.ok(first < second && first / second < 1.1, `first order ${first} kN vs second order ${second} kN`);
  await page.waitForURL(/scheme=first_order/);
  assert.deepEqual(problems, []);
  await context.close();
});

test("FaStrip: toggle, form, its map panel with the other slip boundaries, forces row and exports as railcontact eval/map; differences from the exact theory", async () => {
  const { page, context, problems } = await openPage(browser, `${srv.url}?fastrip=1&fastripn=30&phi=0.3`, { acceptDownloads: true });
  assert.equal(await page.isVisible("#panel-fastrip"), true);
  assert.ok(await distinctColours(page, "fastrip-canvas") > 6, "the FaStrip map is drawn");
  assert.equal(await page.isVisible("#show-fastrip"), true, "FaStrip's curve toggle while it is on");
  const st = await state(page);
  assert.deepEqual(st.case.fastrip, { nx: 30, ny: 30, variant: "modified" });
  const [jsonDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const caseText = await readFile(await jsonDl.path(), "utf8");
  const report = JSON.parse(execFileSync(CLI, ["eval", "-"], { input: caseText }).toString());
  const table = await forcesTable(page);
  const FASTRIP = "FaStrip (Sichani 2016)";
  assert.ok(Math.abs(Number(table[FASTRIP][0]) - report.fastrip.fx / 1e3) <= 1e-3 * Math.abs(report.fastrip.fx / 1e3), "FaStrip Fx as the CLI");
  assert.equal(st.report.fastrip.fy, report.fastrip.fy, "the page's report is the CLI's to the digit");
  const [csvDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-fastrip-csv")]);
  const csv = await readFile(await csvDl.path(), "utf8");
  assert.equal(csv, execFileSync(CLI, ["map", "-", "--model", "fastrip"], { input: caseText }).toString(), "map CSV as railcontact map --model fastrip");
  const [svgDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-fastrip-svg")]);
  const svg = await readFile(await svgDl.path(), "utf8");
  assert.match(svg, /FASTSIM \(Kalker 1982\) slip boundary/, "FASTSIM's slip boundary over FaStrip's map");
  const [curvesDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-curves-csv")]);
  assert.match((await readFile(await curvesDl.path(), "utf8")).split("\n")[0], /,fastsim_f_over_mu_n,fastrip_f_over_mu_n$/);
  // The form goes into the case and the URL.
  await page.selectOption("#fastrip-variant", "original");
  await frames(page);
  assert.equal((await state(page)).case.fastrip.variant, "original");
  await page.waitForURL(/strip=original/);
  // With the exact theory: its boundary joins the maps, the table notes
  // each difference, and the curves can show the differences.
  assert.equal(await page.isVisible("#curves-difference"), false, "no difference toggle without the exact theory");
  await page.locator("#exact-on").check();
  await setInput(page, "exactn", 16);
  await page.waitForFunction(() => /done/.test(document.getElementById("exact-status").textContent), null, { timeout: 60000 });
  const notes = await page.evaluate(() => [...document.querySelectorAll("#forces-table .diff")].map((e) => e.textContent));
  assert.ok(notes.filter((n) => /^[+-]\d\.\d{3} vs\u00a0exact$/.test(n)).length >= 10, notes.join("|"));
  assert.ok(notes.some((n) => /^±\u00a0/.test(n)), "the exact row shows its error estimate");
  const before = await snapshot(page);
  await page.locator("#curves-difference").check();
  await frames(page);
  assert.notDeepEqual(await snapshot(page), before, "the curves are redrawn as differences");
  const [svg2] = await Promise.all([page.waitForEvent("download"), page.click("#export-map-svg")]);
  assert.match(await readFile(await svg2.path(), "utf8"), /Exact theory slip boundary/);
  // Off: the section and the panel go.
  await page.locator("#fastrip-on").uncheck();
  await frames(page);
  assert.equal(await page.isVisible("#panel-fastrip"), false);
  assert.ok(!(await state(page)).case.fastrip, "no fastrip section");
  assert.deepEqual(problems, []);
  await context.close();
});

test("embed mode shows one panel without chrome", async () => {
  const { page, context } = await openPage(browser, `${srv.url}?embed=map&xi=3`, { viewport: { width: 640, height: 520 } });
  assert.equal(await page.isVisible("#panel-map"), true);
  for (const hiddenId of ["panel-curves", "panel-contact", "inputs", "preset"]) {
    assert.equal(await page.isVisible(`#${hiddenId}`), false, `${hiddenId} is hidden`);
  }
  assert.ok(await distinctColours(page, "map-canvas") > 6);
  await context.close();
  for (const [name, query] of [["curves", "&dir=combined&max=6&eta=1&phi=0.3"], ["contact", ""], ["kalker", ""], ["forces", ""], ["equations", ""], ["exact", "&exact=1&exactn=12"]]) {
    const e = await openPage(browser, `${srv.url}?embed=${name}${query}`, { viewport: { width: 640, height: 520 } });
    assert.equal(await e.page.isVisible(`#panel-${name}`), true, `${name} embedded`);
    assert.equal(await e.page.isVisible("#inputs"), false);
    assert.match(e.page.url(), new RegExp(`embed=${name}`), "the URL keeps the embed");
    assert.deepEqual(e.problems, [], name);
    await e.context.close();
  }
  // An exact or FaStrip embed switches its method on by itself.
  for (const name of ["exact", "fastrip"]) {
    const e = await openPage(browser, `${srv.url}?embed=${name}&exactn=12`, { viewport: { width: 640, height: 520 } });
    assert.equal(await e.page.isVisible(`#panel-${name}`), true, `${name} without its switch in the URL`);
    assert.deepEqual(e.problems, [], name);
    await e.context.close();
  }
  // An embed with a bad value says so above its panel.
  const bad = await openPage(browser, `${srv.url}?embed=curves&load=-1`, { viewport: { width: 640, height: 520 } });
  assert.equal(await bad.page.isVisible("#status"), true, "the error is shown in the embed");
  assert.match(await bad.page.locator("#status").textContent(), /load/);
  await bad.context.close();
});

test("exports carry the numbers of railcontact eval on the same case, and import restores it", async () => {
  const { page, context } = await openPage(browser, srv.url, { acceptDownloads: true });
  await setInput(page, "eta", 1.5);
  await setInput(page, "phi", 0.3);
  const [jsonDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const caseText = await readFile(await jsonDl.path(), "utf8");
  const report = JSON.parse(execFileSync(CLI, ["eval", "-"], { input: caseText }).toString());
  const table = await forcesTable(page);
  const close = (shown, value) => Math.abs(Number(shown) - value) <= 1e-3 * Math.abs(value) + 1e-9;
  assert.ok(close(table[LINEAR][0], report.linear.fx / 1e3), "linear Fx");
  assert.ok(close(table["Vermeulen-Johnson"][1], report.laws.vermeulen_johnson.fy / 1e3), "VJ Fy");
  assert.ok(close(table["Polach 2005"][0], report.laws.polach2005.fx / 1e3), "Polach 2005 Fx");
  assert.ok(close(table[FASTSIM][1], report.fastsim.fy / 1e3), "FASTSIM Fy");
  assert.ok(close(await text(page, "#out-a"), report.contact.a * 1e3), "semi-axis a");
  // Curves CSV: one column per model; the map CSV: one line per element.
  const [csvDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-curves-csv")]);
  const csv = (await readFile(await csvDl.path(), "utf8")).trim().split("\n");
  assert.equal(csv.length, 101);
  assert.equal(csv[0], ["xi_permille", ...["linear", "vermeulen_johnson", "shen_hedrick_elkins", "exponential", "tanh", "arctan", "polach2000", "polach2005", "fastsim"].map((m) => `${m}_f_over_mu_n`)].join(","));
  const [mapDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-map-csv")]);
  assert.equal((await readFile(await mapDl.path(), "utf8")).trim().split("\n").length, 40 * 40 + 1);
  const [pngDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-curves-png")]);
  const png = await readFile(await pngDl.path());
  assert.equal(png.subarray(1, 4).toString(), "PNG");
  const [svgDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-map-svg")]);
  assert.match(await readFile(await svgDl.path(), "utf8"), /^<svg/);
  // Import: a CLI case file sets the inputs.
  const imported = JSON.parse(caseText);
  imported.creepage.longitudinal = 0.004;
  await page.setInputFiles("#import-json", { name: "case.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(imported)) });
  await page.waitForFunction(() => document.getElementById("in-xi").value === "4");
  assert.equal(await text(page, "#preset-note"), "Imported case.");
  // A section the page has no input for is kept, used, named in the note
  // and exported again.
  imported.laws = { polach2005: { k_a: 0.3, k_s: 0.1, a_ratio: 0.4, b: 0.6 } };
  await page.setInputFiles("#import-json", { name: "case.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(imported)) });
  await page.waitForFunction(() => /kA = 0\.3/.test(document.getElementById("preset-note").textContent));
  await frames(page);
  const [againDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const again = JSON.parse(await readFile(await againDl.path(), "utf8"));
  assert.deepEqual(again.laws, imported.laws);
  const report2 = JSON.parse(execFileSync(CLI, ["eval", "-"], { input: JSON.stringify(again) }).toString());
  assert.ok(close((await forcesTable(page))["Polach 2005"][0], report2.laws.polach2005.fx / 1e3), "Polach 2005 Fx with the imported kA, kS");
  // A file the CLI rejects: the status line names the field, the input
  // is marked, the case stays.
  const keep = (await state(page)).case;
  imported.normal_load = -1;
  await page.setInputFiles("#import-json", { name: "bad.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(imported)) });
  await page.waitForFunction(() => /Not imported/.test(document.getElementById("status").textContent));
  assert.match(await text(page, "#status"), /normal_load = -1 is out of range/);
  assert.equal(await page.getAttribute("#in-load", "aria-invalid"), "true");
  assert.deepEqual((await state(page)).case, keep);
  await page.setInputFiles("#import-json", { name: "bad.json", mimeType: "application/json", buffer: Buffer.from("{not json") });
  await page.waitForFunction(() => /^Not imported: case: /.test(document.getElementById("status").textContent));
  await context.close();
});

test("updates within one frame: median update time for slider moves (printed)", async () => {
  const { page, context } = await openPage(browser, srv.url);
  await page.evaluate(() => { window.railcontactTimings.length = 0; });
  for (let i = 0; i < 40; i++) {
    await page.locator("#range-xi").fill(String(0.2 + 0.25 * i));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  }
  const t = await page.evaluate(() => [...window.railcontactTimings].sort((a, b) => a - b));
  assert.ok(t.length >= 20, `${t.length} updates measured`);
  const median = t[Math.floor(t.length / 2)];
  console.log(`# page update (default case, 100 points per curve, 40x40 FASTSIM): median ${median.toFixed(2)} ms over ${t.length} slider moves, p90 ${t[Math.floor(t.length * 0.9)].toFixed(2)} ms`);
  // Input to paint, for a drag of the load slider with the pointer (the
  // browser's own input events, as a user's: Chromium dispatches a drag's
  // moves at the start of a frame, before its animation callbacks): from
  // the input event's dispatch to just after that frame's rendering (a
  // message posted from the frame's animation callback arrives after it).
  // Also from the event's timestamp (when the browser took the move in),
  // which adds the wait for the frame, whatever the page does.
  const drag = await dragLatency(page, "range-load", 40);
  const fromEvent = drag.map((d) => d.fromDispatch).sort((a, b) => a - b);
  const fromStamp = drag.map((d) => d.fromStamp).sort((a, b) => a - b);
  assert.ok(drag.length >= 30, `${drag.length} input events measured`);
  const at = (v, q) => v[Math.min(v.length - 1, Math.floor(v.length * q))].toFixed(1);
  console.log(`# input to paint (load slider dragged, default case): median ${at(fromEvent, 0.5)} ms from the input event to the end of the frame that shows it, p90 ${at(fromEvent, 0.9)} ms, over ${drag.length} moves; from the event's timestamp median ${at(fromStamp, 0.5)} ms (load ${loadavg()[0].toFixed(1)} on ${cpus().length} cores)`);
  await context.close();
});


test("first complete render and page weight (printed)", async () => {
  const renders = [], inits = [], requests = [];
  for (let i = 0; i < 5; i++) {
    const { page, context } = await openPage(browser, srv.url);
    const t = await page.evaluate(() => ["railcontact-init", "railcontact-ready"].map((n) => performance.getEntriesByName(n)[0].startTime));
    requests.push(await page.evaluate(() => Math.min(...performance.getEntriesByType("resource").filter((e) => e.name.endsWith("/pkg/railcontact_bg.wasm")).map((e) => e.startTime))));
    // The module is fetched once: the preload's response serves init().
    const wasmRequests = await page.evaluate(() => performance.getEntriesByType("resource").filter((e) => e.name.endsWith("/pkg/railcontact_bg.wasm") && e.initiatorType !== "other").length);
    assert.ok(wasmRequests <= 1, `${wasmRequests} requests of the module from the page`);
    inits.push(t[0]);
    renders.push(t[1]);
    await context.close();
  }
  for (const v of [renders, inits, requests]) v.sort((a, b) => a - b);
  const gz = pageWeight();
  console.log(`# first complete render: median ${renders[2].toFixed(0)} ms of 5 loads (module requested at ${requests[2].toFixed(0)} ms, instantiated at ${inits[2].toFixed(0)} ms); page weight ${(gz / 1024).toFixed(1)} KiB gzip (HTML, JS, workers, CSS, wasm)`);
  assert.ok(gz > 0);
});

// ---- the wheel and rail panel (a contact from the profiles) ----

// A synthetic rail head in the README's convention (upright, y = 0 on the
// centre line, z = 0 on top): a 300 mm crown, flanks of slope 4 beyond
// |y| = 30 mm; 0.5 mm apart, with a comment line.
function railFile() {
  const lines = ["# synthetic rail head: y z [mm]"];
  for (let k = -72; k <= 72; k++) {
    const y = k / 2;
    const a = Math.abs(y);
    const z = a <= 30 ? -(y * y) / 600 : -1.5 - 4 * (a - 30);
    lines.push(`${y} ${z.toFixed(6)}`);
  }
  return lines.join("\n") + "\n";
}

const geometryComplete = (page) => page.waitForFunction(() => document.body.dataset.geometry === "complete", null, { timeout: 120000 });

test("wheel and rail: profiles mode drives every panel; dragging the lateral shift moves the contact point, the forces and the FASTSIM map (update timing printed)", async () => {
  const { page, context, problems } = await openPage(browser, srv.url, { acceptDownloads: true });
  const i = await page.evaluate(() => [...document.querySelectorAll("#preset option")].findIndex((o) => o.textContent === "S1002 on 60E1, 1:40, 1435 mm"));
  assert.ok(i > 0, "the preset is in the menu");
  const chosen = Date.now();
  await page.selectOption("#preset", String(i));
  await page.waitForFunction(() => window.railcontactState?.case?.contact?.profiles !== undefined);
  assert.equal(await page.inputValue("#contact-mode"), "profiles");
  assert.equal(await page.isVisible("#panel-wheelrail"), true);
  assert.equal(await page.inputValue("#in-gauge"), "1435");
  assert.equal(await page.inputValue("#in-incl"), "0.025");
  assert.equal(await page.locator("#range-y").getAttribute("aria-valuetext"), "0 mm");
  await geometryComplete(page);
  console.log(`# geometry table of S1002 on 60E1 1:40 (201 rigid contacts, delta_r, 39 conicities) complete ${Date.now() - chosen} ms after the preset was chosen`);
  assert.match(await text(page, "#geometry-status"), /all \d+ entries computed/);
  for (const id of ["wheelrail-canvas", "geometry-canvas"]) assert.ok(await distinctColours(page, id) > 6, `${id} looks blank`);
  // Drag the shift toward the left flange, step by step.
  const alt = (id) => page.locator(`#${id}`).getAttribute("aria-label");
  const steps = [];
  await page.evaluate(() => { window.railcontactTimings.length = 0; });
  for (const y of [0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5]) {
    await page.locator("#range-y").fill(String(y));
    await frames(page);
    const fastsim = (await forcesTable(page))[FASTSIM];
    steps.push({
      y,
      wheel: await text(page, "#out-pc-wheel-y"),
      angle: await text(page, "#out-pc-angle"),
      fx: fastsim[0],
      slip: await text(page, "#out-slip"),
      map: await alt("map-canvas"),
      mapPixels: (await snapshot(page)).canvases[[...(await page.$$eval("canvas", (cs) => cs.map((c) => c.id)))].indexOf("map-canvas")],
      zoom: await alt("wheelrail-canvas"),
    });
  }
  const t = await page.evaluate(() => [...window.railcontactTimings]);
  console.log(`# lateral-shift steps y = 0.5 to 6.5 mm (S1002 on 60E1 1:40, 40x40 FASTSIM, 100 points per curve), update per step: ${t.map((v) => v.toFixed(1)).join(", ")} ms`);
  const distinct = (k) => new Set(steps.map((s) => s[k])).size;
  for (const k of ["wheel", "angle", "fx", "map", "mapPixels", "zoom"]) assert.ok(distinct(k) >= 5, `${k} changed at only ${distinct(k)} of ${steps.length} steps: ${steps.map((s) => s[k]).join(" | ")}`);
  // The slip fraction moves in steps of a strip of the 40 x 40 grid.
  assert.ok(distinct("slip") >= 3, `slip fraction: ${steps.map((s) => s.slip).join(" | ")}`);
  assert.match(steps.at(-1).zoom, /^Wheel and rail profiles to scale, seen from behind, at y = 6\.5 mm/);
  assert.ok(Number(steps.at(-1).angle) > 45, `flange contact at 6.5 mm: ${steps.at(-1).angle}°`);
  assert.match(steps.at(-1).map, /slip over [0-9.]+ % of the area/);
  // The URL follows once the drag rests (it is written 250 ms after the
  // last change).
  await page.waitForFunction(() => /(^|[?&])y=6\.5(&|$)/.test(location.search));
  assert.match(page.url(), /mode=profiles/);
  // The contact of the right wheel, by its select.
  await page.selectOption("#pc-wheel", "right");
  await frames(page);
  assert.equal((await state(page)).case.contact.profiles.wheel, "right");
  assert.equal(await text(page, "#out-pc-wheel"), "right");
  // The timing figure: 40 slider moves over the table's positions.
  await page.evaluate(() => { window.railcontactTimings.length = 0; });
  for (let k = 0; k < 40; k++) {
    await page.locator("#range-y").fill(String(Math.round((-4 + 0.2 * k) * 10) / 10));
    await frames(page);
  }
  const d = await page.evaluate(() => [...window.railcontactTimings].sort((a, b) => a - b));
  assert.ok(d.length >= 20, `${d.length} updates measured`);
  console.log(`# page update while dragging the lateral shift (S1002 on 60E1, 40x40 FASTSIM, every panel): median ${d[Math.floor(d.length / 2)].toFixed(2)} ms over ${d.length} slider moves, p90 ${d[Math.floor(d.length * 0.9)].toFixed(2)} ms`);
  assert.match(await text(page, "#geometry-status"), /all \d+ entries computed/, "the drag looked the table up");
  const body = await page.locator("body").innerText();
  assert.ok(!/NaN|Infinity|undefined/.test(body), "no NaN, Infinity or undefined on screen");
  // The page's report is railcontact eval's on the exported case, to the bit.
  const [jsonDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const caseText = await readFile(await jsonDl.path(), "utf8");
  assert.ok(JSON.parse(caseText).track && JSON.parse(caseText).wheelset, "the export writes the track and wheelset");
  const report = JSON.parse(execFileSync(CLI, ["eval", "-"], { input: caseText }).toString());
  assert.deepEqual((await state(page)).report, report);
  // The exports of the panel as the CLI's geometry and conicity.
  const [geoDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-geometry-csv")]);
  const geo = await readFile(await geoDl.path(), "utf8");
  assert.equal(geo, execFileSync(CLI, ["geometry", "-", "--from", "-10", "--to", "10", "--step", "0.1"], { input: caseText }).toString(), "geometry CSV as railcontact geometry");
  const [conDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-conicity-csv")]);
  const con = (await readFile(await conDl.path(), "utf8")).trim().split("\n");
  const amps = con.slice(1).map((l) => l.split(",")[0]);
  assert.equal(amps.length, 39);
  const cliCon = execFileSync(CLI, ["conicity", "-", "--amplitudes", amps.join(",")], { input: caseText }).toString().trim().split("\n");
  assert.deepEqual(con.map((l) => l.split(",").slice(0, 2).join(",")), cliCon, "conicity as railcontact conicity");
  const [svgDl] = await Promise.all([page.waitForEvent("download"), page.click("#export-wheelrail-svg")]);
  assert.match(await readFile(await svgDl.path(), "utf8"), /right wheel: the case/);
  // Read-outs by pointer and keyboard.
  await page.locator("#wheelrail-canvas").scrollIntoViewIfNeeded();
  const box = await page.locator("#wheelrail-canvas").boundingBox();
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.5);
  assert.match(await text(page, "#wheelrail-readout"), /left rail, [0-9.]+ mm from the rail profile's origin .*rail surface at/);
  await page.locator("#geometry-canvas").focus();
  await page.keyboard.press("ArrowLeft");
  assert.match(await text(page, "#geometry-readout"), /^(y = -?[0-9.]+ mm: |amplitude )/);
  // A value out of range beside its box, with field and range.
  await setInput(page, "gauge", 2000);
  assert.match(await text(page, "#msg-gauge"), /track\.gauge = 2 is out of range: allowed 0\.3 m <= gauge <= 1\.8 m/);
  assert.equal(await page.getAttribute("#in-gauge", "aria-invalid"), "true");
  await setInput(page, "gauge", 1435);
  assert.equal(await text(page, "#msg-gauge"), "");
  assert.deepEqual(problems, []);
  await context.close();
});

test("wheel and rail: a profile file imported or dropped goes through the core, a bad one is refused in the CLI's words; the exported case imports back", async () => {
  const { page, context, problems } = await openPage(browser, `${srv.url}?mode=profiles&y=3`, { acceptDownloads: true });
  assert.equal(await page.isVisible("#panel-wheelrail"), true);
  assert.equal(await text(page, "#label-rail"), "60E1 (built in)");
  const before = await text(page, "#out-pc-rail-y");
  // A bad file: refused, the case unchanged, the CLI's message.
  const bad = "0 0\n1 -0.1\nnot a number\n";
  await page.setInputFiles("#import-rail", { name: "bad.txt", mimeType: "text/plain", buffer: Buffer.from(bad) });
  await page.waitForFunction(() => document.getElementById("msg-profile").textContent !== "");
  const file = path.join(await mkdtemp(path.join(os.tmpdir(), "railcontact-")), "bad.txt");
  await writeFile(file, bad);
  const cliBad = spawnSync(CLI, ["eval", "-"], { input: JSON.stringify({ normal_load: 1e5, contact: { profiles: {} }, track: { rail_profile: { file } } }), encoding: "utf8" });
  assert.equal(cliBad.status, 2);
  assert.equal(`error: ${await text(page, "#msg-profile")}`, cliBad.stderr.trim(), "the CLI's words for the same file");
  assert.match(await text(page, "#msg-profile"), /^track\.rail_profile\.file: line 3: expected two numbers/);
  assert.equal(await text(page, "#label-rail"), "60E1 (built in)");
  // Dropped on the rail line: a synthetic rail head.
  const dt = await page.evaluateHandle((t) => { const d = new DataTransfer(); d.items.add(new File([t], "rail.txt", { type: "text/plain" })); return d; }, railFile());
  await page.dispatchEvent("#drop-rail", "drop", { dataTransfer: dt });
  await page.waitForFunction(() => /imported, 145 points/.test(document.getElementById("label-rail").textContent));
  await frames(page);
  assert.equal(await text(page, "#msg-profile"), "");
  assert.notEqual(await text(page, "#out-pc-rail-y"), before, "the contact moved to the imported rail");
  assert.equal((await state(page)).case.track.rail_profile.points.length, 145);
  // Exported with the points inline; railcontact eval agrees; imported
  // back, the same state.
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#export-json")]);
  const caseText = await readFile(await dl.path(), "utf8");
  assert.deepEqual((await state(page)).report, JSON.parse(execFileSync(CLI, ["eval", "-"], { input: caseText }).toString()));
  await page.click("#builtin-rail");
  await frames(page);
  assert.equal(await text(page, "#label-rail"), "60E1 (built in)");
  assert.equal(await text(page, "#out-pc-rail-y"), before);
  await page.setInputFiles("#import-json", { name: "case.json", mimeType: "application/json", buffer: Buffer.from(caseText) });
  await page.waitForFunction(() => /imported, 145 points/.test(document.getElementById("label-rail").textContent));
  await frames(page);
  assert.deepEqual(JSON.parse(caseText), (await state(page)).case);
  assert.equal(await page.inputValue("#in-y"), "3");
  // The permalink says what it cannot carry.
  await page.click("#permalink");
  await page.waitForFunction(() => /imported rail profile is not in it/.test(document.getElementById("status").textContent));
  assert.deepEqual(problems, []);
  await context.close();
});
