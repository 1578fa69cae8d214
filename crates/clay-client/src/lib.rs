//! A client of `clayd` (the `clay.v1` gRPC interface): what the `clay` CLI,
//! the server's end-to-end tests and any other Rust client share.
//!
//! - [`replicas`]: the addresses a client may call, one channel each, and
//!   the message size limit ([`MAX_MESSAGE_BYTES`]).
//! - [`route`]: where one caller sends a session's calls and when it sends
//!   one again: retries with back-off, `x-clay-holder` hints, which calls
//!   are safe to repeat ([`Repeat`]).
//! - [`keys`]: idempotency keys (the server applies a key once).
//! - [`command`]: requests and commands built from plain values (rule
//!   names, unit moves, strokes, boxes), the client side's one copy of them.
//! - [`frames`]: whole frames out of a `Watch` stream (decoding itself is
//!   `clay_proto::grid`, shared with the server that encodes them).
//! - [`export`]: an `Export` stream's chunks into the state file's bytes.
//! - [`session`]: the calls above put together against a route: info,
//!   waiting for rest, a command stream that resumes after a cut, a watch
//!   that subscribes again, a whole export.
//!
//! It knows nothing of the server's code: only the wire protocol
//! (`clay-proto`) and the core's plain types (`clay-core`, for rules and
//! state files).

pub mod command;
pub mod error;
pub mod export;
pub mod frames;
pub mod keys;
pub mod replicas;
pub mod route;
pub mod session;

pub use clay_proto::v1 as pb;
pub use error::ClientError;
pub use replicas::{ClientTls, MAX_MESSAGE_BYTES, Replicas, connect, connect_with};
pub use route::{Attempts, Repeat, Retrying, Route, RoutePolicy};

/// The generated client type every call goes through.
pub type Client = clay_proto::v1::clay_client::ClayClient<tonic::transport::Channel>;
