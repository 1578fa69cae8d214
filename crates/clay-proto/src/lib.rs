//! The `clay.v1` gRPC interface (`proto/clay/v1/clay.proto`), generated at
//! build time. Only the server and the clients depend on it; the automaton
//! and the engine know nothing of protobuf.

pub mod grid;

#[allow(clippy::all, missing_docs)]
pub mod v1 {
    tonic::include_proto!("clay.v1");
}

/// The encoded descriptor set, for the reflection service.
pub const FILE_DESCRIPTOR_SET: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/clay_descriptor.bin"));
