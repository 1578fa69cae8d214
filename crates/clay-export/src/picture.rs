//! Pictures of states, drawn on an RGB [`Canvas`] with `embedded-graphics`
//! (built-in bitmap fonts, so no font file on any machine) and encoded as
//! PNG: the density map of a 2D lattice, or of the middle vertical slice
//! `y = ny/2` of a 3D one with a shaded view of the clay's surface beside it.
//! `clay render`, `clay scenario` and the server's `png` export all draw
//! with [`state_png`].

use clay_core::Lattice;
use clay_core::lattice::{FREE, WALL};
use embedded_graphics::mono_font::MonoTextStyle;
use embedded_graphics::mono_font::ascii::{FONT_6X10, FONT_8X13};
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::{PrimitiveStyle, Rectangle};
use embedded_graphics::text::{Alignment, Text};

use crate::State;
pub use crate::canvas::Canvas;
use crate::error::Result;
use crate::mesh::Mesh;
use crate::shade;

pub const EMPTY_COLOUR: Rgb888 = Rgb888::new(250, 250, 246);
pub const WALL_COLOUR: Rgb888 = Rgb888::new(90, 90, 90);
pub const TOOL_COLOUR: Rgb888 = Rgb888::new(200, 40, 40);
pub const INK: Rgb888 = Rgb888::new(20, 20, 20);
/// The colour of the clay's surface in the shaded view.
pub const CLAY_COLOUR: Rgb888 = Rgb888::new(205, 165, 110);

/// Colour of a mass relative to the threshold: a perceptual ramp from pale
/// (little clay) through green (T) to deep purple (2T and over); empty cells
/// are [`EMPTY_COLOUR`].
pub fn density_colour(m: u32, t: u32) -> Rgb888 {
    if m == 0 {
        return EMPTY_COLOUR;
    }
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [253.0, 231.0, 37.0]),
        (0.5, [94.0, 201.0, 98.0]),
        (1.0, [33.0, 145.0, 140.0]),
        (1.5, [59.0, 82.0, 139.0]),
        (2.0, [68.0, 1.0, 84.0]),
    ];
    let v = (m as f64 / t.max(1) as f64).min(2.0);
    let k = STOPS.iter().rposition(|s| s.0 <= v).unwrap_or(0).min(STOPS.len() - 2);
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let f = (v - a.0) / (b.0 - a.0);
    let c = |i: usize| (a.1[i] + f * (b.1[i] - a.1[i])).round() as u8;
    Rgb888::new(c(0), c(1), c(2))
}

/// A vertical cut of a lattice: the whole 2D lattice, or in 3D the plane
/// `y = ny/2` (x across, z up).
struct Slice {
    width: usize,
    height: usize,
    label: String,
    dims: clay_core::Dims,
}

impl Slice {
    fn middle(lattice: &Lattice) -> Slice {
        let d = lattice.dims();
        if d.rank() == 2 {
            Slice { width: d.nx(), height: d.ny(), label: format!("{d}"), dims: d }
        } else {
            Slice { width: d.nx(), height: d.nz(), label: format!("{d}, slice y = {}", d.ny() / 2), dims: d }
        }
    }

    /// The linear index of the cell in column `col`, row `row` counted from
    /// the top (the highest vertical coordinate).
    fn cell(&self, col: usize, row: usize) -> usize {
        let up = self.height - 1 - row;
        if self.dims.rank() == 2 {
            self.dims.index([col, up, 0])
        } else {
            self.dims.index([col, self.dims.ny() / 2, up])
        }
    }

    /// The slice's size in pixels when its longest side is fitted to about
    /// `fit`: whole pixels per cell (at most 16) for small slices, and for
    /// large ones one cell per pixel sampled (so a picture's size is bounded
    /// whatever the lattice).
    fn pixels(&self, fit: usize) -> (u32, u32) {
        let longest = self.width.max(self.height);
        if longest <= fit {
            let scale = (fit / longest).clamp(1, 16);
            ((self.width * scale) as u32, (self.height * scale) as u32)
        } else {
            let shrink = |side: usize| ((side as u64 * fit as u64 / longest as u64).max(1)) as u32;
            (shrink(self.width), shrink(self.height))
        }
    }
}

const MARGIN: u32 = 16;
const TOP: u32 = 30;
const LEGEND: u32 = 56;
const GAP: u32 = 24;

/// The picture of a state as PNG bytes: density colours, walls grey, tools
/// red, a legend, and in 3D the clay's surface at `level` (cells with
/// `mass ≥ level`), shaded, seen from above at an angle, beside the slice.
pub fn state_png(state: State<'_>, threshold: u32, level: u32, title: &str) -> Result<Vec<u8>> {
    let lattice = state.lattice();
    let three_d = lattice.dims().rank() == 3;
    let slice = Slice::middle(lattice);
    let (w, h) = slice.pixels(if three_d { 480 } else { 640 });
    let left = w.max(360);
    let (view_w, view_h) = if three_d { (h.max(320) * 5 / 4, h.max(320)) } else { (0, 0) };
    let width = 2 * MARGIN + left + if three_d { GAP + view_w } else { 0 };
    let height = TOP + h.max(view_h) + LEGEND;
    let mut canvas = Canvas::new(width, height, Rgb888::WHITE);
    let owner = lattice.owner();
    for py in 0..h {
        let row = (py as u64 * slice.height as u64 / h as u64) as usize;
        for px in 0..w {
            let i = slice.cell((px as u64 * slice.width as u64 / w as u64) as usize, row);
            let colour = match owner[i] {
                _ if state.tool_code(i) != 0 => TOOL_COLOUR,
                FREE => density_colour(lattice.mass()[i], threshold),
                WALL => WALL_COLOUR,
                _ => TOOL_COLOUR,
            };
            canvas.set(MARGIN + px, TOP + py, colour);
        }
    }
    let text = MonoTextStyle::new(&FONT_8X13, INK);
    let small = MonoTextStyle::new(&FONT_6X10, INK);
    let heading = if title.is_empty() { slice.label.clone() } else { format!("{title}  ({})", slice.label) };
    let _ = Text::new(&heading, Point::new(MARGIN as i32, 20), text).draw(&mut canvas);
    // Legend: the ramp 0..2T, then the obstacle swatches.
    let ly = (TOP + h + 12) as i32;
    let ramp_w = 200;
    for x in 0..ramp_w {
        let m = ((x as f64 / ramp_w as f64) * 2.0 * threshold as f64).round() as u32;
        for y in 0..12 {
            canvas.set(MARGIN + x, ly as u32 + y, density_colour(m.max(1), threshold));
        }
    }
    for (frac, label) in [(0.0, "0"), (0.5, "T"), (1.0, "2T")] {
        let x = MARGIN as i32 + (frac * ramp_w as f64) as i32;
        let _ = Text::with_alignment(label, Point::new(x, ly + 24), small, Alignment::Center).draw(&mut canvas);
    }
    let mut sx = MARGIN as i32 + ramp_w as i32 + 24;
    for (colour, label) in [(WALL_COLOUR, "wall"), (TOOL_COLOUR, "tool")] {
        let _ = Rectangle::new(Point::new(sx, ly), Size::new(12, 12))
            .into_styled(PrimitiveStyle::with_fill(colour))
            .draw(&mut canvas);
        let _ = Text::new(label, Point::new(sx + 16, ly + 10), small).draw(&mut canvas);
        sx += 64;
    }
    let _ = Text::new(&format!("T = {threshold}"), Point::new(sx, ly + 10), small).draw(&mut canvas);
    if three_d {
        let dims = lattice.dims();
        let mass = lattice.mass();
        let clay = Mesh::of_cells(dims, |i| mass[i] >= level)?;
        let tools = Mesh::of_cells(dims, |i| state.tool_code(i) != 0)?;
        let walls = Mesh::of_cells(dims, |i| owner[i] == WALL && state.tool_code(i) == 0)?;
        let x0 = MARGIN + left + GAP;
        let panel = shade::Panel { x: x0, y: TOP, width: view_w, height: view_h };
        let layers = [
            shade::Layer { mesh: &clay, colour: CLAY_COLOUR, opacity: 1.0 },
            shade::Layer { mesh: &walls, colour: WALL_COLOUR, opacity: 1.0 },
            shade::Layer { mesh: &tools, colour: TOOL_COLOUR, opacity: 0.35 },
        ];
        shade::draw(&mut canvas, panel, dims, &layers);
        let caption = format!("surface: mass >= {level}, {} triangles", clay.triangles().len());
        let _ = Text::new(&caption, Point::new(x0 as i32, (TOP + view_h + 22) as i32), small).draw(&mut canvas);
    }
    canvas.encode_png()
}
