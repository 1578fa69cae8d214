//! The server's configuration: one tree, validated once (by
//! `crate::flags` for `clayd`, or built in code by a test), passed down by
//! reference — each part to the layer that uses it, nothing copied.
//!
//! Every default is written once, here, in the `Default` impls; the flags'
//! defaults are read from them. The automaton's own defaults (SPEC's 100 000
//! steps) come from `clay_core`.

use std::path::PathBuf;
use std::time::Duration;

/// Everything `serve` needs to know.
#[derive(Clone, Debug, Default)]
pub struct ServerConfig {
    /// What one client may ask for: admission and request sizes.
    pub limits: Limits,
    /// How each session runs.
    pub session: SessionConfig,
    /// The gRPC connection: message sizes, windows, CORS, drain.
    pub transport: TransportConfig,
    /// Where sessions are kept.
    pub storage: Storage,
    /// When sessions leave memory and when they expire.
    pub lifecycle: LifecycleConfig,
    /// A token that may list every session (`ListSessions`).
    pub admin_token: Option<String>,
    /// TLS, create keys, quotas: what stands between clayd and clients it
    /// does not know (docs/SECURITY.md).
    pub security: SecurityConfig,
    /// Honour the `x-clay-fault` test header (never in production).
    pub fault_injection: bool,
}

/// Every limit the server enforces on what clients ask; all configurable
/// (`clayd --help`).
#[derive(Clone, Debug)]
pub struct Limits {
    /// Sessions resident (in memory) at once; past it, the least recently
    /// used resting one hibernates to make room.
    pub max_sessions: usize,
    /// Sessions stored, resident or hibernated (with a store; without one
    /// every session is resident and `max_sessions` bounds them).
    pub max_stored_sessions: usize,
    pub max_cells_per_session: usize,
    pub max_cells_total: usize,
    /// Bytes the resident sessions may hold together (their lattices,
    /// histories, frames and fixed part: `admission::resident_estimate`,
    /// then what each measures); past it, the least recently used resting
    /// ones hibernate (0: half of the machine's memory).
    pub max_resident_bytes: usize,
    pub max_threads_per_session: usize,
    pub max_viewers_per_session: u64,
    pub max_commands_per_batch: usize,
    pub max_path_points: usize,
    /// Commands a stroke stream reads ahead of the session.
    pub stroke_read_ahead: usize,
}

impl Limits {
    /// `max_resident_bytes`, with 0 read as half of the machine's memory
    /// (`/proc/meminfo`; 8 GiB where it cannot be read).
    pub fn max_resident_bytes(&self) -> usize {
        match self.max_resident_bytes {
            0 => memory_bytes().map_or(8 << 30, |m| m / 2),
            n => n,
        }
    }
}

/// The machine's memory (`MemTotal`).
fn memory_bytes() -> Option<usize> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    let kib: usize = info.lines().find(|l| l.starts_with("MemTotal:"))?.split_whitespace().nth(1)?.parse().ok()?;
    kib.checked_mul(1024)
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_sessions: 64,
            max_stored_sessions: 100_000,
            max_cells_per_session: 1 << 25,
            max_cells_total: 1 << 27,
            max_resident_bytes: 0,
            max_threads_per_session: 16,
            max_viewers_per_session: 32,
            max_commands_per_batch: 4096,
            max_path_points: 4096,
            stroke_read_ahead: 1024,
        }
    }
}

/// How a session runs (SPEC §8) and is kept.
#[derive(Clone, Debug)]
pub struct SessionConfig {
    /// Steps one run may take (after creation or an operation) before the
    /// session rests as capped; at least 2.
    pub max_run_steps: u64,
    /// Operations kept in the in-memory history; older ones fold into the
    /// base state.
    pub max_history: usize,
    /// What those operations may weigh in memory
    /// (`clay_core::history::entry_bytes`: a stroke's path counts); the
    /// older ones fold into the base past it, as past `max_history`.
    pub max_history_bytes: usize,
    /// A snapshot every this many operations (bounds recovery's replay).
    pub snapshot_every: u64,
    /// The server-wide engine workers: threads lent to the sessions' runs,
    /// p of them to a chunk of a session with `threads` = p, for its length
    /// (0: one per core). Started as runs need them, ended after
    /// `clay_engine::pool::KEEP_ALIVE` without work.
    pub worker_threads: usize,
    /// Sessions in a busy phase at once (each takes as many turns as its
    /// engine's threads, for at most `BUSY_BUDGET`), queued fairly past it
    /// (0: 32 per core).
    pub busy_sessions: usize,
}

impl SessionConfig {
    /// `worker_threads`, with 0 read as one per core.
    pub fn worker_threads(&self) -> usize {
        match self.worker_threads {
            0 => cores(),
            n => n,
        }
    }

    /// `busy_sessions`, with 0 read as 32 per core: a busy phase also
    /// waits (for a commit, a token), and with one turn per core 32
    /// durable sessions lost a third of their strokes/s to the queue
    /// (docs/BENCHMARKS.md, "Issue 20").
    pub fn busy_sessions(&self) -> usize {
        match self.busy_sessions {
            0 => 32 * cores(),
            n => n,
        }
    }
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

impl Default for SessionConfig {
    fn default() -> SessionConfig {
        SessionConfig {
            max_run_steps: clay_core::defaults::MAX_STEPS,
            max_history: 1 << 16,
            max_history_bytes: 64 << 20,
            snapshot_every: 1000,
            worker_threads: 0,
            busy_sessions: 0,
        }
    }
}

/// The gRPC (and gRPC-web) connection.
/// The smallest `max_message_bytes`: a frame's widest header (every tool
/// a scene may hold, about 11 KB) and a row of a viewer's grid must fit.
pub const MIN_MESSAGE_BYTES: usize = 64 << 10;

#[derive(Clone, Debug)]
pub struct TransportConfig {
    /// Largest message in either direction (state uploads; frames and
    /// export chunks are cut to fit).
    pub max_message_bytes: usize,
    /// How long streams get to end after a shutdown signal.
    pub drain_timeout: Duration,
    /// Origins whose pages may call the service with gRPC-web (CORS);
    /// empty: same-origin only. `*` allows any.
    pub cors_origins: Vec<String>,
    /// HTTP/2 flow-control windows, per stream and per connection. A
    /// stream window small against the connection's keeps a stroke stream
    /// whose session lags from queuing more small DATA frames than h2's
    /// flood budget (half the connection window) allows.
    pub stream_window: u32,
    pub connection_window: u32,
    /// A plaintext port serving only `grpc.health.v1.Health` (kubelet's
    /// gRPC probes cannot speak TLS).
    pub health_addr: Option<std::net::SocketAddr>,
    /// Where `/metrics` is served, and what it serves.
    pub metrics: Option<MetricsEndpoint>,
}

/// The metrics endpoint: its address and the exposition it serves (the
/// installed recorder's, in `clayd`).
#[derive(Clone)]
pub struct MetricsEndpoint {
    pub addr: std::net::SocketAddr,
    pub render: std::sync::Arc<dyn Fn() -> String + Send + Sync>,
}

impl std::fmt::Debug for MetricsEndpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MetricsEndpoint").field("addr", &self.addr).finish_non_exhaustive()
    }
}

impl Default for TransportConfig {
    fn default() -> TransportConfig {
        TransportConfig {
            max_message_bytes: 64 << 20,
            drain_timeout: Duration::from_secs(10),
            cors_origins: Vec::new(),
            stream_window: 256 << 10,
            connection_window: 8 << 20,
            health_addr: None,
            metrics: None,
        }
    }
}

/// When sessions leave memory (hibernate: the store keeps them, the next
/// call brings them back) and when they expire (deleted from the store).
/// Both need a store; in memory only, sessions live until deleted.
#[derive(Clone, Debug)]
pub struct LifecycleConfig {
    /// A resting session with no call and no open stream for this long
    /// hibernates (zero: never).
    pub idle: Duration,
    /// A stored session nobody called for this long is deleted (zero:
    /// never).
    pub ttl: Duration,
    /// How often the sweep looks (a manual clock's move wakes it at once).
    pub sweep_every: Duration,
    /// What `idle`, `ttl` and `last_used` are measured by.
    pub clock: crate::clock::Clock,
}

impl Default for LifecycleConfig {
    fn default() -> LifecycleConfig {
        LifecycleConfig {
            idle: Duration::from_secs(300),
            ttl: Duration::from_secs(30 * 24 * 3600),
            sweep_every: Duration::from_secs(1),
            clock: crate::clock::Clock::system(),
        }
    }
}

/// Where sessions are kept.
#[derive(Clone, Debug, Default)]
pub enum Storage {
    /// In memory only: a restart loses them.
    #[default]
    Memory,
    /// The embedded store in this directory.
    Dir(PathBuf),
    /// NATS JetStream, shared with other replicas.
    JetStream(JetStreamConfig),
}

/// TLS, who may create sessions, and how much each creator may hold and do.
#[derive(Clone, Debug)]
pub struct SecurityConfig {
    /// TLS on the service's port (`None`: plaintext).
    pub tls: Option<TlsFiles>,
    /// The metrics endpoint serves with the same TLS.
    pub metrics_tls: bool,
    /// The create keys' file (`--create-tokens`): when set, creating and
    /// forking need a key it names.
    pub create_keys: Option<PathBuf>,
    /// Per creator.
    pub quotas: QuotaConfig,
    /// How often the certificate, key, CA and create-key files are checked
    /// for a change (SIGHUP reloads at once).
    pub reload_every: Duration,
}

impl Default for SecurityConfig {
    fn default() -> SecurityConfig {
        SecurityConfig {
            tls: None,
            metrics_tls: false,
            create_keys: None,
            quotas: QuotaConfig::default(),
            reload_every: Duration::from_secs(2),
        }
    }
}

/// Where the server's certificate, key and (for mTLS) client CA are.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TlsFiles {
    /// The certificate chain, leaf first (PEM).
    pub cert: PathBuf,
    /// Its private key (PEM: PKCS#8, PKCS#1 or SEC1).
    pub key: PathBuf,
    /// When set, clients must present a certificate this CA signed.
    pub client_ca: Option<PathBuf>,
}

/// Each quota, per creator (who created the session: the create key's
/// name, else the client certificate's subject, else the peer's address);
/// 0 turns it off.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct QuotaConfig {
    /// Sessions held at once.
    pub sessions: usize,
    /// Lattice cells of the sessions held.
    pub cells: usize,
    /// Sessions created (and forked) per minute; bursts of as many.
    pub creates_per_minute: u32,
    /// Commands (tool commands, undo, redo) per second; bursts of as many.
    pub commands_per_second: u32,
}

/// How to reach and lay out the JetStream store.
#[derive(Clone, Debug)]
pub struct JetStreamConfig {
    /// `nats://HOST:PORT` (several separated by commas).
    pub url: String,
    /// Where this replica serves: what the holder metadata names (empty:
    /// the listener's address).
    pub advertise: String,
    /// A lease lives this long without renewal.
    pub lease_ttl: Duration,
    /// Replicas of the stream and buckets (1 for a single NATS server).
    pub replicas: usize,
    /// How long one publish waits for JetStream's acknowledgement.
    pub ack_timeout: Duration,
    /// TLS to NATS: the CA that signed its certificate, and this client's
    /// certificate and key if NATS asks for one.
    pub ca: Option<PathBuf>,
    pub client_cert: Option<(PathBuf, PathBuf)>,
    /// How clayd authenticates to NATS.
    pub auth: NatsAuth,
}

/// NATS credentials; secrets come from files or the environment, never
/// from the command line.
#[derive(Clone, Default)]
pub enum NatsAuth {
    #[default]
    None,
    /// A `.creds` file (a user JWT and its nkey seed).
    CredsFile(PathBuf),
    /// A file holding an nkey seed (`SU…`).
    NkeyFile(PathBuf),
    /// A user and password.
    UserPassword { user: String, password: String },
}

impl std::fmt::Debug for NatsAuth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NatsAuth::None => f.write_str("None"),
            NatsAuth::CredsFile(p) => f.debug_tuple("CredsFile").field(p).finish(),
            NatsAuth::NkeyFile(p) => f.debug_tuple("NkeyFile").field(p).finish(),
            // Never the password, not even in a debug print.
            NatsAuth::UserPassword { user, .. } => write!(f, "UserPassword {{ user: {user:?}, password: <hidden> }}"),
        }
    }
}

impl JetStreamConfig {
    /// The store at `url`, with every other setting at its default.
    pub fn new(url: impl Into<String>) -> JetStreamConfig {
        JetStreamConfig {
            url: url.into(),
            advertise: String::new(),
            lease_ttl: Duration::from_secs(3),
            replicas: 1,
            ack_timeout: Duration::from_secs(2),
            ca: None,
            client_cert: None,
            auth: NatsAuth::None,
        }
    }
}
