//! The browser viewer: a single page served on the gRPC port, compiled into
//! the binary. The page is a plain gRPC-web client of `clay.v1` (same origin,
//! so it needs no CORS grant); this module only hands out its files.
//!
//! [`PageLayer`] sits in front of gRPC-web: it answers every `GET` and `HEAD`
//! (gRPC and gRPC-web calls are always `POST`) and passes everything else
//! on. It must come before `tonic_web::GrpcWebLayer`, which turns away any
//! HTTP/1.1 request that is not gRPC-web.
//!
//! The bundle under `web/assets/` is built from `web/` at the repository root
//! (`web/build.sh`) and committed, so `cargo build` needs no JavaScript
//! toolchain; `web/check.sh` rebuilds it and fails if it differs.

use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll};

use http::{HeaderValue, Method, Request, Response, StatusCode, header};
use tonic::body::Body;
use tonic::service::AxumBody;

/// One embedded file.
struct Asset {
    path: &'static str,
    content_type: &'static str,
    bytes: &'static [u8],
}

const ASSETS: [Asset; 3] = [
    Asset { path: "/", content_type: "text/html; charset=utf-8", bytes: include_bytes!("web/assets/index.html") },
    Asset {
        path: "/app.js",
        content_type: "text/javascript; charset=utf-8",
        bytes: include_bytes!("web/assets/app.js"),
    },
    Asset { path: "/app.css", content_type: "text/css; charset=utf-8", bytes: include_bytes!("web/assets/app.css") },
];

/// What the page may load and call: only its own origin.
const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; img-src 'self' data:; \
                   base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

fn bytes(b: &'static [u8]) -> Body {
    Body::new(AxumBody::from(b))
}

/// The answer to a `GET` or `HEAD` of `path`: a page file, or 404.
fn page(path: &str, head: bool) -> Response<Body> {
    let Some(asset) = ASSETS.iter().find(|a| a.path == path) else {
        let mut r = Response::new(bytes(b"not found\n"));
        *r.status_mut() = StatusCode::NOT_FOUND;
        r.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("text/plain; charset=utf-8"));
        return r;
    };
    let mut r = Response::new(if head { Body::empty() } else { bytes(asset.bytes) });
    let h = r.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(asset.content_type));
    h.insert(header::CONTENT_LENGTH, HeaderValue::from(asset.bytes.len()));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    h.insert(header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(CSP));
    h.insert(header::REFERRER_POLICY, HeaderValue::from_static("no-referrer"));
    h.insert(header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    r
}

/// Serves the viewer's page for `GET`/`HEAD`, in front of the gRPC stack:
/// `Server::builder().layer(web::PageLayer).layer(GrpcWebLayer::new())`.
#[derive(Clone, Copy, Debug, Default)]
pub struct PageLayer;

impl<S> tower::Layer<S> for PageLayer {
    type Service = PageService<S>;
    fn layer(&self, inner: S) -> PageService<S> {
        PageService { inner }
    }
}

#[derive(Clone, Debug)]
pub struct PageService<S> {
    inner: S,
}

type BoxFuture<T> = Pin<Box<dyn Future<Output = T> + Send>>;

impl<S, B> tower::Service<Request<B>> for PageService<S>
where
    S: tower::Service<Request<B>, Response = Response<Body>>,
    S::Future: Send + 'static,
    S::Error: Send + 'static,
{
    type Response = Response<Body>;
    type Error = S::Error;
    type Future = BoxFuture<Result<Response<Body>, S::Error>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), S::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request<B>) -> Self::Future {
        let method = req.method();
        if method == Method::GET || method == Method::HEAD {
            let r = page(req.uri().path(), method == Method::HEAD);
            return Box::pin(std::future::ready(Ok(r)));
        }
        Box::pin(self.inner.call(req))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_loads_its_script_and_style() {
        let html = std::str::from_utf8(ASSETS[0].bytes).expect("index.html is UTF-8");
        assert!(html.contains("src=\"app.js\""), "index.html loads app.js");
        assert!(html.contains("href=\"app.css\""), "index.html loads app.css");
        assert!(!ASSETS[1].bytes.is_empty());
    }

    #[test]
    fn files_by_path_and_not_found_for_the_rest() {
        let r = page("/app.js", false);
        assert_eq!(r.status(), StatusCode::OK);
        assert_eq!(r.headers()[header::CONTENT_TYPE], "text/javascript; charset=utf-8");
        assert_eq!(page("/", true).headers()[header::CONTENT_TYPE], "text/html; charset=utf-8");
        assert_eq!(page("/clay.v1.Clay/GetSession", false).status(), StatusCode::NOT_FOUND);
    }

    #[tokio::test]
    async fn gets_are_answered_here_and_the_rest_goes_on_to_grpc() {
        use tower::{Layer, ServiceExt};
        let grpc = tower::service_fn(|_: Request<()>| async {
            let mut r = Response::new(Body::empty());
            r.headers_mut().insert("x-inner", HeaderValue::from_static("1"));
            Ok::<_, std::convert::Infallible>(r)
        });
        let svc = PageLayer.layer(grpc);
        let call = |method: Method, path: &str| {
            let req = Request::builder().method(method).uri(path).body(()).expect("request");
            svc.clone().oneshot(req)
        };
        let r = call(Method::GET, "/").await.expect("infallible");
        assert_eq!(r.headers()[header::CONTENT_TYPE], "text/html; charset=utf-8");
        assert!(r.headers().get("x-inner").is_none());
        let r = call(Method::POST, "/clay.v1.Clay/GetSession").await.expect("infallible");
        assert_eq!(r.headers()["x-inner"], "1");
    }
}
