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
    #[arg(long, env = "CLAYD_MAX_SESSIONS", default_value_t = 64)]
    max_sessions: usize,
    /// Lattice cells one session may have.
    #[arg(long, env = "CLAYD_MAX_CELLS_PER_SESSION", default_value_t = 1 << 25)]
    max_cells_per_session: usize,
    /// Lattice cells of all sessions together.
    #[arg(long, env = "CLAYD_MAX_CELLS_TOTAL", default_value_t = 1 << 27)]
    max_cells_total: usize,
    /// Worker threads one session may ask for.
    #[arg(long, env = "CLAYD_MAX_THREADS_PER_SESSION", default_value_t = 16)]
    max_threads_per_session: usize,
    /// Concurrent Watch streams per session.
    #[arg(long, env = "CLAYD_MAX_VIEWERS_PER_SESSION", default_value_t = 32)]
    max_viewers_per_session: u64,
    /// Largest gRPC message either way (state uploads, exports).
    #[arg(long, env = "CLAYD_MAX_MESSAGE_BYTES", default_value_t = 64 << 20)]
    max_message_bytes: usize,
    /// Seconds that streams get to end after SIGINT/SIGTERM.
    #[arg(long, env = "CLAYD_DRAIN_SECONDS", default_value_t = 10)]
    drain_seconds: u64,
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
    let config = ServerConfig {
        limits: Limits {
            max_sessions: args.max_sessions,
            max_cells_per_session: args.max_cells_per_session,
            max_cells_total: args.max_cells_total,
            max_threads_per_session: args.max_threads_per_session,
            max_viewers_per_session: args.max_viewers_per_session,
            ..Limits::default()
        },
        max_message_bytes: args.max_message_bytes,
        drain_timeout: Duration::from_secs(args.drain_seconds),
    };
    serve(listener, config, shutdown_signal()).await
}
