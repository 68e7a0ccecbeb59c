import init, { evaluate } from "./pkg/railcontact.js";

await init();
const report = JSON.parse(evaluate(`{
  "normal_load": 1e5,
  "contact": {"shape": {"b_over_a": 0.752, "curvature_sum": 2.754}},
  "creepage": {"longitudinal": 0.001, "lateral": 0.0005, "spin": 0.2}
}`));
document.getElementById("fx").textContent = (report.fastsim.fx / 1e3).toFixed(3);
