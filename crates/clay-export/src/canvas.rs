//! The RGB [`Canvas`] that pictures are drawn on, by `embedded-graphics`
//! ([`DrawTarget`]) and by the rasterizer of `shade`, and its PNG encoding.
//! A module of its own so that `picture` (which draws states and calls
//! `shade`) and `shade` both depend on it and not on each other.

use std::convert::Infallible;

use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;

use crate::error::{ExportError, Result};

/// An RGB image that embedded-graphics can draw on.
pub struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, background: Rgb888) -> Canvas {
        let rgb = [background.r(), background.g(), background.b()].repeat(width as usize * height as usize);
        Canvas { width, height, rgb }
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// Sets a pixel; pixels off the canvas are ignored.
    pub fn set(&mut self, x: u32, y: u32, c: Rgb888) {
        if x < self.width && y < self.height {
            let i = (y as usize * self.width as usize + x as usize) * 3;
            self.rgb[i..i + 3].copy_from_slice(&[c.r(), c.g(), c.b()]);
        }
    }

    /// A pixel's colour (black off the canvas).
    pub fn get(&self, x: u32, y: u32) -> Rgb888 {
        if x < self.width && y < self.height {
            let i = (y as usize * self.width as usize + x as usize) * 3;
            Rgb888::new(self.rgb[i], self.rgb[i + 1], self.rgb[i + 2])
        } else {
            Rgb888::BLACK
        }
    }

    /// The canvas as PNG bytes (8-bit RGB).
    pub fn encode_png(&self) -> Result<Vec<u8>> {
        let mut out = Vec::new();
        let png_error = |e: png::EncodingError| ExportError::Png(e.to_string());
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(png_error)?;
        writer.write_image_data(&self.rgb).map_err(png_error)?;
        writer.finish().map_err(png_error)?;
        Ok(out)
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
    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb888>>>(&mut self, pixels: I) -> std::result::Result<(), Infallible> {
        for Pixel(p, c) in pixels {
            if p.x >= 0 && p.y >= 0 {
                self.set(p.x as u32, p.y as u32, c);
            }
        }
        Ok(())
    }
}
