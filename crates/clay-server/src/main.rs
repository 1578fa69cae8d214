//! `clayd`: serves clay sessions over gRPC. Configuration by flags or
//! environment; graceful shutdown on SIGINT and SIGTERM.

use anyhow::Context;
use clap::Parser;
use clay_server::flags::Flags;
use clay_server::serve;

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
    let flags = Flags::parse();
    let config = flags.config()?;
    if let Some(addr) = flags.metrics_addr {
        metrics_exporter_prometheus::PrometheusBuilder::new()
            .with_http_listener(addr)
            .install()
            .with_context(|| format!("starting the metrics listener on {addr}"))?;
        tracing::info!(%addr, "metrics on /metrics");
    }
    let listener =
        tokio::net::TcpListener::bind(flags.addr).await.with_context(|| format!("binding {}", flags.addr))?;
    tracing::info!("viewer at http://{}/", listener.local_addr().unwrap_or(flags.addr));
    Ok(serve(listener, config, shutdown_signal()).await?)
}
