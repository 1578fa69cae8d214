//! The top layer: `clay.v1.Clay` over gRPC. The only code that knows the
//! wire protocol; nothing below imports it.
//!
//! - [`service`]: the RPC handlers, over the registry's sessions.
//! - [`convert`]: protobuf ↔ core and session types, validated.
//! - [`frames`]: keyframes and delta frames for viewers.
//! - [`credentials`]: the bearer tokens a request presents.
//! - [`status`]: service errors as gRPC statuses, in one place.

pub mod convert;
pub mod credentials;
pub mod frames;
pub mod service;
pub mod status;
