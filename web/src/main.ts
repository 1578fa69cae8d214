// The clay viewer: a gRPC-web client of clay.v1, served by clayd on its own
// port. Tokens live in localStorage and in the page's fragment
// (`?session=<id>#token=<token>`); they travel only as `authorization:
// Bearer` metadata, never in a request's URL. A create key (a clayd with
// `--create-tokens`) is kept only in the create form's password field, in
// this page's memory: never in the URL, localStorage or sessionStorage (the
// page keeps nothing there), so a reload or a shared link carries none.

import { Code, ConnectError, createClient, type Client } from "@connectrpc/connect";
import { createGrpcWebTransport } from "@connectrpc/connect-web";
import {
  Axis,
  Clay,
  Role as PbRole,
  Rule,
  SessionState,
  type Ack,
  type Frame,
  type Point,
  type SessionInfo,
  type ToolState,
  type WatchRequestSchema,
} from "./gen/clay/v1/clay_pb.js";
import type { MessageInitShape } from "@bufbuild/protobuf";
import { Palette } from "./colour.js";
import { Grid, applyFrame } from "./grid.js";
import { SurfaceView, surfaceStep } from "./surface.js";

type Role = "owner" | "viewer";
interface Held {
  token: string;
  role?: Role;
}

const client: Client<typeof Clay> = createClient(
  Clay,
  createGrpcWebTransport({ baseUrl: location.origin, useBinaryFormat: true }),
);

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => {
  const e = document.getElementById(id);
  if (!e) throw new Error(`#${id} is missing`);
  return e as T;
};

const auth = (token: string) => ({ headers: { authorization: `Bearer ${token}` } });

const describe = (e: unknown): string =>
  e instanceof ConnectError ? `${Code[e.code]}: ${e.rawMessage}` : e instanceof Error ? e.message : String(e);

/** Resolves after `ms`, or at once when `signal` aborts. */
const sleep = (ms: number, signal?: AbortSignal): Promise<void> =>
  new Promise((resolve) => {
    const done = () => {
      clearTimeout(timer);
      signal?.removeEventListener("abort", done);
      resolve();
    };
    const timer = setTimeout(done, ms);
    signal?.addEventListener("abort", done);
  });

// ---- quotas -----------------------------------------------------------------

/**
 * How long a refusal over a quota asks to wait, in ms: gRPC's standard
 * `grpc-retry-pushback-ms` (gRPC-web's trailers, or the headers of a
 * response without a body, are the error's metadata). Null without it, or
 * with a negative one: waiting would not help (a quota of sessions or cells,
 * a batch past the burst).
 */
function pushback(e: unknown): number | null {
  if (!(e instanceof ConnectError) || e.code !== Code.ResourceExhausted) return null;
  const ms = e.metadata.get("grpc-retry-pushback-ms")?.trim() ?? "";
  return /^\d+$/.test(ms) ? Number(ms) : null;
}

const waitText = (e: unknown, ms: number): string => `${describe(e)}; waiting ${(ms / 1000).toFixed(1)} s to try again`;

/**
 * Runs `call` until it answers; a refusal over a quota that says when to try
 * again is shown (`waiting`) and sent again after that long, never sooner (it
 * was not applied, so any call may be). Any other error, or a refusal
 * without the hint, is thrown for the caller to report.
 */
async function patiently<T>(call: () => Promise<T>, waiting: (text: string) => void): Promise<T> {
  for (;;) {
    try {
      return await call();
    } catch (e) {
      const ms = pushback(e);
      if (ms === null) throw e;
      waiting(waitText(e, ms));
      await sleep(ms);
    }
  }
}

// ---- tokens -------------------------------------------------------------

const STORE = "clay.tokens.v1";

function held(): Record<string, Held> {
  try {
    return JSON.parse(localStorage.getItem(STORE) ?? "{}") as Record<string, Held>;
  } catch {
    return {};
  }
}

function hold(id: string, h: Held): void {
  const all = held();
  const old = all[id];
  // An owner token is never replaced by a viewer token for the same session.
  if (old?.role === "owner" && h.role !== "owner" && old.token !== h.token) return;
  all[id] = h;
  localStorage.setItem(STORE, JSON.stringify(all));
}

function forget(id: string): void {
  const all = held();
  delete all[id];
  localStorage.setItem(STORE, JSON.stringify(all));
}

function shareLink(id: string, token: string): string {
  return `${location.origin}/?session=${encodeURIComponent(id)}#token=${encodeURIComponent(token)}`;
}

/** What the page lets a credential do: only an owner sculpts (an admin token reads). */
const roleOf = (info: SessionInfo): Role => (info.callerRole === PbRole.OWNER ? "owner" : "viewer");

// ---- the session list -----------------------------------------------------

const stateName = (s: SessionState, stable: boolean): string => {
  switch (s) {
    case SessionState.RUNNING:
      return "running";
    case SessionState.STABLE:
      return "stable";
    case SessionState.CAPPED:
      return "capped";
    case SessionState.FAILED:
      return "failed";
    default:
      return stable ? "stable" : "running";
  }
};

let listing: Promise<void> | null = null;

/** Refreshes the session list (one refresh at a time; calls meanwhile are dropped). */
function refreshList(): Promise<void> {
  listing ??= listSessions().finally(() => (listing = null));
  return listing;
}

/** Each held token asks for its own session (a browser joins repeated headers into one). */
async function listSessions(): Promise<void> {
  const list = $("sessions");
  const entries = Object.entries(held());
  if (entries.length === 0) {
    list.replaceChildren(Object.assign(document.createElement("li"), { className: "muted", textContent: "none yet" }));
    return;
  }
  const items = await Promise.all(
    entries.map(async ([id, h]) => {
      const li = document.createElement("li");
      li.dataset.session = id;
      const a = Object.assign(document.createElement("a"), { href: shareLink(id, h.token), textContent: id });
      a.addEventListener("click", (ev) => {
        ev.preventDefault();
        navigate(id, h.token);
      });
      li.append(a);
      try {
        const info = await patiently(
          () => client.getSession({ sessionId: id }, auth(h.token)),
          (text) => setStatus(`session list: ${text}`, true),
        );
        li.append(` ${info.sides.join("×")} · step ${info.step} · ${stateName(info.state, info.stable)} · ${roleOf(info)}`);
      } catch (e) {
        if (e instanceof ConnectError && e.code === Code.NotFound) {
          forget(id);
          return null;
        }
        li.append(Object.assign(document.createElement("span"), { className: "error", textContent: ` ${describe(e)}` }));
      }
      return li;
    }),
  );
  const live = items.filter((li): li is HTMLLIElement => li !== null);
  list.replaceChildren(
    ...(live.length ? live : [Object.assign(document.createElement("li"), { className: "muted", textContent: "none yet" })]),
  );
}

// ---- creating -------------------------------------------------------------

/** A create's failure in words: UNAUTHENTICATED means this server wants a create key. */
function createFailure(e: unknown, keyGiven: boolean): string {
  if (e instanceof ConnectError && e.code === Code.Unauthenticated) {
    return keyGiven
      ? `this server needs a create key and refused this one (${describe(e)})`
      : `this server needs a create key: enter it under "Create key" (${describe(e)})`;
  }
  return describe(e);
}

async function create(ev: Event): Promise<void> {
  ev.preventDefault();
  const err = $("create-error");
  err.hidden = true;
  const button = $<HTMLButtonElement>("create");
  button.disabled = true;
  // Sent as `authorization: Bearer <key>` when given (the server trims it too).
  const key = $<HTMLInputElement>("create-key").value.trim();
  try {
    if (!/^[\x21-\x7e]*$/.test(key)) throw new Error("a create key is printable ASCII without spaces");
    const size = Number($<HTMLInputElement>("size").value || 0);
    const file = $<HTMLInputElement>("npz").files?.[0];
    const initial = file
      ? { case: "npz" as const, value: new Uint8Array(await file.arrayBuffer()) }
      : { case: "scenario" as const, value: { name: $<HTMLSelectElement>("scenario").value, size } };
    const req = {
      params: { rule: Number($<HTMLSelectElement>("rule").value) as Rule },
      threads: Number($<HTMLInputElement>("threads").value || 1),
      initial,
    };
    const res = await patiently(
      () => client.createSession(req, key ? auth(key) : {}),
      (text) => {
        err.textContent = text;
        err.className = "waiting";
        err.hidden = false;
      },
    );
    err.hidden = true;
    hold(res.sessionId, { token: res.ownerToken, role: "owner" });
    viewerTokens.set(res.sessionId, res.viewerToken);
    navigate(res.sessionId, res.ownerToken);
    void refreshList();
  } catch (e) {
    err.textContent = createFailure(e, key !== "");
    err.className = "error";
    err.hidden = false;
    if (e instanceof ConnectError && e.code === Code.Unauthenticated) $("create-key").focus();
  } finally {
    button.disabled = false;
  }
}

/** Viewer tokens of the sessions this page created, for their share links. */
const viewerTokens = new Map<string, string>();

// ---- watching -------------------------------------------------------------

/**
 * Runs a Watch stream until `signal` aborts, handing each message to
 * `frame`; a dropped stream is retried after a second, or after the wait a
 * refusal over a quota asks for (with `reset` first, since the next stream
 * begins with a keyframe). A refusal that retrying cannot mend ends it.
 */
function watchLoop(
  req: MessageInitShape<typeof WatchRequestSchema>,
  token: string,
  signal: AbortSignal,
  frame: (f: Frame) => void,
  reset: () => void,
  status: (text: string, error?: boolean) => void,
): void {
  void (async () => {
    while (!signal.aborted) {
      let wait = 1000;
      try {
        status("watching");
        for await (const f of client.watch(req, { ...auth(token), signal })) frame(f);
        if (!signal.aborted) status("stream ended; reconnecting");
      } catch (e) {
        if (signal.aborted) return;
        const ms = pushback(e);
        if (ms !== null) {
          wait = ms;
          status(waitText(e, ms), true);
        } else if (
          e instanceof ConnectError &&
          (e.code === Code.NotFound || e.code === Code.PermissionDenied || e.code === Code.ResourceExhausted)
        ) {
          status(describe(e), true);
          return;
        } else {
          status(`${describe(e)}; reconnecting`, true);
        }
      }
      reset();
      await sleep(wait, signal);
    }
  })();
}

interface Plane {
  /** The lattice axes along the canvas' columns and rows, and the normal. */
  u: number;
  v: number;
  normal: number;
  index: number;
}

class Viewer {
  private grid: Grid | null = null;
  private palette = new Palette(100);
  private image: ImageData | null = null;
  private readonly ctx: CanvasRenderingContext2D;
  private abort: AbortController | null = null;
  private frameTimes: number[] = [];
  private tools: ToolState[] = [];
  private readonly canvas = $<HTMLCanvasElement>("heatmap");
  info: SessionInfo | null = null;
  role: Role = "viewer";
  plane: Plane = { u: 0, v: 1, normal: 2, index: 0 };
  private surface: SurfaceView | null = null;
  private volumeAbort: AbortController | null = null;
  private busy = false;
  private pending: (() => Promise<void>) | null = null;
  private commandId = 1n;
  private ticker = 0;

  constructor(
    readonly id: string,
    readonly token: string,
  ) {
    const ctx = this.canvas.getContext("2d");
    if (!ctx) throw new Error("no 2d canvas");
    this.ctx = ctx;
  }

  async open(): Promise<void> {
    $("viewer").hidden = false;
    $("title").textContent = `session ${this.id}`;
    setStatus("connecting…");
    const info = await patiently(
      () => client.getSession({ sessionId: this.id }, auth(this.token)),
      (text) => setStatus(text, true),
    );
    this.info = info;
    this.palette = new Palette(info.params?.threshold || 100);
    this.role = roleOf(info);
    hold(this.id, { token: this.token, role: this.role });
    this.showRole();
    this.showHistory(info);
    const three = info.sides.length === 3;
    $("slice-controls").hidden = !three;
    $("surface-box").hidden = !three;
    if (three) {
      this.setPlane(1, Math.floor(info.sides[1] / 2));
      this.openVolume();
    } else {
      this.plane = { u: 0, v: 1, normal: 2, index: 0 };
    }
    this.bindInput();
    this.ticker = window.setInterval(() => this.tickFps(), 500);
    this.watch();
  }

  private showRole(): void {
    const owner = this.role === "owner";
    $("role").textContent = owner ? "owner" : "viewer (read-only)";
    $("sculpt").hidden = !owner;
    $("readonly").hidden = owner;
    for (const el of $("sculpt").querySelectorAll<HTMLInputElement | HTMLButtonElement>("button, input")) el.disabled = !owner;
    this.canvas.dataset.role = this.role;
    const links = $("links");
    links.hidden = !owner;
    if (owner) {
      const o = $<HTMLAnchorElement>("owner-link");
      o.href = o.textContent = shareLink(this.id, this.token);
      const vt = viewerTokens.get(this.id);
      const v = $<HTMLAnchorElement>("viewer-link");
      v.href = v.textContent = vt ? shareLink(this.id, vt) : "";
      v.parentElement!.hidden = !vt;
    }
  }

  setPlane(normal: number, index: number): void {
    const [u, v] = normal === 0 ? [1, 2] : normal === 1 ? [0, 2] : [0, 1];
    const side = this.info!.sides[normal];
    this.plane = { u, v, normal, index: Math.max(0, Math.min(index, side - 1)) };
    const range = $<HTMLInputElement>("slice-index");
    range.max = String(side - 1);
    range.value = String(this.plane.index);
    $("slice-value").textContent = String(this.plane.index);
    $<HTMLSelectElement>("axis").value = String(normal);
  }

  /** Display zoom over the fitted size (whole pixels per cell where they fit 512 px). */
  zoom = 1;

  resize(): void {
    const c = this.canvas;
    const longest = Math.max(c.width, c.height, 1);
    const fit = longest <= 512 ? Math.max(1, Math.floor(512 / longest)) : 512 / longest;
    c.style.width = `${c.width * fit * this.zoom}px`;
    c.style.height = `${c.height * fit * this.zoom}px`;
  }

  setZoom(z: number): void {
    this.zoom = Math.min(16, Math.max(1, z));
    this.resize();
  }

  /**
   * A hidden tab gives its streams back (a browser holds at most six
   * HTTP/1.1 connections per server, and a 3D session's page uses two) and
   * opens them again when it is shown.
   */
  visibility(hidden: boolean): void {
    if (hidden) {
      this.abort?.abort();
      this.volumeAbort?.abort();
      setStatus("paused while the tab is hidden");
    } else {
      this.watch();
      this.watchVolume();
    }
  }

  close(): void {
    this.abort?.abort();
    this.volumeAbort?.abort();
    this.surface?.dispose();
    clearInterval(this.ticker);
  }

  /** Undo and redo are enabled while there is something to take back or apply again. */
  showHistory(info: SessionInfo): void {
    const owner = this.role === "owner";
    const undo = $<HTMLButtonElement>("undo");
    const redo = $<HTMLButtonElement>("redo");
    undo.disabled = !owner || info.undoLen === 0n;
    redo.disabled = !owner || info.redoLen === 0n;
    undo.textContent = info.undoLen > 0n ? `Undo (${info.undoLen})` : "Undo";
    redo.textContent = info.redoLen > 0n ? `Redo (${info.redoLen})` : "Redo";
    undo.dataset.len = info.undoLen.toString();
    redo.dataset.len = info.redoLen.toString();
  }

  private async refreshInfo(): Promise<void> {
    const info = await patiently(
      () => client.getSession({ sessionId: this.id }, auth(this.token)),
      (text) => setStatus(text, true),
    );
    this.info = info;
    this.showHistory(info);
  }

  /** Takes back the newest operation (undo) or applies the first undone one again (redo). */
  undoRedo(redo: boolean): void {
    this.enqueue(async () => {
      const req = { sessionId: this.id, count: 1n };
      const info = await patiently(
        () => (redo ? client.redo(req, auth(this.token)) : client.undo(req, auth(this.token))),
        showWaiting,
      );
      this.info = info;
      this.showHistory(info);
      showAck(`${redo ? "redone" : "undone"}: at step ${info.step} (${stateName(info.state, info.stable)})`, false);
      void refreshList();
    });
  }

  /** Frames drawn in the last second (it falls to 0 while the session rests). */
  private tickFps(): void {
    const now = performance.now();
    while (this.frameTimes.length && this.frameTimes[0] < now - 1000) this.frameTimes.shift();
    $("fps").textContent = String(this.frameTimes.length);
  }

  /** (Re)starts the frame stream of the slice view; a dropped stream is retried after a second. */
  watch(): void {
    this.abort?.abort();
    const abort = new AbortController();
    this.abort = abort;
    this.grid = null;
    const three = this.info!.sides.length === 3;
    const req = {
      sessionId: this.id,
      maxFps: 30,
      slice: three ? { axis: this.plane.normal as Axis, index: this.plane.index } : undefined,
    };
    this.surface?.setSlice(this.plane.normal, this.plane.index);
    watchLoop(
      req,
      this.token,
      abort.signal,
      (frame) => {
        this.grid = applyFrame(this.grid, frame);
        if (!frame.partial) this.draw(frame);
      },
      () => (this.grid = null),
      setStatus,
    );
  }

  /**
   * The 3D view: a second Watch stream of the whole volume, every k-th cell
   * along each axis (at most 48 per axis), at most 10 frames a second.
   */
  private openVolume(): void {
    const sides = this.info!.sides;
    // A fresh canvas per session: a WebGL context and its listeners stay with their canvas.
    const canvas = Object.assign(document.createElement("canvas"), { id: "surface", width: 420, height: 420 });
    $("surface").replaceWith(canvas);
    let surface: SurfaceView;
    try {
      surface = new SurfaceView(canvas, sides, this.info!.params?.threshold || 100);
    } catch (e) {
      $("surface-grid").textContent = `– (no 3D view: ${describe(e)})`;
      return;
    }
    this.surface = surface;
    const k = surfaceStep(sides);
    const dims = sides.map((n) => Math.ceil(n / k)) as [number, number, number];
    const nth = k === 2 ? "2nd" : k === 3 ? "3rd" : `${k}th`;
    $("surface-grid").textContent = `${dims.join("×")}${k > 1 ? ` (every ${nth} cell)` : ""}`;
    this.watchVolume = () => this.streamVolume(surface, dims, k);
    this.watchVolume();
  }

  /** (Re)starts the 3D view's stream (set up by `openVolume` for 3D sessions). */
  watchVolume: () => void = () => {};

  private streamVolume(surface: SurfaceView, dims: [number, number, number], k: number): void {
    this.volumeAbort?.abort();
    const abort = new AbortController();
    this.volumeAbort = abort;
    let grid: Grid | null = null;
    watchLoop(
      { sessionId: this.id, maxFps: 10, slice: { fullVolume: true }, downsample: k },
      this.token,
      abort.signal,
      (frame) => {
        grid = applyFrame(grid, frame);
        if (!frame.partial) surface.setVolume({ grid, dims, k, step: frame.step });
      },
      () => (grid = null),
      (text, error) => error && setStatus(`3D view: ${text}`, true),
    );
  }

  private draw(frame: Frame): void {
    const g = this.grid!;
    const c = this.canvas;
    if (c.width !== g.width || c.height !== g.height || !this.image) {
      c.width = g.width;
      c.height = g.height;
      this.image = this.ctx.createImageData(g.width, g.height);
      this.resize();
    }
    const px = new Uint32Array(this.image.data.buffer);
    const { width: w, height: h } = g;
    // Row 0 of the canvas is the grid's highest row (the vertical axis up).
    for (let row = 0; row < h; row++) {
      const src = (h - 1 - row) * w;
      const dst = row * w;
      for (let x = 0; x < w; x++) px[dst + x] = this.palette.cell(g.mass[src + x], g.obstacle[src + x]);
    }
    this.ctx.putImageData(this.image, 0, 0);
    this.tools = frame.tools;
    const now = performance.now();
    this.frameTimes.push(now);
    while (this.frameTimes.length && this.frameTimes[0] < now - 1000) this.frameTimes.shift();
    const lagMs = frame.publishedUs > 0n ? Date.now() - Number(frame.publishedUs) / 1000 : NaN;
    const state = stateName(frame.state, frame.stable);
    $("step").textContent = frame.step.toString();
    $("mass").textContent = frame.totalMass.toString();
    $("state").textContent = state;
    $("fps").textContent = String(this.frameTimes.length);
    $("lag").textContent = Number.isFinite(lagMs) ? `${Math.max(0, Math.round(lagMs))} ms` : "–";
    c.dataset.step = frame.step.toString();
    c.dataset.totalMass = frame.totalMass.toString();
    c.dataset.state = state;
    c.dataset.fps = String(this.frameTimes.length);
    c.dataset.lagMs = Number.isFinite(lagMs) ? String(Math.round(lagMs)) : "";
    c.dataset.frames = String(Number(c.dataset.frames ?? "0") + 1);
  }

  // ---- pointer: hover, drag a tool, brush ----

  /** The grid cell under a pointer event, or null outside the canvas. */
  private cellAt(ev: MouseEvent, inside = true): { col: number; row: number } | null {
    const g = this.grid;
    if (!g) return null;
    const r = this.canvas.getBoundingClientRect();
    const col = Math.floor(((ev.clientX - r.left) / r.width) * g.width);
    const top = Math.floor(((ev.clientY - r.top) / r.height) * g.height);
    if (inside && (col < 0 || col >= g.width || top < 0 || top >= g.height)) return null;
    return { col, row: g.height - 1 - top };
  }

  /** The lattice point of a grid cell. */
  private point(col: number, row: number): Point {
    const p = [0, 0, 0];
    p[this.plane.u] = col;
    p[this.plane.v] = row;
    p[this.plane.normal] = this.info!.sides.length === 3 ? this.plane.index : 0;
    return { x: BigInt(p[0]), y: BigInt(p[1]), z: BigInt(p[2]) } as Point;
  }

  private bindInput(): void {
    const c = this.canvas;
    let drag: { tool: number; start: { col: number; row: number }; anchor: Point; last: string; path: Point[] } | null =
      null;
    let brushing = false;
    const mode = () => (document.querySelector<HTMLInputElement>("input[name=mode]:checked")?.value ?? "tool");
    // A drag holds the pointer: past the canvas' edge the tool is asked to
    // leave the lattice, and the acknowledgement says why it stopped.
    c.onpointermove = (ev) => {
      const cell = this.cellAt(ev, !drag);
      const g = this.grid;
      if (cell && g && !drag) {
        const i = cell.row * g.width + cell.col;
        const kind = ["", " (wall)", " (tool)"][g.obstacle[i]] ?? "";
        const p = this.point(cell.col, cell.row);
        const at = this.info!.sides.length === 3 ? `(${p.x}, ${p.y}, ${p.z})` : `(${p.x}, ${p.y})`;
        $("hover").textContent = `cell ${at}: mass ${g.mass[i]}${kind}`;
      }
      if (!cell || this.role !== "owner") return;
      if (drag) {
        const d = [0n, 0n, 0n];
        d[this.plane.u] = BigInt(cell.col - drag.start.col);
        d[this.plane.v] = BigInt(cell.row - drag.start.row);
        const a = drag.anchor;
        const target = { x: a.x + d[0], y: a.y + d[1], z: a.z + d[2] } as Point;
        const key = `${target.x},${target.y},${target.z}`;
        if (key !== drag.last) {
          drag.last = key;
          drag.path.push(target);
          this.flushDrag(drag);
        }
      } else if (brushing) {
        this.brush(cell);
      }
    };
    c.onpointerdown = (ev) => {
      const cell = this.cellAt(ev);
      if (!cell || this.role !== "owner") return;
      ev.preventDefault();
      c.setPointerCapture(ev.pointerId);
      if (mode() === "tool") {
        const tool = this.nearestTool(cell);
        if (tool) drag = { tool: tool.id, start: cell, anchor: tool.position!, last: "", path: [] };
      } else if (mode() === "place") {
        this.place(cell);
      } else {
        brushing = true;
        this.brush(cell);
      }
    };
    const end = () => {
      if (drag) this.flushDrag(drag);
      drag = null;
      brushing = false;
    };
    c.onpointerup = end;
    c.onpointercancel = end;
  }

  /** The tool whose anchor is nearest the cell in the plane shown. */
  private nearestTool(cell: { col: number; row: number }): ToolState | null {
    let best: ToolState | null = null;
    let bestD = Infinity;
    for (const t of this.tools) {
      if (!t.position) continue;
      const p = [t.position.x, t.position.y, t.position.z].map(Number);
      const d = Math.hypot(p[this.plane.u] - cell.col, p[this.plane.v] - cell.row);
      if (d < bestD) {
        bestD = d;
        best = t;
      }
    }
    return best;
  }

  private flushDrag(drag: { tool: number; path: Point[] }): void {
    this.enqueue(async () => {
      if (drag.path.length === 0) return;
      const path = drag.path.splice(0);
      await this.send([{ command: { case: "move", value: { tool: drag.tool, path } } }], 0n);
    });
  }

  private brush(cell: { col: number; row: number }): void {
    const center = this.point(cell.col, cell.row);
    const radius = Number($<HTMLInputElement>("radius").value || 0);
    const shape = { kind: { case: "sphere" as const, value: { center, radius } } };
    const amount = Number($<HTMLInputElement>("amount").value || 1);
    const carve = (document.querySelector<HTMLInputElement>("input[name=mode]:checked")?.value ?? "") === "carve";
    this.enqueue(() =>
      this.send(
        [carve ? { command: { case: "carve", value: { shape } } } : { command: { case: "deposit", value: { shape, amount } } }],
        0n,
      ),
    );
  }

  /** Places a new box tool (the next free id) of the brush's radius around the cell. */
  private place(cell: { col: number; row: number }): void {
    const r = BigInt(Number($<HTMLInputElement>("radius").value || 0));
    const c = this.point(cell.col, cell.row);
    const three = this.info!.sides.length === 3;
    const min = { x: c.x - r, y: c.y - r, z: three ? c.z - r : 0n } as Point;
    const size = { x: 2n * r + 1n, y: 2n * r + 1n, z: three ? 2n * r + 1n : 1n } as Point;
    const tool = this.tools.reduce((m, t) => Math.max(m, t.id + 1), 0);
    this.enqueue(() => this.send([{ command: { case: "place", value: { tool, shape: { kind: { case: "box", value: { min, size } } } } } }], 0n));
  }

  /** Presses the scenario's plate (tool 0) one unit down the vertical axis; a second plate (tool 1) one unit up. */
  press(): void {
    const three = this.info!.sides.length === 3;
    const down = three ? Axis.Z : Axis.Y;
    const commands: Cmd[] = [{ command: { case: "unitMove", value: { tool: 0, axis: down, positive: false } } }];
    if (three && this.tools.some((t) => t.id === 1)) {
      commands.push({ command: { case: "unitMove", value: { tool: 1, axis: down, positive: true } } });
    }
    this.enqueue(() => this.send(commands, 100000n));
  }

  /**
   * One request in flight at a time; while one is (or waits out a quota's
   * pushback), the latest next one waits (older ones are merged or dropped).
   */
  private enqueue(job: () => Promise<void>): void {
    if (this.busy) {
      this.pending = job;
      return;
    }
    this.busy = true;
    void (async () => {
      let next: (() => Promise<void>) | null = job;
      while (next) {
        try {
          await next();
        } catch (e) {
          showAck(describe(e), true);
        }
        next = this.pending;
        this.pending = null;
      }
      this.busy = false;
    })();
  }

  private async send(commands: Cmd[], settle: bigint): Promise<void> {
    const full = commands.map((c) => ({ ...c, commandId: this.commandId++, settleMaxSteps: settle }));
    const res = await patiently(() => client.applyStrokes({ sessionId: this.id, commands: full }, auth(this.token)), showWaiting);
    showAck(res.acks.map(ackText).join("; "), res.acks.some((a) => a.refused));
    await this.refreshInfo();
    void refreshList();
  }
}

type Cmd = { command: NonNullable<Parameters<Client<typeof Clay>["applyStrokes"]>[0]["commands"]>[number]["command"] };

function ackText(a: Ack): string {
  if (a.refused) return `refused at step ${a.step}: ${a.reason}`;
  let s = `applied at step ${a.step}`;
  if (a.unitMoves) s += `, ${a.unitMoves} unit moves`;
  if (a.massDelta) s += `, mass ${a.massDelta > 0n ? "+" : ""}${a.massDelta}`;
  if (a.settleSteps) s += `, settled in ${a.settleSteps} steps (${stateName(a.state, a.stable)})`;
  if (a.reason) s += ` — ${a.reason}`;
  return s;
}

function showAck(text: string, refused: boolean): void {
  const el = $("ack");
  el.textContent = text;
  el.className = refused ? "refused" : "muted";
  el.dataset.refused = String(refused);
}

/** A call of the sculpting controls waits out a quota's pushback (then its answer replaces this). */
function showWaiting(text: string): void {
  const el = $("ack");
  el.textContent = text;
  el.className = "waiting";
}

function setStatus(text: string, error = false): void {
  const el = $("status");
  el.textContent = text;
  el.className = error ? "error" : "muted";
}

// ---- the page -------------------------------------------------------------

let current: Viewer | null = null;

function navigate(id: string, token: string): void {
  history.pushState(null, "", `/?session=${encodeURIComponent(id)}#token=${encodeURIComponent(token)}`);
  void openSession(id, token);
}

async function openSession(id: string, token: string): Promise<void> {
  current?.close();
  current = null;
  const canvas = $("heatmap");
  for (const k of ["step", "totalMass", "state", "fps", "lagMs", "frames", "role"]) delete canvas.dataset[k];
  const v = new Viewer(id, token);
  try {
    await v.open();
    current = v;
    void refreshList();
  } catch (e) {
    setStatus(describe(e), true);
  }
}

function fromLocation(): void {
  const id = new URLSearchParams(location.search).get("session");
  const fragment = new URLSearchParams(location.hash.slice(1));
  const token = fragment.get("token") ?? (id ? held()[id]?.token : undefined);
  if (id && token) {
    void openSession(id, token);
  } else {
    current?.close();
    current = null;
    $("viewer").hidden = true;
    setStatus(id ? "no token for this session: open its link with #token=…" : "ready", !!id);
  }
}

function main(): void {
  $("create-form").addEventListener("submit", (ev) => void create(ev));
  $("refresh").addEventListener("click", () => void refreshList());
  $("press").addEventListener("click", () => current?.press());
  $("undo").addEventListener("click", () => current?.undoRedo(false));
  $("redo").addEventListener("click", () => current?.undoRedo(true));
  $("axis").addEventListener("change", () => {
    if (!current?.info) return;
    const n = Number($<HTMLSelectElement>("axis").value);
    current.setPlane(n, Math.floor(current.info.sides[n] / 2));
    current.watch();
  });
  $("slice-index").addEventListener("input", () => {
    if (!current) return;
    current.setPlane(current.plane.normal, Number($<HTMLInputElement>("slice-index").value));
    current.watch();
  });
  $("zoom-in").addEventListener("click", () => current?.setZoom(current.zoom * 2));
  $("zoom-out").addEventListener("click", () => current?.setZoom(current.zoom / 2));
  $("zoom-fit").addEventListener("click", () => current?.setZoom(1));
  $("canvas-box").addEventListener(
    "wheel",
    (ev) => {
      if (!ev.ctrlKey || !current) return;
      ev.preventDefault();
      current.setZoom(current.zoom * (ev.deltaY < 0 ? 1.25 : 0.8));
    },
    { passive: false },
  );
  window.addEventListener("popstate", fromLocation);
  document.addEventListener("visibilitychange", () => current?.visibility(document.hidden));
  fromLocation();
  void refreshList();
}

main();
