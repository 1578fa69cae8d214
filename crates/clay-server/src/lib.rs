//! `clayd`, the gRPC clay-session server, and the pieces its clients share.
//!
//! # Layout
//! - [`server`]: assembling the tonic server (clay, health, reflection,
//!   gRPC-web) and draining it.
//! - [`service`]: the `clay.v1.Clay` RPCs, the session registry, limits.
//! - [`session`]: one session's actor thread around a `clay_engine::Engine`:
//!   bounded command queue in, latest-state channel out.
//! - [`store`]: durable sessions (operation log, snapshots) behind one trait; redb.
//! - [`jetstream`]: the replicated store on NATS JetStream (`--store nats://…`).
//! - [`ownership`]: which replica steps a session: leases, renewal, fencing.
//! - [`frames`]: keyframes and delta frames for viewers (and their decoding).
//! - [`convert`]: protobuf ↔ core types, the only place that knows both.
//! - [`admission`]: atomic admission of sessions and cells against the limits.
//! - [`auth`]: owner and viewer tokens, kept as hashes, compared in constant time.
//! - [`error`]: service errors mapped to gRPC codes in one place.
//! - [`web`]: the browser viewer's page (embedded), served on the gRPC port.

pub mod admission;
pub mod auth;
pub mod convert;
pub mod error;
pub mod frames;
pub mod jetstream;
pub mod ownership;
pub mod published;
pub mod server;
pub mod service;
pub mod session;
pub mod store;
pub mod web;

pub use server::{ServeError, ServerConfig, serve};
pub use service::{Limits, ServiceOptions};
