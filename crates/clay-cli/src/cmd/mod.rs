//! One module per subcommand of `clay`: its arguments (`…Args`, parsed by
//! clap in `main.rs`) and its `run`. The local ones (`step`, `stabilize`,
//! `scenario`, `render`, `export`, `bench`) drive the core and the engine;
//! the gRPC ones (`remote`, `load`, `demo`) are clients of `clayd` through
//! `clay-client`. Modules here depend on `crate::args` and
//! `crate::picture`, never on each other.

pub(crate) mod bench;
pub(crate) mod demo;
pub(crate) mod export;
pub(crate) mod load;
pub(crate) mod remote;
pub(crate) mod render;
pub(crate) mod scenario;
pub(crate) mod stabilize;
pub(crate) mod step;
