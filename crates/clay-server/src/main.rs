//! `clayd`: serves clay sessions over gRPC. Configuration by flags or
//! environment; graceful shutdown on SIGINT and SIGTERM.

use std::io::Read;
use std::sync::Arc;

use anyhow::Context;
use clap::Parser;
use clay_server::config::MetricsEndpoint;
use clay_server::flags::{Command, Flags};
use clay_server::{create_keys, serve};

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

fn main() -> anyhow::Result<()> {
    // Sessions' busy phases run on the blocking pool: a thread left idle
    // goes after a second, so that a server at rest holds a fixed few.
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_keep_alive(std::time::Duration::from_secs(1))
        .build()?
        .block_on(run())
}

async fn run() -> anyhow::Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::try_from_env("CLAYD_LOG").unwrap_or_else(|_| "info".into()))
        // Colours on a terminal only: a log file or a pipe gets plain text.
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stdout()))
        .init();
    let flags = Flags::parse();
    if let Some(Command::HashToken { name }) = &flags.command {
        return hash_token(name);
    }
    let mut config = flags.config()?;
    if let Some(addr) = flags.metrics_addr {
        let handle = metrics_exporter_prometheus::PrometheusBuilder::new()
            .install_recorder()
            .context("installing the metrics recorder")?;
        config.transport.metrics = Some(MetricsEndpoint { addr, render: Arc::new(move || handle.render()) });
    }
    let listener =
        tokio::net::TcpListener::bind(flags.addr).await.with_context(|| format!("binding {}", flags.addr))?;
    let scheme = if config.security.tls.is_some() { "https" } else { "http" };
    tracing::info!("viewer at {scheme}://{}/", listener.local_addr().unwrap_or(flags.addr));
    Ok(serve(listener, config, shutdown_signal()).await?)
}

/// `clayd hash-token NAME`: the key from stdin (one line; a trailing
/// newline is not part of it), its file line on stdout.
fn hash_token(name: &str) -> anyhow::Result<()> {
    anyhow::ensure!(
        create_keys::valid_name(name),
        "`{name}`: a key's name is 1–{} of A–Z a–z 0–9 . _ -",
        create_keys::MAX_NAME
    );
    let mut key = String::new();
    std::io::stdin().read_to_string(&mut key).context("reading the key from stdin")?;
    let key = key.trim_end_matches(['\r', '\n']);
    anyhow::ensure!(
        !key.is_empty(),
        "no key on stdin (give it one line, e.g. `openssl rand -hex 32 | tee key | clayd hash-token {name}`)"
    );
    anyhow::ensure!(key.trim() == key, "the key on stdin starts or ends with spaces; clients send it trimmed");
    println!("{}", create_keys::line(name, key));
    Ok(())
}
