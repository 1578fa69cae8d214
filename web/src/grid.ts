// The client side of `Watch`, as crates/clay-proto/src/grid.rs: a viewer's
// grid rebuilt from a keyframe and the delta frames after it. A frame split
// into several messages (`partial` on all but the last) is whole once its
// last message is applied.

import type { Frame } from "./gen/clay/v1/clay_pb.js";

export const MAX_GRID_CELLS = 1 << 28;

export class Grid {
  readonly mass: Uint32Array;
  readonly obstacle: Uint8Array;
  constructor(
    readonly width: number,
    readonly height: number,
  ) {
    this.mass = new Uint32Array(width * height);
    this.obstacle = new Uint8Array(width * height);
  }

  totalMass(): number {
    let s = 0;
    for (const m of this.mass) s += m;
    return s;
  }
}

/** Applies one frame message; returns the grid (a new one on a keyframe). */
export function applyFrame(grid: Grid | null, frame: Frame): Grid {
  const w = frame.width;
  const h = frame.height;
  const cells = w * h;
  if (!Number.isSafeInteger(cells) || cells > MAX_GRID_CELLS) {
    throw new Error(`frame is ${w}x${h}, more than ${MAX_GRID_CELLS} cells`);
  }
  let g = grid;
  if (frame.keyframe || g === null) g = new Grid(w, h);
  if (g.width !== w || g.height !== h) {
    throw new Error(`frame is ${w}x${h}, the grid ${g.width}x${g.height}`);
  }
  for (const t of frame.tiles) {
    const r0 = t.rowStart;
    const rows = t.rows;
    if (r0 + rows > h || t.mass.length !== rows * w * 4 || t.obstacle.length !== rows * w) {
      throw new Error(`tile at row ${r0} does not fit the ${w}x${h} grid`);
    }
    const view = new DataView(t.mass.buffer, t.mass.byteOffset, t.mass.byteLength);
    const base = r0 * w;
    for (let k = 0; k < rows * w; k++) g.mass[base + k] = view.getUint32(4 * k, true);
    g.obstacle.set(t.obstacle, base);
  }
  return g;
}
