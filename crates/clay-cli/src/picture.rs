//! Pictures on disk: state pictures (drawn by `clay_export::picture`, the
//! same code the server's `png` export uses), frames a viewer received, and
//! line plots, drawn on its RGB canvas with embedded-graphics' built-in
//! bitmap fonts.

use std::path::Path;

use anyhow::{Context, Result};
use clay_client::frames::Grid;
use clay_core::{Dims, Lattice};
use clay_export::picture::{Canvas, INK};
use clay_export::{State, default_level};
use embedded_graphics::mono_font::MonoTextStyle;
use embedded_graphics::mono_font::ascii::{FONT_6X10, FONT_8X13};
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::{Line, PrimitiveStyle, Rectangle};
use embedded_graphics::text::{Alignment, Text};

fn write_png(canvas: &Canvas, path: &Path) -> Result<()> {
    let bytes = canvas.encode_png().with_context(|| format!("writing {}", path.display()))?;
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// Draws a state: density colours, walls grey, tools red, with a legend; a
/// 3D state gets its middle slice and, beside it, the shaded surface of the
/// cells at or above `T / 2`. `tools` marks tool cells (nonzero) where the
/// owner codes do not (a state read back from a file has only walls).
pub fn render_state(lattice: &Lattice, tools: Option<&[u8]>, threshold: u32, title: &str, path: &Path) -> Result<()> {
    let state = State::new(lattice, tools)?;
    let bytes = clay_export::picture::state_png(state, threshold, default_level(threshold), title)?;
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// Draws a frame's grid as [`render_state`] does (walls grey, tools red).
pub fn write_grid(grid: &Grid, threshold: u32, title: &str, path: &Path) -> Result<()> {
    let dims = Dims::new2(grid.width, grid.height)?;
    let lattice =
        Lattice::from_parts(dims, grid.mass.clone(), Some(grid.obstacle.iter().map(|&o| (o != 0) as u8).collect()))?;
    let tools: Vec<u8> = grid.obstacle.iter().map(|&o| (o == 2) as u8).collect();
    render_state(&lattice, Some(&tools), threshold, title, path)
}

/// One line of a plot: its points in increasing `x`.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Drawn thin and grey (a reference such as ideal scaling) instead of
    /// in the next colour.
    pub reference: bool,
}

impl Series {
    /// Values plotted against their index, from 1.
    pub fn indexed(label: impl Into<String>, values: &[u64]) -> Series {
        let points = values.iter().enumerate().map(|(i, &v)| (i as f64 + 1.0, v as f64)).collect();
        Series { label: label.into(), points, reference: false }
    }
}

/// A tick's label: as many decimals as the tick step needs.
fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 { 0 } else { (-step.log10().floor()) as usize };
    format!("{v:.decimals$}")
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

/// A line plot of series (from `x` = 0 and `y` = 0 up), in the manner of
/// the paper's figure 6.
pub fn line_plot(title: &str, x_label: &str, y_label: &str, series: &[Series], path: &Path) -> Result<()> {
    let (w, h) = (900u32, 520u32);
    let (left, right, top, bottom) = (80i32, 150i32, 40i32, 60i32);
    let mut canvas = Canvas::new(w, h, Rgb888::WHITE);
    let text = MonoTextStyle::new(&FONT_8X13, INK);
    let small = MonoTextStyle::new(&FONT_6X10, INK);
    let (pw, ph) = (w as i32 - left - right, h as i32 - top - bottom);
    let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
    let x_max = series.iter().flat_map(|s| s.points.iter().map(|p| finite(p.0))).fold(1.0, f64::max);
    let y_max_raw = series.iter().flat_map(|s| s.points.iter().map(|p| finite(p.1))).fold(1.0, f64::max);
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
        let _ = Text::with_alignment(&tick_label(y, y_step), Point::new(left - 6, py(y) + 3), small, Alignment::Right)
            .draw(&mut canvas);
        y += y_step;
    }
    let mut x = 0.0;
    while x <= x_max + 1e-9 {
        let _ =
            Line::new(Point::new(px(x), top + ph), Point::new(px(x), top + ph + 4)).into_styled(axis).draw(&mut canvas);
        let _ =
            Text::with_alignment(&tick_label(x, x_step), Point::new(px(x), top + ph + 16), small, Alignment::Center)
                .draw(&mut canvas);
        x += x_step;
    }
    let _ = Line::new(Point::new(left, top), Point::new(left, top + ph)).into_styled(axis).draw(&mut canvas);
    let _ = Line::new(Point::new(left, top + ph), Point::new(left + pw, top + ph)).into_styled(axis).draw(&mut canvas);
    let mut colours = SERIES_COLOURS.iter().cycle();
    for (k, s) in series.iter().enumerate() {
        let (colour, width) = if s.reference {
            (Rgb888::new(150, 150, 150), 1)
        } else {
            (*colours.next().expect("cycle of a non-empty array"), 2)
        };
        let style = PrimitiveStyle::with_stroke(colour, width);
        let points: Vec<Point> = s.points.iter().map(|&(x, y)| Point::new(px(finite(x)), py(finite(y)))).collect();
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
    write_png(&canvas, path)
}
