//! `clayd`, the gRPC clay-session server.
//!
//! # Layout
//! In layers, each importing only those below it (ARCHITECTURE.md draws
//! the graph):
//!
//! 1. The session's data and its encoding, and the configuration:
//!    - [`data`]: run states, landed operations, log entries, cuts, what
//!      the stores hand back;
//!    - [`codec`]: the operation log's one encoding (versioned, with the
//!      reader of the protobuf-era version);
//!    - [`config`]: the configuration tree and every default;
//!    - [`clock`]: the wall clock session lifetimes run by (a test's own);
//!    - [`gates`]: one holder at a time per session id.
//! 2. [`store`]: where sessions are kept, behind one trait: the embedded
//!    redb store and the replicated JetStream store (with its leases).
//! 3. [`error`]: the service's errors, one per gRPC code; [`quota`] (what
//!    each creator may hold and do, and its refusal, which an error carries).
//! 4. [`auth`] (session tokens, as hashes), [`create_keys`] (who may
//!    create) and [`admission`] (sessions and cells against the limits and
//!    quotas).
//! 5. [`session`]: one session's actor around a `clay_engine::Engine`.
//! 6. [`replicas`] (which replica serves a session) and [`registry`] (the
//!    sessions this server holds, resident or hibernated: when they leave
//!    memory, wake and expire).
//! 7. The edge: [`grpc`] (handlers, `convert`, `frames`), [`web`] (the
//!    browser viewer), [`metrics_http`] (`/metrics`), [`tls`] (the reloadable acceptor), [`server`]
//!    (assembling, reloading and draining), [`flags`] (`clayd`'s command
//!    line).
//!
//! Nothing below [`grpc`] names protobuf or tonic.

pub mod admission;
pub mod auth;
pub mod clock;
pub mod codec;
pub mod config;
pub mod create_keys;
pub mod data;
pub mod error;
pub mod flags;
pub mod gates;
pub mod grpc;
pub mod metrics_http;
pub mod quota;
pub mod registry;
pub mod replicas;
pub mod server;
pub mod session;
pub mod store;
pub mod tls;
pub mod web;

pub use config::{Limits, ServerConfig};
pub use grpc::{convert, frames};
pub use server::{ServeError, serve};
pub use store::jetstream;
