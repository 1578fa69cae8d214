// The viewer's frame rate and lag on a live session, measured in headless
// chromium against a running clayd:
//   node bench/rate.mjs http://127.0.0.1:PORT press2d 256 [presses]
//   DRAG=80 node bench/rate.mjs http://127.0.0.1:PORT press2d 256 0
//   NPZ=state.npz RULE=4 node bench/rate.mjs http://127.0.0.1:PORT press2d 256 0
// Creates the session through the page (THREADS workers, default 1), then
// makes it run: `presses` unit presses of the plate (each runs the session to
// rest while frames stream), then optionally one large deposit (DEPOSIT: the
// amount, radius N/8, in the clay's middle) or one drag of the plate DRAG
// cells down, each watched until the session rests (at most 30 s); or, with
// NPZ, a session from that state file, watched for WATCH s. Every
// frame the page draws is logged with its time, state and lag (now −
// Frame.published_us, the page's own `lag`); the report is the frames per
// second the page drew while the session was running, and the lag of those
// frames. For 3D sessions it also reports the surface view's volume frames
// and its meshing time.
import { chromium } from "playwright-core";

const [base, scenario = "press2d", size = "256", presses = "4"] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
await page.goto(`${base}/`);
await page.selectOption("#scenario", scenario);
await page.fill("#size", size);
// NPZ=FILE uploads that state instead (RULE: the rule's number, 1..4).
if (process.env.NPZ) await page.setInputFiles("#npz", process.env.NPZ);
if (process.env.RULE) await page.selectOption("#rule", process.env.RULE);
await page.fill("#threads", process.env.THREADS ?? "1");
const created = Date.now();
await page.click("#create");
if (process.env.NPZ) {
  // An uploaded state may run (or never rest): watch it run for WATCH seconds (default 10).
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.frames, null, { timeout: 600_000 });
  console.log(`${process.env.NPZ}: uploaded`);
} else {
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, { timeout: 600_000 });
  console.log(`${scenario} N=${size}: created and at rest in ${((Date.now() - created) / 1000).toFixed(1)} s`);
}
// Log every frame drawn (slice view) and every volume meshed (3D view).
await page.evaluate(() => {
  const c = document.querySelector("#heatmap");
  window.log = [];
  new MutationObserver(() => {
    window.log.push({ t: performance.now(), state: c.dataset.state, lag: Number(c.dataset.lagMs), step: Number(c.dataset.step) });
  }).observe(c, { attributes: true, attributeFilter: ["data-frames"] });
  const s = document.querySelector("#surface");
  window.meshes = [];
  if (s) {
    new MutationObserver(() => {
      const el = document.querySelector("#surface");
      window.meshes.push({ t: performance.now(), ms: Number(el.dataset.meshMs), tris: Number(el.dataset.triangles) });
    }).observe(s, { attributes: true, attributeFilter: ["data-frames"] });
  }
});
if (process.env.NPZ) {
  const watchMs = 1000 * Number(process.env.WATCH ?? 10);
  const surfaceBox = await page.locator("#surface").boundingBox().catch(() => null);
  if (surfaceBox && (await page.isVisible("#surface"))) {
    // Rotate the 3D view for 3 s while the session runs: renders per second of the view.
    const t = Date.now();
    const r0 = await page.$eval("#surface", (c) => Number(c.dataset.renders));
    await page.evaluate(() => {
      window.renderMs = [];
      const el = document.querySelector("#surface");
      new MutationObserver(() => window.renderMs.push(Number(document.querySelector("#surface").dataset.renderMs))).observe(el, {
        attributes: true,
        attributeFilter: ["data-renders"],
      });
    });
    const cx = surfaceBox.x + surfaceBox.width / 2;
    const cy = surfaceBox.y + surfaceBox.height / 2;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 0; Date.now() - t < 3000; i++) {
      await page.mouse.move(cx + 100 * Math.sin(i / 10), cy + 40 * Math.cos(i / 10));
      await page.waitForTimeout(16);
    }
    await page.mouse.up();
    const r1 = await page.$eval("#surface", (c) => Number(c.dataset.renders));
    const ms = await page.evaluate(() => window.renderMs);
    const sortedMs = [...ms].sort((a, b) => a - b);
    console.log(`  3D view while dragged: ${((r1 - r0) / ((Date.now() - t) / 1000)).toFixed(1)} renders/s (as fast as the drag's events come), render median ${sortedMs[Math.floor(ms.length / 2)]} ms, p95 ${sortedMs[Math.floor(ms.length * 0.95)]} ms`);
    await page.waitForTimeout(Math.max(0, watchMs - (Date.now() - t)));
  } else {
    await page.waitForTimeout(watchMs);
  }
}
const rest = () =>
  page.waitForFunction(() => document.querySelector("#heatmap").dataset.state !== "running", null, { timeout: 30_000 }).catch(() => {});
const running = () =>
  page.waitForFunction(() => document.querySelector("#heatmap").dataset.state === "running", null, { timeout: 5_000 }).catch(() => {});
for (let k = 0; k < Number(presses); k++) {
  const step = await page.$eval("#heatmap", (c) => Number(c.dataset.step));
  await page.click("#press");
  await page.waitForFunction((s) => {
    const c = document.querySelector("#heatmap");
    return Number(c.dataset.step) > s && c.dataset.state === "stable" && /applied|refused/.test(document.querySelector("#ack").textContent);
  }, step, { timeout: 600_000 });
}
const heatmap = () => page.$eval("#heatmap", (c) => c.getBoundingClientRect().toJSON());
if (process.env.DEPOSIT) {
  await page.check("input[name=mode][value=deposit]");
  await page.fill("#radius", String(Math.floor(Number(size) / 8)));
  await page.fill("#amount", process.env.DEPOSIT);
  const r = await heatmap();
  await page.mouse.click(r.x + r.width / 2, r.y + r.height * 0.85);
  await page.waitForFunction(() => /mass \+|refused/.test(document.querySelector("#ack").textContent), null, { timeout: 60_000 }).catch(() => {});
  console.log("  deposit:", await page.textContent("#ack"));
  await running();
  await rest();
}
if (process.env.DRAG) {
  const plate = await page.$eval("#heatmap", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let top = Infinity, bottom = -1, left = Infinity, right = -1;
    for (let y = 0; y < c.height; y++)
      for (let x = 0; x < c.width; x++) {
        const i = 4 * (y * c.width + x);
        if (d[i] === 200 && d[i + 1] === 40 && d[i + 2] === 40)
          (top = Math.min(top, y)), (bottom = Math.max(bottom, y)), (left = Math.min(left, x)), (right = Math.max(right, x));
      }
    const r = c.getBoundingClientRect();
    const cell = r.height / c.height;
    return { x: r.left + ((left + right + 1) / 2) * cell, y: r.top + ((top + bottom + 1) / 2) * cell, cell };
  });
  await page.mouse.move(plate.x, plate.y);
  await page.mouse.down();
  await page.mouse.move(plate.x, plate.y + Number(process.env.DRAG) * plate.cell, { steps: Number(process.env.DRAG_STEPS ?? process.env.DRAG) });
  await page.mouse.up();
  await running();
  await rest();
  console.log("  drag:", await page.textContent("#ack"));
}
const { log, meshes } = await page.evaluate(() => ({ log: window.log, meshes: window.meshes }));
const sorted = (a) => [...a].sort((x, y) => x - y);
const q = (a, f) => (a.length ? sorted(a)[Math.min(a.length - 1, Math.floor(a.length * f))] : NaN);
const all = log.slice(1);
const allSpan = all.length > 1 ? (all[all.length - 1].t - all[0].t) / 1000 : NaN;
const allLags = all.map((f) => f.lag).filter(Number.isFinite);
console.log(`  all frames after the first: ${all.length} over ${allSpan.toFixed(1)} s = ${((all.length - 1) / allSpan).toFixed(1)} frames/s; lag median ${q(allLags, 0.5)} ms, p95 ${q(allLags, 0.95)} ms, max ${q(allLags, 1)} ms`);
const run = log.filter((f) => f.state === "running");
const span = run.length > 1 ? (run[run.length - 1].t - run[0].t) / 1000 : NaN;
const lags = run.map((f) => f.lag).filter(Number.isFinite);
console.log(`  ${log.length} frames drawn, ${run.length} while running over ${span.toFixed(1)} s (steps ${run[0]?.step}..${run[run.length - 1]?.step})`);
console.log(`  while running: ${((run.length - 1) / span).toFixed(1)} frames/s; lag median ${q(lags, 0.5)} ms, p95 ${q(lags, 0.95)} ms, max ${q(lags, 1)} ms`);
if (meshes.length) {
  const grid = await page.$eval("#surface", (c) => c.dataset.grid);
  const mspan = meshes.length > 1 ? (meshes[meshes.length - 1].t - meshes[0].t) / 1000 : NaN;
  console.log(`  3D view: ${grid} samples, ${meshes.length} volumes meshed over ${mspan.toFixed(1)} s (${((meshes.length - 1) / mspan).toFixed(1)}/s), mesh median ${q(meshes.map((m) => m.ms), 0.5)} ms, p95 ${q(meshes.map((m) => m.ms), 0.95)} ms, ${meshes[meshes.length - 1].tris} triangles`);
}
await browser.close();
