//! A small software rasterizer: meshes seen from above at an angle
//! (orthographic, azimuth 35° from the front, elevation 30°), with a depth
//! buffer, back faces culled, and Lambert shading of normals interpolated
//! across each triangle. Opaque meshes are drawn first; translucent ones
//! (the tools, so that a plate does not hide the clay it presses) are then
//! blended over what lies behind them without writing depth. The lattice's
//! floor (`z = 0`) is drawn beneath in light grey so that the clay stands on
//! something.

use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;

use clay_core::Dims;

use crate::canvas::Canvas;
use crate::mesh::{Mesh, add, cross, dot, sub, unit};

/// Where on the canvas to draw.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Panel {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
}

const FLOOR: Rgb888 = Rgb888::new(232, 232, 226);
const BACKGROUND: Rgb888 = Rgb888::new(246, 247, 250);

/// The camera: unit vectors to the right, up (on screen) and towards the
/// viewer, and the lattice point at the panel's centre.
struct Camera {
    right: [f64; 3],
    up: [f64; 3],
    toward: [f64; 3],
    centre: [f64; 3],
    scale: f64,
    origin: [f64; 2],
    light: [f64; 3],
}

impl Camera {
    /// A camera that fits the box `[lo, hi]` into the panel.
    fn new(lo: [f64; 3], hi: [f64; 3], panel: Panel) -> Camera {
        let (az, el) = (35f64.to_radians(), 30f64.to_radians());
        let toward = [az.sin() * el.cos(), -az.cos() * el.cos(), el.sin()];
        let right = unit(cross([0.0, 0.0, 1.0], toward));
        let up = cross(toward, right);
        let centre = [0, 1, 2].map(|a| (lo[a] + hi[a]) / 2.0);
        let size = sub(hi, lo);
        let (mut slo, mut shi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for k in 0..8 {
            let p = [0, 1, 2].map(|a| lo[a] + size[a] * (k >> a & 1) as f64);
            let d = sub(p, centre);
            let s = [dot(d, right), dot(d, up)];
            for a in 0..2 {
                slo[a] = slo[a].min(s[a]);
                shi[a] = shi[a].max(s[a]);
            }
        }
        let scale = 0.9 * (panel.width as f64 / (shi[0] - slo[0])).min(panel.height as f64 / (shi[1] - slo[1]));
        let origin = [
            panel.x as f64 + panel.width as f64 / 2.0 - scale * (slo[0] + shi[0]) / 2.0,
            panel.y as f64 + panel.height as f64 / 2.0 + scale * (slo[1] + shi[1]) / 2.0,
        ];
        // Light from over the viewer's left shoulder.
        let light = unit(add(add(toward, right.map(|c| -0.45 * c)), up.map(|c| 0.8 * c)));
        Camera { right, up, toward, centre, scale, origin, light }
    }

    /// Pixel coordinates and depth (larger is nearer).
    fn project(&self, p: [f64; 3]) -> [f64; 3] {
        let d = sub(p, self.centre);
        [
            self.origin[0] + self.scale * dot(d, self.right),
            self.origin[1] - self.scale * dot(d, self.up),
            dot(d, self.toward),
        ]
    }
}

struct Target<'a> {
    canvas: &'a mut Canvas,
    panel: Panel,
    depth: Vec<f64>,
}

impl Target<'_> {
    /// Fills a projected triangle, shading each pixel from its normal; with
    /// `opacity < 1` blends over the pixel and leaves the depth alone.
    fn triangle(&mut self, p: [[f64; 3]; 3], n: [[f64; 3]; 3], camera: &Camera, colour: Rgb888, opacity: f64) {
        let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
        if area.abs() < 1e-12 {
            return;
        }
        let Panel { x, y, width, height } = self.panel;
        let x0 = p.iter().map(|q| q[0]).fold(f64::MAX, f64::min).floor().max(x as f64) as i64;
        let x1 = p.iter().map(|q| q[0]).fold(f64::MIN, f64::max).ceil().min((x + width) as f64 - 1.0) as i64;
        let y0 = p.iter().map(|q| q[1]).fold(f64::MAX, f64::min).floor().max(y as f64) as i64;
        let y1 = p.iter().map(|q| q[1]).fold(f64::MIN, f64::max).ceil().min((y + height) as f64 - 1.0) as i64;
        for py in y0..=y1 {
            for px in x0..=x1 {
                let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
                let edge =
                    |a: [f64; 3], b: [f64; 3]| ((b[0] - a[0]) * (cy - a[1]) - (cx - a[0]) * (b[1] - a[1])) / area;
                let w = [edge(p[1], p[2]), edge(p[2], p[0]), edge(p[0], p[1])];
                if w.iter().any(|&v| v < -1e-9) {
                    continue;
                }
                let z = w[0] * p[0][2] + w[1] * p[1][2] + w[2] * p[2][2];
                let k = (py as u32 - y) as usize * width as usize + (px as u32 - x) as usize;
                if z <= self.depth[k] {
                    continue;
                }
                let normal = unit((0..3).fold([0.0; 3], |s, i| add(s, n[i].map(|c| c * w[i]))));
                let light = 0.32 + 0.68 * dot(normal, camera.light).max(0.0);
                let (px, py) = (px as u32, py as u32);
                let behind = if opacity < 1.0 { self.canvas.get(px, py) } else { colour };
                let shade =
                    |c: u8, b: u8| (opacity * c as f64 * light + (1.0 - opacity) * b as f64).round().min(255.0) as u8;
                let shaded = Rgb888::new(
                    shade(colour.r(), behind.r()),
                    shade(colour.g(), behind.g()),
                    shade(colour.b(), behind.b()),
                );
                self.canvas.set(px, py, shaded);
                if opacity >= 1.0 {
                    self.depth[k] = z;
                }
            }
        }
    }
}

/// A mesh to draw, its colour and opacity (1 for opaque).
pub(crate) struct Layer<'a> {
    pub mesh: &'a Mesh,
    pub colour: Rgb888,
    pub opacity: f64,
}

/// Draws meshes of a lattice of `dims` into a panel of the canvas.
pub(crate) fn draw(canvas: &mut Canvas, panel: Panel, dims: Dims, layers: &[Layer<'_>]) {
    for py in panel.y..panel.y + panel.height {
        for px in panel.x..panel.x + panel.width {
            canvas.set(px, py, BACKGROUND);
        }
    }
    // Fit what is drawn, from the floor up (the whole lattice when nothing is).
    let [nx, ny, nz] = dims.sides().map(|s| s as f64);
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for v in layers.iter().flat_map(|l| l.mesh.vertices()) {
        for a in 0..3 {
            lo[a] = lo[a].min(v[a] as f64);
            hi[a] = hi[a].max(v[a] as f64);
        }
    }
    if lo[0] > hi[0] {
        (lo, hi) = ([0.0; 3], [nx, ny, nz]);
    }
    lo[2] = 0.0;
    let camera = Camera::new(lo, hi, panel);
    let mut target = Target { canvas, panel, depth: vec![f64::MIN; panel.width as usize * panel.height as usize] };
    let up = [[0.0, 0.0, 1.0]; 3];
    let floor = [[0.0, 0.0, 0.0], [nx, 0.0, 0.0], [nx, ny, 0.0], [0.0, ny, 0.0]].map(|q| camera.project(q));
    target.triangle([floor[0], floor[1], floor[2]], up, &camera, FLOOR, 1.0);
    target.triangle([floor[0], floor[2], floor[3]], up, &camera, FLOOR, 1.0);
    let mut ordered: Vec<&Layer<'_>> = layers.iter().collect();
    ordered.sort_by(|a, b| b.opacity.total_cmp(&a.opacity));
    for &&Layer { mesh, colour, opacity } in &ordered {
        let normals = mesh.vertex_normals();
        let v = mesh.vertices();
        for (k, t) in mesh.triangles().iter().enumerate() {
            if dot(mesh.triangle_normal(k), camera.toward) <= 0.0 {
                continue; // facing away
            }
            let p = t.map(|i| camera.project(v[i as usize].map(f64::from)));
            let n = t.map(|i| normals[i as usize].map(f64::from));
            target.triangle(p, n, &camera, colour, opacity);
        }
    }
}
