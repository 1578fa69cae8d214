//! `clay export`: a state file as npz, png, vti, or (3D) the clay's surface
//! as stl, obj or ply — the same bytes the server's `Export` sends.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use clay_core::defaults;
use clay_export::{ExportOptions, Format, State, encode_mesh, export, mesh};

#[derive(Args)]
pub(crate) struct ExportArgs {
    /// State file to export (.npz).
    input: PathBuf,
    /// npz, png, vti, stl, obj or ply.
    #[arg(long, default_value = "npz")]
    format: Format,
    /// File to write.
    #[arg(long)]
    out: PathBuf,
    /// Surface level L: cells with mass >= L are clay (default: T / 2).
    #[arg(long)]
    level: Option<u32>,
    /// Threshold T: centres a picture's colour ramp and sets the default level.
    #[arg(long, default_value_t = defaults::THRESHOLD)]
    threshold: u32,
    #[command(flatten)]
    limit: crate::args::LimitArgs,
}

pub(crate) fn run(a: ExportArgs) -> Result<()> {
    let file = a.limit.load(&a.input)?;
    // A file that records its tools' shapes comes back as a scene, so that
    // an npz export keeps them; otherwise its `tool` array marks the tools.
    let scene = if file.tool_shapes.is_some() { Some(file.clone().into_scene()?) } else { None };
    let state = match &scene {
        Some(scene) => State::from(scene),
        None => State::new(&file.lattice, file.tools.as_deref())?,
    };
    let title = a.input.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let mut opts = ExportOptions::new(a.threshold).with_title(title);
    opts.level = a.level;
    let (bytes, summary) = if a.format.is_mesh() {
        let level = opts.surface_level()?;
        let m = mesh(state.lattice(), level)?;
        let (volume, cells) = (m.signed_volume(), m.cells());
        let off = if cells > 0 {
            format!(" ({:+.2}%)", 100.0 * (volume - cells as f64) / cells as f64)
        } else {
            String::new()
        };
        let summary = format!(
            "vertices={} triangles={} watertight={} volume={volume:.1} cells={cells}{off} level={level} filled={}",
            m.vertices().len(),
            m.triangles().len(),
            if m.is_watertight() && m.is_consistently_oriented() { "yes" } else { "no" },
            m.filled_cells(),
        );
        (encode_mesh(&m, a.format)?, summary)
    } else {
        (export(state, a.format, &opts)?, String::new())
    };
    std::fs::write(&a.out, &bytes).with_context(|| format!("writing {}", a.out.display()))?;
    let line = format!("wrote {} ({}, {} bytes) {summary}", a.out.display(), a.format, bytes.len());
    println!("{}", line.trim_end());
    Ok(())
}
