//! `clayd`'s command line: the raw flags (each also an environment
//! variable), grouped as the configuration tree is, and their validation
//! into a [`ServerConfig`] — once, here. Every default is read from the
//! configuration's `Default` impls, so a default is written in one place.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use clap::{Args, Parser};

use crate::config::{
    JetStreamConfig, Limits, MIN_MESSAGE_BYTES, ServerConfig, SessionConfig, Storage, TransportConfig,
};

/// The address `clayd` serves on unless told otherwise (loopback).
pub const DEFAULT_ADDR: &str = "127.0.0.1:50051";

#[derive(Parser, Debug)]
#[command(name = "clayd", version, about = "gRPC server of virtual-clay sessions on the pipelined Margolus engine")]
pub struct Flags {
    /// Address to serve gRPC (and gRPC-web) on.
    #[arg(long, env = "CLAYD_ADDR", default_value = DEFAULT_ADDR)]
    pub addr: SocketAddr,
    /// Address for Prometheus metrics over HTTP (`/metrics`); off if unset.
    #[arg(long, env = "CLAYD_METRICS_ADDR")]
    pub metrics_addr: Option<SocketAddr>,
    #[command(flatten)]
    pub limits: LimitFlags,
    #[command(flatten)]
    pub session: SessionFlags,
    #[command(flatten)]
    pub transport: TransportFlags,
    #[command(flatten)]
    pub storage: StorageFlags,
    /// A token that may list every session; without it, ListSessions shows
    /// the sessions whose tokens the caller presents.
    #[arg(long, env = "CLAYD_ADMIN_TOKEN", hide_env_values = true)]
    pub admin_token: Option<String>,
    /// Test hook: honour the `x-clay-fault` header on CreateSession.
    #[arg(long, env = "CLAYD_FAULT_INJECTION", hide = true)]
    pub fault_injection: bool,
}

/// [`Limits`] as flags.
#[derive(Args, Debug)]
pub struct LimitFlags {
    /// Sessions the server holds at once.
    #[arg(long, env = "CLAYD_MAX_SESSIONS", default_value_t = Limits::default().max_sessions)]
    pub max_sessions: usize,
    /// Lattice cells one session may have.
    #[arg(long, env = "CLAYD_MAX_CELLS_PER_SESSION", default_value_t = Limits::default().max_cells_per_session)]
    pub max_cells_per_session: usize,
    /// Lattice cells of all sessions together.
    #[arg(long, env = "CLAYD_MAX_CELLS_TOTAL", default_value_t = Limits::default().max_cells_total)]
    pub max_cells_total: usize,
    /// Worker threads one session may ask for.
    #[arg(long, env = "CLAYD_MAX_THREADS_PER_SESSION", default_value_t = Limits::default().max_threads_per_session)]
    pub max_threads_per_session: usize,
    /// Concurrent Watch streams per session.
    #[arg(long, env = "CLAYD_MAX_VIEWERS_PER_SESSION", default_value_t = Limits::default().max_viewers_per_session)]
    pub max_viewers_per_session: u64,
    /// Commands one ApplyStrokes batch may carry.
    #[arg(long, env = "CLAYD_MAX_COMMANDS_PER_BATCH", default_value_t = Limits::default().max_commands_per_batch)]
    pub max_commands_per_batch: usize,
    /// Points one stroke (MoveTool) path may have.
    #[arg(long, env = "CLAYD_MAX_PATH_POINTS", default_value_t = Limits::default().max_path_points)]
    pub max_path_points: usize,
    /// Commands a stroke stream reads ahead of its session.
    #[arg(long, env = "CLAYD_STROKE_READ_AHEAD", default_value_t = Limits::default().stroke_read_ahead)]
    pub stroke_read_ahead: usize,
}

/// [`SessionConfig`] as flags.
#[derive(Args, Debug)]
pub struct SessionFlags {
    /// Steps one run of a session may take (after creation or an
    /// operation) before it rests as capped (SPEC §8).
    #[arg(long, env = "CLAYD_MAX_RUN_STEPS", default_value_t = SessionConfig::default().max_run_steps, value_parser = clap::value_parser!(u64).range(2..))]
    pub max_run_steps: u64,
    /// Operations a session keeps in memory; older ones are folded into a
    /// base state (replay stays exact).
    #[arg(long, env = "CLAYD_MAX_HISTORY", default_value_t = SessionConfig::default().max_history)]
    pub max_history: usize,
    /// A snapshot of a session every this many operations (bounds the log
    /// that recovery replays).
    #[arg(long, env = "CLAYD_SNAPSHOT_EVERY", default_value_t = SessionConfig::default().snapshot_every, value_parser = clap::value_parser!(u64).range(1..))]
    pub snapshot_every: u64,
}

/// [`TransportConfig`] as flags.
#[derive(Args, Debug)]
pub struct TransportFlags {
    /// Largest gRPC message either way (state uploads, exports).
    #[arg(
        long,
        env = "CLAYD_MAX_MESSAGE_BYTES",
        default_value_t = TransportConfig::default().max_message_bytes,
        value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(MIN_MESSAGE_BYTES as u64..)
    )]
    pub max_message_bytes: usize,
    /// Seconds that streams get to end after SIGINT/SIGTERM.
    #[arg(long, env = "CLAYD_DRAIN_SECONDS", default_value_t = TransportConfig::default().drain_timeout.as_secs())]
    pub drain_seconds: u64,
    /// HTTP/2 flow-control window per stream, in bytes.
    #[arg(long, env = "CLAYD_STREAM_WINDOW", default_value_t = TransportConfig::default().stream_window)]
    pub stream_window: u32,
    /// HTTP/2 flow-control window per connection, in bytes.
    #[arg(long, env = "CLAYD_CONNECTION_WINDOW", default_value_t = TransportConfig::default().connection_window)]
    pub connection_window: u32,
    /// An origin whose pages may call clayd with gRPC-web (CORS); repeat
    /// or comma-separate; `*` allows any. Default: same-origin only.
    #[arg(long = "cors-allow-origin", env = "CLAYD_CORS_ALLOW_ORIGINS", value_delimiter = ',')]
    pub cors_allow_origins: Vec<String>,
}

/// [`Storage`] as flags.
#[derive(Args, Debug)]
pub struct StorageFlags {
    /// Where sessions are kept (operation log, snapshots), so that they
    /// survive a restart; an Ack is sent only once its operation is
    /// durably committed.
    #[arg(long, env = "CLAYD_DATA_DIR", default_value = "clayd-data", conflicts_with = "ephemeral")]
    pub data_dir: PathBuf,
    /// Keep sessions in memory only: a restart loses them.
    #[arg(long, env = "CLAYD_EPHEMERAL")]
    pub ephemeral: bool,
    /// Keep sessions in NATS JetStream (`nats://HOST:PORT`, several
    /// comma-separated) instead of `--data-dir`, shared with other replicas:
    /// any replica can take a session over when its holder dies or drains.
    #[arg(long, env = "CLAYD_STORE")]
    pub store: Option<String>,
    /// The address other replicas send clients to (`x-clay-holder`) while
    /// this one holds a session (default: `--addr` as bound).
    #[arg(long, env = "CLAYD_ADVERTISE_ADDR")]
    pub advertise_addr: Option<String>,
    /// With `--store`: how long a replica's hold on a session lasts without
    /// renewal, in milliseconds (a dead replica's sessions move after this).
    #[arg(long, env = "CLAYD_LEASE_MS", default_value_t = JetStreamConfig::new("").lease_ttl.as_millis() as u64, value_parser = clap::value_parser!(u64).range(400..))]
    pub lease_ms: u64,
    /// With `--store`: replicas of the JetStream stream and buckets that
    /// clayd creates (3 on a 3-node NATS cluster).
    #[arg(long, env = "CLAYD_STORE_REPLICAS", default_value_t = JetStreamConfig::new("").replicas)]
    pub store_replicas: usize,
}

/// Flags that do not make a configuration.
#[derive(Debug, thiserror::Error)]
pub enum FlagError {
    #[error("`--store {0}`: expected nats://HOST:PORT")]
    Store(String),
}

impl Flags {
    /// The configuration the flags describe.
    pub fn config(&self) -> Result<ServerConfig, FlagError> {
        let l = &self.limits;
        let t = &self.transport;
        Ok(ServerConfig {
            limits: Limits {
                max_sessions: l.max_sessions,
                max_cells_per_session: l.max_cells_per_session,
                max_cells_total: l.max_cells_total,
                max_threads_per_session: l.max_threads_per_session,
                max_viewers_per_session: l.max_viewers_per_session,
                max_commands_per_batch: l.max_commands_per_batch,
                max_path_points: l.max_path_points,
                stroke_read_ahead: l.stroke_read_ahead,
            },
            session: SessionConfig {
                max_run_steps: self.session.max_run_steps,
                max_history: self.session.max_history,
                snapshot_every: self.session.snapshot_every,
            },
            transport: TransportConfig {
                max_message_bytes: t.max_message_bytes,
                drain_timeout: Duration::from_secs(t.drain_seconds),
                cors_origins: t.cors_allow_origins.clone(),
                stream_window: t.stream_window,
                connection_window: t.connection_window,
            },
            storage: self.storage.storage()?,
            admin_token: self.admin_token.clone(),
            fault_injection: self.fault_injection,
        })
    }
}

impl StorageFlags {
    fn storage(&self) -> Result<Storage, FlagError> {
        Ok(match &self.store {
            Some(url) if url.starts_with("nats://") || url.starts_with("tls://") => {
                Storage::JetStream(JetStreamConfig {
                    advertise: self.advertise_addr.clone().unwrap_or_default(),
                    lease_ttl: Duration::from_millis(self.lease_ms),
                    replicas: self.store_replicas,
                    ..JetStreamConfig::new(url.clone())
                })
            }
            Some(other) => return Err(FlagError::Store(other.clone())),
            None if self.ephemeral => Storage::Memory,
            None => Storage::Dir(self.data_dir.clone()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_flags_is_the_default_configuration_on_the_default_directory() {
        let flags = Flags::try_parse_from(["clayd"]).unwrap();
        let config = flags.config().unwrap();
        let default = ServerConfig::default();
        assert_eq!(format!("{:?}", config.limits), format!("{:?}", default.limits));
        assert_eq!(format!("{:?}", config.session), format!("{:?}", default.session));
        assert_eq!(format!("{:?}", config.transport), format!("{:?}", default.transport));
        assert!(matches!(config.storage, Storage::Dir(d) if d == std::path::Path::new("clayd-data")));
        assert_eq!(flags.addr.to_string(), DEFAULT_ADDR);
    }

    #[test]
    fn flags_land_in_their_place_of_the_tree() {
        let flags = Flags::try_parse_from([
            "clayd",
            "--max-sessions",
            "3",
            "--max-run-steps",
            "7",
            "--drain-seconds",
            "2",
            "--store",
            "nats://127.0.0.1:4222",
            "--lease-ms",
            "900",
        ])
        .unwrap();
        let c = flags.config().unwrap();
        assert_eq!(c.limits.max_sessions, 3);
        assert_eq!(c.session.max_run_steps, 7);
        assert_eq!(c.transport.drain_timeout, Duration::from_secs(2));
        match c.storage {
            Storage::JetStream(js) => {
                assert_eq!((js.url.as_str(), js.lease_ttl), ("nats://127.0.0.1:4222", Duration::from_millis(900)))
            }
            other => panic!("{other:?}"),
        }
        assert!(
            Flags::try_parse_from(["clayd", "--ephemeral"])
                .unwrap()
                .config()
                .is_ok_and(|c| matches!(c.storage, Storage::Memory))
        );
        let bad = Flags::try_parse_from(["clayd", "--store", "redis://x"]).unwrap().config().unwrap_err();
        assert!(bad.to_string().contains("nats://"), "{bad}");
        assert!(Flags::try_parse_from(["clayd", "--max-run-steps", "1"]).is_err());
    }
}
