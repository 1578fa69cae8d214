//! Pictures: density maps of states and line plots, drawn on an RGB canvas
//! and written as PNG. Text uses embedded-graphics' built-in bitmap fonts, so
//! no font file is needed on any machine.

use std::convert::Infallible;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use anyhow::{Context, Result};
use clay_core::Lattice;
use clay_core::lattice::{FREE, TOOL_BASE, WALL};
use embedded_graphics::mono_font::MonoTextStyle;
use embedded_graphics::mono_font::ascii::{FONT_6X10, FONT_8X13};
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::{Line, PrimitiveStyle, Rectangle};
use embedded_graphics::text::{Alignment, Text};

/// An RGB image that embedded-graphics can draw on.
pub struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, background: Rgb888) -> Canvas {
        let mut rgb = Vec::with_capacity((width * height * 3) as usize);
        for _ in 0..width * height {
            rgb.extend_from_slice(&[background.r(), background.g(), background.b()]);
        }
        Canvas { width, height, rgb }
    }

    pub fn set(&mut self, x: u32, y: u32, c: Rgb888) {
        if x < self.width && y < self.height {
            let i = ((y * self.width + x) * 3) as usize;
            self.rgb[i..i + 3].copy_from_slice(&[c.r(), c.g(), c.b()]);
        }
    }

    pub fn write_png(&self, path: &Path) -> Result<()> {
        let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
        let mut encoder = png::Encoder::new(BufWriter::new(file), self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().with_context(|| format!("writing {}", path.display()))?;
        writer.write_image_data(&self.rgb).with_context(|| format!("writing {}", path.display()))?;
        writer.finish().with_context(|| format!("writing {}", path.display()))?;
        Ok(())
    }
}

impl OriginDimensions for Canvas {
    fn size(&self) -> Size {
        Size::new(self.width, self.height)
    }
}

impl DrawTarget for Canvas {
    type Color = Rgb888;
    type Error = Infallible;
    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb888>>>(&mut self, pixels: I) -> Result<(), Infallible> {
        for Pixel(p, c) in pixels {
            if p.x >= 0 && p.y >= 0 {
                self.set(p.x as u32, p.y as u32, c);
            }
        }
        Ok(())
    }
}

const EMPTY: Rgb888 = Rgb888::new(250, 250, 246);
const WALL_COLOUR: Rgb888 = Rgb888::new(90, 90, 90);
const TOOL_COLOUR: Rgb888 = Rgb888::new(200, 40, 40);
const INK: Rgb888 = Rgb888::new(20, 20, 20);

/// Colour of a mass relative to the threshold: a perceptual ramp from pale
/// (little clay) through green (T) to deep purple (2T and over).
fn density_colour(m: u32, t: u32) -> Rgb888 {
    if m == 0 {
        return EMPTY;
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
/// `y = index` (x across, z up).
pub struct Slice {
    pub width: usize,
    pub height: usize,
    /// Linear indices, row by row from the top (highest vertical) down.
    cells: Vec<usize>,
    pub label: String,
}

impl Slice {
    pub fn middle(lattice: &Lattice) -> Slice {
        let d = lattice.dims();
        if d.rank() == 2 {
            let cells = (0..d.ny()).rev().flat_map(|y| (0..d.nx()).map(move |x| d.index([x, y, 0]))).collect();
            Slice { width: d.nx(), height: d.ny(), cells, label: format!("{d}") }
        } else {
            let y = d.ny() / 2;
            let cells = (0..d.nz()).rev().flat_map(|z| (0..d.nx()).map(move |x| d.index([x, y, z]))).collect();
            Slice { width: d.nx(), height: d.nz(), cells, label: format!("{d}, slice y = {y}") }
        }
    }
}

/// Draws a state: density colours, walls grey, tools red, with a legend.
/// `tools` marks tool cells (nonzero) where the owner codes do not (a state
/// read back from a file has only walls).
pub fn render_state(lattice: &Lattice, tools: Option<&[u8]>, threshold: u32, title: &str, path: &Path) -> Result<()> {
    let slice = Slice::middle(lattice);
    let longest = slice.width.max(slice.height);
    let scale = (640 / longest).clamp(1, 16) as u32;
    let (w, h) = (slice.width as u32 * scale, slice.height as u32 * scale);
    let (margin, top, legend) = (16u32, 30u32, 56u32);
    let mut canvas = Canvas::new(w.max(360) + 2 * margin, h + top + legend, Rgb888::WHITE);
    let owner = lattice.owner();
    for (k, &i) in slice.cells.iter().enumerate() {
        let is_tool = owner[i] >= TOOL_BASE || tools.is_some_and(|t| t[i] != 0);
        let colour = match owner[i] {
            FREE => density_colour(lattice.mass()[i], threshold),
            WALL if !is_tool => WALL_COLOUR,
            _ => TOOL_COLOUR,
        };
        let (x, y) = ((k % slice.width) as u32 * scale, (k / slice.width) as u32 * scale);
        for dy in 0..scale {
            for dx in 0..scale {
                canvas.set(margin + x + dx, top + y + dy, colour);
            }
        }
    }
    let text = MonoTextStyle::new(&FONT_8X13, INK);
    let small = MonoTextStyle::new(&FONT_6X10, INK);
    let _ = Text::new(&format!("{title}  ({})", slice.label), Point::new(margin as i32, 20), text).draw(&mut canvas);
    // Legend: the ramp 0..2T, then the obstacle swatches.
    let ly = (top + h + 12) as i32;
    let ramp_w = 200;
    for x in 0..ramp_w {
        let m = ((x as f64 / ramp_w as f64) * 2.0 * threshold as f64).round() as u32;
        for y in 0..12 {
            canvas.set(margin + x, ly as u32 + y, density_colour(m.max(1), threshold));
        }
    }
    for (frac, label) in [(0.0, "0"), (0.5, "T"), (1.0, "2T")] {
        let x = margin as i32 + (frac * ramp_w as f64) as i32;
        let _ = Text::with_alignment(label, Point::new(x, ly + 24), small, Alignment::Center).draw(&mut canvas);
    }
    let mut sx = margin as i32 + ramp_w as i32 + 24;
    for (colour, label) in [(WALL_COLOUR, "wall"), (TOOL_COLOUR, "tool")] {
        let _ = Rectangle::new(Point::new(sx, ly), Size::new(12, 12))
            .into_styled(PrimitiveStyle::with_fill(colour))
            .draw(&mut canvas);
        let _ = Text::new(label, Point::new(sx + 16, ly + 10), small).draw(&mut canvas);
        sx += 64;
    }
    let _ = Text::new(&format!("T = {threshold}"), Point::new(sx, ly + 10), small).draw(&mut canvas);
    canvas.write_png(path)
}

/// One line of a plot.
pub struct Series {
    pub label: String,
    pub values: Vec<u64>,
}

const SERIES_COLOURS: [Rgb888; 6] = [
    Rgb888::new(31, 119, 180),
    Rgb888::new(255, 127, 14),
    Rgb888::new(44, 160, 44),
    Rgb888::new(214, 39, 40),
    Rgb888::new(148, 103, 189),
    Rgb888::new(140, 86, 75),
];

/// A "nice" step for about `target` ticks over `0..=max`.
fn tick_step(max: f64, target: f64) -> f64 {
    let raw = (max / target).max(1e-9);
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * mag).find(|&s| s >= raw).unwrap_or(10.0 * mag)
}

/// A line plot of series against their index (1-based), in the manner of the
/// paper's figure 6.
pub fn line_plot(title: &str, x_label: &str, y_label: &str, series: &[Series], path: &Path) -> Result<()> {
    let (w, h) = (900u32, 520u32);
    let (left, right, top, bottom) = (80i32, 150i32, 40i32, 60i32);
    let mut canvas = Canvas::new(w, h, Rgb888::WHITE);
    let text = MonoTextStyle::new(&FONT_8X13, INK);
    let small = MonoTextStyle::new(&FONT_6X10, INK);
    let (pw, ph) = (w as i32 - left - right, h as i32 - top - bottom);
    let x_max = series.iter().map(|s| s.values.len()).max().unwrap_or(1).max(1) as f64;
    let y_max_raw = series.iter().flat_map(|s| s.values.iter().copied()).max().unwrap_or(1).max(1) as f64;
    let y_step = tick_step(y_max_raw, 6.0);
    let y_max = (y_max_raw / y_step).ceil() * y_step;
    let x_step = tick_step(x_max, 8.0).max(1.0);
    let px = |x: f64| left + ((x / x_max) * pw as f64).round() as i32;
    let py = |y: f64| top + ph - ((y / y_max) * ph as f64).round() as i32;
    let axis = PrimitiveStyle::with_stroke(INK, 1);
    let grid = PrimitiveStyle::with_stroke(Rgb888::new(225, 225, 225), 1);
    let mut y = 0.0;
    while y <= y_max + 1e-9 {
        let _ = Line::new(Point::new(left, py(y)), Point::new(left + pw, py(y))).into_styled(grid).draw(&mut canvas);
        let _ = Text::with_alignment(&format!("{y}"), Point::new(left - 6, py(y) + 3), small, Alignment::Right)
            .draw(&mut canvas);
        y += y_step;
    }
    let mut x = 0.0;
    while x <= x_max + 1e-9 {
        let _ =
            Line::new(Point::new(px(x), top + ph), Point::new(px(x), top + ph + 4)).into_styled(axis).draw(&mut canvas);
        let _ = Text::with_alignment(&format!("{x}"), Point::new(px(x), top + ph + 16), small, Alignment::Center)
            .draw(&mut canvas);
        x += x_step;
    }
    let _ = Line::new(Point::new(left, top), Point::new(left, top + ph)).into_styled(axis).draw(&mut canvas);
    let _ = Line::new(Point::new(left, top + ph), Point::new(left + pw, top + ph)).into_styled(axis).draw(&mut canvas);
    for (k, s) in series.iter().enumerate() {
        let colour = SERIES_COLOURS[k % SERIES_COLOURS.len()];
        let style = PrimitiveStyle::with_stroke(colour, 2);
        let points: Vec<Point> =
            s.values.iter().enumerate().map(|(i, &v)| Point::new(px(i as f64 + 1.0), py(v as f64))).collect();
        for pair in points.windows(2) {
            let _ = Line::new(pair[0], pair[1]).into_styled(style).draw(&mut canvas);
        }
        if let [only] = points[..] {
            let _ = Rectangle::with_center(only, Size::new(5, 5))
                .into_styled(PrimitiveStyle::with_fill(colour))
                .draw(&mut canvas);
        }
        let ly = top + 10 + 20 * k as i32;
        let lx = left + pw + 16;
        let _ = Line::new(Point::new(lx, ly), Point::new(lx + 24, ly)).into_styled(style).draw(&mut canvas);
        let _ = Text::new(&s.label, Point::new(lx + 30, ly + 4), text).draw(&mut canvas);
    }
    let _ = Text::with_alignment(title, Point::new(w as i32 / 2, 24), text, Alignment::Center).draw(&mut canvas);
    let _ = Text::with_alignment(x_label, Point::new(left + pw / 2, h as i32 - 18), text, Alignment::Center)
        .draw(&mut canvas);
    let _ = Text::new(y_label, Point::new(8, top - 10), small).draw(&mut canvas);
    canvas.write_png(path)
}
