// The colours of `clay render` (crates/clay-export/src/picture.rs): a
// viridis-like ramp from 0 to 2T, walls grey, tools red, empty off-white.

export type Rgb = [number, number, number];

export const EMPTY_COLOUR: Rgb = [250, 250, 246];
export const WALL_COLOUR: Rgb = [90, 90, 90];
export const TOOL_COLOUR: Rgb = [200, 40, 40];

const STOPS: [number, Rgb][] = [
  [0.0, [253, 231, 37]],
  [0.5, [94, 201, 98]],
  [1.0, [33, 145, 140]],
  [1.5, [59, 82, 139]],
  [2.0, [68, 1, 84]],
];

// Rust's f64::round: half away from zero (all values here are positive).
const round = (v: number): number => Math.floor(v + 0.5);

/** `density_colour(m, t)` of picture.rs. */
export function densityColour(m: number, t: number): Rgb {
  if (m === 0) return EMPTY_COLOUR;
  const v = Math.min(m / Math.max(t, 1), 2.0);
  let k = 0;
  for (let i = STOPS.length - 1; i >= 0; i--) {
    if (STOPS[i][0] <= v) {
      k = i;
      break;
    }
  }
  k = Math.min(k, STOPS.length - 2);
  const [a0, a] = STOPS[k];
  const [b0, b] = STOPS[k + 1];
  const f = (v - a0) / (b0 - a0);
  return [0, 1, 2].map((i) => round(a[i] + f * (b[i] - a[i]))) as Rgb;
}

/** Little-endian RGBA words for an ImageData's Uint32Array view. */
const rgba = ([r, g, b]: Rgb): number => ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;

/** Cell colours as RGBA words: masses 0..2T from a table, walls and tools fixed. */
export class Palette {
  private readonly table: Uint32Array;
  readonly wall = rgba(WALL_COLOUR);
  readonly tool = rgba(TOOL_COLOUR);

  constructor(readonly threshold: number) {
    const top = 2 * Math.max(threshold, 1);
    this.table = new Uint32Array(top + 1);
    for (let m = 0; m <= top; m++) this.table[m] = rgba(densityColour(m, threshold));
  }

  cell(mass: number, obstacle: number): number {
    if (obstacle === 1) return this.wall;
    if (obstacle === 2) return this.tool;
    return this.table[Math.min(mass, this.table.length - 1)];
  }
}
