//! Assembling and running the gRPC server: the clay service, standard health
//! and reflection, gRPC-web, TLS and the files it reloads, the health and
//! metrics ports, graceful drain.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use clay_proto::v1::clay_server::ClayServer;
use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio_stream::wrappers::TcpListenerStream;

use crate::config::{ServerConfig, Storage};
use crate::create_keys::{CreateKeys, KeysError};
use crate::grpc::service::ClayService;
use crate::grpc::status::oversize_as_resource_exhausted;
use crate::quota::Rates;
use crate::registry::Registry;
use crate::replicas::Replicas;
use crate::store::Store;
use crate::store::jetstream::JetStreamStore;
use crate::store::redb::RedbStore;
use crate::tls::{ServerTls, TlsError};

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
    #[error(transparent)]
    Tls(#[from] TlsError),
    #[error(transparent)]
    CreateKeys(#[from] KeysError),
    #[error("the listener: {0}")]
    Io(#[from] std::io::Error),
    #[error("binding {what} {addr}: {source}")]
    Bind { what: &'static str, addr: std::net::SocketAddr, source: std::io::Error },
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
            // What a page on another origin needs to follow a holder and
            // to wait as a quota asks.
            http::HeaderName::from_static("grpc-retry-pushback-ms"),
            http::HeaderName::from_static("x-clay-holder"),
        ])
        .max_age(Duration::from_secs(600)))
}

type Stores = (Option<Arc<dyn Store>>, Option<Arc<Replicas>>);

/// The store `config` names: JetStream (shared by replicas), the embedded
/// one, or none.
async fn open_store(storage: &Storage, local: std::net::SocketAddr) -> Result<Stores, ServeError> {
    Ok(match storage {
        Storage::Memory => (None, None),
        Storage::Dir(dir) => (Some(Arc::new(RedbStore::open(dir)?) as Arc<dyn Store>), None),
        Storage::JetStream(js) => {
            let mut js = js.clone();
            if js.advertise.is_empty() {
                js.advertise = local.to_string();
            }
            let store = Arc::new(tokio::task::spawn_blocking(move || JetStreamStore::connect(js)).await??);
            tracing::info!(url = %store.url(), holder = %store.leases().holder(), "sessions kept in JetStream");
            (Some(store.clone() as Arc<dyn Store>), Some(Arc::new(Replicas::new(store))))
        }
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
    // Every file first: a bad one stops clayd before it serves anything.
    let security = config.security.clone();
    let tls = security.tls.clone().map(ServerTls::load).transpose()?.map(Arc::new);
    let create_keys = security.create_keys.as_deref().map(CreateKeys::load).transpose()?.map(Arc::new);
    if let Some(keys) = &create_keys {
        tracing::info!(file = %keys.path().display(), keys = keys.names().len(), "creating sessions needs a create key");
    }
    let (health, health_service) = tonic_health::server::health_reporter();
    // Not ready until the stored sessions are back: the health port
    // (`--health-addr`) answers during recovery, and a readiness probe
    // must not send traffic to a replica still replaying. The overall
    // status ("", what liveness probes ask) is SERVING throughout.
    health.set_not_serving::<ClayServer<ClayService>>().await;
    // Both reflection versions: grpcurl speaks v1, many tools only v1alpha.
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(clay_proto::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_v1 = reflection().build_v1()?;
    let reflection_v1alpha = reflection().build_v1alpha()?;
    let (stop_streams, streams_stopped) = watch::channel(false);
    let (store, replicas) = open_store(&config.storage, listener.local_addr()?).await?;
    let config = Arc::new(config);
    let registry = Arc::new(Registry::new(config.clone(), store, replicas.clone()));
    let service = ClayService::new(registry.clone(), create_keys.clone(), streams_stopped);
    let reloader = tokio::spawn(reload(tls.clone(), create_keys, service.rates().clone(), security.reload_every));
    let health_port = match config.transport.health_addr {
        Some(addr) => {
            let l = TcpListener::bind(addr).await.map_err(|source| ServeError::Bind {
                what: "--health-addr",
                addr,
                source,
            })?;
            tracing::info!(addr = %l.local_addr()?, "gRPC health (plaintext) serving");
            let health = tonic::transport::Server::builder()
                .add_service(health_service.clone())
                .serve_with_incoming(TcpListenerStream::new(l));
            Some(tokio::spawn(health))
        }
        None => None,
    };
    let metrics_port = match &config.transport.metrics {
        Some(m) => {
            let addr = m.addr;
            let l = TcpListener::bind(addr).await.map_err(|source| ServeError::Bind {
                what: "--metrics-addr",
                addr,
                source,
            })?;
            let metrics_tls = tls.clone().filter(|_| security.metrics_tls);
            let scheme = if metrics_tls.is_some() { "https" } else { "http" };
            tracing::info!("metrics on {scheme}://{}/metrics", l.local_addr()?);
            Some(tokio::spawn(crate::metrics_http::serve(l, Arc::new(m.clone()), metrics_tls)))
        }
        None => None,
    };
    let recovered = {
        let r = registry.clone();
        tokio::task::spawn_blocking(move || r.recover()).await??
    };
    if recovered > 0 {
        tracing::info!(recovered, "sessions back from the store");
    }
    // What expired while the server was down goes before it serves.
    if registry.has_store() {
        let r = registry.clone();
        tokio::task::spawn_blocking(move || r.sweep()).await?;
    }
    health.set_serving::<ClayServer<ClayService>>().await;
    // Sessions whose leases were lost stop here, whether or not a call
    // comes for them.
    let sweeper = replicas.clone().map(|r| {
        let (registry, every) = (registry.clone(), r.store().leases().ttl() / 2);
        tokio::spawn(async move {
            loop {
                tokio::time::sleep(every).await;
                let (r, registry) = (r.clone(), registry.clone());
                let _ = tokio::task::spawn_blocking(move || r.sweep(&*registry)).await;
            }
        })
    });
    // Idle sessions hibernate, abandoned ones expire (a store's only). It
    // is stopped, not aborted, at the end: a sweep under way finishes
    // first, so that nothing holds the store once `serve` returns.
    let (lifecycle_stop, mut lifecycle_stopped) = watch::channel(false);
    let lifecycle = registry.has_store().then(|| {
        let (registry, clock, every) = (registry.clone(), config.lifecycle.clock.clone(), config.lifecycle.sweep_every);
        tokio::spawn(async move {
            loop {
                tokio::select! {
                    () = clock.tick(every) => {}
                    _ = lifecycle_stopped.changed() => return,
                }
                let r = registry.clone();
                let _ = tokio::task::spawn_blocking(move || r.sweep()).await;
            }
        })
    });
    let transport = &config.transport;
    let clay = ClayServer::new(service)
        .max_decoding_message_size(transport.max_message_bytes)
        .max_encoding_message_size(transport.max_message_bytes);
    let addr = listener.local_addr()?;
    tracing::info!(%addr, tls = tls.is_some(), mtls = tls.as_ref().is_some_and(|t| t.requires_client_certs()), "clayd serving");
    let drain = registry.clone();
    let timeout = transport.drain_timeout;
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
    let router = tonic::transport::Server::builder()
        // A span per RPC; each session's actor has its own span too.
        .trace_fn(|req: &tonic::codegen::http::Request<()>| tracing::info_span!("rpc", path = %req.uri().path()))
        .initial_stream_window_size(transport.stream_window)
        .initial_connection_window_size(transport.connection_window)
        .accept_http1(true)
        .layer(tower::util::MapResponseLayer::new(oversize_as_resource_exhausted))
        .layer(cors(&transport.cors_origins)?)
        // The browser viewer's page (GETs), before gRPC-web turns HTTP/1.1 GETs away.
        .layer(crate::web::PageLayer)
        .layer(tonic_web::GrpcWebLayer::new())
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .add_service(clay);
    let server = async move {
        match tls {
            Some(tls) => router.serve_with_incoming_shutdown(crate::tls::incoming(listener, tls), graceful).await,
            None => {
                // Nagle off, as for TLS connections (`tls::incoming`): an
                // ack is one small write, and Nagle held it back behind the
                // client's delayed ACK (p99 of 32 sessions × 4 viewers on
                // loopback: 24–30 ms with it, 6–7 ms without).
                let incoming = tokio_stream::StreamExt::map(TcpListenerStream::new(listener), |s| {
                    if let Ok(s) = &s {
                        let _ = s.set_nodelay(true);
                    }
                    s
                });
                router.serve_with_incoming_shutdown(incoming, graceful).await
            }
        }
    };
    tokio::select! {
        r = server => r?,
        _ = forced_rx => tracing::warn!("drain timeout reached; closing remaining streams"),
    }
    let _ = lifecycle_stop.send(true);
    if let Some(t) = lifecycle {
        let _ = t.await;
    }
    let tasks = [
        sweeper.map(|t| t.abort_handle()),
        health_port.map(|t| t.abort_handle()),
        metrics_port.map(|t| t.abort_handle()),
    ];
    for task in tasks.into_iter().flatten() {
        task.abort();
    }
    reloader.abort();
    tokio::task::spawn_blocking(move || {
        registry.stop_all();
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

/// Reads the certificate, key, client CA and create-key files again on
/// SIGHUP, and whenever `every` finds them changed. A file that cannot be
/// used keeps what is in force, and says why (once per distinct error,
/// not every poll). Also forgets the rate state of creators long idle.
async fn reload(tls: Option<Arc<ServerTls>>, keys: Option<Arc<CreateKeys>>, rates: Arc<Rates>, every: Duration) {
    #[cfg(unix)]
    let mut hangup = if tls.is_some() || keys.is_some() {
        tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup()).ok()
    } else {
        None
    };
    let (mut tls_error, mut keys_error) = (None::<String>, None::<String>);
    loop {
        #[cfg(unix)]
        let asked = tokio::select! {
            _ = tokio::time::sleep(every) => false,
            Some(()) = async { match hangup.as_mut() { Some(h) => h.recv().await, None => std::future::pending().await } } => true,
        };
        #[cfg(not(unix))]
        let asked = {
            tokio::time::sleep(every).await;
            false
        };
        if asked {
            tracing::info!("SIGHUP: reading the TLS and create-key files again");
        }
        rates.forget_idle();
        if let Some(tls) = &tls {
            reload_one(tls, ServerTls::reload, &mut tls_error, asked, "keeping the TLS certificate in use", |t| {
                tracing::info!(cert = %t.files().cert.display(), "TLS certificate reloaded: new connections get it")
            })
            .await;
        }
        if let Some(keys) = &keys {
            reload_one(
                keys,
                CreateKeys::reload,
                &mut keys_error,
                asked,
                "keeping the create keys in force",
                |k| tracing::info!(file = %k.path().display(), keys = k.names().len(), "create keys reloaded"),
            )
            .await;
        }
    }
}

/// One reloadable thing's files read again (off the runtime): `changed`
/// is told when they changed; an error keeps what is in force and is
/// warned of once per distinct error (every time when `asked`, a SIGHUP).
async fn reload_one<T, E>(
    thing: &Arc<T>,
    reload: fn(&T) -> Result<bool, E>,
    last_error: &mut Option<String>,
    asked: bool,
    keeping: &str,
    changed: impl Fn(&T),
) where
    T: Send + Sync + 'static,
    E: std::fmt::Display + Send + 'static,
{
    let t = thing.clone();
    match tokio::task::spawn_blocking(move || reload(&t)).await {
        Ok(Ok(true)) => {
            *last_error = None;
            changed(thing);
        }
        Ok(Ok(false)) => *last_error = None,
        Ok(Err(e)) => warn_once(last_error, e.to_string(), asked, keeping),
        Err(e) => tracing::error!(error = %e, "{keeping}: the reload task failed"),
    }
}

fn warn_once(last: &mut Option<String>, error: String, asked: bool, keeping: &str) {
    if asked || last.as_deref() != Some(error.as_str()) {
        tracing::warn!(%error, "{keeping}");
    }
    *last = Some(error);
}
