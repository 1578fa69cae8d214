//! The metrics endpoint: `GET /metrics` in Prometheus's text format, over
//! plain HTTP or the service's TLS (`--metrics-tls`: the same certificate,
//! reloaded with it, and the same client CA). Ours rather than the
//! exporter's listener, which speaks plaintext only.

use std::convert::Infallible;
use std::sync::Arc;

use http::{Request, Response, StatusCode, header};
use http_body_util::Full;
use hyper::body::{Bytes, Incoming};
use hyper_util::rt::{TokioExecutor, TokioIo};
use tokio::net::TcpListener;
use tokio_stream::StreamExt;

use crate::config::MetricsEndpoint;
use crate::tls::ServerTls;

fn answer(render: &MetricsEndpoint, req: &Request<Incoming>) -> Response<Full<Bytes>> {
    let (status, body, kind) = match (req.method(), req.uri().path()) {
        (&http::Method::GET, "/metrics") => (StatusCode::OK, (render.render)(), "text/plain; version=0.0.4"),
        (&http::Method::GET, _) => (StatusCode::NOT_FOUND, "not found: try /metrics\n".into(), "text/plain"),
        _ => (StatusCode::METHOD_NOT_ALLOWED, "GET /metrics\n".into(), "text/plain"),
    };
    let mut r = Response::new(Full::new(Bytes::from(body)));
    *r.status_mut() = status;
    r.headers_mut().insert(header::CONTENT_TYPE, http::HeaderValue::from_static(kind));
    r
}

async fn serve_one<IO>(io: IO, endpoint: Arc<MetricsEndpoint>)
where
    IO: tokio::io::AsyncRead + tokio::io::AsyncWrite + Unpin + Send + 'static,
{
    let service = hyper::service::service_fn(move |req| {
        let r = answer(&endpoint, &req);
        async move { Ok::<_, Infallible>(r) }
    });
    // HTTP/1.1 or, where TLS's ALPN chose it, HTTP/2.
    let _ = hyper_util::server::conn::auto::Builder::new(TokioExecutor::new())
        .serve_connection(TokioIo::new(io), service)
        .await;
}

/// Serves `/metrics` on `listener` until the task is aborted.
pub async fn serve(listener: TcpListener, endpoint: Arc<MetricsEndpoint>, tls: Option<Arc<ServerTls>>) {
    match tls {
        Some(tls) => {
            let mut incoming = crate::tls::incoming(listener, tls);
            while let Some(Ok(stream)) = incoming.next().await {
                tokio::spawn(serve_one(stream, endpoint.clone()));
            }
        }
        None => loop {
            match listener.accept().await {
                Ok((stream, _)) => {
                    tokio::spawn(serve_one(stream, endpoint.clone()));
                }
                Err(e) => {
                    tracing::warn!(error = %e, "accepting a metrics connection");
                    tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                }
            }
        },
    }
}
