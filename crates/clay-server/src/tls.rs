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

/// A PEM error as words (pki-types prints the markers it names as bytes).
fn pem_error(e: rustls_pki_types::pem::Error) -> String {
    use rustls_pki_types::pem::Error;
    match e {
        Error::MissingSectionEnd { end_marker } => {
            format!("a PEM block has no end line (`-----END {}-----`)", String::from_utf8_lossy(&end_marker))
        }
        Error::IllegalSectionStart { line } => {
            format!("a malformed PEM begin line: `{}`", String::from_utf8_lossy(&line))
        }
        Error::NoItemsFound => "no PEM block of the kind expected in it".into(),
        other => other.to_string(),
    }
}

fn certificates(what: &'static str, path: &Path, pem: &[u8]) -> Result<Vec<CertificateDer<'static>>, TlsError> {
    let certs = CertificateDer::pem_slice_iter(pem)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| file_error(what, path, pem_error(e)))?;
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
    let key =
        PrivateKeyDer::from_pem_slice(&read.key).map_err(|e| file_error("--tls-key", &files.key, pem_error(e)))?;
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
                        // mTLS: who connected, once per connection.
                        if let Some(leaf) = tls.get_ref().1.peer_certificates().and_then(|c| c.first()) {
                            let subject = subject(leaf).unwrap_or_else(|| "(unparsable)".into());
                            tracing::info!(%peer, %subject, "client certificate accepted");
                        }
                        let _ = tx.send(Ok(tls)).await;
                    }
                    Ok(Ok(None)) => tracing::info!(%peer, "a plaintext connection to the TLS port was refused"),
                    // At info: a refused client (no certificate, another
                    // CA) is what an operator looks for first.
                    Ok(Err(e)) => tracing::info!(%peer, error = %e, "TLS handshake failed"),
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
    let _ = tokio::time::timeout(Duration::from_secs(2), async {
        let mut start = [0u8; 14];
        let Ok(n) = stream.read(&mut start).await else { return };
        if n > 0 && start[..n] == H2_PREFACE[..n] {
            refuse_h2(&mut stream).await;
        } else {
            let reply = format!(
                "HTTP/1.1 400 Bad Request\r\ncontent-type: text/plain\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{PLAINTEXT_REFUSED}",
                PLAINTEXT_REFUSED.len()
            );
            let _ = stream.write_all(reply.as_bytes()).await;
        }
        // Then leave the peer to close first, reading what it still sends:
        // closing with its bytes unread makes the kernel send a reset,
        // which a client may see before the answer.
        let mut sink = [0u8; 4096];
        let mut left = 64usize << 10;
        while left > 0 {
            match stream.read(&mut sink).await {
                Ok(0) | Err(_) => break,
                Ok(n) => left = left.saturating_sub(n),
            }
        }
    })
    .await;
    let _ = stream.shutdown().await;
}

const H2_SETTINGS: u8 = 0x4;
const H2_HEADERS: u8 = 0x1;
const H2_GOAWAY: u8 = 0x7;
const H2_ACK: u8 = 0x1;

/// A plaintext HTTP/2 peer, its preface's first 14 bytes read: the
/// server's preface, then the answer to its first request as a gRPC
/// status that says why ([`h2_refusal`]) and a GOAWAY. A GOAWAY alone
/// would be retried without end by grpc-go and grpcio (it proves the
/// request was never processed). Reads at most 64 KiB of frames.
async fn refuse_h2(stream: &mut TcpStream) {
    let why = PLAINTEXT_REFUSED.trim_end();
    let mut rest_of_preface = [0u8; 24 - 14];
    if stream.read_exact(&mut rest_of_preface).await.is_err()
        || stream.write_all(&h2_frame(H2_SETTINGS, 0, 0, &[])).await.is_err()
    {
        return;
    }
    let mut budget = 64usize << 10;
    let mut request = None;
    while request.is_none() {
        let mut head = [0u8; 9];
        if stream.read_exact(&mut head).await.is_err() {
            break;
        }
        let len = u32::from_be_bytes([0, head[0], head[1], head[2]]) as usize;
        let id = u32::from_be_bytes([head[5], head[6], head[7], head[8]]) & 0x7fff_ffff;
        let Some(left) = budget.checked_sub(9 + len) else { break };
        budget = left;
        let mut payload = vec![0u8; len];
        if stream.read_exact(&mut payload).await.is_err() {
            break;
        }
        let settings_to_ack = head[3] == H2_SETTINGS && head[4] & H2_ACK == 0;
        if settings_to_ack && stream.write_all(&h2_frame(H2_SETTINGS, H2_ACK, 0, &[])).await.is_err() {
            return;
        }
        if head[3] == H2_HEADERS {
            request = Some(id);
        }
    }
    let _ = stream.write_all(&h2_refusal(request, why)).await;
}

fn h2_frame(kind: u8, flags: u8, stream_id: u32, payload: &[u8]) -> Vec<u8> {
    let len = payload.len() as u32;
    let mut f = vec![(len >> 16) as u8, (len >> 8) as u8, len as u8, kind, flags];
    f.extend_from_slice(&stream_id.to_be_bytes());
    f.extend_from_slice(payload);
    f
}

/// An HPACK literal header field without indexing, new name (no Huffman:
/// names and values here are short ASCII).
fn hpack_literal(out: &mut Vec<u8>, name: &str, value: &str) {
    debug_assert!(name.len() < 127 && value.len() < 127);
    out.push(0x00);
    out.push(name.len() as u8);
    out.extend_from_slice(name.as_bytes());
    out.push(value.len() as u8);
    out.extend_from_slice(value.as_bytes());
}

/// The end of the answer to a plaintext HTTP/2 peer: if it sent a
/// request, a trailers-only gRPC response on that stream (`grpc-status`
/// 9, FAILED_PRECONDITION — not UNAVAILABLE, which clients retry — with
/// `why`); then a GOAWAY (PROTOCOL_ERROR, `why` as debug data) closing the
/// connection.
fn h2_refusal(stream_id: Option<u32>, why: &str) -> Vec<u8> {
    const END_STREAM_AND_HEADERS: u8 = 0x1 | 0x4;
    const PROTOCOL_ERROR: u32 = 0x1;
    let mut out = Vec::new();
    if let Some(id) = stream_id {
        let mut block = vec![0x88]; // `:status: 200`, HPACK static index 8
        hpack_literal(&mut block, "content-type", "application/grpc");
        hpack_literal(&mut block, "grpc-status", "9");
        hpack_literal(&mut block, "grpc-message", why);
        out.extend(h2_frame(H2_HEADERS, END_STREAM_AND_HEADERS, id, &block));
    }
    let mut goaway = stream_id.unwrap_or(0).to_be_bytes().to_vec();
    goaway.extend_from_slice(&PROTOCOL_ERROR.to_be_bytes());
    goaway.extend_from_slice(why.as_bytes());
    out.extend(h2_frame(H2_GOAWAY, 0, 0, &goaway));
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
    fn a_plaintext_h2_request_gets_a_grpc_status_on_its_stream_then_a_goaway() {
        let bytes = h2_refusal(Some(3), "why");
        let len = u32::from_be_bytes([0, bytes[0], bytes[1], bytes[2]]) as usize;
        let head = (bytes[3], bytes[4], u32::from_be_bytes([bytes[5], bytes[6], bytes[7], bytes[8]]));
        assert_eq!(head, (1, 5, 3), "HEADERS, ended, on stream 3");
        let block = &bytes[9..9 + len];
        assert_eq!(block[0], 0x88, ":status 200");
        let text = String::from_utf8_lossy(block);
        assert!(text.contains("grpc-status\u{1}9") && text.contains("grpc-message\u{3}why"), "{text:?}");
        let g = &bytes[9 + len..];
        assert_eq!((g[3], u32::from_be_bytes([0, g[0], g[1], g[2]])), (7, 8 + 3), "a GOAWAY");
        assert_eq!(&g[9..13], &3u32.to_be_bytes(), "stream 3 was the last one answered");
        assert_eq!(&g[13..17], &1u32.to_be_bytes(), "PROTOCOL_ERROR");
        assert_eq!(&g[17..], b"why");
        // No request: the GOAWAY only, naming no stream.
        let bare = h2_refusal(None, "why");
        assert_eq!((bare.len(), bare[3], &bare[9..13]), (9 + 8 + 3, 7, &[0u8; 4][..]));
    }

    #[test]
    fn missing_files_are_named() {
        let files = TlsFiles { cert: "/nonexistent/c.pem".into(), key: "/nonexistent/k.pem".into(), client_ca: None };
        let e = ServerTls::load(files).unwrap_err().to_string();
        assert!(e.contains("--tls-cert") && e.contains("/nonexistent/c.pem"), "{e}");
    }
}
