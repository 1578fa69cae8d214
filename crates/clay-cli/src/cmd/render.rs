//! `clay render`: a state file drawn as a PNG (3D: its middle slice and the
//! shaded clay surface beside it).

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use clay_core::defaults;

use crate::args::LimitArgs;
use crate::picture;

#[derive(Args)]
pub(crate) struct RenderArgs {
    /// State file to draw.
    input: PathBuf,
    /// PNG to write.
    #[arg(long)]
    out: PathBuf,
    /// Threshold T that the colour ramp is centred on.
    #[arg(long, default_value_t = defaults::THRESHOLD)]
    threshold: u32,
    #[command(flatten)]
    limit: LimitArgs,
}

pub(crate) fn run(a: RenderArgs) -> Result<()> {
    let state = a.limit.load(&a.input)?;
    let title = a.input.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    picture::render_state(&state.lattice, state.tools.as_deref(), a.threshold, &title, &a.out)
        .with_context(|| format!("rendering {}", a.input.display()))?;
    println!("wrote {}", a.out.display());
    Ok(())
}
