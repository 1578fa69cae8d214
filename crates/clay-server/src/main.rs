//! `clayd`: serves clay sessions over gRPC. Configuration by flags or
//! environment; graceful shutdown on SIGINT and SIGTERM.

use std::net::SocketAddr;
use std::time::Duration;

use anyhow::Context;
use clap::Parser;
use clay_server::{Limits, ServerConfig, serve};

#[derive(Parser)]
#[command(name = "clayd", version, about = "gRPC server of virtual-clay sessions on the pipelined Margolus engine")]
struct Args {
    /// Address to serve gRPC (and gRPC-web) on.
    #[arg(long, env = "CLAYD_ADDR", default_value = "127.0.0.1:50051")]
    addr: SocketAddr,
    /// Address for Prometheus metrics over HTTP (`/metrics`); off if unset.
    #[arg(long, env = "CLAYD_METRICS_ADDR")]
    metrics_addr: Option<SocketAddr>,
    /// Sessions the server holds at once.
    #[arg(long, env = "CLAYD_MAX_SESSIONS", default_value_t = Limits::default().max_sessions)]
    max_sessions: usize,
    /// Lattice cells one session may have.
    #[arg(long, env = "CLAYD_MAX_CELLS_PER_SESSION", default_value_t = Limits::default().max_cells_per_session)]
    max_cells_per_session: usize,
    /// Lattice cells of all sessions together.
    #[arg(long, env = "CLAYD_MAX_CELLS_TOTAL", default_value_t = Limits::default().max_cells_total)]
    max_cells_total: usize,
    /// Worker threads one session may ask for.
    #[arg(long, env = "CLAYD_MAX_THREADS_PER_SESSION", default_value_t = Limits::default().max_threads_per_session)]
    max_threads_per_session: usize,
    /// Concurrent Watch streams per session.
    #[arg(long, env = "CLAYD_MAX_VIEWERS_PER_SESSION", default_value_t = Limits::default().max_viewers_per_session)]
    max_viewers_per_session: u64,
    /// Largest gRPC message either way (state uploads, exports).
    #[arg(long, env = "CLAYD_MAX_MESSAGE_BYTES", default_value_t = ServerConfig::default().max_message_bytes)]
    max_message_bytes: usize,
    /// Seconds that streams get to end after SIGINT/SIGTERM.
    #[arg(long, env = "CLAYD_DRAIN_SECONDS", default_value_t = 10)]
    drain_seconds: u64,
    /// Commands one ApplyStrokes batch may carry.
    #[arg(long, env = "CLAYD_MAX_COMMANDS_PER_BATCH", default_value_t = Limits::default().max_commands_per_batch)]
    max_commands_per_batch: usize,
    /// Points one stroke (MoveTool) path may have.
    #[arg(long, env = "CLAYD_MAX_PATH_POINTS", default_value_t = Limits::default().max_path_points)]
    max_path_points: usize,
    /// Steps one run of a session may take (after creation or an
    /// operation) before it rests as capped (SPEC §8).
    #[arg(long, env = "CLAYD_MAX_RUN_STEPS", default_value_t = Limits::default().max_run_steps, value_parser = clap::value_parser!(u64).range(2..))]
    max_run_steps: u64,
    /// Operations a session keeps in memory; older ones are folded into a
    /// base state (replay stays exact).
    #[arg(long, env = "CLAYD_MAX_HISTORY", default_value_t = Limits::default().max_history)]
    max_history: usize,
    /// Commands a stroke stream reads ahead of its session.
    #[arg(long, env = "CLAYD_STROKE_READ_AHEAD", default_value_t = Limits::default().stroke_read_ahead)]
    stroke_read_ahead: usize,
    /// HTTP/2 flow-control window per stream, in bytes.
    #[arg(long, env = "CLAYD_STREAM_WINDOW", default_value_t = ServerConfig::default().stream_window)]
    stream_window: u32,
    /// HTTP/2 flow-control window per connection, in bytes.
    #[arg(long, env = "CLAYD_CONNECTION_WINDOW", default_value_t = ServerConfig::default().connection_window)]
    connection_window: u32,
    /// A token that may list every session; without it, ListSessions shows
    /// the sessions whose tokens the caller presents.
    #[arg(long, env = "CLAYD_ADMIN_TOKEN", hide_env_values = true)]
    admin_token: Option<String>,
    /// An origin whose pages may call clayd with gRPC-web (CORS); repeat
    /// or comma-separate; `*` allows any. Default: same-origin only.
    #[arg(long = "cors-allow-origin", env = "CLAYD_CORS_ALLOW_ORIGINS", value_delimiter = ',')]
    cors_allow_origins: Vec<String>,
    /// Where sessions are kept (operation log, snapshots), so that they
    /// survive a restart; an Ack is sent only once its operation is
    /// durably committed.
    #[arg(long, env = "CLAYD_DATA_DIR", default_value = "clayd-data", conflicts_with = "ephemeral")]
    data_dir: std::path::PathBuf,
    /// Keep sessions in memory only: a restart loses them.
    #[arg(long, env = "CLAYD_EPHEMERAL")]
    ephemeral: bool,
    /// A snapshot of a session every this many operations (bounds the log
    /// that recovery replays).
    #[arg(long, env = "CLAYD_SNAPSHOT_EVERY", default_value_t = ServerConfig::default().snapshot_every, value_parser = clap::value_parser!(u64).range(1..))]
    snapshot_every: u64,
    /// Keep sessions in NATS JetStream (`nats://HOST:PORT`, several
    /// comma-separated) instead of `--data-dir`, shared with other replicas:
    /// any replica can take a session over when its holder dies or drains.
    #[arg(long, env = "CLAYD_STORE")]
    store: Option<String>,
    /// The address other replicas send clients to (`x-clay-holder`) while
    /// this one holds a session (default: `--addr` as bound).
    #[arg(long, env = "CLAYD_ADVERTISE_ADDR")]
    advertise_addr: Option<String>,
    /// With `--store`: how long a replica's hold on a session lasts without
    /// renewal, in milliseconds (a dead replica's sessions move after this).
    #[arg(long, env = "CLAYD_LEASE_MS", default_value_t = 3000, value_parser = clap::value_parser!(u64).range(400..))]
    lease_ms: u64,
    /// With `--store`: replicas of the JetStream stream and buckets that
    /// clayd creates (3 on a 3-node NATS cluster).
    #[arg(long, env = "CLAYD_STORE_REPLICAS", default_value_t = 1)]
    store_replicas: usize,
    /// Test hook: honour the `x-clay-fault` header on CreateSession.
    #[arg(long, env = "CLAYD_FAULT_INJECTION", hide = true)]
    fault_injection: bool,
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
}

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::try_from_env("CLAYD_LOG").unwrap_or_else(|_| "info".into()))
        .init();
    let args = Args::parse();
    if let Some(addr) = args.metrics_addr {
        metrics_exporter_prometheus::PrometheusBuilder::new()
            .with_http_listener(addr)
            .install()
            .with_context(|| format!("starting the metrics listener on {addr}"))?;
        tracing::info!(%addr, "metrics on /metrics");
    }
    let listener = tokio::net::TcpListener::bind(args.addr).await.with_context(|| format!("binding {}", args.addr))?;
    tracing::info!("viewer at http://{}/", listener.local_addr().unwrap_or(args.addr));
    let config = ServerConfig {
        limits: Limits {
            max_sessions: args.max_sessions,
            max_cells_per_session: args.max_cells_per_session,
            max_cells_total: args.max_cells_total,
            max_threads_per_session: args.max_threads_per_session,
            max_viewers_per_session: args.max_viewers_per_session,
            max_commands_per_batch: args.max_commands_per_batch,
            max_path_points: args.max_path_points,
            max_run_steps: args.max_run_steps,
            max_history: args.max_history,
            stroke_read_ahead: args.stroke_read_ahead,
        },
        max_message_bytes: args.max_message_bytes,
        drain_timeout: Duration::from_secs(args.drain_seconds),
        admin_token: args.admin_token,
        cors_origins: args.cors_allow_origins,
        stream_window: args.stream_window,
        connection_window: args.connection_window,
        fault_injection: args.fault_injection,
        data_dir: (!args.ephemeral && args.store.is_none()).then_some(args.data_dir),
        snapshot_every: args.snapshot_every,
        jetstream: match args.store {
            Some(url) if url.starts_with("nats://") || url.starts_with("tls://") => {
                Some(clay_server::jetstream::JetStreamConfig {
                    url,
                    advertise: args.advertise_addr.unwrap_or_default(),
                    lease_ttl: Duration::from_millis(args.lease_ms),
                    replicas: args.store_replicas,
                    ack_timeout: Duration::from_secs(2),
                })
            }
            Some(other) => anyhow::bail!("`--store {other}`: expected nats://HOST:PORT"),
            None => None,
        },
    };
    Ok(serve(listener, config, shutdown_signal()).await?)
}
