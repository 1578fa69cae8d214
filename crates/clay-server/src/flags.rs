//! `clayd`'s command line: the raw flags (each also an environment
//! variable), grouped as the configuration tree is, and their validation
//! into a [`ServerConfig`] — once, here. Every default is read from the
//! configuration's `Default` impls, so a default is written in one place.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use clap::{Args, Parser, Subcommand};

use crate::config::{
    JetStreamConfig, LifecycleConfig, Limits, MIN_MESSAGE_BYTES, NatsAuth, QuotaConfig, SecurityConfig, ServerConfig,
    SessionConfig, Storage, TlsFiles, TransportConfig,
};

/// The address `clayd` serves on unless told otherwise (loopback).
pub const DEFAULT_ADDR: &str = "127.0.0.1:50051";

#[derive(Parser, Debug)]
#[command(
    name = "clayd",
    version,
    about = "gRPC server of virtual-clay sessions on the pipelined Margolus engine",
    args_conflicts_with_subcommands = true
)]
pub struct Flags {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Address to serve gRPC (and gRPC-web, and the viewer) on.
    #[arg(long, env = "CLAYD_ADDR", default_value = DEFAULT_ADDR)]
    pub addr: SocketAddr,
    /// Address for Prometheus metrics over HTTP (`/metrics`); off if unset.
    #[arg(long, env = "CLAYD_METRICS_ADDR")]
    pub metrics_addr: Option<SocketAddr>,
    /// A plaintext port serving only gRPC health (for probes that cannot
    /// speak TLS, as kubelet's); off if unset.
    #[arg(long, env = "CLAYD_HEALTH_ADDR")]
    pub health_addr: Option<SocketAddr>,
    #[command(flatten)]
    pub security: SecurityFlags,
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

/// What else `clayd` does.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Reads a create key from stdin and prints its `--create-tokens` line
    /// (`NAME sha256:HEX`): the file holds the hash, never the key.
    HashToken {
        /// The key's name (what the admin listing and metrics show).
        name: String,
    },
}

/// [`SecurityConfig`] as flags (docs/SECURITY.md).
#[derive(Args, Debug)]
pub struct SecurityFlags {
    /// The server's certificate chain (PEM): serve TLS (h2 and http/1.1).
    /// Reloaded on SIGHUP and when the file changes.
    #[arg(long, env = "CLAYD_TLS_CERT", requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,
    /// The certificate's private key (PEM).
    #[arg(long, env = "CLAYD_TLS_KEY", requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,
    /// Require client certificates signed by this CA (PEM): mutual TLS.
    #[arg(long, env = "CLAYD_TLS_CLIENT_CA", requires = "tls_cert")]
    pub tls_client_ca: Option<PathBuf>,
    /// Serve `--metrics-addr` with the same TLS (and client CA).
    #[arg(long, env = "CLAYD_METRICS_TLS", requires = "tls_cert")]
    pub metrics_tls: bool,
    /// The create keys (`NAME sha256:HEX` a line; `clayd hash-token`):
    /// creating and forking sessions need one. Reloaded on SIGHUP and when
    /// the file changes.
    #[arg(long, env = "CLAYD_CREATE_TOKENS")]
    pub create_tokens: Option<PathBuf>,
    /// Without `--create-tokens`, let anyone who reaches a non-loopback
    /// `--addr` create sessions (within the quotas).
    #[arg(long, env = "CLAYD_OPEN")]
    pub open: bool,
    /// Sessions one creator may hold (0: no quota).
    #[arg(long, env = "CLAYD_QUOTA_SESSIONS", default_value_t = 0)]
    pub quota_sessions: usize,
    /// Lattice cells one creator's sessions may hold (0: no quota).
    #[arg(long, env = "CLAYD_QUOTA_CELLS", default_value_t = 0)]
    pub quota_cells: usize,
    /// Sessions one creator may create (or fork) a minute (0: no quota).
    #[arg(long, env = "CLAYD_QUOTA_CREATES_PER_MINUTE", default_value_t = 0)]
    pub quota_creates_per_minute: u32,
    /// Commands a second in one creator's sessions (0: no quota); stroke
    /// streams are paced to it, unary calls refused past it.
    #[arg(long, env = "CLAYD_QUOTA_COMMANDS_PER_SECOND", default_value_t = 0)]
    pub quota_commands_per_second: u32,
    /// How often, in milliseconds, the TLS and create-key files are checked
    /// for a change.
    #[arg(long, env = "CLAYD_RELOAD_MS", default_value_t = SecurityConfig::default().reload_every.as_millis() as u64, value_parser = clap::value_parser!(u64).range(10..))]
    pub reload_ms: u64,
}

/// [`Limits`] as flags.
#[derive(Args, Debug)]
pub struct LimitFlags {
    /// Sessions resident in memory at once; past it the least recently
    /// used resting one hibernates (with a store), else a create is refused.
    #[arg(long, env = "CLAYD_MAX_SESSIONS", default_value_t = Limits::default().max_sessions)]
    pub max_sessions: usize,
    /// Sessions stored at once, resident or hibernated (with a store).
    #[arg(long, env = "CLAYD_MAX_STORED_SESSIONS", default_value_t = Limits::default().max_stored_sessions)]
    pub max_stored_sessions: usize,
    /// Lattice cells one session may have.
    #[arg(long, env = "CLAYD_MAX_CELLS_PER_SESSION", default_value_t = Limits::default().max_cells_per_session)]
    pub max_cells_per_session: usize,
    /// Lattice cells of all sessions together.
    #[arg(long, env = "CLAYD_MAX_CELLS_TOTAL", default_value_t = Limits::default().max_cells_total)]
    pub max_cells_total: usize,
    /// Bytes resident sessions may hold together; past it the least
    /// recently used resting ones hibernate (0: half of the machine's
    /// memory).
    #[arg(long, env = "CLAYD_MAX_RESIDENT_BYTES", default_value_t = Limits::default().max_resident_bytes)]
    pub max_resident_bytes: usize,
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
    /// What a session's kept operations may weigh in memory, in bytes (a
    /// stroke's path counts); older ones are folded past it too.
    #[arg(long, env = "CLAYD_MAX_HISTORY_BYTES", default_value_t = SessionConfig::default().max_history_bytes)]
    pub max_history_bytes: usize,
    /// A snapshot of a session every this many operations (bounds the log
    /// that recovery replays).
    #[arg(long, env = "CLAYD_SNAPSHOT_EVERY", default_value_t = SessionConfig::default().snapshot_every, value_parser = clap::value_parser!(u64).range(1..))]
    pub snapshot_every: u64,
    /// The engine's worker threads, shared by every session: a chunk of a
    /// session's run borrows its `threads` of them for its length (0: one
    /// per core). Idle ones end after 10 s.
    #[arg(
        long,
        env = "CLAYD_WORKER_THREADS",
        default_value_t = SessionConfig::default().worker_threads,
        value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(0..=clay_engine::pool::MAX_CREW as u64)
    )]
    pub worker_threads: usize,
    /// Sessions computing at once, each for busy phases of at most 20 ms,
    /// queued fairly past it (0: 32 per core).
    #[arg(long, env = "CLAYD_BUSY_SESSIONS", default_value_t = SessionConfig::default().busy_sessions)]
    pub busy_sessions: usize,
    /// Seconds a resting session with no call and no open stream stays in
    /// memory; then it hibernates (the store keeps it, the next call brings
    /// it back). 0: never. Needs a store.
    #[arg(long, env = "CLAYD_IDLE_SECONDS", default_value_t = LifecycleConfig::default().idle.as_secs())]
    pub idle_seconds: u64,
    /// A stored session nobody called for this long is deleted: `30d`,
    /// `12h`, `90m`, `45s` or seconds; 0: never. Needs a store.
    #[arg(long, env = "CLAYD_SESSION_TTL", default_value = "30d", value_parser = parse_span)]
    pub session_ttl: Duration,
}

/// `30d`, `12h`, `90m`, `45s`, or plain seconds.
fn parse_span(s: &str) -> Result<Duration, String> {
    let s = s.trim();
    let (digits, unit) = match s.find(|c: char| !c.is_ascii_digit()) {
        Some(i) => s.split_at(i),
        None => (s, "s"),
    };
    let n: u64 = digits.parse().map_err(|_| format!("`{s}`: expected a number and one of d, h, m, s"))?;
    let per = match unit {
        "d" => 86_400,
        "h" => 3_600,
        "m" => 60,
        "s" => 1,
        other => return Err(format!("`{s}`: unknown unit `{other}` (d, h, m or s)")),
    };
    n.checked_mul(per).map(Duration::from_secs).ok_or_else(|| format!("`{s}` is too long"))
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
    /// The CA that signed NATS's certificate (PEM): TLS to the store
    /// (`tls://` URLs, or a server that requires it).
    #[arg(long, env = "CLAYD_STORE_CA", requires = "store")]
    pub store_ca: Option<PathBuf>,
    /// A client certificate for NATS (PEM), with `--store-client-key`.
    #[arg(long, env = "CLAYD_STORE_CLIENT_CERT", requires_all = ["store", "store_client_key"])]
    pub store_client_cert: Option<PathBuf>,
    #[arg(long, env = "CLAYD_STORE_CLIENT_KEY", requires = "store_client_cert")]
    pub store_client_key: Option<PathBuf>,
    /// NATS credentials: a `.creds` file (user JWT and nkey seed).
    #[arg(long, env = "CLAYD_STORE_CREDS", requires = "store", conflicts_with_all = ["store_nkey_file", "store_user"])]
    pub store_creds: Option<PathBuf>,
    /// NATS credentials: a file holding an nkey seed.
    #[arg(long, env = "CLAYD_STORE_NKEY_FILE", requires = "store", conflicts_with = "store_user")]
    pub store_nkey_file: Option<PathBuf>,
    /// NATS credentials: a user, whose password comes from
    /// `--store-password-file` or `CLAYD_STORE_PASSWORD` (never a flag).
    #[arg(long, env = "CLAYD_STORE_USER", requires = "store")]
    pub store_user: Option<String>,
    #[arg(long, env = "CLAYD_STORE_PASSWORD_FILE", requires = "store_user")]
    pub store_password_file: Option<PathBuf>,
}

/// Flags that do not make a configuration.
#[derive(Debug, thiserror::Error)]
pub enum FlagError {
    #[error("`--store {0}`: expected nats://HOST:PORT or tls://HOST:PORT")]
    Store(String),
    #[error(
        "`--addr {0}` can be reached from other machines, and anyone who reaches it could create sessions: \
         give `--create-tokens FILE` (the keys that may create; `clayd hash-token NAME` makes a line) \
         or `--open` (anyone may, within the `--quota-*` flags)"
    )]
    Open(SocketAddr),
    #[error("`--store-user {user}` needs a password: `--store-password-file FILE` or CLAYD_STORE_PASSWORD")]
    NoPassword { user: String },
    #[error("`--store-password-file {}`: {why}", path.display())]
    PasswordFile { path: PathBuf, why: String },
}

impl Flags {
    /// The configuration the flags describe.
    pub fn config(&self) -> Result<ServerConfig, FlagError> {
        let l = &self.limits;
        let t = &self.transport;
        let sec = &self.security;
        if !self.addr.ip().is_loopback() && sec.create_tokens.is_none() && !sec.open {
            return Err(FlagError::Open(self.addr));
        }
        Ok(ServerConfig {
            limits: Limits {
                max_sessions: l.max_sessions,
                max_stored_sessions: l.max_stored_sessions,
                max_cells_per_session: l.max_cells_per_session,
                max_cells_total: l.max_cells_total,
                max_resident_bytes: l.max_resident_bytes,
                max_threads_per_session: l.max_threads_per_session,
                max_viewers_per_session: l.max_viewers_per_session,
                max_commands_per_batch: l.max_commands_per_batch,
                max_path_points: l.max_path_points,
                stroke_read_ahead: l.stroke_read_ahead,
            },
            session: SessionConfig {
                max_run_steps: self.session.max_run_steps,
                max_history: self.session.max_history,
                max_history_bytes: self.session.max_history_bytes,
                worker_threads: self.session.worker_threads,
                busy_sessions: self.session.busy_sessions,
                snapshot_every: self.session.snapshot_every,
            },
            transport: TransportConfig {
                max_message_bytes: t.max_message_bytes,
                drain_timeout: Duration::from_secs(t.drain_seconds),
                cors_origins: t.cors_allow_origins.clone(),
                stream_window: t.stream_window,
                connection_window: t.connection_window,
                health_addr: self.health_addr,
                // The exposition is the installed recorder's: `clayd` sets it.
                metrics: None,
            },
            storage: self.storage.storage()?,
            lifecycle: LifecycleConfig {
                idle: Duration::from_secs(self.session.idle_seconds),
                ttl: self.session.session_ttl,
                ..LifecycleConfig::default()
            },
            admin_token: self.admin_token.clone(),
            security: SecurityConfig {
                tls: match (&sec.tls_cert, &sec.tls_key) {
                    (Some(cert), Some(key)) => {
                        Some(TlsFiles { cert: cert.clone(), key: key.clone(), client_ca: sec.tls_client_ca.clone() })
                    }
                    _ => None,
                },
                metrics_tls: sec.metrics_tls,
                create_keys: sec.create_tokens.clone(),
                quotas: QuotaConfig {
                    sessions: sec.quota_sessions,
                    cells: sec.quota_cells,
                    creates_per_minute: sec.quota_creates_per_minute,
                    commands_per_second: sec.quota_commands_per_second,
                },
                reload_every: Duration::from_millis(sec.reload_ms),
            },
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
                    ca: self.store_ca.clone(),
                    client_cert: self.store_client_cert.clone().zip(self.store_client_key.clone()),
                    auth: self.nats_auth()?,
                    ..JetStreamConfig::new(url.clone())
                })
            }
            Some(other) => return Err(FlagError::Store(other.clone())),
            None if self.ephemeral => Storage::Memory,
            None => Storage::Dir(self.data_dir.clone()),
        })
    }
}

impl StorageFlags {
    fn nats_auth(&self) -> Result<NatsAuth, FlagError> {
        if let Some(creds) = &self.store_creds {
            return Ok(NatsAuth::CredsFile(creds.clone()));
        }
        if let Some(seed) = &self.store_nkey_file {
            return Ok(NatsAuth::NkeyFile(seed.clone()));
        }
        let Some(user) = &self.store_user else { return Ok(NatsAuth::None) };
        let password = match &self.store_password_file {
            Some(path) => std::fs::read_to_string(path)
                .map_err(|e| FlagError::PasswordFile { path: path.clone(), why: e.to_string() })?
                .trim_end_matches(['\r', '\n'])
                .to_owned(),
            None => std::env::var("CLAYD_STORE_PASSWORD").map_err(|_| FlagError::NoPassword { user: user.clone() })?,
        };
        Ok(NatsAuth::UserPassword { user: user.clone(), password })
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

    #[test]
    fn lifetimes_read_as_spans_and_the_defaults_are_the_configs() {
        let c = Flags::try_parse_from(["clayd"]).unwrap().config().unwrap();
        let d = LifecycleConfig::default();
        assert_eq!((c.lifecycle.idle, c.lifecycle.ttl), (d.idle, d.ttl));
        assert_eq!(d.ttl, Duration::from_secs(30 * 86_400));
        for (arg, secs) in [("30d", 30 * 86_400), ("12h", 43_200), ("90m", 5_400), ("45s", 45), ("7", 7), ("0", 0)] {
            let c = Flags::try_parse_from(["clayd", "--session-ttl", arg, "--idle-seconds", "9"]).unwrap().config();
            let c = c.unwrap();
            assert_eq!(
                (c.lifecycle.ttl, c.lifecycle.idle),
                (Duration::from_secs(secs), Duration::from_secs(9)),
                "{arg}"
            );
        }
        for bad in ["", "d", "3w", "-1d", "99999999999999999999d", "18446744073709551615d"] {
            assert!(Flags::try_parse_from(["clayd", "--session-ttl", bad]).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn a_reachable_address_needs_create_keys_or_open() {
        let config = |args: &[&str]| Flags::try_parse_from(args.iter().copied()).unwrap().config();
        let e = config(&["clayd", "--addr", "0.0.0.0:50051"]).unwrap_err().to_string();
        assert!(e.contains("--create-tokens") && e.contains("--open") && e.contains("0.0.0.0:50051"), "{e}");
        assert!(config(&["clayd", "--addr", "0.0.0.0:50051", "--open"]).is_ok());
        let keyed = config(&["clayd", "--addr", "[::]:50051", "--create-tokens", "/k"]).unwrap();
        assert_eq!(keyed.security.create_keys.as_deref(), Some(std::path::Path::new("/k")));
        assert!(config(&["clayd", "--addr", "[::1]:50051"]).is_ok(), "loopback stays open");
    }

    #[test]
    fn tls_and_quota_flags_land_in_the_security_config() {
        let flags = Flags::try_parse_from([
            "clayd",
            "--tls-cert",
            "c.pem",
            "--tls-key",
            "k.pem",
            "--tls-client-ca",
            "ca.pem",
            "--quota-sessions",
            "5",
            "--quota-creates-per-minute",
            "60",
        ])
        .unwrap();
        let c = flags.config().unwrap();
        let tls = c.security.tls.unwrap();
        assert_eq!(
            (tls.cert.to_str(), tls.client_ca.as_deref().and_then(|p| p.to_str())),
            (Some("c.pem"), Some("ca.pem"))
        );
        assert_eq!((c.security.quotas.sessions, c.security.quotas.creates_per_minute), (5, 60));
        assert!(Flags::try_parse_from(["clayd", "--tls-cert", "c.pem"]).is_err(), "a certificate needs its key");
        assert!(matches!(
            Flags::try_parse_from(["clayd", "hash-token", "alice"]).unwrap().command,
            Some(Command::HashToken { name }) if name == "alice"
        ));
    }
}
