//! TLS on the service's port (and the metrics endpoint): rustls, with the
//! certificate, key and client CA read from PEM files and read again on
//! demand ([`ServerTls::reload`]: SIGHUP, or a change to the files that
//! `crate::server` polls for). A reload swaps the configuration that *new*
//! connections get; a connection already open keeps the one it was
//! accepted with, so no session or stream notices a rotation.
//!
//! The acceptor is ours rather than tonic's `ServerTlsConfig` because
//! tonic's is fixed at start. Handshakes run on their own tasks (one slow
//! or silent peer never holds up the accept loop), bounded in number and
//! in time. A peer that speaks plaintext to the TLS port is told so in its
//! own protocol (HTTP/1 gets a 400, an HTTP/2 client a GOAWAY) and closed.

use std::io;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use parking_lot::RwLock;
use rustls_pki_types::pem::PemObject;
use rustls_pki_types::{CertificateDer, PrivateKeyDer};
use sha2::{Digest, Sha256};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{Semaphore, mpsc};
use tokio_rustls::TlsAcceptor;
use tokio_rustls::rustls::server::WebPkiClientVerifier;
use tokio_rustls::rustls::{RootCertStore, ServerConfig};
use tokio_rustls::server::TlsStream;
use tokio_stream::wrappers::ReceiverStream;

pub use crate::config::TlsFiles;

/// A TLS file or configuration that cannot be used; the message names the
/// file.
#[derive(Debug, thiserror::Error)]
pub enum TlsError {
    #[error("{what} `{}`: {why}", path.display())]
    File { what: &'static str, path: PathBuf, why: String },
    #[error("the TLS configuration: {0}")]
    Config(String),
}

fn file_error(what: &'static str, path: &Path, why: impl std::fmt::Display) -> TlsError {
    TlsError::File { what, path: path.to_owned(), why: why.to_string() }
}

/// The bytes of every file, read once, and their fingerprint (a reload
/// that finds the same bytes changes nothing).
struct Read {
    cert: Vec<u8>,
    key: Vec<u8>,
    client_ca: Option<Vec<u8>>,
    fingerprint: [u8; 32],
}

fn read(files: &TlsFiles) -> Result<Read, TlsError> {
    let read_one = |what, path: &Path| std::fs::read(path).map_err(|e| file_error(what, path, e));
    let cert = read_one("--tls-cert", &files.cert)?;
    let key = read_one("--tls-key", &files.key)?;
    let client_ca = files.client_ca.as_deref().map(|p| read_one("--tls-client-ca", p)).transpose()?;
    let mut h = Sha256::new();
    for part in [Some(&cert), Some(&key), client_ca.as_ref()] {
        let part = part.map_or(&[][..], |p| &p[..]);
        h.update((part.len() as u64).to_le_bytes());
        h.update(part);
    }
    Ok(Read { cert, key, client_ca, fingerprint: h.finalize().into() })
}

fn certificates(what: &'static str, path: &Path, pem: &[u8]) -> Result<Vec<CertificateDer<'static>>, TlsError> {
    let certs =
        CertificateDer::pem_slice_iter(pem).collect::<Result<Vec<_>, _>>().map_err(|e| file_error(what, path, e))?;
    if certs.is_empty() {
        return Err(file_error(what, path, "no PEM `CERTIFICATE` block in it"));
    }
    Ok(certs)
}

/// The rustls configuration the files describe: TLS 1.2 and 1.3 with
/// ring, ALPN `h2` then `http/1.1` (gRPC-web and the viewer's page come
/// over HTTP/1.1 on the same port), client certificates required when a
/// client CA is set.
fn config(files: &TlsFiles, read: &Read) -> Result<ServerConfig, TlsError> {
    let chain = certificates("--tls-cert", &files.cert, &read.cert)?;
    let key = PrivateKeyDer::from_pem_slice(&read.key).map_err(|e| file_error("--tls-key", &files.key, e))?;
    // ring, as tonic's `tls-ring` and async-nats use: aws-lc-rs would add a
    // C toolchain (cmake) and minutes to a cold build. rustls deprecates
    // it for lacking post-quantum key exchange (X25519MLKEM768).
    #[allow(deprecated)]
    let provider = Arc::new(tokio_rustls::rustls::crypto::ring::default_provider());
    let builder = ServerConfig::builder_with_provider(provider.clone())
        .with_safe_default_protocol_versions()
        .map_err(|e| TlsError::Config(e.to_string()))?;
    let builder = match (&files.client_ca, &read.client_ca) {
        (Some(path), Some(pem)) => {
            let mut roots = RootCertStore::empty();
            for ca in certificates("--tls-client-ca", path, pem)? {
                roots.add(ca).map_err(|e| file_error("--tls-client-ca", path, e))?;
            }
            let verifier = WebPkiClientVerifier::builder_with_provider(Arc::new(roots), provider)
                .build()
                .map_err(|e| file_error("--tls-client-ca", path, e))?;
            builder.with_client_cert_verifier(verifier)
        }
        _ => builder.with_no_client_auth(),
    };
    let mut config = builder.with_single_cert(chain, key).map_err(|e| {
        file_error(
            "--tls-key",
            &files.key,
            format_args!("does not go with the certificate `{}`: {e}", files.cert.display()),
        )
    })?;
    config.alpn_protocols = vec![b"h2".to_vec(), b"http/1.1".to_vec()];
    Ok(config)
}

/// The server's TLS configuration, reloadable.
pub struct ServerTls {
    files: TlsFiles,
    current: RwLock<(Arc<ServerConfig>, [u8; 32])>,
}

impl std::fmt::Debug for ServerTls {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ServerTls").field("files", &self.files).finish_non_exhaustive()
    }
}

impl ServerTls {
    /// Reads the files; any that is missing, unreadable or malformed is an
    /// error naming it.
    pub fn load(files: TlsFiles) -> Result<ServerTls, TlsError> {
        let read = read(&files)?;
        let config = Arc::new(config(&files, &read)?);
        Ok(ServerTls { current: RwLock::new((config, read.fingerprint)), files })
    }

    pub fn files(&self) -> &TlsFiles {
        &self.files
    }

    /// Whether clients must present a certificate.
    pub fn requires_client_certs(&self) -> bool {
        self.files.client_ca.is_some()
    }

    /// The configuration a connection accepted now gets.
    pub fn current(&self) -> Arc<ServerConfig> {
        self.current.read().0.clone()
    }

    /// Reads the files again: `Ok(true)` if they changed and new
    /// connections now get them, `Ok(false)` if they are as they were. On
    /// an error the configuration in use stays.
    pub fn reload(&self) -> Result<bool, TlsError> {
        let read = read(&self.files)?;
        if read.fingerprint == self.current.read().1 {
            return Ok(false);
        }
        let config = Arc::new(config(&self.files, &read)?);
        *self.current.write() = (config, read.fingerprint);
        Ok(true)
    }
}

/// How long a peer has to finish its handshake.
const HANDSHAKE_TIMEOUT: Duration = Duration::from_secs(10);
/// Handshakes in progress at once; past it, accepted connections wait.
const MAX_HANDSHAKES: usize = 1024;
/// Established connections not yet taken by the server.
const ACCEPTED_QUEUE: usize = 256;

/// The connections `listener` accepts, each after its TLS handshake, for
/// `tonic`'s `serve_with_incoming*`. Ends when the server stops taking
/// connections (the stream is dropped).
pub fn incoming(listener: TcpListener, tls: Arc<ServerTls>) -> ReceiverStream<io::Result<TlsStream<TcpStream>>> {
    let (tx, rx) = mpsc::channel(ACCEPTED_QUEUE);
    tokio::spawn(async move {
        let handshakes = Arc::new(Semaphore::new(MAX_HANDSHAKES));
        loop {
            let accepted = tokio::select! {
                _ = tx.closed() => return,
                a = listener.accept() => a,
            };
            let (stream, peer) = match accepted {
                Ok(a) => a,
                Err(e) => {
                    // Out of descriptors and the like: the listener is
                    // fine, the next accept may succeed.
                    tracing::warn!(error = %e, "accepting a connection");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            };
            let Ok(permit) = handshakes.clone().acquire_owned().await else { return };
            let (tx, acceptor) = (tx.clone(), TlsAcceptor::from(tls.current()));
            tokio::spawn(async move {
                let _permit = permit;
                let _ = stream.set_nodelay(true);
                match tokio::time::timeout(HANDSHAKE_TIMEOUT, handshake(stream, acceptor)).await {
                    Ok(Ok(Some(tls))) => {
                        let _ = tx.send(Ok(tls)).await;
                    }
                    Ok(Ok(None)) => tracing::info!(%peer, "a plaintext connection to the TLS port was refused"),
                    Ok(Err(e)) => tracing::debug!(%peer, error = %e, "TLS handshake failed"),
                    Err(_) => tracing::debug!(%peer, "TLS handshake timed out"),
                }
            });
        }
    });
    ReceiverStream::new(rx)
}

/// The TLS record type of a handshake, which every TLS client sends first.
const TLS_HANDSHAKE_RECORD: u8 = 0x16;

/// The handshake, or `None` for a plaintext peer (told, then closed).
async fn handshake(stream: TcpStream, acceptor: TlsAcceptor) -> io::Result<Option<TlsStream<TcpStream>>> {
    let mut first = [0u8; 1];
    if stream.peek(&mut first).await? == 0 {
        return Err(io::Error::new(io::ErrorKind::UnexpectedEof, "closed before the handshake"));
    }
    if first[0] != TLS_HANDSHAKE_RECORD {
        refuse_plaintext(stream).await;
        return Ok(None);
    }
    acceptor.accept(stream).await.map(Some)
}

/// The HTTP/2 client preface's start (gRPC with `http://`).
const H2_PREFACE: &[u8] = b"PRI * HTTP/2.0";
const PLAINTEXT_REFUSED: &str = "clayd serves TLS on this port: use https:// (a TLS client)\n";

/// Tells a plaintext peer in its own protocol that this port wants TLS.
async fn refuse_plaintext(mut stream: TcpStream) {
    let mut start = [0u8; 14];
    let n = tokio::time::timeout(Duration::from_secs(1), stream.read(&mut start)).await.ok().and_then(Result::ok);
    let reply = if n.is_some_and(|n| start[..n] == H2_PREFACE[..n] && n > 0) {
        h2_goaway(PLAINTEXT_REFUSED.trim_end())
    } else {
        format!(
            "HTTP/1.1 400 Bad Request\r\ncontent-type: text/plain\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{PLAINTEXT_REFUSED}",
            PLAINTEXT_REFUSED.len()
        )
        .into_bytes()
    };
    let _ = tokio::time::timeout(Duration::from_secs(1), async {
        let _ = stream.write_all(&reply).await;
        let _ = stream.shutdown().await;
    })
    .await;
}

/// An HTTP/2 server preface (empty SETTINGS) and a GOAWAY with
/// PROTOCOL_ERROR and `why` as its debug data: what an HTTP/2 client
/// reports when the server will not talk to it.
fn h2_goaway(why: &str) -> Vec<u8> {
    let frame = |kind: u8, payload: &[u8]| {
        let len = payload.len() as u32;
        let mut f = vec![(len >> 16) as u8, (len >> 8) as u8, len as u8, kind, 0, 0, 0, 0, 0];
        f.extend_from_slice(payload);
        f
    };
    const SETTINGS: u8 = 0x4;
    const GOAWAY: u8 = 0x7;
    const PROTOCOL_ERROR: u32 = 0x1;
    let mut goaway = 0u32.to_be_bytes().to_vec(); // last stream id: none was processed
    goaway.extend_from_slice(&PROTOCOL_ERROR.to_be_bytes());
    goaway.extend_from_slice(why.as_bytes());
    let mut out = frame(SETTINGS, &[]);
    out.extend(frame(GOAWAY, &goaway));
    out
}

/// The subject of a client's leaf certificate, as RFC 4514 text
/// (`CN=alice,O=Example`), if it parses.
pub fn subject(cert: &CertificateDer<'_>) -> Option<String> {
    let (_, parsed) = x509_parser::parse_x509_certificate(cert.as_ref()).ok()?;
    Some(parsed.subject().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_goaway_is_a_settings_frame_then_a_goaway_frame_with_the_reason() {
        let bytes = h2_goaway("why");
        assert_eq!(&bytes[..9], &[0, 0, 0, 4, 0, 0, 0, 0, 0], "an empty SETTINGS frame first");
        let g = &bytes[9..];
        assert_eq!((g[3], u32::from_be_bytes([0, g[0], g[1], g[2]])), (7, 8 + 3));
        assert_eq!(&g[13..17], &1u32.to_be_bytes(), "PROTOCOL_ERROR");
        assert_eq!(&g[17..], b"why");
    }

    #[test]
    fn missing_files_are_named() {
        let files = TlsFiles { cert: "/nonexistent/c.pem".into(), key: "/nonexistent/k.pem".into(), client_ca: None };
        let e = ServerTls::load(files).unwrap_err().to_string();
        assert!(e.contains("--tls-cert") && e.contains("/nonexistent/c.pem"), "{e}");
    }
}
