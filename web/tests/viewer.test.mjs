// The viewer in a real browser (headless Debian chromium driven by
// playwright-core) against the real clayd binary: create a press2d session
// through the page, press the plate, watch the canvas change, check that a
// viewer link cannot sculpt, undo and redo, create a session from an
// uploaded .npz (made by the `clay` CLI), and rotate and zoom the 3D view
// of a cube; over https (certificates made here with the openssl CLI), a
// browser that trusts exactly clayd's certificate renders frames and one that
// does not refuses the page; over a command-rate quota the page waits out the
// server's pushback; on a clayd with `--create-tokens` the page creates only
// with a create key (typed into its form, sent as `authorization`, kept
// nowhere else). Screenshots go to $SCREENSHOTS (default
// web/test-results/; docs/img/viewer-*.png are copies of them).
//
// CLAYD: the clayd binary (default target/release/clayd); CLAY: the clay CLI
// (default: beside CLAYD); CHROMIUM: the browser (default /usr/bin/chromium);
// OPENSSL: the openssl CLI (default /usr/bin/openssl).

import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn, spawnSync } from "node:child_process";
import { createHash, randomBytes, X509Certificate } from "node:crypto";
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = fileURLToPath(new URL("../../", import.meta.url));
const clayd = process.env.CLAYD ?? `${root}target/release/clayd`;
const clay = process.env.CLAY ?? join(dirname(clayd), "clay");
const executablePath = process.env.CHROMIUM ?? "/usr/bin/chromium";
const openssl = process.env.OPENSSL ?? "/usr/bin/openssl";
const shots = process.env.SCREENSHOTS ?? `${root}web/test-results/`;
const WAIT = 60_000;

let server;
let browser;
let base;

/**
 * Starts clayd on a port of its choosing (`--addr 127.0.0.1:0`) and waits
 * for the log line that says where it serves (bounded), instead of sleeping
 * a fixed time. `stop()` ends it and waits for it to exit.
 */
async function startClayd(extra = [], scheme = "http") {
  // Keep no data on disk where this clayd has the option (durable sessions).
  const help = spawnSync(clayd, ["--help"], { encoding: "utf8" });
  if (help.error) throw new Error(`cannot run ${clayd}: ${help.error.message}`);
  const args = ["--addr", "127.0.0.1:0", ...(help.stdout.includes("--ephemeral") ? ["--ephemeral"] : []), ...extra];
  const proc = spawn(clayd, args, { stdio: ["ignore", "pipe", "pipe"] });
  let log = "";
  const addr = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      proc.kill("SIGKILL");
      reject(new Error(`clayd did not serve in ${WAIT} ms:\n${log}`));
    }, WAIT);
    const seen = (d) => {
      log += d;
      // tracing colours its fields even into a pipe.
      const m = /clayd serving addr=(\S+)/.exec(log.replace(/\x1b\[[0-9;]*m/g, ""));
      if (m) {
        clearTimeout(timer);
        resolve(m[1]);
      }
    };
    proc.stdout.on("data", seen);
    proc.stderr.on("data", seen);
    proc.on("exit", (code, signal) => {
      clearTimeout(timer);
      reject(new Error(`clayd ${args.join(" ")} exited (${code ?? signal}):\n${log}`));
    });
  });
  const stop = async () => {
    if (proc.exitCode !== null || proc.signalCode !== null) return;
    const exited = new Promise((r) => proc.once("exit", r));
    proc.kill("SIGTERM");
    await exited;
  };
  return { base: `${scheme}://${addr}`, log: () => log, stop };
}

const chromiumArgs = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

before(async () => {
  mkdirSync(shots, { recursive: true });
  server = await startClayd();
  base = server.base;
  browser = await chromium.launch({ executablePath, args: chromiumArgs });
});

after(async () => {
  await browser?.close();
  await server?.stop();
});

/** The canvas' data-* attributes. */
const attrs = (page) =>
  page.$eval("#heatmap", (c) => ({
    step: c.dataset.step,
    mass: c.dataset.totalMass,
    state: c.dataset.state,
    fps: c.dataset.fps,
    lag: c.dataset.lagMs,
    role: c.dataset.role,
  }));

/** A digest of the canvas' pixels. */
const pixels = (page) =>
  page.$eval("#heatmap", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i++) h = Math.imul(h ^ d[i], 16777619);
    return `${c.width}x${c.height}:${h >>> 0}`;
  });

/** Requests whose URL carries a token (there must be none). */
function watchUrls(page, tokens) {
  const leaked = [];
  page.on("request", (r) => {
    if (tokens().some((t) => t && r.url().includes(t))) leaked.push(r.url());
  });
  return leaked;
}

let ownerLink;
let viewerLink;
let pressedStep;

test("create a press2d session, see it at rest, press the plate", async () => {
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  const tokens = [];
  const leaked = watchUrls(page, () => tokens);
  await page.goto(`${base}/`);
  await page.selectOption("#scenario", "press2d");
  await page.fill("#size", "64");
  await page.click("#create");
  // The new session opens; its first frame arrives and the run comes to rest.
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });
  const rest = await attrs(page);
  assert.equal(rest.role, "owner");
  assert.equal(rest.mass, String((64 / 3 | 0) * (64 / 2) * 50), "press2d's clay is N/3 × N/2 cells of 50");
  assert.equal(await page.$eval("#heatmap", (c) => `${c.width}x${c.height}`), "64x64");
  ownerLink = await page.$eval("#owner-link", (a) => a.href);
  viewerLink = await page.$eval("#viewer-link", (a) => a.href);
  assert.match(ownerLink, /\?session=[^#]+#token=.+/);
  assert.match(viewerLink, /\?session=[^#]+#token=.+/);
  tokens.push(new URL(ownerLink).hash.slice(7), new URL(viewerLink).hash.slice(7));
  await page.screenshot({ path: `${shots}viewer-press2d-rest.png` });

  // Hovering a clay cell reads its mass.
  const box = await page.$eval("#heatmap", (c) => {
    const r = c.getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  await page.mouse.move(box.x + box.w / 2, box.y + box.h * 0.9);
  assert.match(await page.textContent("#hover"), /mass \d+/);

  // Press the plate several units: each press lands and settles.
  const before = await pixels(page);
  let step = Number(rest.step);
  for (let k = 0; k < 6; k++) {
    await page.click("#press");
    await page.waitForFunction(
      (s) => {
        const c = document.querySelector("#heatmap");
        return Number(c.dataset.step) > s && c.dataset.state === "stable";
      },
      step,
      { timeout: WAIT },
    );
    const ack = await page.textContent("#ack");
    assert.match(ack, /applied at step \d+, 1 unit moves/, ack);
    step = Number((await attrs(page)).step);
  }
  pressedStep = step;
  assert.ok(step > Number(rest.step), `step moved on from ${rest.step} to ${step}`);
  assert.notEqual(await pixels(page), before, "the canvas changed");
  assert.equal((await attrs(page)).mass, rest.mass, "pressing conserves mass");
  await page.screenshot({ path: `${shots}viewer-press2d-pressed.png` });
  assert.deepEqual(errors, []);
  assert.deepEqual(leaked, [], "no request URL carries a token");
  await page.close();
});

test("a viewer link watches the same session and cannot sculpt", async () => {
  assert.ok(viewerLink, "the first test made a session");
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 760 } });
  const page = await ctx.newPage();
  const token = new URL(viewerLink).hash.slice(7);
  const leaked = watchUrls(page, () => [token]);
  await page.goto(viewerLink);
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return c?.dataset.role === "viewer" && Number(c.dataset.step) === s;
    },
    pressedStep,
    { timeout: WAIT },
  );
  assert.equal(await page.isVisible("#press"), false, "no press button");
  assert.equal(await page.isVisible("#sculpt"), false, "no sculpting controls");
  assert.equal(await page.isVisible("#readonly"), true, "the page says it is read-only");
  // Dragging over the canvas sends nothing and changes nothing.
  const before = await attrs(page);
  const box = await page.$eval("#heatmap", (c) => {
    const r = c.getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  let strokes = 0;
  page.on("request", (r) => r.url().includes("ApplyStrokes") && strokes++);
  await page.mouse.move(box.x + box.w / 2, box.y + box.h * 0.4);
  await page.mouse.down();
  await page.mouse.move(box.x + box.w / 2, box.y + box.h * 0.7, { steps: 8 });
  await page.mouse.up();
  assert.equal(strokes, 0, "a viewer's drag sends no strokes");
  assert.equal((await attrs(page)).step, before.step);
  await page.screenshot({ path: `${shots}viewer-press2d-readonly.png` });
  assert.deepEqual(leaked, []);
  await ctx.close();
});

test("the owner link in a fresh browser drags the plate and lists the session", async () => {
  assert.ok(ownerLink, "the first test made a session");
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 760 } });
  const page = await ctx.newPage();
  await page.goto(ownerLink);
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.role === "owner", null, {
    timeout: WAIT,
  });
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });
  // Zoom in and back out: the canvas doubles on the page, then fits again.
  const cssWidth = () => page.$eval("#heatmap", (c) => c.getBoundingClientRect().width);
  const fitted = await cssWidth();
  await page.click("#zoom-in");
  assert.equal(await cssWidth(), 2 * fitted);
  await page.click("#zoom-fit");
  assert.equal(await cssWidth(), fitted);
  const id = new URL(ownerLink).searchParams.get("session");
  await page.waitForSelector(`#sessions li[data-session="${id}"]`, { timeout: WAIT });
  // Drag the plate down a few cells: the move goes out as ApplyStrokes.
  const start = Number((await attrs(page)).step);
  // Find the plate (the tool's red) on the canvas and grab its middle.
  const plate = await page.$eval("#heatmap", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let top = Infinity, bottom = -1, left = Infinity, right = -1;
    for (let y = 0; y < c.height; y++)
      for (let x = 0; x < c.width; x++) {
        const i = 4 * (y * c.width + x);
        if (d[i] === 200 && d[i + 1] === 40 && d[i + 2] === 40) {
          top = Math.min(top, y), bottom = Math.max(bottom, y), left = Math.min(left, x), right = Math.max(right, x);
        }
      }
    const r = c.getBoundingClientRect();
    const cell = r.height / c.height;
    return { found: bottom >= 0, x: r.left + ((left + right + 1) / 2) * cell, y: r.top + ((top + bottom + 1) / 2) * cell, cell };
  });
  assert.ok(plate.found, "the plate is drawn in the tool colour");
  await page.mouse.move(plate.x, plate.y);
  await page.mouse.down();
  await page.mouse.move(plate.x, plate.y + 3 * plate.cell, { steps: 6 });
  await page.mouse.up();
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return Number(c.dataset.step) > s;
    },
    start,
    { timeout: WAIT },
  );
  await page.waitForFunction(() => /applied|refused/.test(document.querySelector("#ack")?.textContent ?? ""), null, {
    timeout: WAIT,
  });
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });

  // Dragging the plate up out of the lattice stops at the edge, and the page says why.
  const top = await page.$eval("#heatmap", (c) => c.getBoundingClientRect().top);
  await page.mouse.move(plate.x, plate.y + 3 * plate.cell);
  await page.mouse.down();
  await page.mouse.move(plate.x, top + 1, { steps: 4 });
  await page.mouse.move(plate.x, top - 10 * plate.cell, { steps: 2 });
  await page.mouse.up();
  await page
    .waitForFunction(() => document.querySelector("#ack")?.dataset.refused === "true" || / — /.test(document.querySelector("#ack")?.textContent ?? ""), null, { timeout: 10000 })
    .catch(async (e) => {
      throw new Error(`${e.message}; ack: ${await page.textContent("#ack")}; hover: ${await page.textContent("#hover")}`);
    });
  console.log(`drag out of the lattice: ${await page.textContent("#ack")}`);

  // Deposit with the brush in empty space: the total mass grows; carving takes it away again.
  const mass0 = Number((await attrs(page)).mass);
  await page.check("input[name=mode][value=deposit]");
  await page.fill("#radius", "2");
  await page.fill("#amount", "40");
  const r = await page.$eval("#heatmap", (c) => c.getBoundingClientRect().toJSON());
  await page.mouse.click(r.x + r.width * 0.1, r.y + r.height * 0.95);
  await page.waitForFunction((m) => Number(document.querySelector("#heatmap").dataset.totalMass) > m, mass0, {
    timeout: WAIT,
  });
  assert.match(await page.textContent("#ack"), /mass \+\d+/);
  const mass1 = Number((await attrs(page)).mass);
  await page.check("input[name=mode][value=carve]");
  await page.mouse.click(r.x + r.width * 0.1, r.y + r.height * 0.95);
  await page.waitForFunction((m) => Number(document.querySelector("#heatmap").dataset.totalMass) < m, mass1, {
    timeout: WAIT,
  });
  assert.match(await page.textContent("#ack"), /mass -\d+/);

  // Place a new box tool in empty space: more of the canvas is tool-red.
  const red = () =>
    page.$eval("#heatmap", (c) => {
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) n += d[i] === 200 && d[i + 1] === 40 && d[i + 2] === 40 ? 1 : 0;
      return n;
    });
  const red0 = await red();
  await page.check("input[name=mode][value=place]");
  await page.fill("#radius", "1");
  await page.mouse.click(r.x + r.width * 0.9, r.y + r.height * 0.9);
  await page.waitForFunction((n) => {
    const c = document.querySelector("#heatmap");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let k = 0;
    for (let i = 0; i < d.length; i += 4) k += d[i] === 200 && d[i + 1] === 40 && d[i + 2] === 40 ? 1 : 0;
    return k === n + 9;
  }, red0, { timeout: WAIT });
  assert.equal(await red(), red0 + 9, "a 3×3 box tool appeared");
  await ctx.close();
});

test("a 3D session shows the slice chosen, and presses", async () => {
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  await page.goto(`${base}/`);
  await page.selectOption("#scenario", "cube-small-plate");
  await page.fill("#size", "24");
  await page.click("#create");
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });
  assert.equal((await attrs(page)).mass, String(8 * 8 * 8 * 50), "the cube is (N/3)³ cells of 50");
  assert.equal(await page.isVisible("#slice-controls"), true);
  // Default: the plane y = N/2 (x across, z up).
  const side = await pixels(page);
  assert.match(side, /^24x24:/);
  // A horizontal cut through the cube (normal z, index 4).
  const frames = () => page.$eval("#heatmap", (c) => Number(c.dataset.frames));
  let f = await frames();
  await page.selectOption("#axis", "2");
  await page.waitForFunction((n) => Number(document.querySelector("#heatmap").dataset.frames) > n, f, { timeout: WAIT });
  f = await frames();
  await page.$eval("#slice-index", (e) => {
    e.value = "4";
    e.dispatchEvent(new Event("input"));
  });
  await page.waitForFunction((n) => Number(document.querySelector("#heatmap").dataset.frames) > n, f, { timeout: WAIT });
  assert.notEqual(await pixels(page), side, "the horizontal cut differs from the vertical one");
  await page.screenshot({ path: `${shots}viewer-cube-slice.png` });
  // Back to the side view and press the plate.
  await page.selectOption("#axis", "1");
  const step = Number((await attrs(page)).step);
  await page.click("#press");
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return Number(c.dataset.step) > s && c.dataset.state === "stable";
    },
    step,
    { timeout: WAIT },
  );
  assert.match(await page.textContent("#ack"), /applied at step \d+, 1 unit moves/);
  await page.screenshot({ path: `${shots}viewer-cube-pressed.png` });
  await page.close();
});

/** The surface canvas' data-* attributes. */
const surface = (page) =>
  page.$eval("#surface", (c) => ({
    step: c.dataset.step,
    triangles: Number(c.dataset.triangles ?? 0),
    tools: Number(c.dataset.toolTriangles ?? 0),
    grid: c.dataset.grid,
    renders: Number(c.dataset.renders ?? 0),
  }));

test("a 3D session's surface view follows the frames, rotates with a drag and zooms with the wheel", async () => {
  const page = await browser.newPage({ viewport: { width: 1300, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${base}/`);
  await page.selectOption("#scenario", "cube-big-plate");
  await page.fill("#size", "24");
  await page.click("#create");
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });
  assert.equal(await page.isVisible("#surface"), true, "the 3D view is shown beside the slice");
  const stable = (await attrs(page)).step;
  await page.waitForFunction((s) => document.querySelector("#surface")?.dataset.step === s, stable, { timeout: WAIT });
  const s0 = await surface(page);
  assert.equal(s0.grid, "24x24x24", "a 24³ lattice is shown whole");
  assert.ok(s0.triangles > 100, `the clay's surface is meshed (${s0.triangles} triangles)`);
  assert.ok(s0.tools > 0, "the plate is meshed");
  const view = page.locator("#surface");
  const shot = () => view.screenshot();
  const rendered = (n) =>
    page.waitForFunction((r) => Number(document.querySelector("#surface").dataset.renders) > r, n, { timeout: WAIT });
  // Two presses: the surface follows the session to each new resting step.
  let img = await shot();
  for (let k = 0; k < 2; k++) {
    const { step: pressed } = await pressOnce(page);
    await page.waitForFunction((s) => document.querySelector("#surface")?.dataset.step === s, pressed, { timeout: WAIT });
    const next = await shot();
    assert.notDeepEqual(next, img, "the pressed clay looks different");
    img = next;
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: `${shots}viewer-cube-surface.png` });
  // Drag across the view: the camera orbits and the pixels change.
  const r = await view.boundingBox();
  let n = (await surface(page)).renders;
  await page.mouse.move(r.x + r.width / 2, r.y + r.height / 2);
  await page.mouse.down();
  await page.mouse.move(r.x + r.width / 2 + 120, r.y + r.height / 2 + 30, { steps: 8 });
  await page.mouse.up();
  await rendered(n);
  const img1 = await shot();
  assert.notDeepEqual(img1, img, "rotating changes the picture");
  // The wheel zooms (and does not scroll the page).
  n = (await surface(page)).renders;
  const scroll = await page.evaluate(() => window.scrollY);
  await page.mouse.move(r.x + r.width / 2, r.y + r.height / 2);
  await page.mouse.wheel(0, -400);
  await rendered(n);
  const img2 = await shot();
  assert.notDeepEqual(img2, img1, "zooming changes the picture");
  assert.equal(await page.evaluate(() => window.scrollY), scroll, "the wheel zooms the view, not the page");
  await page.screenshot({ path: `${shots}viewer-cube-surface-rotated.png` });
  // A hidden tab closes both streams; shown again, it reopens them (each starts with a keyframe).
  const hide = (hidden) =>
    page.evaluate((h) => {
      Object.defineProperty(document, "hidden", { configurable: true, get: () => h });
      document.dispatchEvent(new Event("visibilitychange"));
    }, hidden);
  await hide(true);
  assert.match(await page.textContent("#status"), /paused/);
  const frames = await page.$eval("#heatmap", (c) => Number(c.dataset.frames));
  const volumes = await page.$eval("#surface", (c) => Number(c.dataset.frames));
  await hide(false);
  await page.waitForFunction(
    ([f, v]) =>
      Number(document.querySelector("#heatmap").dataset.frames) > f && Number(document.querySelector("#surface").dataset.frames) > v,
    [frames, volumes],
    { timeout: WAIT },
  );
  assert.equal(await page.textContent("#status"), "watching");
  assert.deepEqual(errors, []);
  await page.close();
});

test("a large 3D session's surface is downsampled to at most 48 cells a side", async () => {
  const page = await browser.newPage({ viewport: { width: 1300, height: 860 } });
  await page.goto(`${base}/`);
  await page.selectOption("#scenario", "cube-small-plate");
  await page.fill("#size", "50");
  await page.click("#create");
  await page.waitForFunction(() => Number(document.querySelector("#surface")?.dataset.triangles ?? 0) > 0, null, {
    timeout: WAIT,
  });
  assert.equal((await surface(page)).grid, "25x25x25", "every 2nd cell of 50³");
  await page.close();
});

/** Presses the plate once through the page and waits for the session to rest after it. */
/** Waits until the page shows an owned session at rest with frames drawn;
 * on a timeout, says so with what `context()` reports of the page. */
async function untilOwnedAndRendered(page, context) {
  await page
    .waitForFunction(() => {
      const c = document.querySelector("#heatmap");
      return c?.dataset.role === "owner" && c.dataset.state === "stable" && Number(c.dataset.frames) > 0;
    }, null, { timeout: WAIT })
    .catch(async (e) => {
      throw new Error(`${e.message}; ${await context()}`);
    });
}

async function pressOnce(page) {
  const step = Number((await attrs(page)).step);
  await page.click("#press");
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return Number(c.dataset.step) > s && c.dataset.state === "stable" && /applied/.test(document.querySelector("#ack").textContent);
    },
    step,
    { timeout: WAIT },
  );
  return { step: (await attrs(page)).step, pixels: await pixels(page) };
}

test("undo takes a press back and redo applies it again, bit for bit", async () => {
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${base}/`);
  await page.selectOption("#scenario", "press2d");
  await page.fill("#size", "48");
  await page.click("#create");
  await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, {
    timeout: WAIT,
  });
  const enabled = async () => ({
    undo: !(await page.isDisabled("#undo")),
    redo: !(await page.isDisabled("#redo")),
  });
  assert.deepEqual(await enabled(), { undo: false, redo: false }, "nothing to undo or redo yet");
  const one = await pressOnce(page);
  const two = await pressOnce(page);
  await page.waitForFunction(() => document.querySelector("#undo").dataset.len === "2", null, { timeout: WAIT });
  assert.deepEqual(await enabled(), { undo: true, redo: false });
  assert.notEqual(two.pixels, one.pixels);

  await page.click("#undo");
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return c.dataset.step === s && c.dataset.state === "stable";
    },
    one.step,
    { timeout: WAIT },
  );
  assert.equal(await pixels(page), one.pixels, "undo gives back the state after the first press");
  assert.match(await page.textContent("#ack"), /undone: at step/);
  await page.waitForFunction(() => document.querySelector("#redo").dataset.len === "1", null, { timeout: WAIT });
  assert.deepEqual(await enabled(), { undo: true, redo: true });
  await page.screenshot({ path: `${shots}viewer-press2d-undone.png` });

  await page.click("#redo");
  await page.waitForFunction(
    (s) => {
      const c = document.querySelector("#heatmap");
      return c.dataset.step === s && c.dataset.state === "stable";
    },
    two.step,
    { timeout: WAIT },
  );
  assert.equal(await pixels(page), two.pixels, "redo gives back the state after the second press");
  await page.waitForFunction(() => document.querySelector("#redo").dataset.len === "0", null, { timeout: WAIT });
  assert.deepEqual(await enabled(), { undo: true, redo: false });

  // Undo both, then a new press: nothing is left to redo.
  await page.click("#undo");
  await page.waitForFunction(() => document.querySelector("#undo").dataset.len === "1", null, { timeout: WAIT });
  await page.click("#undo");
  await page.waitForFunction(() => document.querySelector("#undo").dataset.len === "0", null, { timeout: WAIT });
  assert.deepEqual(await enabled(), { undo: false, redo: true });
  await pressOnce(page);
  await page.waitForFunction(() => document.querySelector("#redo").dataset.len === "0", null, { timeout: WAIT });
  assert.deepEqual(await enabled(), { undo: true, redo: false }, "a new operation discards the redo list");

  // A viewer link of the same session has no undo button.
  const viewer = await page.$eval("#viewer-link", (a) => a.href);
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 760 } });
  const vp = await ctx.newPage();
  await vp.goto(viewer);
  await vp.waitForFunction(() => document.querySelector("#heatmap")?.dataset.role === "viewer", null, { timeout: WAIT });
  assert.equal(await vp.isVisible("#undo"), false);
  assert.equal(await vp.isVisible("#redo"), false);
  await ctx.close();
  assert.deepEqual(errors, []);
  await page.close();
});

test("a session from an uploaded .npz (written by `clay scenario`) shows that state and sculpts", async () => {
  const dir = mkdtempSync(join(tmpdir(), "clay-npz-"));
  try {
    const made = spawnSync(clay, ["scenario", "press2d", "--size", "40", "--rule", "arata", "--out", dir], {
      encoding: "utf8",
    });
    assert.equal(made.status, 0, `clay scenario failed: ${made.error?.message ?? ""}${made.stderr}`);
    const npz = readdirSync(dir).find((f) => f.endsWith(".npz"));
    assert.ok(npz, `clay scenario wrote a .npz in ${dir}: ${readdirSync(dir)}`);
    const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(`${base}/`);
    await page.setInputFiles("#npz", join(dir, npz));
    await page.selectOption("#rule", "1");
    await page.click("#create");
    await page
      .waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, { timeout: WAIT })
      .catch(async (e) => {
        throw new Error(`${e.message}; create: ${await page.textContent("#create-error")}; status: ${await page.textContent("#status")}`);
      });
    const a = await attrs(page);
    assert.equal(a.role, "owner");
    assert.equal(await page.$eval("#heatmap", (c) => `${c.width}x${c.height}`), "40x40");
    assert.equal(a.mass, String(13 * 20 * 50), "the pressed clay's mass (N/3 × N/2 cells of 50)");
    // `clay scenario` writes no tool shapes: the file's plate comes back as a wall (grey).
    const grey = await page.$eval("#heatmap", (c) => {
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) n += d[i] === 90 && d[i + 1] === 90 && d[i + 2] === 90 ? 1 : 0;
      return n;
    });
    assert.ok(grey > 0, "the file's plate is drawn as a wall");
    await page.screenshot({ path: `${shots}viewer-npz-upload.png` });
    // The uploaded session sculpts: a deposit in empty space adds mass.
    await page.check("input[name=mode][value=deposit]");
    await page.fill("#radius", "1");
    await page.fill("#amount", "30");
    const r = await page.$eval("#heatmap", (c) => c.getBoundingClientRect().toJSON());
    await page.mouse.click(r.x + r.width * 0.9, r.y + r.height * 0.1);
    await page.waitForFunction((m) => Number(document.querySelector("#heatmap").dataset.totalMass) > m, Number(a.mass), {
      timeout: WAIT,
    });
    assert.match(await page.textContent("#ack"), /applied at step \d+, mass \+\d+/);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

/** Runs the openssl CLI in `dir`; fails the test with its output if it fails. */
function ssl(dir, ...args) {
  const r = spawnSync(openssl, args, { cwd: dir, encoding: "utf8" });
  assert.equal(r.status, 0, `openssl ${args.join(" ")}: ${r.error?.message ?? ""}${r.stderr}`);
}

/**
 * A CA and a server certificate it signs for 127.0.0.1 (P-256 keys), in
 * `dir`; and the server certificate's pin for chromium's
 * --ignore-certificate-errors-spki-list: the base64 SHA-256 of its
 * SubjectPublicKeyInfo (DER).
 */
function makeCertificates(dir) {
  const ec = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256", "-nodes"];
  ssl(dir, "req", "-x509", ...ec, "-keyout", "ca.key", "-out", "ca.pem", "-days", "2", "-subj", "/CN=clay viewer test CA",
    "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign");
  ssl(dir, "req", ...ec, "-keyout", "server.key", "-out", "server.csr", "-subj", "/CN=127.0.0.1");
  writeFileSync(join(dir, "server.ext"),
    "subjectAltName=IP:127.0.0.1\nbasicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\nextendedKeyUsage=serverAuth\n");
  ssl(dir, "x509", "-req", "-in", "server.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial", "-days", "2",
    "-extfile", "server.ext", "-out", "server.pem");
  const pin = (pem) =>
    createHash("sha256").update(new X509Certificate(pem).publicKey.export({ type: "spki", format: "der" })).digest("base64");
  return {
    ca: join(dir, "ca.pem"),
    cert: join(dir, "server.pem"),
    key: join(dir, "server.key"),
    spki: pin(readFileSync(join(dir, "server.pem"))),
    caSpki: pin(readFileSync(join(dir, "ca.pem"))),
  };
}

test("over https, a browser trusting exactly clayd's certificate renders frames; without that trust the page does not load", async () => {
  const dir = mkdtempSync(join(tmpdir(), "clay-tls-"));
  const certs = makeCertificates(dir);
  const tls = await startClayd(["--tls-cert", certs.cert, "--tls-key", certs.key], "https");
  let trusting;
  try {
    assert.match(tls.log(), /viewer at https:\/\//);
    // A session made by the CLI over TLS, trusting the test's CA.
    const made = spawnSync(clay, ["remote", "--addr", tls.base, "--ca-cert", certs.ca, "create", "--scenario", "press2d", "--size", "48"], {
      encoding: "utf8",
    });
    assert.equal(made.status, 0, `clay remote create over https failed: ${made.error?.message ?? ""}${made.stderr}\n${tls.log()}`);
    const [, id, owner] = /session=(\S+) owner=(\S+)/.exec(made.stdout) ?? [];
    assert.ok(id && owner, `clay remote create printed a session: ${made.stdout}`);
    const link = `${tls.base}/?session=${encodeURIComponent(id)}#token=${encodeURIComponent(owner)}`;

    // Pinned to the server certificate's public key, not every certificate error ignored.
    trusting = await chromium.launch({ executablePath, args: [...chromiumArgs, `--ignore-certificate-errors-spki-list=${certs.spki}`] });
    const page = await trusting.newPage({ viewport: { width: 1000, height: 760 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    const response = await page.goto(link);
    assert.equal(response.status(), 200);
    const security = await response.securityDetails();
    assert.equal(security?.subjectName, "127.0.0.1", `the page came over TLS: ${JSON.stringify(security)}`);
    assert.equal(security?.issuer, "clay viewer test CA");
    await untilOwnedAndRendered(page, async () => `status: ${await page.textContent("#status")}\n${tls.log()}`);
    const rest = await attrs(page);
    assert.equal(rest.mass, String(16 * 24 * 50), "press2d's clay is N/3 × N/2 cells of 50");
    assert.equal(await page.$eval("#heatmap", (c) => `${c.width}x${c.height}`), "48x48");
    // A press goes out over gRPC-web too, and its frames come back.
    const before = await pixels(page);
    const pressed = await pressOnce(page);
    assert.ok(Number(pressed.step) > Number(rest.step));
    assert.notEqual(pressed.pixels, before, "the canvas changed");
    // The calls went over TLS on the one port (HTTP/2 by ALPN, or HTTP/1.1).
    const protocols = await page.evaluate(() => [
      ...new Set(
        performance
          .getEntriesByType("resource")
          .filter((e) => e.name.includes("/clay.v1.Clay/"))
          .map((e) => `${new URL(e.name).protocol}${e.nextHopProtocol}`),
      ),
    ]);
    assert.ok(protocols.length > 0 && protocols.every((p) => /^https:(h2|http\/1\.1)$/.test(p)), `gRPC-web over https: ${protocols}`);
    console.log(`viewer over https: ${protocols.join(", ")}`);
    await page.screenshot({ path: `${shots}viewer-https.png` });
    assert.deepEqual(errors, []);
    await trusting.close();

    // A browser that does not trust it (no pin) refuses the page ...
    const refusing = await browser.newPage();
    await assert.rejects(refusing.goto(link), /net::ERR_CERT_AUTHORITY_INVALID/);
    await refusing.close();
    // ... and so does one pinned to another key (the CA's, which the server does not send).
    trusting = await chromium.launch({ executablePath, args: [...chromiumArgs, `--ignore-certificate-errors-spki-list=${certs.caSpki}`] });
    const other = await trusting.newPage();
    await assert.rejects(other.goto(link), /net::ERR_CERT_AUTHORITY_INVALID/);
  } finally {
    await trusting?.close();
    await tls.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});

test("over a command-rate quota the viewer waits out the pushback; refusals without one are reported, not retried", async () => {
  // One command a second per creator (every page here is addr:127.0.0.1), two sessions.
  const q = await startClayd(["--quota-commands-per-second", "1", "--quota-sessions", "2"]);
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  try {
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    // Every call the page makes: when it went out, and how it was answered.
    const calls = [];
    page.on("request", (r) => {
      if (r.url().includes("/clay.v1.Clay/")) calls.push({ request: r, method: r.url().split("/").pop() });
    });
    const sent = (method) => calls.filter((c) => c.method === method).length;
    const answered = (method) =>
      Promise.all(
        calls
          .filter((c) => c.method === method)
          .map(async (c) => {
            const res = await c.request.response();
            const h = res ? await res.allHeaders() : {};
            const t = c.request.timing();
            return {
              sent: t.startTime,
              answered: t.startTime + t.responseStart,
              // A refusal is trailers-only: its status is in the headers; an answer's, in the body.
              status: h["grpc-status"] ?? "0",
              pushback: h["grpc-retry-pushback-ms"] === undefined ? null : Number(h["grpc-retry-pushback-ms"]),
            };
          }),
      );
    await page.goto(`${q.base}/`);
    await page.selectOption("#scenario", "press2d");
    await page.fill("#size", "32");
    await page.click("#create");
    await page.waitForFunction(() => document.querySelector("#heatmap")?.dataset.state === "stable", null, { timeout: WAIT });

    // Two presses at once: the second is over the rate, waits as told, then lands.
    const start = Number((await attrs(page)).step);
    let waited = false;
    for (let round = 0; round < 5 && !waited; round++) {
      const n = sent("ApplyStrokes");
      await page.click("#press");
      await page.click("#press");
      waited = await page
        .waitForFunction(() => /waiting \d+\.\d s to try again/.test(document.querySelector("#ack").textContent), null, { timeout: 3000 })
        .then(() => true, () => false);
      if (waited) {
        assert.equal(await page.$eval("#ack", (e) => e.className), "waiting");
        assert.match(await page.textContent("#ack"), /ResourceExhausted: .*--quota-commands-per-second/);
      }
      // Both presses land, one after the other.
      await page.waitForFunction(
        () =>
          /applied at step \d+, 1 unit moves/.test(document.querySelector("#ack").textContent) &&
          document.querySelector("#heatmap").dataset.state === "stable",
        null,
        { timeout: WAIT },
      ).catch(async (e) => {
        throw new Error(`${e.message}; ack: ${await page.textContent("#ack")}; status: ${await page.textContent("#status")}`);
      });
      assert.ok(sent("ApplyStrokes") >= n + 2);
    }
    assert.ok(waited, "a second press within the second was over the rate and waited");
    assert.ok(Number((await attrs(page)).step) > start, "the presses landed");
    const strokes = await answered("ApplyStrokes");
    const refused = strokes.filter((c) => c.status === "8");
    assert.ok(refused.length > 0, `a refusal came: ${JSON.stringify(strokes)}`);
    for (const r of refused) {
      assert.ok(r.pushback > 0 && r.pushback <= 1000, `the hint is at most a second: ${r.pushback}`);
      const next = strokes.find((c) => c.sent > r.sent);
      assert.ok(next, "the refused press was sent again");
      assert.ok(next.sent >= r.answered + r.pushback - 20, `sent again ${next.sent - r.answered} ms after a pushback of ${r.pushback} ms`);
    }
    console.log(`quota: ${strokes.map((c) => (c.status === "8" ? `refused (${c.pushback} ms)` : "ok")).join(", ")}`);

    // A batch past the burst (a two-plate press: two commands) has no hint: reported, not sent again.
    await page.selectOption("#scenario", "cube-two-plates");
    await page.fill("#size", "24");
    await page.click("#create");
    await page.waitForFunction(
      () => {
        const c = document.querySelector("#heatmap");
        return !document.querySelector("#slice-controls").hidden && c.width === 24 && c.dataset.state === "stable";
      },
      null,
      { timeout: WAIT },
    );
    const n = sent("ApplyStrokes");
    await page.click("#press");
    await page.waitForFunction(() => document.querySelector("#ack").dataset.refused === "true", null, { timeout: WAIT });
    assert.match(await page.textContent("#ack"), /ResourceExhausted: .*2 at once is more than the burst of 1/);
    await page.waitForTimeout(1500);
    assert.equal(sent("ApplyStrokes"), n + 1, "sent once");
    assert.deepEqual((await answered("ApplyStrokes")).at(-1).pushback, null);

    // A third session is past --quota-sessions: no hint, reported, not sent again.
    const creates = sent("CreateSession");
    await page.selectOption("#scenario", "press2d");
    await page.fill("#size", "16");
    await page.click("#create");
    await page.waitForSelector("#create-error:not([hidden])", { timeout: WAIT });
    assert.match(await page.textContent("#create-error"), /ResourceExhausted: .*--quota-sessions/);
    assert.equal(await page.$eval("#create-error", (e) => e.className), "error");
    await page.waitForTimeout(1500);
    assert.equal(sent("CreateSession"), creates + 1, "sent once");
    const last = (await answered("CreateSession")).at(-1);
    assert.deepEqual([last.status, last.pushback], ["8", null]);
    await page.screenshot({ path: `${shots}viewer-quota.png` });
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
    await q.stop();
  }
});

test("on a clayd with --create-tokens the page says a create key is needed, and creates with one", async () => {
  const dir = mkdtempSync(join(tmpdir(), "clay-keys-"));
  const key = randomBytes(32).toString("hex");
  // The file holds the key's hash, as `clayd hash-token` prints it.
  const line = spawnSync(clayd, ["hash-token", "viewer-test"], { input: key, encoding: "utf8" });
  assert.equal(line.status, 0, `clayd hash-token failed: ${line.error?.message ?? ""}${line.stderr}`);
  assert.match(line.stdout, /^viewer-test sha256:[0-9a-f]{64}\n?$/);
  assert.ok(!line.stdout.includes(key), "the file line holds no key");
  const file = join(dir, "create-tokens");
  writeFileSync(file, line.stdout);
  const k = await startClayd(["--create-tokens", file]);
  const page = await browser.newPage({ viewport: { width: 1000, height: 760 } });
  try {
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    const tokens = [key];
    const leaked = watchUrls(page, () => tokens);
    // The `authorization` each CreateSession went out with.
    const creates = [];
    page.on("request", (r) => {
      if (r.url().endsWith("/clay.v1.Clay/CreateSession")) creates.push(r.allHeaders().then((h) => h.authorization ?? null));
    });
    await page.goto(`${k.base}/`);
    assert.equal(await page.getAttribute("#create-key", "type"), "password");
    await page.selectOption("#scenario", "press2d");
    await page.fill("#size", "32");
    const refusal = async () => {
      await page.waitForSelector("#create-error:not([hidden])", { timeout: WAIT });
      assert.equal(await page.$eval("#create-error", (e) => e.className), "error");
      return page.textContent("#create-error");
    };

    // Without a key: refused, and the page says why.
    await page.click("#create");
    const none = await refusal();
    assert.match(none, /this server needs a create key: enter it under "Create key"/, none);
    assert.match(none, /Unauthenticated: CreateSession needs a create key/, none);
    assert.equal(await page.isVisible("#viewer"), false, "no session opened");
    assert.equal(await page.evaluate(() => document.activeElement?.id), "create-key", "the key field has the focus");

    // A key this server never issued: refused too.
    await page.fill("#create-key", randomBytes(32).toString("hex"));
    await page.click("#create");
    await page.waitForFunction(() => /refused this one/.test(document.querySelector("#create-error").textContent), null, {
      timeout: WAIT,
    });
    assert.match(await refusal(), /this server needs a create key and refused this one \(Unauthenticated: .*no create key presented is valid/);

    // The issued key (pasted with spaces around it): the session is created and renders.
    await page.fill("#create-key", ` ${key} `);
    await page.click("#create");
    await untilOwnedAndRendered(
      page,
      async () => `create: ${await page.textContent("#create-error")}; status: ${await page.textContent("#status")}\n${k.log()}`,
    );
    assert.equal(await page.isVisible("#create-error"), false, "the refusal is gone");
    assert.equal((await attrs(page)).mass, String((32 / 3 | 0) * 16 * 50), "press2d's clay is N/3 × N/2 cells of 50");
    const sent = await Promise.all(creates);
    assert.equal(sent.length, 3, "three creates went out");
    assert.equal(sent[0], null, "none without a key");
    assert.match(sent[1], /^Bearer [0-9a-f]{64}$/);
    assert.equal(sent[2], `Bearer ${key}`, "the key as authorization, trimmed");
    // The owner token it answered with sculpts (the create key is for creating only).
    await pressOnce(page);
    assert.match(await page.textContent("#ack"), /applied at step \d+, 1 unit moves/);
    await page.screenshot({ path: `${shots}viewer-create-key.png` });

    // The key is nowhere but the field: not in the URL, the links, or storage.
    tokens.push(new URL(await page.$eval("#owner-link", (a) => a.href)).hash.slice(7));
    const kept = await page.evaluate(() => JSON.stringify([location.href, { ...localStorage }, { ...sessionStorage }, document.cookie]));
    assert.ok(!kept.includes(key), `the key is kept only in the form: ${kept}`);
    assert.ok(!(await page.content()).includes(key), "nor in the page's markup");
    assert.deepEqual(leaked, [], "no request URL carries the key or a token");
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
    await k.stop();
    rmSync(dir, { recursive: true, force: true });
  }
});
