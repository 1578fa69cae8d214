//! Assembling and running the gRPC server: the clay service, standard health
//! and reflection, gRPC-web, graceful drain.

use std::future::Future;
use std::time::Duration;

use clay_proto::v1::clay_server::ClayServer;
use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio_stream::wrappers::TcpListenerStream;

use crate::service::{ClayService, Limits};

#[derive(Clone, Debug)]
pub struct ServerConfig {
    pub limits: Limits,
    /// Largest message in either direction (state uploads, exports).
    pub max_message_bytes: usize,
    /// How long streams get to end after a shutdown signal.
    pub drain_timeout: Duration,
}

impl Default for ServerConfig {
    fn default() -> ServerConfig {
        ServerConfig { limits: Limits::default(), max_message_bytes: 64 << 20, drain_timeout: Duration::from_secs(10) }
    }
}

/// Serves on `listener` until `shutdown` resolves, then drains: health goes
/// NOT_SERVING, new work is refused (UNAVAILABLE), streams are told to end,
/// and after at most `drain_timeout` the server stops and the sessions with it.
pub async fn serve(
    listener: TcpListener,
    config: ServerConfig,
    shutdown: impl Future<Output = ()> + Send,
) -> anyhow::Result<()> {
    let (health, health_service) = tonic_health::server::health_reporter();
    health.set_serving::<ClayServer<ClayService>>().await;
    let reflection = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(clay_proto::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .build_v1()?;
    let (stop_streams, streams_stopped) = watch::channel(false);
    let service = ClayService::new(config.limits.clone(), streams_stopped);
    let clay = ClayServer::new(service.clone())
        .max_decoding_message_size(config.max_message_bytes)
        .max_encoding_message_size(config.max_message_bytes);
    let addr = listener.local_addr()?;
    tracing::info!(%addr, "clayd serving");
    let drain = service.clone();
    let timeout = config.drain_timeout;
    let (forced_tx, forced_rx) = tokio::sync::oneshot::channel::<()>();
    let graceful = async move {
        shutdown.await;
        tracing::info!("shutdown requested: draining");
        health.set_not_serving::<ClayServer<ClayService>>().await;
        drain.drain();
        let _ = stop_streams.send(true);
        // Past the drain timeout, stop waiting for streams that will not end.
        tokio::spawn(async move {
            tokio::time::sleep(timeout).await;
            let _ = forced_tx.send(());
        });
    };
    let server = tonic::transport::Server::builder()
        // A span per RPC; each session's actor has its own span too.
        .trace_fn(|req: &tonic::codegen::http::Request<()>| tracing::info_span!("rpc", path = %req.uri().path()))
        .accept_http1(true)
        .layer(tonic_web::GrpcWebLayer::new())
        .add_service(health_service)
        .add_service(reflection)
        .add_service(clay)
        .serve_with_incoming_shutdown(TcpListenerStream::new(listener), graceful);
    tokio::select! {
        r = server => r?,
        _ = forced_rx => tracing::warn!("drain timeout reached; closing remaining streams"),
    }
    tokio::task::spawn_blocking(move || service.stop_all()).await?;
    tracing::info!("clayd stopped");
    Ok(())
}
