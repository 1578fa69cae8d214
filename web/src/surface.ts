// The rotatable 3D view of a 3D session: the clay's surface (cells with mass
// ≥ T/2, as `clay export --format stl`) meshed with surface nets from a
// downsampled full-volume Watch stream, tools translucent red, walls
// translucent grey, the lattice's box and the slice shown beside it. Drag
// rotates, the wheel zooms (three.js' OrbitControls); a frame re-meshes at
// most once per animation frame, and nothing is drawn while nothing moves.

import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  PlaneGeometry,
  Scene,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { densityColour, TOOL_COLOUR, WALL_COLOUR } from "./colour.js";
import type { Grid } from "./grid.js";

/** Cells per axis the volume is downsampled to (at most): 48³ meshes in a few ms. */
export const SURFACE_CELLS = 48;

/** The downsampling step for a lattice: every k-th cell along each axis. */
export function surfaceStep(sides: readonly number[]): number {
  return Math.max(1, Math.ceil(Math.max(...sides) / SURFACE_CELLS));
}

/** An sRGB byte as a linear channel (vertex colours are linear in three.js). */
const linear = (c: number): number => {
  const v = c / 255;
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
};

const hex = ([r, g, b]: readonly number[]): Color => new Color().setRGB(r / 255, g / 255, b / 255, SRGBColorSpace);

export interface Mesh3 {
  positions: Float32Array;
  colours: Float32Array;
  indices: Uint32Array;
}

/**
 * Naive surface nets over a sampled field (`inside(i)` per sample, `value(i)`
 * for the crossing), padded with outside samples so the surface is closed.
 * Sample (x, y, z) of the `dims` grid sits at lattice point `(x·k + ½, …)`.
 * Quads are wound counter-clockwise seen from outside.
 */
export function surfaceNets(
  dims: [number, number, number],
  k: number,
  value: (i: number) => number,
  level: number,
  colour: (i: number) => [number, number, number],
): Mesh3 {
  const [X, Y, Z] = dims;
  // Padded sample grid: (X + 2) × (Y + 2) × (Z + 2).
  const PX = X + 2;
  const PY = Y + 2;
  const PZ = Z + 2;
  const field = new Float32Array(PX * PY * PZ).fill(-1);
  const src = new Int32Array(PX * PY * PZ).fill(-1);
  // The box of inside samples: only the cubes and edges around it are visited.
  let x0 = X, y0 = Y, z0 = Z, x1 = -1, y1 = -1, z1 = -1;
  for (let z = 0; z < Z; z++)
    for (let y = 0; y < Y; y++)
      for (let x = 0; x < X; x++) {
        const i = x + X * (y + Y * z);
        const p = x + 1 + PX * (y + 1 + PY * (z + 1));
        const f = value(i) - level;
        field[p] = f;
        src[p] = i;
        if (f >= 0) {
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
          if (z < z0) z0 = z;
          if (z > z1) z1 = z;
        }
      }
  if (x1 < 0) return { positions: new Float32Array(0), colours: new Float32Array(0), indices: new Uint32Array(0) };
  // One vertex per cube (a, b, c) with corners (a..a+1, b..b+1, c..c+1), 0 ≤ a ≤ X;
  // inside sample x (padded x + 1) is a corner of cubes x and x + 1.
  const CX = PX - 1;
  const CY = PY - 1;
  const CZ = PZ - 1;
  const vertexOf = new Int32Array(CX * CY * CZ).fill(-1);
  const pos: number[] = [];
  const col: number[] = [];
  const corner = [0, 0, 0, 0, 0, 0, 0, 0];
  const offs = [0, 1, PX, PX + 1, PX * PY, PX * PY + 1, PX * PY + PX, PX * PY + PX + 1];
  // The 12 cube edges as corner pairs (corner bit 0: x, 1: y, 2: z).
  const edges = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];
  for (let c = z0; c <= z1 + 1; c++)
    for (let b = y0; b <= y1 + 1; b++)
      for (let a = x0; a <= x1 + 1; a++) {
        const p0 = a + PX * (b + PY * c);
        let mask = 0;
        for (let q = 0; q < 8; q++) {
          corner[q] = field[p0 + offs[q]];
          if (corner[q] >= 0) mask |= 1 << q;
        }
        if (mask === 0 || mask === 255) continue;
        let sx = 0, sy = 0, sz = 0, n = 0;
        for (let e = 0; e < 24; e += 2) {
          const e0 = edges[e];
          const e1 = edges[e + 1];
          const f0 = corner[e0];
          const f1 = corner[e1];
          if (f0 >= 0 === f1 >= 0) continue;
          const t = f0 / (f0 - f1);
          sx += (e0 & 1) + t * ((e1 & 1) - (e0 & 1));
          sy += ((e0 >> 1) & 1) + t * (((e1 >> 1) & 1) - ((e0 >> 1) & 1));
          sz += ((e0 >> 2) & 1) + t * (((e1 >> 2) & 1) - ((e0 >> 2) & 1));
          n++;
        }
        // Padded sample a is lattice point (a − 1)·k + ½.
        pos.push((a - 1 + sx / n) * k + 0.5, (b - 1 + sy / n) * k + 0.5, (c - 1 + sz / n) * k + 0.5);
        // The colour of the inside corner with the highest value.
        let best = -1;
        let bestF = -Infinity;
        for (let q = 0; q < 8; q++)
          if (corner[q] >= 0 && corner[q] > bestF && src[p0 + offs[q]] >= 0) {
            bestF = corner[q];
            best = src[p0 + offs[q]];
          }
        const rgb = best >= 0 ? colour(best) : [200, 200, 200];
        col.push(linear(rgb[0]), linear(rgb[1]), linear(rgb[2]));
        vertexOf[a + CX * (b + CY * c)] = pos.length / 3 - 1;
      }
  // A quad for every sample edge with a sign change, joining the four cubes around it.
  const idx: number[] = [];
  const cube = (a: number, b: number, c: number) => vertexOf[a + CX * (b + CY * c)];
  const quad = (q0: number, q1: number, q2: number, q3: number, out: boolean) => {
    if (q0 < 0 || q1 < 0 || q2 < 0 || q3 < 0) return;
    if (out) idx.push(q0, q1, q2, q0, q2, q3);
    else idx.push(q0, q2, q1, q0, q3, q2);
  };
  for (let c = z0; c <= z1 + 1; c++)
    for (let b = y0; b <= y1 + 1; b++)
      for (let a = x0; a <= x1 + 1; a++) {
        const p = a + PX * (b + PY * c);
        const inside = field[p] >= 0;
        // x edge: (d, u, v) = (x, y, z).
        if (a + 1 < PX && b >= 1 && c >= 1 && b < CY && c < CZ && inside !== field[p + 1] >= 0)
          quad(cube(a, b - 1, c - 1), cube(a, b, c - 1), cube(a, b, c), cube(a, b - 1, c), inside);
        // y edge: (d, u, v) = (y, z, x).
        if (b + 1 < PY && a >= 1 && c >= 1 && a < CX && c < CZ && inside !== field[p + PX] >= 0)
          quad(cube(a - 1, b, c - 1), cube(a - 1, b, c), cube(a, b, c), cube(a, b, c - 1), inside);
        // z edge: (d, u, v) = (z, x, y).
        if (c + 1 < PZ && a >= 1 && b >= 1 && a < CX && b < CY && inside !== field[p + PX * PY] >= 0)
          quad(cube(a - 1, b - 1, c), cube(a, b - 1, c), cube(a, b, c), cube(a - 1, b, c), inside);
      }
  return { positions: new Float32Array(pos), colours: new Float32Array(col), indices: new Uint32Array(idx) };
}

function geometry(m: Mesh3): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(m.positions, 3));
  g.setAttribute("color", new BufferAttribute(m.colours, 3));
  g.setIndex(new BufferAttribute(m.indices, 1));
  g.computeVertexNormals();
  return g;
}

export interface Volume {
  grid: Grid;
  /** Samples per axis of the downsampled volume. */
  dims: [number, number, number];
  /** Every k-th lattice cell. */
  k: number;
  step: bigint;
}

export class SurfaceView {
  private readonly renderer: WebGLRenderer;
  private readonly scene = new Scene();
  private readonly camera: PerspectiveCamera;
  private readonly controls: OrbitControls;
  private readonly clay = new Mesh(new BufferGeometry(), new MeshLambertMaterial({ vertexColors: true }));
  private readonly tools = new Mesh(
    new BufferGeometry(),
    new MeshLambertMaterial({ color: hex(TOOL_COLOUR), transparent: true, opacity: 0.45, depthWrite: false }),
  );
  private readonly walls = new Mesh(
    new BufferGeometry(),
    new MeshLambertMaterial({ color: hex(WALL_COLOUR), transparent: true, opacity: 0.25, depthWrite: false }),
  );
  private readonly slice = new Mesh(
    new PlaneGeometry(1, 1),
    new MeshBasicMaterial({ color: 0x3060c0, transparent: true, opacity: 0.12, side: DoubleSide, depthWrite: false }),
  );
  private volume: Volume | null = null;
  private dirty = false;
  private queued = false;
  private renders = 0;

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly sides: readonly number[],
    readonly threshold: number,
  ) {
    this.renderer = new WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setSize(canvas.clientWidth || 420, canvas.clientHeight || 420, false);
    this.renderer.setClearColor(0xfafaf6);
    const [nx, ny, nz] = sides;
    const centre = new Vector3(nx / 2, ny / 2, nz / 2);
    const diag = Math.hypot(nx, ny, nz);
    this.camera = new PerspectiveCamera(35, 1, diag / 100, diag * 10);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(centre).add(new Vector3(0.9, -1.6, 0.9).normalize().multiplyScalar(diag * 1.5));
    this.camera.lookAt(centre);
    // The key light rides with the camera: from above right, behind the eye.
    const key = new DirectionalLight(0xffffff, 2.2);
    key.position.set(0.5, 1, 1);
    key.target.position.set(0, 0, -1);
    this.camera.add(key, key.target);
    this.scene.add(this.camera, new AmbientLight(0xffffff, 1.2));
    const box = new LineSegments(new EdgesGeometry(new BoxGeometry(nx, ny, nz)), new LineBasicMaterial({ color: 0xb0b0a8 }));
    box.position.copy(centre);
    this.tools.renderOrder = 1;
    this.walls.renderOrder = 2;
    this.slice.renderOrder = 3;
    this.scene.add(box, this.clay, this.tools, this.walls, this.slice);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener("change", () => this.request());
    this.request();
  }

  /** The plane the slice view shows: normal axis and index. */
  setSlice(normal: number, index: number): void {
    const s = this.sides;
    const c = [s[0] / 2, s[1] / 2, s[2] / 2];
    c[normal] = index + 0.5;
    this.slice.position.set(c[0], c[1], c[2]);
    this.slice.rotation.set(normal === 1 ? Math.PI / 2 : 0, normal === 0 ? Math.PI / 2 : 0, 0);
    const [u, v] = normal === 0 ? [2, 1] : normal === 1 ? [0, 2] : [0, 1];
    this.slice.scale.set(s[u], s[v], 1);
    this.request();
  }

  /** A new (whole) volume frame: re-meshed at the next animation frame. */
  setVolume(v: Volume): void {
    this.volume = v;
    this.dirty = true;
    this.request();
  }

  private request(): void {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      if (this.dirty) this.remesh();
      const t0 = performance.now();
      this.renderer.render(this.scene, this.camera);
      const d = this.canvas.dataset;
      d.renderMs = (performance.now() - t0).toFixed(1);
      d.renders = String(++this.renders);
    });
  }

  private remesh(): void {
    this.dirty = false;
    const v = this.volume;
    if (!v) return;
    const t0 = performance.now();
    const { grid, dims, k } = v;
    const t = this.threshold;
    const level = Math.max(1, Math.floor(t / 2));
    const set = (m: Mesh, mesh: Mesh3) => {
      m.geometry.dispose();
      m.geometry = geometry(mesh);
      return mesh.indices.length / 3;
    };
    const tris = set(
      this.clay,
      surfaceNets(dims, k, (i) => (grid.obstacle[i] === 0 ? grid.mass[i] : 0), level, (i) => densityColour(grid.mass[i], t)),
    );
    const toolTris = set(this.tools, surfaceNets(dims, k, (i) => (grid.obstacle[i] === 2 ? 1 : 0), 0.5, () => TOOL_COLOUR));
    set(this.walls, surfaceNets(dims, k, (i) => (grid.obstacle[i] === 1 ? 1 : 0), 0.5, () => WALL_COLOUR));
    const d = this.canvas.dataset;
    d.step = v.step.toString();
    d.triangles = String(tris);
    d.toolTriangles = String(toolTris);
    d.grid = dims.join("x");
    d.frames = String(Number(d.frames ?? "0") + 1);
    d.meshMs = (performance.now() - t0).toFixed(1);
  }

  dispose(): void {
    this.controls.dispose();
    for (const m of [this.clay, this.tools, this.walls, this.slice]) m.geometry.dispose();
    this.renderer.dispose();
  }
}
