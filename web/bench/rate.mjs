// The viewer's frame rate and lag on a live session, measured in headless
// chromium against a running clayd:
//   node bench/rate.mjs http://127.0.0.1:PORT press2d 256 [presses]
// Creates the session through the page, presses the plate `presses` times
// (each press runs the session to rest while frames stream), and prints the
// frames per second and frame lag (now − Frame.published_us) the page saw
// while the session ran.
import { chromium } from "playwright-core";

const [base, scenario = "press2d", size = "256", presses = "4"] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1000, height: 800 } });
await page.goto(`${base}/`);
await page.selectOption("#scenario", scenario);
await page.fill("#size", size);
await page.click("#create");
await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, { timeout: 300_000 });
// Sample the page's own counters every 100 ms while the session runs.
await page.evaluate(() => {
  const c = document.querySelector("#heatmap");
  window.samples = [];
  window.lags = [];
  let frames = Number(c.dataset.frames);
  new MutationObserver(() => {
    if (c.dataset.lagMs) window.lags.push(Number(c.dataset.lagMs));
  }).observe(c, { attributes: true, attributeFilter: ["data-frames"] });
  setInterval(() => {
    const f = Number(c.dataset.frames);
    if (c.dataset.state === "running") window.samples.push((f - frames) * 10);
    frames = f;
  }, 100);
});
const f0 = await page.$eval("#heatmap", (c) => Number(c.dataset.frames));
const sf0 = await page.$eval("#surface", (c) => Number(c.dataset.frames ?? 0)).catch(() => 0);
const t0 = Date.now();
for (let k = 0; k < Number(presses); k++) {
  const step = await page.$eval("#heatmap", (c) => Number(c.dataset.step));
  await page.click("#press");
  await page.waitForFunction((s) => {
    const c = document.querySelector("#heatmap");
    return Number(c.dataset.step) > s && c.dataset.state === "stable" && /applied|refused/.test(document.querySelector("#ack").textContent);
  }, step, { timeout: 600_000 });
}
// Then one large deposit in the middle of the clay: a long run to rest, watched for up to 10 s.
if (process.env.DEPOSIT) {
  await page.check("input[name=mode][value=deposit]");
  await page.fill("#radius", String(Math.floor(Number(size) / 8)));
  await page.fill("#amount", process.env.DEPOSIT);
  const r = await page.$eval("#heatmap", (c) => c.getBoundingClientRect().toJSON());
  await page.mouse.click(r.x + r.width / 2, r.y + r.height * 0.8);
  await page.waitForFunction(() => /mass \+/.test(document.querySelector("#ack").textContent) || document.querySelector("#ack").dataset.refused === "true", null, { timeout: 60_000 }).catch(() => {});
  console.log("deposit:", await page.textContent("#ack"));
  await page.waitForFunction(() => document.querySelector("#heatmap").dataset.state !== "running", null, { timeout: 10_000 }).catch(() => {});
}
// Or drag the plate DRAG cells down in one stroke (acknowledged at once; the
// session then runs by itself to rest), watched for up to 60 s.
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
  await page.mouse.move(plate.x, plate.y + Number(process.env.DRAG) * plate.cell, { steps: Number(process.env.DRAG) });
  await page.mouse.up();
  await page.waitForFunction(() => document.querySelector("#heatmap").dataset.state === "running", null, { timeout: 5_000 }).catch(() => {});
  await page.waitForFunction(() => document.querySelector("#heatmap").dataset.state !== "running" && /applied|refused/.test(document.querySelector("#ack").textContent), null, { timeout: 60_000 }).catch(() => {});
  console.log("drag:", await page.textContent("#ack"));
}
const secs = (Date.now() - t0) / 1000;
// 3D: the surface view's own frames (a downsampled full-volume stream) and its meshing time.
const surf = await page.$eval("#surface", (c) => ({ ...c.dataset })).catch(() => null);
if (surf?.frames) {
  console.log(`  3D view: ${surf.grid} samples, ${Number(surf.frames) - sf0} volume frames meshed over the presses (${((Number(surf.frames) - sf0) / secs).toFixed(1)}/s), last mesh ${surf.meshMs} ms, ${surf.triangles} triangles`);
}
const { samples, lags, step, frames } = await page.evaluate(() => ({
  samples: window.samples, lags: window.lags,
  step: document.querySelector("#heatmap").dataset.step, frames: document.querySelector("#heatmap").dataset.frames,
}));
const med = (a) => (a.length ? [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)] : NaN);
const p95 = (a) => (a.length ? [...a].sort((x, y) => x - y)[Math.floor(a.length * 0.95)] : NaN);
// fps over 100 ms windows is coarse: report the mean over the running time as well.
const mean = (a) => (a.length ? a.reduce((x, y) => x + y, 0) / a.length : NaN);
console.log(`${scenario} N=${size}: ${presses} presses in ${secs.toFixed(1)} s, now at step ${step}, ${frames} frames drawn`);
console.log(`  ${((Number(frames) - f0) / secs).toFixed(1)} frames/s drawn over the presses, lag median ${med(lags)} ms, p95 ${p95(lags)} ms (${lags.length} frames)`);
console.log(`  while running: ${mean(samples).toFixed(1)} fps mean (median 100 ms window ${med(samples)}), lag median ${med(lags)} ms, p95 ${p95(lags)} ms (${lags.length} frames)`);
await browser.close();
