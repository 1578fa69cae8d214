//! Assembling and running the gRPC server: the clay service, standard health
//! and reflection, gRPC-web, graceful drain.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use clay_proto::v1::clay_server::ClayServer;
use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio_stream::wrappers::TcpListenerStream;

use crate::error::oversize_as_resource_exhausted;
use crate::jetstream::JetStreamStore;
use crate::ownership::Replicas;
use crate::service::{ClayService, Limits, ServiceOptions};
use crate::store::Store;

#[derive(Clone, Debug)]
pub struct ServerConfig {
    pub limits: Limits,
    /// Largest message in either direction (state uploads; frames and
    /// export chunks are cut to fit).
    pub max_message_bytes: usize,
    /// How long streams get to end after a shutdown signal.
    pub drain_timeout: Duration,
    /// A token that may list every session (`ListSessions`).
    pub admin_token: Option<String>,
    /// Origins whose pages may call the service with gRPC-web (CORS);
    /// empty: same-origin only. `*` allows any.
    pub cors_origins: Vec<String>,
    /// HTTP/2 flow-control windows, per stream and per connection. A
    /// stream window small against the connection's keeps a stroke stream
    /// whose session lags from queuing more small DATA frames than h2's
    /// flood budget (half the connection window) allows.
    pub stream_window: u32,
    pub connection_window: u32,
    /// Honour the `x-clay-fault` test header (never in production).
    pub fault_injection: bool,
    /// Where sessions are kept; `None` keeps them in memory only.
    pub data_dir: Option<std::path::PathBuf>,
    /// A snapshot every this many operations of a session.
    pub snapshot_every: u64,
    /// Keep sessions in NATS JetStream instead (`--store nats://…`), shared
    /// with other replicas; `data_dir` is then unused. An empty
    /// `advertise` is the listener's address.
    pub jetstream: Option<crate::jetstream::JetStreamConfig>,
}

impl Default for ServerConfig {
    fn default() -> ServerConfig {
        ServerConfig {
            limits: Limits::default(),
            max_message_bytes: 64 << 20,
            drain_timeout: Duration::from_secs(10),
            admin_token: None,
            cors_origins: Vec::new(),
            stream_window: 256 << 10,
            connection_window: 8 << 20,
            fault_injection: false,
            data_dir: None,
            snapshot_every: 1000,
            jetstream: None,
        }
    }
}

/// Why the server could not start or stopped abnormally.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("`--cors-allow-origin`: {0}")]
    Cors(#[from] http::header::InvalidHeaderValue),
    #[error("reflection: {0}")]
    Reflection(#[from] tonic_reflection::server::Error),
    #[error(transparent)]
    Store(#[from] crate::store::StoreError),
    #[error("recovering the stored sessions: {0}")]
    Recovery(#[from] crate::error::ServiceError),
    #[error("the listener: {0}")]
    Io(#[from] std::io::Error),
    #[error("serving: {0}")]
    Transport(#[from] tonic::transport::Error),
    #[error("a server task failed: {0}")]
    Task(#[from] tokio::task::JoinError),
}

fn cors(origins: &[String]) -> Result<tower_http::cors::CorsLayer, ServeError> {
    use tower_http::cors::{AllowOrigin, CorsLayer};
    let origin = if origins.is_empty() {
        // Same-origin only: no cross-origin grants at all.
        AllowOrigin::list(Vec::<http::HeaderValue>::new())
    } else if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(origins.iter().map(|o| o.parse()).collect::<Result<Vec<http::HeaderValue>, _>>()?)
    };
    Ok(CorsLayer::new()
        .allow_origin(origin)
        .allow_methods([http::Method::POST, http::Method::OPTIONS])
        .allow_headers([
            http::header::AUTHORIZATION,
            http::header::CONTENT_TYPE,
            http::HeaderName::from_static("x-grpc-web"),
            http::HeaderName::from_static("x-user-agent"),
            http::HeaderName::from_static("grpc-timeout"),
        ])
        .expose_headers([
            http::HeaderName::from_static("grpc-status"),
            http::HeaderName::from_static("grpc-message"),
            http::HeaderName::from_static("grpc-status-details-bin"),
        ])
        .max_age(Duration::from_secs(600)))
}

type Stores = (Option<Arc<dyn Store>>, Option<Arc<Replicas>>);

/// The store `config` names: JetStream (shared by replicas), the embedded
/// one, or none.
async fn open_store(config: &ServerConfig, local: std::net::SocketAddr) -> Result<Stores, ServeError> {
    if let Some(js) = &config.jetstream {
        let mut js = js.clone();
        if js.advertise.is_empty() {
            js.advertise = local.to_string();
        }
        let store = Arc::new(tokio::task::spawn_blocking(move || JetStreamStore::connect(js)).await??);
        tracing::info!(url = %store.url(), holder = %store.leases().holder(), "sessions kept in JetStream");
        return Ok((Some(store.clone() as Arc<dyn Store>), Some(Arc::new(Replicas::new(store)))));
    }
    Ok(match &config.data_dir {
        Some(dir) => (Some(Arc::new(crate::store::RedbStore::open(dir)?) as Arc<dyn Store>), None),
        None => (None, None),
    })
}

/// Serves on `listener` until `shutdown` resolves, then drains: health goes
/// NOT_SERVING, new work is refused (UNAVAILABLE), streams are told to end,
/// and after at most `drain_timeout` the server stops and the sessions with it.
pub async fn serve(
    listener: TcpListener,
    config: ServerConfig,
    shutdown: impl Future<Output = ()> + Send,
) -> Result<(), ServeError> {
    let (health, health_service) = tonic_health::server::health_reporter();
    health.set_serving::<ClayServer<ClayService>>().await;
    // Both reflection versions: grpcurl speaks v1, many tools only v1alpha.
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(clay_proto::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_v1 = reflection().build_v1()?;
    let reflection_v1alpha = reflection().build_v1alpha()?;
    let (stop_streams, streams_stopped) = watch::channel(false);
    let (store, replicas) = open_store(&config, listener.local_addr()?).await?;
    let options = ServiceOptions {
        limits: config.limits.clone(),
        max_message_bytes: config.max_message_bytes,
        admin_token: config.admin_token.clone(),
        fault_injection: config.fault_injection,
        store,
        replicas: replicas.clone(),
        snapshot_every: config.snapshot_every,
    };
    let service = ClayService::new(options, streams_stopped);
    let recovered = {
        let s = service.clone();
        tokio::task::spawn_blocking(move || s.recover()).await??
    };
    if recovered > 0 {
        tracing::info!(recovered, "sessions back from the store");
    }
    // Sessions whose leases were lost stop here, whether or not a call
    // comes for them.
    let sweeper = replicas.clone().map(|r| {
        let (service, every) = (service.clone(), r.store().leases().ttl() / 2);
        tokio::spawn(async move {
            loop {
                tokio::time::sleep(every).await;
                let (r, service) = (r.clone(), service.clone());
                let _ = tokio::task::spawn_blocking(move || r.sweep(&service)).await;
            }
        })
    });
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
        .initial_stream_window_size(config.stream_window)
        .initial_connection_window_size(config.connection_window)
        .accept_http1(true)
        .layer(tower::util::MapResponseLayer::new(oversize_as_resource_exhausted))
        .layer(cors(&config.cors_origins)?)
        // The browser viewer's page (GETs), before gRPC-web turns HTTP/1.1 GETs away.
        .layer(crate::web::PageLayer)
        .layer(tonic_web::GrpcWebLayer::new())
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .add_service(clay)
        .serve_with_incoming_shutdown(TcpListenerStream::new(listener), graceful);
    tokio::select! {
        r = server => r?,
        _ = forced_rx => tracing::warn!("drain timeout reached; closing remaining streams"),
    }
    if let Some(s) = sweeper {
        s.abort();
    }
    tokio::task::spawn_blocking(move || {
        service.stop_all();
        // Every session has stopped: hand them over at once rather than
        // when their leases run out.
        if let Some(r) = replicas {
            r.store().release_all();
        }
    })
    .await?;
    tracing::info!("clayd stopped");
    Ok(())
}
