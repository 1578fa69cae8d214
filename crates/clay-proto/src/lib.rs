//! The `clay.v1` gRPC interface (`proto/clay/v1/clay.proto`), generated at
//! build time. Only the server and the clients depend on it; the automaton
//! and the engine know nothing of protobuf.

pub mod grid;
pub mod size;

#[allow(clippy::all, missing_docs)]
pub mod v1 {
    tonic::include_proto!("clay.v1");
}

/// The encoded descriptor set, for the reflection service.
pub const FILE_DESCRIPTOR_SET: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/clay_descriptor.bin"));

/// Whether a call failed because the server went away rather than because
/// it answered with an error: what a client may retry (elsewhere, or once
/// the server is back) when the call is safe to repeat. UNAVAILABLE, and
/// UNKNOWN and CANCELLED (how tonic reports a stream cut mid-way), or any
/// status tonic made from a transport error of its own: a draining
/// server's GOAWAY reaches a call sent as it closed as INTERNAL ("h2
/// protocol error"), while an INTERNAL the server sent carries no source.
pub fn server_went_away(status: &tonic::Status) -> bool {
    use tonic::Code::*;
    matches!(status.code(), Unavailable | Unknown | Cancelled)
        || std::error::Error::source(status).is_some_and(|e| e.is::<tonic::transport::Error>())
}
