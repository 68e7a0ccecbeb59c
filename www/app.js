// railcontact page: wiring only. The case is the CLI's JSON object (SI
// units) exactly as the core hands it out; every edit goes through the
// core (setInput, setChoice, ...), which parses, checks and converts; every
// number shown, every label, unit, range, colour and the pixel-to-data
// mapping of the read-outs come from the core. This file wires events to
// calls and results to the DOM.
import init, { Calculator } from "./pkg/railcontact.js";

const $ = (id) => document.getElementById(id);
const darkQuery = window.matchMedia("(prefers-color-scheme: dark)");
const params = new URLSearchParams(location.search);
const embed = params.get("embed");

let calc = null;
let inputs = []; // calc.inputs()
let models = []; // calc.models()
let presets = []; // calc.presets()
let axes = []; // calc.sweepAxes()
let depthMeasures = []; // calc.depthMeasures(): [key, label]
let depthMeasure = "";

// ---- the state: the case (as the core hands it out) and page options ----
let kase = null;
let sweepDir = "";
let sweepMax = "";
let sweep = null; // the last valid calc.sweepSpec(sweepDir, sweepMax)
let hidden = new Set();
let exactOn = false;
let fastripOn = false;
// Inputs whose text the core rejected: key -> message. While any is
// here the page does not update (the case was not changed).
const bad = new Map();
let rendered = false;
const timings = [];

const SWEEP_KEY = "sweep-max";
const hiddenList = () => [...hidden];

// ---- building the form from calc.inputs() ----
function inputShown(meta) {
  const w = meta.when;
  if (w === "always") return true;
  if (w === "exact") return exactOn;
  if (w === "fastrip") return fastripOn;
  if (w && w.contact !== undefined) return calc.contactMode(kase) === w.contact;
  if (w && w.modulus !== undefined) return calc.modulusKind(kase) === w.modulus;
  return true;
}

function buildForm() {
  for (const meta of inputs) {
    const row = document.createElement("div");
    row.className = "field";
    row.id = `row-${meta.key}`;
    const label = document.createElement("label");
    label.id = `label-${meta.key}`;
    label.htmlFor = `in-${meta.key}`;
    label.textContent = meta.label;
    label.title = `allowed ${meta.allowed}`;
    const range = document.createElement("input");
    range.type = "range";
    range.id = `range-${meta.key}`;
    range.min = String(meta.slider_min);
    range.max = String(meta.slider_max);
    range.step = String(meta.slider_step);
    // The one visible label names both the slider and the box.
    range.setAttribute("aria-labelledby", `label-${meta.key}`);
    const box = document.createElement("input");
    box.type = "text";
    box.id = `in-${meta.key}`;
    box.setAttribute("inputmode", "decimal");
    box.setAttribute("autocomplete", "off");
    box.setAttribute("spellcheck", "false");
    box.setAttribute("aria-describedby", `msg-${meta.key}`);
    const unit = document.createElement("span");
    unit.className = "unit";
    unit.textContent = meta.unit;
    const msg = document.createElement("span");
    msg.className = "msg";
    msg.id = `msg-${meta.key}`;
    range.addEventListener("input", () => {
      const text = calc.sliderText(meta.field, Number(range.value));
      if (text === undefined) return;
      box.value = text;
      valueText(range, meta, text);
      editInput(meta, text);
    });
    box.addEventListener("input", () => {
      const pos = calc.sliderPosition(meta.field, box.value);
      if (pos !== undefined) {
        range.value = String(pos);
        valueText(range, meta, box.value);
      }
      editInput(meta, box.value);
    });
    row.append(label, range, box, unit, msg);
    $(`group-${meta.group}`).append(row);
  }
}

// A slider announces the value in the box's display unit, not its own
// position (a log slider's position is the decade).
function valueText(range, meta, text) {
  setAttr(range, "aria-valuetext", meta.unit ? `${text} ${meta.unit}` : text);
}

function mark(key, message) {
  const box = key === SWEEP_KEY ? $("sweep-max") : $(`in-${key}`);
  const msg = key === SWEEP_KEY ? $("msg-sweep-max") : $(`msg-${key}`);
  setText(msg, message);
  box.setAttribute("aria-invalid", "true");
}

function unmark(key) {
  const box = key === SWEEP_KEY ? $("sweep-max") : $(`in-${key}`);
  const msg = key === SWEEP_KEY ? $("msg-sweep-max") : $(`msg-${key}`);
  setText(msg, "");
  if (box.hasAttribute("aria-invalid")) box.removeAttribute("aria-invalid");
}

// DOM writes only where something changed: an unchanged text or
// attribute costs no style, layout or paint in the next frame.
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

function setAttr(el, name, value) {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

// The one path of a number box, slider or URL value into the case.
function editInput(meta, text) {
  try {
    kase = calc.setInput(kase, meta.field, text);
    bad.delete(meta.key);
    unmark(meta.key);
  } catch (e) {
    bad.set(meta.key, String(e?.message ?? e));
    mark(meta.key, bad.get(meta.key));
  }
  schedule();
}

function editSweepMax(text) {
  sweepMax = text;
  try {
    sweep = calc.sweepSpec(sweepDir, sweepMax);
    bad.delete(SWEEP_KEY);
    unmark(SWEEP_KEY);
  } catch (e) {
    bad.set(SWEEP_KEY, String(e?.message ?? e));
    mark(SWEEP_KEY, bad.get(SWEEP_KEY));
  }
  schedule();
}

function setSweepDirection(dir) {
  const axis = axes.find((a) => a.direction === dir) ?? axes[0];
  sweepDir = axis.direction;
  $("sweep-direction").value = sweepDir;
  $("sweep-unit").textContent = axis.unit;
  $("sweep-max").value = String(axis.default_max);
  editSweepMax($("sweep-max").value);
}

// Boxes, sliders and selects from the case. A box holding rejected text
// keeps it (and its message) while its input is shown, unless `all`.
function refreshForm(all) {
  const form = JSON.parse(calc.formState(kase));
  const texts = new Map(form.texts);
  for (const meta of inputs) {
    const shown = inputShown(meta);
    $(`row-${meta.key}`).hidden = !shown;
    if (bad.has(meta.key) && shown && !all) continue;
    bad.delete(meta.key);
    unmark(meta.key);
    const text = texts.get(meta.key) ?? "";
    $(`in-${meta.key}`).value = text;
    const pos = calc.sliderPosition(meta.field, text);
    if (pos !== undefined) $(`range-${meta.key}`).value = String(pos);
    valueText($(`range-${meta.key}`), meta, text);
  }
  $("contact-mode").value = form.mode;
  $("modulus-kind").value = form.modulus;
  const choices = new Map(form.choices);
  for (const [id, field] of CHOICES) {
    const v = choices.get(field) ?? calc.choiceDefault(field);
    if (v !== null && v !== undefined) $(id).value = v;
  }
  if (depthMeasure) $("depth-measure").value = depthMeasure;
  $("exact-on").checked = exactOn;
  $("row-exact-scheme").hidden = !exactOn;
  $("fastrip-on").checked = fastripOn;
  $("row-fastrip-variant").hidden = !fastripOn;
  refreshWheelRail();
}

const CHOICES = [
  ["kalker-method", "kalker.method"],
  ["fastsim-bound", "fastsim.bound"],
  ["fastsim-flex", "fastsim.flexibility"],
  ["exact-scheme", "exact.scheme"],
  ["fastrip-variant", "fastrip.variant"],
  ["depth-plane", "subsurface.plane"],
  ["depth-traction", "subsurface.traction"],
];
const URL_CHOICES = { method: "kalker.method", bound: "fastsim.bound", flex: "fastsim.flexibility", scheme: "exact.scheme", strip: "fastrip.variant", plane: "subsurface.plane", traction: "subsurface.traction", side: "contact.profiles.wheel", point: "contact.profiles.point" };

// A select's change through the core; a rejected value leaves the case
// and says why in the status line.
function editCase(change) {
  try {
    kase = change(kase);
  } catch (e) {
    showError(e);
    refreshForm(false);
    return;
  }
  refreshForm(false);
  schedule();
}

function wireSelects() {
  for (const [id, field] of CHOICES) {
    $(id).addEventListener("change", () => editCase((c) => calc.setChoice(c, field, $(id).value)));
  }
  $("contact-mode").addEventListener("change", () => editCase((c) => calc.setContactMode(c, $("contact-mode").value)));
  $("modulus-kind").addEventListener("change", () => editCase((c) => calc.setModulusKind(c, $("modulus-kind").value)));
  $("exact-on").addEventListener("change", () => {
    exactOn = $("exact-on").checked;
    buildToggles();
    editCase((c) => calc.setExact(c, exactOn));
  });
  $("curves-difference").addEventListener("change", () => {
    calc.setCurvesDifference($("curves-difference").checked);
    if (rendered) paintCurves();
  });
  $("fastrip-on").addEventListener("change", () => {
    fastripOn = $("fastrip-on").checked;
    buildToggles();
    editCase((c) => calc.setFastrip(c, fastripOn));
  });
  for (const [key, label] of depthMeasures) {
    const o = document.createElement("option");
    o.value = key;
    o.textContent = label;
    $("depth-measure").append(o);
  }
  $("depth-measure").value = depthMeasure;
  $("depth-measure").addEventListener("change", () => {
    depthMeasure = $("depth-measure").value;
    if (rendered) {
      paintDepth();
      paintDepthView();
    }
    writeUrl();
  });
  $("sweep-direction").addEventListener("change", () => setSweepDirection($("sweep-direction").value));
  $("sweep-max").addEventListener("input", () => editSweepMax($("sweep-max").value));
  const sel = $("preset");
  presets.forEach((p, i) => {
    const o = document.createElement("option");
    o.value = String(i);
    o.textContent = p.name;
    sel.append(o);
  });
  sel.addEventListener("change", () => applyPreset(Number(sel.value)));
  $("reset").addEventListener("click", () => applyPreset(0));
}

function buildToggles() {
  $("row-difference").hidden = !exactOn;
  const box = $("law-toggles");
  box.replaceChildren();
  for (const m of models) {
    if (m.key === "exact" && !exactOn) continue;
    if (m.key === "fastrip" && !fastripOn) continue;
    const label = document.createElement("label");
    label.title = m.source;
    const cb = document.createElement("input");
    cb.type = "checkbox";
    cb.checked = !hidden.has(m.key);
    cb.id = `show-${m.key}`;
    cb.addEventListener("change", () => {
      if (cb.checked) hidden.delete(m.key);
      else hidden.add(m.key);
      if (rendered) paintCurves();
      writeUrl();
    });
    const sw = document.createElement("span");
    sw.className = "swatch";
    // CSSOM, allowed under the page's CSP (inline style attributes are not).
    sw.style.backgroundColor = m.colour;
    label.append(cb, sw, document.createTextNode(m.label));
    box.append(label);
  }
}

function applyPreset(i) {
  const p = presets[i] ?? presets[0];
  $("preset").value = String(presets.indexOf(p));
  kase = calc.presetCase(presets.indexOf(p));
  exactOn = false;
  fastripOn = false;
  hidden = new Set();
  bad.clear();
  refreshForm(true);
  buildToggles();
  setSweepDirection(p.sweep);
  // A preset's own sweep range (the core's number, display units).
  if (p.sweep_max !== undefined) {
    $("sweep-max").value = String(p.sweep_max);
    editSweepMax($("sweep-max").value);
  }
  $("preset-note").textContent = p.note;
  schedule();
}

// ---- the URL: the inputs' keys with their display texts ----
// The URL follows the case once the inputs settle, not at every frame of
// a drag: history.replaceState costs milliseconds, and Chromium refuses
// more than about 200 calls in 10 seconds. The permalink button writes it
// at once.
let urlTimer = 0;
function writeUrlSoon() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(writeUrl, 250);
}

function writeUrl() {
  clearTimeout(urlTimer);
  if (!kase) return;
  const q = new URLSearchParams();
  const form = JSON.parse(calc.formState(kase));
  q.set("mode", form.mode);
  q.set("modulus", form.modulus);
  const choices = new Map(form.choices);
  for (const [key, field] of Object.entries(URL_CHOICES)) {
    const v = choices.get(field);
    if (v !== null && v !== undefined) q.set(key, v);
  }
  for (const [key, t] of form.texts) {
    if (t !== null) q.set(key, t);
  }
  q.set("dir", sweepDir);
  q.set("max", bad.has(SWEEP_KEY) ? $("sweep-max").value : sweepMax);
  if (hidden.size) q.set("hide", hiddenList().join(","));
  if (depthMeasure !== depthMeasures[0]?.[0]) q.set("measure", depthMeasure);
  if (exactOn) q.set("exact", "1");
  if (fastripOn) q.set("fastrip", "1");
  if (embed) q.set("embed", embed);
  history.replaceState(null, "", `${location.pathname}?${q}`);
}

// Starts from preset 0's case, applies mode and modulus first, then every
// key through the core. Returns the keys the core rejected. URL text only
// ever goes into the core and into inputs' values (never as HTML).
function readUrl() {
  // [key, the core's message] of each value rejected.
  const rejected = [];
  const apply = (key, change) => {
    try {
      kase = change(kase);
    } catch (e) {
      rejected.push([key, String(e?.message ?? e)]);
    }
  };
  kase = calc.presetCase(0);
  if (params.has("mode")) apply("mode", (c) => calc.setContactMode(c, params.get("mode")));
  if (params.has("modulus")) apply("modulus", (c) => calc.setModulusKind(c, params.get("modulus")));
  exactOn = params.get("exact") === "1";
  kase = calc.setExact(kase, exactOn);
  fastripOn = params.get("fastrip") === "1";
  kase = calc.setFastrip(kase, fastripOn);
  for (const [key, field] of Object.entries(URL_CHOICES)) {
    if (params.has(key)) apply(key, (c) => calc.setChoice(c, field, params.get(key)));
  }
  // Rejected texts stay in their boxes with the core's message.
  const badTexts = new Map();
  for (const meta of inputs) {
    if (!params.has(meta.key)) continue;
    const text = params.get(meta.key);
    try {
      kase = calc.setInput(kase, meta.field, text);
    } catch (e) {
      rejected.push([meta.key, String(e?.message ?? e)]);
      badTexts.set(meta.key, [text, String(e?.message ?? e)]);
    }
  }
  if (params.has("measure")) {
    const m = params.get("measure");
    if (depthMeasures.some(([key]) => key === m)) depthMeasure = m;
    else rejected.push("measure");
  }
  const modelKeys = new Set(models.map((m) => m.key));
  hidden = new Set((params.get("hide") ?? "").split(",").filter((k) => modelKeys.has(k)));
  refreshForm(true);
  for (const [key, [text, message]] of badTexts) {
    $(`in-${key}`).value = text;
    bad.set(key, message);
    mark(key, message);
  }
  const dir = params.get("dir");
  if (dir !== null && !axes.some((a) => a.direction === dir)) {
    // The core's message for a direction it does not know.
    try {
      calc.sweepSpec(dir, "1");
    } catch (e) {
      rejected.push(["dir", String(e?.message ?? e)]);
    }
  }
  setSweepDirection(dir ?? presets[0].sweep);
  if (params.has("max")) {
    $("sweep-max").value = params.get("max");
    editSweepMax(params.get("max"));
    if (bad.has(SWEEP_KEY)) rejected.push(["max", bad.get(SWEEP_KEY)]);
  }
  return rejected;
}

// ---- errors: the core names the field; the page marks its input ----
function inputOfField(field) {
  // The FASTSIM grid box edits fastsim.nx and sets fastsim.ny with it.
  const f = field === "fastsim.ny" ? "fastsim.nx" : field;
  return inputs.find((m) => m.field === f && inputShown(m));
}

const transient = new Set(); // inputs marked by the last failed update

function clearTransient() {
  // An input whose own text is rejected gets its own message back.
  for (const key of transient) {
    if (bad.has(key)) mark(key, bad.get(key));
    else unmark(key);
  }
  transient.clear();
}

function showError(e, prefix = "Not updated") {
  const field = e?.field;
  const message = String(e?.message ?? e);
  let key = null;
  if (typeof field === "string") {
    if (field.startsWith("sweep")) key = SWEEP_KEY;
    else key = inputOfField(field)?.key ?? null;
  }
  if (key) {
    mark(key, message);
    transient.add(key);
  }
  setStatus(`${prefix}: ${message}${field && !message.startsWith(field) ? ` (${field})` : ""}. The results shown are for the last valid case.`, true);
}

function setStatus(text, error) {
  const s = $("status");
  setText(s, text);
  if (s.className !== (error ? "error" : "")) s.className = error ? "error" : "";
}

function badSummary() {
  const names = [...bad.keys()].map((k) => (k === SWEEP_KEY ? "sweep range" : inputs.find((m) => m.key === k)?.label ?? k));
  return `fix ${names.join(", ")} (${[...bad.values()].join("; ")})`;
}

// ---- one update per animation frame at most ----
let pending = false;
// An input's update runs as soon as its event is handled (a microtask:
// the events of one task are coalesced into one update), so that the next
// frame already shows it; waiting for an animation frame would paint it a
// frame later.
function schedule() {
  if (pending || !calc || !rendered) return;
  pending = true;
  queueMicrotask(() => {
    pending = false;
    update(false);
  });
}

function update(force) {
  clearTransient();
  if (bad.size && !force) {
    setStatus(`Not updated: ${badSummary()}. The results shown are for the last valid case.`, true);
    return false;
  }
  const t0 = performance.now();
  let report;
  try {
    report = calc.update(kase, sweep);
  } catch (e) {
    showError(e);
    return false;
  }
  // No layout is read here (the charts' sizes come from a
  // ResizeObserver): the frame after the input does the one layout.
  paintEllipse();
  paintCurves();
  paintMap();
  paintFastrip();
  paintExact();
  paintDepth();
  paintShakedown();
  paintTemperature();
  paintWheelRail();
  startExact(kase, sweep);
  requestDepth(kase);
  paintView();
  paintTemperatureView();
  const ms = performance.now() - t0;
  timings.push(ms);
  if (timings.length > 200) timings.shift();
  setStatus(`Updated in ${ms.toFixed(1)} ms.`, false);
  // For the end-to-end tests: the case and the report as objects.
  window.railcontactState = { case: JSON.parse(kase), report: JSON.parse(report) };
  writeUrlSoon();
  return true;
}

// ---- painting what the core formatted ----
// A table keeps its rows while the models listed stay the same; only the
// cells whose text changed are written.
function fillRows(tbody, rows) {
  const same = tbody.rows.length === rows.length
    && rows.every((row, i) => tbody.rows[i].dataset.key === row.key && tbody.rows[i].cells.length === row.cells.length + 1);
  if (same) {
    rows.forEach((row, i) => {
      const tr = tbody.rows[i];
      if (tr.classList.contains("in-use") !== row.in_use) tr.classList.toggle("in-use", row.in_use);
      // (cells[0] is the row's heading.)
      row.cells.forEach((text, j) => fillCell(tr.cells[j + 1], text, row.notes[j]));
    });
    return;
  }
  tbody.replaceChildren();
  for (const row of rows) {
    const tr = document.createElement("tr");
    tr.dataset.key = row.key;
    if (row.in_use) tr.className = "in-use";
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = row.label;
    tr.append(th);
    row.cells.forEach((text, i) => {
      const td = document.createElement("td");
      fillCell(td, text, row.notes[i]);
      tr.append(td);
    });
    tbody.append(tr);
  }
}

// A value cell: its number, and under it a note (a difference) if any.
function fillCell(td, text, note = "") {
  const d = td.querySelector(".diff");
  if ((td.firstChild?.nodeValue ?? "") === text && (d?.textContent ?? "") === note) return;
  td.replaceChildren(text);
  if (note) {
    const span = document.createElement("span");
    span.className = "diff";
    span.textContent = note;
    td.append(document.createElement("br"), span);
  }
}

function paintView() {
  const v = JSON.parse(calc.view());
  for (const [id, text] of v.cells) {
    const el = $(id);
    if (el) setText(el, text);
  }
  // Each chart in words, for screen readers.
  for (const [id, text] of v.alts) {
    const el = $(id);
    if (el) setAttr(el, "aria-label", text);
  }
  fillRows($("kalker-table").tBodies[0], v.kalker);
  fillRows($("forces-table").tBodies[0], v.forces);
  const box = $("equations");
  const shownEquations = [...box.children].map((p) => p.textContent);
  const equations = v.equations.map(([equation, source]) => equation + (source ? ` (${source})` : ""));
  if (shownEquations.length === equations.length && shownEquations.every((t, i) => t === equations[i])) return;
  box.replaceChildren();
  for (const [equation, source] of v.equations) {
    const p = document.createElement("p");
    const e = document.createElement("span");
    e.className = "eq";
    e.textContent = equation;
    p.append(e);
    if (source) {
      const s = document.createElement("span");
      s.className = "src";
      s.textContent = ` (${source})`;
      p.append(s);
    }
    box.append(p);
  }
}

// The charts' CSS sizes, kept by a ResizeObserver (its callbacks come
// after the layout of a frame), so that an update reads no layout: a read
// after a DOM write would force a second layout into the frame. A chart
// whose size changes is painted again (on resize, or when its panel is
// shown). Until the first callback the size is read from the layout.
const chartSize = new Map();
const painters = new Map();
const chartObserver = new ResizeObserver((entries) => {
  for (const e of entries) chartSize.set(e.target, [e.contentRect.width, e.contentRect.height]);
  if (!rendered) return;
  for (const e of entries) painters.get(e.target.id)?.();
});
const cssSize = (canvas) => chartSize.get(canvas) ?? [canvas.clientWidth, canvas.clientHeight];

// Backing store at the device's pixel ratio; returns the ratio.
function sizeCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const [cw, ch] = cssSize(canvas);
  const w = Math.max(1, Math.round(cw * dpr));
  const h = Math.max(1, Math.round(ch * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}

const shown = (canvas) => cssSize(canvas)[0] > 0;

function paintEllipse() {
  const canvas = $("ellipse-canvas");
  if (!shown(canvas)) return;
  calc.drawEllipse(canvas, darkQuery.matches, sizeCanvas(canvas));
}

function paintCurves() {
  const canvas = $("curves-canvas");
  if (shown(canvas)) {
    const inside = calc.drawCurves(canvas, hiddenList(), darkQuery.matches, sizeCanvas(canvas));
    // A chart too narrow for its legend: the toggles are its legend (an
    // embed shows them then).
    const panel = $("panel-curves");
    if (panel.classList.contains("legend-outside") === inside) panel.classList.toggle("legend-outside", !inside);
  }
  clearCrosshair();
}

function paintMap() {
  const canvas = $("map-canvas");
  if (!shown(canvas)) return;
  calc.drawMap(canvas, darkQuery.matches, sizeCanvas(canvas));
}

function paintFastrip() {
  if ($("panel-fastrip").hidden !== !fastripOn) $("panel-fastrip").hidden = !fastripOn;
  const canvas = $("fastrip-canvas");
  if (!fastripOn || !shown(canvas)) return;
  calc.drawFastripMap(canvas, darkQuery.matches, sizeCanvas(canvas));
}

function paintExact() {
  const canvas = $("exact-canvas");
  if (!shown(canvas)) return;
  const dpr = sizeCanvas(canvas);
  if (hasExact) calc.drawExactMap(canvas, darkQuery.matches, dpr);
  else canvas.getContext("2d").clearRect(0, 0, canvas.width, canvas.height);
}

// ---- the subsurface stresses in a second worker ----
// Every valid case asks for a coarse slice (at most one job runs; a newer
// case waits in its place); once the inputs settle, the fine slice. A
// result older than the one shown is dropped.
let depthWorker = null;
let depthBusy = false;
let depthQueued = null;
let depthTimer = 0;
let depthJob = 0;
let depthShownJob = 0;

function depthWanted() {
  return !embed || embed === "depth";
}

function requestDepth(c) {
  if (!depthWanted()) return;
  depthJob += 1;
  const id = depthJob;
  // Which slice of the current case is drawn: pending, coarse, fine.
  document.body.dataset.depth = "pending";
  clearTimeout(depthTimer);
  depthTimer = setTimeout(() => postDepth({ id, c, fine: true }), 250);
  postDepth({ id, c, fine: false });
}

function postDepth(job) {
  if (!depthWorker) {
    depthWorker = new Worker("depth-worker.js", { type: "module" });
    depthWorker.onmessage = onDepthMessage;
    depthWorker.onerror = (e) => {
      depthBusy = false;
      $("depth-summary").textContent = `Subsurface stresses failed: ${e.message}`;
    };
  }
  if (depthBusy) {
    depthQueued = job;
    return;
  }
  depthBusy = true;
  depthWorker.postMessage(job);
}

function onDepthMessage({ data }) {
  depthBusy = false;
  if (data.id >= depthShownJob) {
    if (data.kind === "slice") {
      try {
        calc.setDepthSlice(data.packed, data.fine);
        depthShownJob = data.id;
        if (data.id === depthJob) document.body.dataset.depth = data.fine ? "fine" : "coarse";
        paintDepth();
        paintDepthView();
      } catch (e) {
        $("depth-summary").textContent = `Subsurface stresses: ${e?.message ?? e}`;
      }
    } else if (data.kind === "error") {
      $("depth-summary").textContent = `Subsurface stresses: ${data.message}`;
    }
  }
  if (depthQueued) {
    const job = depthQueued;
    depthQueued = null;
    postDepth(job);
  }
}

function paintDepth() {
  const canvas = $("depth-canvas");
  if (!shown(canvas)) return;
  calc.drawDepth(canvas, depthMeasure, darkQuery.matches, sizeCanvas(canvas));
}

function paintShakedown() {
  const canvas = $("shakedown-canvas");
  if (!shown(canvas)) return;
  calc.drawShakedown(canvas, darkQuery.matches, sizeCanvas(canvas));
}

function paintTemperature() {
  const canvas = $("temperature-canvas");
  if (!shown(canvas)) return;
  calc.drawTemperature(canvas, darkQuery.matches, sizeCanvas(canvas));
}

function paintTemperatureView() {
  const v = JSON.parse(calc.temperatureView());
  for (const [id, text] of v.cells) {
    const el = $(id);
    if (el) el.textContent = text;
  }
  $("temperature-canvas").setAttribute("aria-label", v.alt);
}

function hoverTemperatureAt(px, py) {
  if (!rendered) return;
  $("temperature-readout").textContent = calc.temperatureHover(px, py) ?? "";
}

function hoverShakedownAt(px, py) {
  if (!rendered) return;
  $("shakedown-readout").textContent = calc.shakedownHover(px, py) ?? "";
}

function paintDepthView() {
  const v = JSON.parse(calc.depthView(depthMeasure));
  $("depth-summary").textContent = v.summary;
  $("depth-canvas").setAttribute("aria-label", v.alt);
}

function hoverDepthAt(px, py) {
  if (!rendered) return;
  $("depth-readout").textContent = calc.depthHover(depthMeasure, px, py) ?? "";
}

// ---- Kalker's exact theory in a Web Worker ----
// One job per valid case: the map, then the curve point by point. A new
// case ends a running worker (cancellation) after a short pause, so that
// a slider drag does not start a solve per frame.
let exactWorker = null;
let exactJob = 0;
let exactBusy = false;
let exactTimer = 0;
let hasExact = false;
let exactMapMs = 0;

function exactProgress(text, fraction) {
  setText($("exact-status"), text);
  const bar = $("exact-progress");
  if (fraction === null) bar.removeAttribute("value");
  else bar.value = fraction;
}

function stopExact() {
  clearTimeout(exactTimer);
  // Messages of the job stopped, still on their way, are for another case.
  exactJob += 1;
  if (exactWorker && exactBusy) {
    exactWorker.terminate();
    exactWorker = null;
  }
  exactBusy = false;
}

function startExact(c, spec) {
  stopExact();
  calc.clearExact();
  hasExact = false;
  if ($("panel-exact").hidden !== !exactOn) $("panel-exact").hidden = !exactOn;
  setText($("exact-readout"), "");
  if (!exactOn) return;
  exactProgress("Exact theory: waiting for the inputs to settle…", 0);
  const job = { c, sweep: calc.exactSweepSpec(sweepDir, sweepMax) };
  exactTimer = setTimeout(() => {
    if (!exactWorker) {
      exactWorker = new Worker("exact-worker.js", { type: "module" });
      exactWorker.onmessage = onExactMessage;
      exactWorker.onerror = (e) => {
        exactBusy = false;
        exactProgress(`Exact theory failed: ${e.message}`, 0);
      };
    }
    exactBusy = true;
    exactJob += 1;
    exactProgress(calc.exactStatus(0), null);
    exactWorker.postMessage({ id: exactJob, ...job });
  }, 150);
}

function onExactMessage({ data }) {
  if (data.id !== exactJob) return;
  if (data.kind === "map") {
    try {
      calc.setExactSolution(data.solution);
    } catch (e) {
      exactBusy = false;
      exactProgress(`Exact theory: ${e.message}`, 0);
      return;
    }
    hasExact = true;
    exactMapMs = data.ms;
    // The report of `update` has no exact section (the worker computes
    // it); its result joins the state for the tests.
    window.railcontactState = { ...window.railcontactState, exact: JSON.parse(calc.exactReport()) };
    paintExact();
    // The exact slip boundary joins the other maps, its traction the
    // shakedown map.
    paintShakedown();
    paintMap();
    paintFastrip();
    paintView();
    exactProgress(calc.exactStatus(exactMapMs), 0.1);
  } else if (data.kind === "point") {
    calc.pushExactPoint(data.x, data.value);
    paintCurves();
    exactProgress(`${calc.exactStatus(exactMapMs)} point ${data.i + 1} of ${data.n}`, 0.1 + 0.9 * (data.i + 1) / data.n);
  } else if (data.kind === "done") {
    exactBusy = false;
    exactProgress(`${calc.exactStatus(exactMapMs)} done (${data.n} points).`, 1);
  } else if (data.kind === "error") {
    exactBusy = false;
    exactProgress(`Exact theory: ${data.message}`, 0);
  }
}

// ---- hover read-outs: the core maps backing pixels to data ----
function backingPoint(canvas, ev) {
  const r = canvas.getBoundingClientRect();
  return [(ev.clientX - r.left) * canvas.width / r.width, (ev.clientY - r.top) * canvas.height / r.height];
}

// The crosshair lives on a transparent canvas over the chart, so the
// chart itself is not redrawn while the pointer moves.
// (Cleared only when drawn: a canvas touched is a canvas the next frame
// copies to the compositor.)
let crosshairDrawn = false;
function clearCrosshair() {
  if (!crosshairDrawn) return;
  crosshairDrawn = false;
  const o = $("curves-overlay");
  o.getContext("2d").clearRect(0, 0, o.width, o.height);
}

function hoverCurves(ev) {
  hoverCurvesAt(...backingPoint($("curves-canvas"), ev));
}

function hoverCurvesAt(px, py) {
  if (!rendered) return;
  const chart = $("curves-canvas");
  const text = calc.curvesHover(px, py, hiddenList());
  const h = text && JSON.parse(text);
  if (!h) {
    clearCrosshair();
    $("curves-readout").textContent = "";
    return;
  }
  const o = $("curves-overlay");
  if (o.width !== chart.width || o.height !== chart.height) {
    o.width = chart.width;
    o.height = chart.height;
  }
  const ctx = o.getContext("2d");
  ctx.clearRect(0, 0, o.width, o.height);
  crosshairDrawn = true;
  const dpr = chart.width / chart.clientWidth;
  ctx.lineWidth = dpr;
  // The crosshair takes the text colour (style.css).
  ctx.strokeStyle = getComputedStyle(o).color;
  ctx.globalAlpha = 0.55;
  ctx.beginPath();
  ctx.moveTo(h.px, h.top);
  ctx.lineTo(h.px, h.bottom);
  ctx.moveTo(h.left, h.py);
  ctx.lineTo(h.right, h.py);
  ctx.stroke();
  ctx.globalAlpha = 1;
  for (const d of h.dots) {
    ctx.fillStyle = d.colour;
    ctx.beginPath();
    ctx.arc(h.px, d.y, 3.5 * dpr, 0, 2 * Math.PI);
    ctx.fill();
  }
  $("curves-readout").textContent = h.text;
}

function hoverMap(model, canvas, readout) {
  return (ev) => hoverMapAt(model, readout, ...backingPoint(canvas, ev));
}

function hoverMapAt(model, readout, px, py) {
  if (!rendered) return;
  $(readout).textContent = calc.mapHover(model, px, py) ?? "";
}

// The charts by keyboard: arrow keys move a cursor (in backing pixels,
// from `start`, the middle unless a canvas holds several charts, 2 % of
// the canvas a step, 10 % with Shift) and the read-out follows it as it
// follows the pointer.
function keyCursor(canvas, show, start = [0.5, 0.5]) {
  let at = null;
  canvas.addEventListener("keydown", (ev) => {
    const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[ev.key];
    if (!d) return;
    ev.preventDefault();
    at ??= [canvas.width * start[0], canvas.height * start[1]];
    const step = ev.shiftKey ? 0.1 : 0.02;
    at = [Math.min(Math.max(at[0] + d[0] * step * canvas.width, 0), canvas.width), Math.min(Math.max(at[1] + d[1] * step * canvas.height, 0), canvas.height)];
    show(...at);
  });
}

// ---- the wheel and rail panel (a contact from the profiles) ----
// The core keeps the geometry table of the case's profile pair: dragging
// the lateral shift looks the contact up; the rest of the table is filled
// a frame's budget at a time (calc.fillGeometry) while the charts sharpen.
const WHEEL_CHOICES = [["pc-wheel", "contact.profiles.wheel"], ["pc-point", "contact.profiles.point"]];
let geometryFilling = false;
const profilesMode = () => calc.contactMode(kase) === "profiles";

function refreshWheelRail() {
  for (const [id, field] of WHEEL_CHOICES) {
    const v = calc.choice(kase, field);
    if (v !== undefined) $(id).value = v;
  }
  const labels = JSON.parse(calc.profileLabels(kase));
  for (const target of ["wheel", "rail"]) $(`label-${target}`).textContent = labels[target] ?? "";
}

function paintWheelRail() {
  const on = profilesMode();
  $("panel-wheelrail").hidden = !on;
  if (!on) return;
  const canvas = $("wheelrail-canvas");
  if (shown(canvas)) calc.drawWheelRail(canvas, darkQuery.matches, sizeCanvas(canvas));
  paintGeometry();
  if (!geometryFilling) {
    geometryFilling = true;
    document.body.dataset.geometry = "filling";
    requestAnimationFrame(fillGeometry);
  }
}

function paintGeometry() {
  const canvas = $("geometry-canvas");
  const overlay = $("geometry-overlay");
  if (shown(canvas)) {
    const dpr = sizeCanvas(canvas);
    sizeCanvas(overlay);
    calc.drawGeometry(canvas, overlay, darkQuery.matches, dpr);
  }
  for (const [id, text] of JSON.parse(calc.wheelRailAlts())) $(id).setAttribute("aria-label", text);
  $("geometry-status").textContent = calc.geometryStatus();
}

function fillGeometry() {
  if (!rendered || !profilesMode()) {
    geometryFilling = false;
    return;
  }
  const done = calc.fillGeometry();
  paintGeometry();
  if (done) {
    geometryFilling = false;
    document.body.dataset.geometry = "complete";
  } else {
    requestAnimationFrame(fillGeometry);
  }
}

// A profile file through the core's parser: a rejected file leaves the
// case and says why (as the CLI words it) under the profile lines.
function importProfile(target, text) {
  try {
    kase = calc.setProfile(kase, target, text);
  } catch (e) {
    $("msg-profile").textContent = String(e?.message ?? e);
    return;
  }
  $("msg-profile").textContent = "";
  refreshWheelRail();
  schedule();
}

function hoverWheelRailAt(which, readout, px, py) {
  if (!rendered) return;
  $(readout).textContent = calc.wheelRailHover(which, px, py) ?? "";
}

function wireWheelRail() {
  for (const [id, field] of WHEEL_CHOICES) {
    $(id).addEventListener("change", () => editCase((c) => calc.setChoice(c, field, $(id).value)));
  }
  for (const target of ["wheel", "rail"]) {
    $(`import-${target}`).addEventListener("change", async (ev) => {
      const file = ev.target.files[0];
      ev.target.value = "";
      if (file) importProfile(target, await file.text());
    });
    $(`builtin-${target}`).addEventListener("click", () => {
      $("msg-profile").textContent = "";
      editCase((c) => calc.setProfile(c, target, undefined));
    });
    const zone = $(`drop-${target}`);
    zone.addEventListener("dragover", (ev) => { ev.preventDefault(); zone.classList.add("over"); });
    zone.addEventListener("dragleave", () => zone.classList.remove("over"));
    zone.addEventListener("drop", async (ev) => {
      ev.preventDefault();
      zone.classList.remove("over");
      const file = ev.dataTransfer?.files?.[0];
      if (file) importProfile(zone.dataset.target, await file.text());
    });
  }
  for (const [which, id, readout] of [["profiles", "wheelrail-canvas", "wheelrail-readout"], ["geometry", "geometry-canvas", "geometry-readout"]]) {
    const canvas = $(id);
    canvas.addEventListener("pointermove", (ev) => hoverWheelRailAt(which, readout, ...backingPoint(canvas, ev)));
    // From the middle of the first pane or chart (the canvas's middle
    // lies between them).
    keyCursor(canvas, (x, y) => hoverWheelRailAt(which, readout, x, y), [0.25, 0.25]);
  }
  $("export-geometry-csv").addEventListener("click", exporting("railcontact-geometry.csv", "text/csv", () => calc.wheelRailCsv("geometry")));
  $("export-conicity-csv").addEventListener("click", exporting("railcontact-conicity.csv", "text/csv", () => calc.wheelRailCsv("conicity")));
  $("export-wheelrail-svg").addEventListener("click", exporting("railcontact-profiles.svg", "image/svg+xml", () => calc.wheelRailSvg("profiles")));
  $("export-geometry-svg").addEventListener("click", exporting("railcontact-geometry.svg", "image/svg+xml", () => calc.wheelRailSvg("geometry")));
  $("export-wheelrail-png").addEventListener("click", () => $("wheelrail-canvas").toBlob((b) => download("railcontact-profiles.png", b)));
}

// ---- exports and import ----
function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
const blob = (s, type) => new Blob([s], { type });

function exporting(name, type, make) {
  return () => {
    if (!rendered) return;
    try {
      download(name, blob(make(), type));
    } catch (e) {
      setStatus(`Not exported: ${e?.message ?? e}`, true);
    }
  };
}

function wireExports() {
  $("export-curves-csv").addEventListener("click", exporting("railcontact-curves.csv", "text/csv", () => calc.curvesCsv(hiddenList())));
  $("export-curves-svg").addEventListener("click", exporting("railcontact-curves.svg", "image/svg+xml", () => calc.curvesSvg(hiddenList())));
  $("export-map-csv").addEventListener("click", exporting("railcontact-map.csv", "text/csv", () => calc.mapCsv("fastsim")));
  $("export-map-svg").addEventListener("click", exporting("railcontact-map.svg", "image/svg+xml", () => calc.mapSvg("fastsim")));
  $("export-curves-png").addEventListener("click", () => $("curves-canvas").toBlob((b) => download("railcontact-curves.png", b)));
  $("export-map-png").addEventListener("click", () => $("map-canvas").toBlob((b) => download("railcontact-map.png", b)));
  $("export-fastrip-csv").addEventListener("click", exporting("railcontact-fastrip-map.csv", "text/csv", () => calc.mapCsv("fastrip")));
  $("export-fastrip-svg").addEventListener("click", exporting("railcontact-fastrip-map.svg", "image/svg+xml", () => calc.mapSvg("fastrip")));
  $("export-fastrip-png").addEventListener("click", () => $("fastrip-canvas").toBlob((b) => download("railcontact-fastrip-map.png", b)));
  $("export-depth-csv").addEventListener("click", exporting("railcontact-subsurface.csv", "text/csv", () => calc.depthCsv()));
  $("export-depth-svg").addEventListener("click", exporting("railcontact-subsurface.svg", "image/svg+xml", () => calc.depthSvg(depthMeasure)));
  $("export-depth-png").addEventListener("click", () => $("depth-canvas").toBlob((b) => download("railcontact-subsurface.png", b)));
  $("export-temperature-csv").addEventListener("click", exporting("railcontact-temperature.csv", "text/csv", () => calc.temperatureCsv()));
  $("export-temperature-svg").addEventListener("click", exporting("railcontact-temperature.svg", "image/svg+xml", () => calc.temperatureSvg()));
  $("export-temperature-png").addEventListener("click", () => $("temperature-canvas").toBlob((b) => download("railcontact-temperature.png", b)));
  $("export-shakedown-svg").addEventListener("click", exporting("railcontact-shakedown.svg", "image/svg+xml", () => calc.shakedownSvg()));
  $("export-shakedown-png").addEventListener("click", () => $("shakedown-canvas").toBlob((b) => download("railcontact-shakedown.png", b)));
  $("export-json").addEventListener("click", exporting("railcontact-case.json", "application/json", () => calc.exportCase(kase)));
  $("import-json").addEventListener("change", async (ev) => {
    const file = ev.target.files[0];
    ev.target.value = "";
    if (file) importCase(await file.text());
  });
  $("permalink").addEventListener("click", async () => {
    writeUrl();
    const omits = JSON.parse(calc.profileLabels(kase)).permalink;
    try {
      await navigator.clipboard.writeText(location.href);
      setStatus(`Permalink copied.${omits ? ` ${omits}` : ""}`, false);
    } catch {
      setStatus(`Permalink: ${location.href}${omits ? ` ${omits}` : ""}`, false);
    }
  });
}

// A case file as `railcontact eval` reads it. The case object is kept
// whole: sections the page has no input for survive to the export.
function importCase(text) {
  let imported;
  try {
    imported = calc.importCase(text);
  } catch (e) {
    clearTransient();
    showError(e, "Not imported");
    return;
  }
  kase = imported;
  exactOn = calc.choice(kase, "exact.scheme") !== undefined;
  fastripOn = calc.choice(kase, "fastrip.variant") !== undefined;
  bad.clear();
  refreshForm(true);
  buildToggles();
  editSweepMax($("sweep-max").value);
  const note = $("preset-note");
  note.replaceChildren("Imported case.");
  const kept = JSON.parse(calc.keptSections(kase));
  if (kept.length) {
    note.append(" Kept and used, with no input on this page:");
    for (const line of kept) note.append(document.createElement("br"), line);
  }
  schedule();
}

// ---- start ----
// An embed tells the page around it the height its panel needs, whenever
// that changes: {railcontact: "resize", embed, height} in CSS pixels (the
// README shows the listener). The height is not private: any parent may
// read it.
function tellParentHeight() {
  if (window.parent === window) return;
  let last = -1;
  new ResizeObserver(() => {
    const cs = getComputedStyle(document.body);
    const height = Math.ceil(document.body.getBoundingClientRect().height + parseFloat(cs.marginTop) + parseFloat(cs.marginBottom));
    if (height === last) return;
    last = height;
    window.parent.postMessage({ railcontact: "resize", embed, height }, "*");
  }).observe(document.body);
}

// This script is loaded async. The module is compiled from the end of
// parsing on (boot.js starts it), or from here should this script run
// first; the page is built once the module is instantiated and the
// document parsed.
const documentParsed = document.readyState === "loading"
  ? new Promise((resolve) => document.addEventListener("DOMContentLoaded", resolve, { once: true }))
  : Promise.resolve();
if (!("railcontactModule" in window)) window.railcontactModule = undefined;
const moduleReady = Promise.resolve(window.railcontactModule)
  .then((compiled) => init(compiled ? { module_or_path: compiled } : undefined));

Promise.all([moduleReady, documentParsed]).then(() => {
  performance.mark("railcontact-init");
  calc = new Calculator();
  inputs = JSON.parse(calc.inputs());
  models = JSON.parse(calc.models());
  presets = JSON.parse(calc.presets());
  axes = JSON.parse(calc.sweepAxes());
  depthMeasures = JSON.parse(calc.depthMeasures());
  depthMeasure = depthMeasures[0][0];
  buildForm();
  wireSelects();
  wireExports();
  wireWheelRail();
  const fromUrl = [...params.keys()].some((k) => k !== "embed");
  let rejected = [];
  if (fromUrl) {
    rejected = readUrl();
  } else {
    kase = calc.presetCase(0);
    exactOn = false;
    refreshForm(true);
    setSweepDirection(presets[0].sweep);
  }
  // An embedded exact theory or FaStrip panel switches its method on.
  if (embed === "exact" && !exactOn) {
    exactOn = true;
    kase = calc.setExact(kase, true);
    refreshForm(false);
  }
  if (embed === "fastrip" && !fastripOn) {
    fastripOn = true;
    kase = calc.setFastrip(kase, true);
    refreshForm(false);
  }
  $("preset").value = "0";
  $("preset-note").textContent = fromUrl ? "Case from the URL." : presets[0].note;
  buildToggles();
  $("curves-canvas").addEventListener("pointermove", hoverCurves);
  $("curves-canvas").addEventListener("pointerleave", () => { clearCrosshair(); $("curves-readout").textContent = ""; });
  $("map-canvas").addEventListener("pointermove", hoverMap("fastsim", $("map-canvas"), "map-readout"));
  $("exact-canvas").addEventListener("pointermove", hoverMap("exact", $("exact-canvas"), "exact-readout"));
  $("fastrip-canvas").addEventListener("pointermove", hoverMap("fastrip", $("fastrip-canvas"), "fastrip-readout"));
  keyCursor($("curves-canvas"), hoverCurvesAt);
  keyCursor($("map-canvas"), (x, y) => hoverMapAt("fastsim", "map-readout", x, y));
  keyCursor($("fastrip-canvas"), (x, y) => hoverMapAt("fastrip", "fastrip-readout", x, y));
  keyCursor($("exact-canvas"), (x, y) => hoverMapAt("exact", "exact-readout", x, y));
  $("depth-canvas").addEventListener("pointermove", (ev) => hoverDepthAt(...backingPoint($("depth-canvas"), ev)));
  keyCursor($("depth-canvas"), hoverDepthAt);
  $("shakedown-canvas").addEventListener("pointermove", (ev) => hoverShakedownAt(...backingPoint($("shakedown-canvas"), ev)));
  keyCursor($("shakedown-canvas"), hoverShakedownAt);
  $("temperature-canvas").addEventListener("pointermove", (ev) => hoverTemperatureAt(...backingPoint($("temperature-canvas"), ev)));
  keyCursor($("temperature-canvas"), hoverTemperatureAt);
  // A rejected sweep range draws the preset's range meanwhile.
  if (!sweep) sweep = calc.sweepSpec(sweepDir, String(axes.find((a) => a.direction === sweepDir).default_max));
  // The form is built; the first update paints every chart (marks for
  // the timing of the first render: railcontact-init, -form, -ready).
  performance.mark("railcontact-form");
  rendered = update(true);
  if (!rendered) {
    // The URL's case is valid value by value but not as a whole: the
    // preset's case instead, saying so.
    const message = $("status").textContent;
    kase = calc.presetCase(0);
    refreshForm(true);
    rendered = update(true);
    setStatus(`${message} The URL's case was not used; the results shown are for preset 0.`, true);
  }
  if (rejected.length) {
    const said = rejected.map(([key, message]) => `${key} (${message})`).join("; ");
    setStatus(`URL values rejected: ${said}. The results shown are for the case without them (preset values).`, true);
  }
  writeUrl();
  for (const [id, paint] of [["ellipse-canvas", paintEllipse], ["curves-canvas", paintCurves], ["map-canvas", paintMap], ["fastrip-canvas", paintFastrip], ["exact-canvas", paintExact], ["depth-canvas", paintDepth], ["shakedown-canvas", paintShakedown], ["temperature-canvas", paintTemperature]]) {
    painters.set(id, paint);
    chartObserver.observe($(id));
  }
  if (embed) tellParentHeight();
  document.body.dataset.ready = "true";
  performance.mark("railcontact-ready");
}).catch(async (e) => {
  // A module that fails to load can do so before the status line is parsed.
  await documentParsed;
  setStatus(`The calculator could not start: ${e?.message ?? e}`, true);
});

const repaint = () => {
  if (!rendered) return;
  paintEllipse();
  paintCurves();
  paintMap();
  paintFastrip();
  paintExact();
  paintDepth();
  paintShakedown();
  paintTemperature();
  paintWheelRail();
};
darkQuery.addEventListener("change", repaint);
window.addEventListener("resize", repaint);
// For the end-to-end test's timing figure.
window.railcontactTimings = timings;
