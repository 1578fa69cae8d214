//! The one error type of the crate, each variant naming what is wrong.

use clay_core::ClayError;

pub type Result<T> = std::result::Result<T, ExportError>;

#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("unknown export format `{0}` (expected npz, png, vti, stl, obj or ply)")]
    UnknownFormat(String),
    #[error("invalid parameter `level`: must be at least 1 (a cell is clay where mass >= level)")]
    Level,
    #[error("a surface (stl, obj, ply) needs a 3D state; this one is 2D ({dims})")]
    NotThreeD { dims: String },
    #[error("`{0}` is not a mesh format (stl, obj, ply)")]
    NotAMesh(crate::Format),
    #[error("invalid tool array: {len} values for a lattice of {cells} cells")]
    ToolArray { len: usize, cells: usize },
    #[error("{what} too large: {detail}")]
    TooLarge { what: &'static str, detail: String },
    #[error("not a clay .vti file: {0}")]
    Vti(String),
    #[error("encoding png: {0}")]
    Png(String),
    #[error(transparent)]
    State(#[from] ClayError),
    #[error("writing: {0}")]
    Io(#[from] std::io::Error),
}
