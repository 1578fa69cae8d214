//! The one error type of the client: what failed, where, and the status or
//! error underneath as its source (so that `{:#}` prints the whole chain).

use thiserror::Error;

/// Why a client call or a client-side step failed.
#[derive(Debug, Error)]
pub enum ClientError {
    /// An address (or the list of them) that is not one.
    #[error("invalid parameter `addr`: {addr}")]
    Address {
        addr: String,
        #[source]
        source: Option<tonic::transport::Error>,
    },
    /// None of the addresses answered the first connection.
    #[error("connecting to {addrs}")]
    Connect {
        addrs: String,
        #[source]
        source: tonic::transport::Error,
    },
    /// A call failed and is not (or no longer) sent again: `what` at `addr`.
    #[error("{what} at {addr}")]
    Call {
        what: String,
        addr: String,
        #[source]
        status: Box<tonic::Status>,
    },
    /// A TLS file (`--ca-cert`, `--client-cert`, `--client-key`) that
    /// cannot be read.
    #[error("{flag} `{path}`")]
    TlsFile {
        flag: &'static str,
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// TLS options that do not go together, or with the address.
    #[error("{0}")]
    TlsConfig(String),
    /// A bearer token that cannot go into a header.
    #[error("the token is not valid ASCII")]
    Token,
    /// A line of a path file that is not a point (`at`: `FILE:LINE`).
    #[error("{at}: {reason}")]
    Points {
        at: String,
        reason: &'static str,
        #[source]
        source: Option<std::num::ParseIntError>,
    },
    /// The session's engine failed (its state says so).
    #[error("{session}: the session failed")]
    SessionFailed { session: String },
    /// The session did not come to rest in time.
    #[error("{session}: still running after {minutes} minutes")]
    StillRunning { session: String, minutes: u64 },
    /// A `Stroke` stream ended before every command was acknowledged.
    #[error("{session}: the server ended the stroke stream after {acked} of {count} acks")]
    StreamEnded { session: String, acked: u64, count: u64 },
    /// A frame that does not fit the grid it is applied to.
    #[error(transparent)]
    Frame(#[from] clay_proto::grid::FrameError),
    /// A rule name, or an exported state file, the core refused.
    #[error(transparent)]
    Core(#[from] clay_core::ClayError),
}

impl ClientError {
    /// The status a failed call ended with, if a call failed.
    pub fn status(&self) -> Option<&tonic::Status> {
        match self {
            ClientError::Call { status, .. } => Some(status),
            _ => None,
        }
    }

    /// The status a failed call ended with, if a call failed.
    pub fn into_status(self) -> Option<tonic::Status> {
        match self {
            ClientError::Call { status, .. } => Some(*status),
            _ => None,
        }
    }
}
