// Kalker's exact theory off the main thread: one job per message. The
// core validates the case and the sweep once (start), solves the map,
// then the saturation curve point by point, each posted as it is done.
// The page cancels a job by ending this worker and starting a new one.
import init, { ExactWorker } from "./pkg/railcontact.js";

const ready = init().then(() => new ExactWorker());

onmessage = async ({ data }) => {
  const { id, c, sweep } = data;
  try {
    const worker = await ready;
    const t0 = performance.now();
    worker.start(c, sweep);
    const solution = worker.solveMap();
    postMessage({ id, kind: "map", solution, ms: performance.now() - t0 });
    const n = worker.points();
    for (let i = 0; i < n; i++) {
      const p = JSON.parse(worker.curvePoint(i));
      postMessage({ id, kind: "point", i, n, x: p.x, value: p.value, converged: p.converged });
    }
    postMessage({ id, kind: "done", n });
  } catch (e) {
    postMessage({ id, kind: "error", field: e?.field ?? null, message: String(e?.message ?? e) });
  }
};
