//! The trust boundary (docs/SECURITY.md), end to end with real certificates
//! made here by `rcgen`: TLS on the service's port (gRPC, gRPC-web's
//! HTTP/1.1, the page, metrics), plaintext refused, mTLS, rotation under
//! live streams, create keys and their revocation, quotas with the retry
//! hint, bad files at start-up, NATS over TLS with credentials.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use clay_client::{ClientTls, Repeat, Replicas, Route, RoutePolicy, connect_with};
use clay_proto::v1 as pb;
use clay_server::ServerConfig;
use clay_server::config::{MetricsEndpoint, QuotaConfig, TlsFiles};
use rcgen::{BasicConstraints, CertificateParams, DnType, IsCa, Issuer, KeyPair};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio_rustls::rustls;
use tokio_stream::StreamExt;
use tonic::Code;

use crate::{TestServer, authed, params, press_down};

/// A certificate authority, and the certificates it signs.
pub(crate) struct Pki {
    ca_params: CertificateParams,
    ca_key: KeyPair,
    pub ca_pem: String,
}

/// A certificate and its key, as PEM.
pub(crate) struct Leaf {
    pub cert_pem: String,
    pub key_pem: String,
    pub der: Vec<u8>,
}

impl Pki {
    pub(crate) fn new(name: &str) -> Pki {
        let ca_key = KeyPair::generate().unwrap();
        let mut ca_params = CertificateParams::new(Vec::<String>::new()).unwrap();
        ca_params.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
        ca_params.distinguished_name.push(DnType::CommonName, name);
        let ca_pem = ca_params.self_signed(&ca_key).unwrap().pem();
        Pki { ca_params, ca_key, ca_pem }
    }

    /// A certificate for `cn`, valid for 127.0.0.1 and localhost.
    pub(crate) fn leaf(&self, cn: &str) -> Leaf {
        let key = KeyPair::generate().unwrap();
        let mut p = CertificateParams::new(vec!["127.0.0.1".to_string(), "localhost".to_string()]).unwrap();
        p.distinguished_name.push(DnType::CommonName, cn);
        let issuer = Issuer::from_params(&self.ca_params, &self.ca_key);
        let cert = p.signed_by(&key, &issuer).unwrap();
        Leaf { cert_pem: cert.pem(), key_pem: key.serialize_pem(), der: cert.der().to_vec() }
    }
}

/// Writes `leaf` as `cert.pem` and `key.pem` in `dir` (replacing them the
/// way a secret mount does: each file whole, by rename).
pub(crate) fn write_leaf(dir: &Path, leaf: &Leaf) -> (PathBuf, PathBuf) {
    let (cert, key) = (dir.join("cert.pem"), dir.join("key.pem"));
    for (path, text) in [(&key, &leaf.key_pem), (&cert, &leaf.cert_pem)] {
        let tmp = path.with_extension("tmp");
        std::fs::write(&tmp, text).unwrap();
        std::fs::rename(&tmp, path).unwrap();
    }
    (cert, key)
}

fn tls_config(dir: &Path, leaf: &Leaf, client_ca: Option<&str>) -> ServerConfig {
    let (cert, key) = write_leaf(dir, leaf);
    let client_ca = client_ca.map(|pem| {
        let p = dir.join("client-ca.pem");
        std::fs::write(&p, pem).unwrap();
        p
    });
    let mut config = ServerConfig::default();
    config.security.tls = Some(TlsFiles { cert, key, client_ca });
    config.security.reload_every = Duration::from_millis(50);
    config.admin_token = Some("admin".into());
    config
}

fn client_tls(pki: &Pki, identity: Option<&Leaf>) -> ClientTls {
    ClientTls {
        ca_pem: Some(pki.ca_pem.clone().into_bytes()),
        identity: identity.map(|l| (l.cert_pem.clone().into_bytes(), l.key_pem.clone().into_bytes())),
        domain: None,
    }
}

fn https(addr: SocketAddr) -> String {
    format!("https://{addr}")
}

fn press_request() -> pb::CreateSessionRequest {
    pb::CreateSessionRequest {
        params: params(pb::Rule::Bingham, 100),
        threads: 1,
        initial: Some(pb::create_session_request::Initial::Scenario(pb::ScenarioInit {
            name: "press2d".into(),
            size: 32,
            m0: 0,
        })),
    }
}

/// A raw TLS connection trusting `ca_pem`, offering `alpn`; the peer's leaf
/// certificate and the protocol chosen.
async fn raw_tls(
    addr: SocketAddr,
    ca_pem: &str,
    alpn: &[&[u8]],
) -> std::io::Result<(tokio_rustls::client::TlsStream<tokio::net::TcpStream>, Vec<u8>, Option<Vec<u8>>)> {
    use rustls_pki_types::pem::PemObject;
    let mut roots = rustls::RootCertStore::empty();
    for c in rustls_pki_types::CertificateDer::pem_slice_iter(ca_pem.as_bytes()) {
        roots.add(c.unwrap()).unwrap();
    }
    #[allow(deprecated)] // ring, as the server (`clay_server::tls` says why)
    let provider = Arc::new(rustls::crypto::ring::default_provider());
    let mut config = rustls::ClientConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .unwrap()
        .with_root_certificates(roots)
        .with_no_client_auth();
    config.alpn_protocols = alpn.iter().map(|p| p.to_vec()).collect();
    let tcp = tokio::net::TcpStream::connect(addr).await?;
    let name = rustls_pki_types::ServerName::try_from("127.0.0.1").unwrap();
    let stream = tokio_rustls::TlsConnector::from(Arc::new(config)).connect(name, tcp).await?;
    let (_, conn) = stream.get_ref();
    let leaf = conn.peer_certificates().and_then(|c| c.first()).map(|c| c.to_vec()).unwrap_or_default();
    let alpn = conn.alpn_protocol().map(|p| p.to_vec());
    Ok((stream, leaf, alpn))
}

/// An HTTP/1.1 GET over `stream`, read to the end.
async fn http1_get<S: tokio::io::AsyncRead + tokio::io::AsyncWrite + Unpin>(mut stream: S, path: &str) -> String {
    stream.write_all(format!("GET {path} HTTP/1.1\r\nhost: x\r\nconnection: close\r\n\r\n").as_bytes()).await.unwrap();
    let mut out = Vec::new();
    let _ = tokio::time::timeout(Duration::from_secs(10), stream.read_to_end(&mut out)).await;
    String::from_utf8_lossy(&out).into_owned()
}

#[tokio::test]
async fn tls_serves_grpc_the_page_and_metrics_and_refuses_plaintext() {
    let pki = Pki::new("clay test CA");
    let dir = tempfile::tempdir().unwrap();
    let mut config = tls_config(dir.path(), &pki.leaf("clayd"), None);
    let metrics_addr: SocketAddr = format!("127.0.0.1:{}", crate::replicas::free_port()).parse().unwrap();
    let health_addr: SocketAddr = format!("127.0.0.1:{}", crate::replicas::free_port()).parse().unwrap();
    config.transport.metrics =
        Some(MetricsEndpoint { addr: metrics_addr, render: Arc::new(|| "clay_test_gauge 7\n".to_string()) });
    config.security.metrics_tls = true;
    config.transport.health_addr = Some(health_addr);
    let server = TestServer::start(config).await;

    // gRPC over TLS (ALPN h2), by the project's client.
    let mut c = connect_with(&https(server.addr), Some(&client_tls(&pki, None))).await.unwrap();
    let s = c.create_session(press_request()).await.unwrap().into_inner();
    let acks = crate::apply(&mut c, &s, vec![press_down("", 1, 0)]).await;
    assert!(!acks[0].refused);

    // The viewer's page over TLS with HTTP/1.1 (as a browser without h2).
    let (stream, _, alpn) = raw_tls(server.addr, &pki.ca_pem, &[b"http/1.1"]).await.unwrap();
    assert_eq!(alpn.as_deref(), Some(&b"http/1.1"[..]));
    let page = http1_get(stream, "/").await;
    assert!(page.starts_with("HTTP/1.1 200"), "{page:.200}");
    assert!(page.contains("<html") || page.contains("<!doctype") || page.contains("<!DOCTYPE"), "{page:.300}");
    // And h2 is what a gRPC client gets.
    let (_, _, alpn) = raw_tls(server.addr, &pki.ca_pem, &[b"h2", b"http/1.1"]).await.unwrap();
    assert_eq!(alpn.as_deref(), Some(&b"h2"[..]));

    // Plaintext is refused in the peer's own protocol: HTTP/1 gets a 400
    // naming https, an h2 client a GOAWAY (tonic reports an error).
    let plain = tokio::net::TcpStream::connect(server.addr).await.unwrap();
    let answer = http1_get(plain, "/").await;
    assert!(answer.starts_with("HTTP/1.1 400") && answer.contains("https://"), "{answer}");
    // A gRPC client with http:// gets a status that says why (the
    // connection opens: the refusal is the first call's answer).
    let mut plain = clay_client::connect(&format!("http://{}", server.addr)).await.unwrap();
    let e = plain.create_session(press_request()).await.unwrap_err();
    assert_eq!(e.code(), Code::FailedPrecondition, "{e:?}");
    assert!(e.message().contains("use https://"), "{}", e.message());
    // A client that does not trust the server's CA cannot connect.
    let other = Pki::new("another CA");
    assert!(connect_with(&https(server.addr), Some(&client_tls(&other, None))).await.is_err());

    // Metrics with the same TLS.
    let (stream, _, _) = raw_tls(metrics_addr, &pki.ca_pem, &[b"http/1.1"]).await.unwrap();
    let metrics = http1_get(stream, "/metrics").await;
    assert!(metrics.starts_with("HTTP/1.1 200") && metrics.contains("clay_test_gauge 7"), "{metrics}");
    // Health on its own plaintext port, for probes.
    let ch = tonic::transport::Channel::from_shared(format!("http://{health_addr}")).unwrap().connect().await.unwrap();
    let health = tonic_health::pb::health_client::HealthClient::new(ch)
        .check(tonic_health::pb::HealthCheckRequest { service: "clay.v1.Clay".into() })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(health.status, tonic_health::pb::health_check_response::ServingStatus::Serving as i32);
    server.shutdown().await;
}

#[tokio::test]
async fn mtls_refuses_clients_without_a_certificate_of_its_ca_and_names_the_subject() {
    let (pki, clients, strangers) = (Pki::new("server CA"), Pki::new("client CA"), Pki::new("stranger CA"));
    let dir = tempfile::tempdir().unwrap();
    let server = TestServer::start(tls_config(dir.path(), &pki.leaf("clayd"), Some(&clients.ca_pem))).await;
    let create =
        |tls: ClientTls| async move {
            let mut c = connect_with(&https(server.addr), Some(&tls)).await?;
            c.create_session(press_request()).await.map(|r| r.into_inner()).map_err(|s| {
                clay_client::ClientError::Call { what: "create".into(), addr: String::new(), status: Box::new(s) }
            })
        };
    assert!(create(client_tls(&pki, None)).await.is_err(), "no client certificate");
    assert!(create(client_tls(&pki, Some(&strangers.leaf("mallory")))).await.is_err(), "another CA's certificate");
    let s = create(client_tls(&pki, Some(&clients.leaf("alice")))).await.unwrap();
    // The subject is the creator, which the admin sees.
    let mut c = connect_with(&https(server.addr), Some(&client_tls(&pki, Some(&clients.leaf("admin"))))).await.unwrap();
    let list = c.list_sessions(authed(pb::ListSessionsRequest::default(), "admin")).await.unwrap().into_inner();
    let info = list.sessions.iter().find(|i| i.session_id == s.session_id).unwrap();
    assert_eq!((info.caller_role, info.creator.as_str()), (pb::Role::Admin as i32, "cert:CN=alice"));
    // The owner is not shown who created it.
    let own = c.get_session(authed(pb::GetSessionRequest { session_id: s.session_id }, &s.owner_token)).await.unwrap();
    assert_eq!(own.into_inner().creator, "");
    server.shutdown().await;
}

/// Waits until a new connection is served `want` (the rotation has landed).
async fn until_served(addr: SocketAddr, ca_pem: &str, want: &[u8]) {
    let t0 = Instant::now();
    loop {
        if let Ok((_, leaf, _)) = raw_tls(addr, ca_pem, &[b"h2"]).await
            && leaf == want
        {
            return;
        }
        assert!(t0.elapsed() < Duration::from_secs(20), "the new certificate was never served");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

#[tokio::test]
async fn a_rotated_certificate_reaches_new_connections_while_live_streams_go_on() {
    let pki = Pki::new("rotation CA");
    let dir = tempfile::tempdir().unwrap();
    let first = pki.leaf("clayd-1");
    let server = TestServer::start(tls_config(dir.path(), &first, None)).await;
    let tls = client_tls(&pki, None);
    let mut c = connect_with(&https(server.addr), Some(&tls)).await.unwrap();
    let s = c.create_session(press_request()).await.unwrap().into_inner();
    // A live Stroke stream and a live Watch, on the first certificate.
    let (tx, rx) = tokio::sync::mpsc::channel(16);
    let mut acks =
        c.stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token)).await.unwrap().into_inner();
    tx.send(press_down(&s.session_id, 1, 0)).await.unwrap();
    assert_eq!(acks.next().await.unwrap().unwrap().command_id, 1);
    let mut frames = c
        .watch(authed(
            pb::WatchRequest { session_id: s.session_id.clone(), max_fps: 100.0, ..Default::default() },
            &s.viewer_token,
        ))
        .await
        .unwrap()
        .into_inner();
    frames.next().await.unwrap().unwrap();

    // Rotate: new key and certificate, written as a secret mount does.
    let second = pki.leaf("clayd-2");
    write_leaf(dir.path(), &second);
    until_served(server.addr, &pki.ca_pem, &second.der).await;
    // A broken file keeps the certificate in use.
    std::fs::write(dir.path().join("cert.pem"), "not a certificate").unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    let (_, leaf, _) = raw_tls(server.addr, &pki.ca_pem, &[b"h2"]).await.unwrap();
    assert_eq!(leaf, second.der, "a broken certificate file is not taken");

    // The streams opened before the rotation go on.
    for id in 2..=4 {
        tx.send(press_down(&s.session_id, id, 0)).await.unwrap();
        let ack = tokio::time::timeout(Duration::from_secs(20), acks.next()).await.unwrap().unwrap().unwrap();
        assert_eq!(ack.command_id, id);
    }
    let frame = tokio::time::timeout(Duration::from_secs(20), frames.next()).await.unwrap().unwrap().unwrap();
    assert!(frame.step > 0, "the watch still delivers");
    // New connections work, on the new certificate.
    let mut again = connect_with(&https(server.addr), Some(&tls)).await.unwrap();
    again
        .get_session(authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.viewer_token))
        .await
        .unwrap();
    drop(tx);
    server.shutdown().await;
}

fn keys_file(dir: &Path, keys: &[(&str, &str)]) -> PathBuf {
    let path = dir.join("create-tokens");
    let text: String = keys.iter().map(|(name, key)| clay_server::create_keys::line(name, key) + "\n").collect();
    let tmp = dir.join("create-tokens.tmp");
    std::fs::write(&tmp, format!("# test keys\n{text}")).unwrap();
    std::fs::rename(&tmp, &path).unwrap();
    path
}

fn keyed(key: &str) -> tonic::Request<pb::CreateSessionRequest> {
    authed(press_request(), key)
}

#[tokio::test]
async fn create_keys_guard_create_and_fork_and_a_revoked_key_stops_while_its_sessions_go_on() {
    let dir = tempfile::tempdir().unwrap();
    let path = keys_file(dir.path(), &[("alice", "alice-key"), ("bob", "bob-key")]);
    let mut config = ServerConfig::default();
    config.security.create_keys = Some(path);
    config.security.reload_every = Duration::from_millis(50);
    config.admin_token = Some("admin".into());
    let server = TestServer::start(config).await;
    let mut c = server.client().await;
    let e = c.create_session(press_request()).await.unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated);
    assert!(e.message().contains("create key"), "{}", e.message());
    let e = c.create_session(keyed("not-a-key")).await.unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated);
    let s = c.create_session(keyed("alice-key")).await.unwrap().into_inner();
    // Fork: the session's token and a create key, both.
    let fork = pb::ForkSessionRequest { session_id: s.session_id.clone(), before_seq: 0, threads: 0 };
    let e = c.fork_session(authed(fork.clone(), &s.viewer_token)).await.unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated, "{}", e.message());
    let mut both = authed(fork, &s.viewer_token);
    clay_client::command::add_bearer(&mut both, "bob-key").unwrap();
    let forked = c.fork_session(both).await.unwrap().into_inner();
    let list = c.list_sessions(authed(pb::ListSessionsRequest::default(), "admin")).await.unwrap().into_inner();
    let creators: std::collections::BTreeMap<String, String> =
        list.sessions.into_iter().map(|i| (i.session_id, i.creator)).collect();
    assert_eq!(creators[&s.session_id], "key:alice");
    assert_eq!(creators[&forked.session_id], "key:bob");

    // Revoke alice: the file changes, and her key stops creating.
    keys_file(dir.path(), &[("bob", "bob-key")]);
    let t0 = Instant::now();
    while c.create_session(keyed("alice-key")).await.is_ok() {
        assert!(t0.elapsed() < Duration::from_secs(20), "the revoked key still creates");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    c.create_session(keyed("bob-key")).await.unwrap();
    // Her session goes on with its own tokens.
    let acks = crate::apply(&mut c, &s, vec![press_down("", 7, 0)]).await;
    assert_eq!(acks[0].command_id, 7);
    server.shutdown().await;
}

fn quota_of(status: &tonic::Status) -> (String, Option<u64>) {
    use tonic_types::StatusExt;
    let details = status.get_error_details();
    let subject = details.quota_failure().map(|q| q.violations[0].subject.clone()).unwrap_or_default();
    let hint = status.metadata().get("grpc-retry-pushback-ms").map(|v| v.to_str().unwrap().parse().unwrap());
    if hint.is_some() {
        assert!(details.retry_info().is_some(), "a hint comes with a RetryInfo");
    }
    (subject, hint)
}

#[tokio::test]
async fn quotas_hold_a_hostile_key_while_another_creates_and_the_client_waits_for_the_hint() {
    let dir = tempfile::tempdir().unwrap();
    let path = keys_file(dir.path(), &[("hostile", "h"), ("other", "o")]);
    let mut config = ServerConfig::default();
    config.security.create_keys = Some(path);
    config.security.quotas = QuotaConfig { sessions: 4, cells: 0, creates_per_minute: 120, commands_per_second: 10 };
    let server = TestServer::start(config).await;
    let mut c = server.client().await;
    // The hostile key floods: held to 4 sessions, whatever it sends.
    let mut held = Vec::new();
    let mut refusals = Vec::new();
    for _ in 0..40 {
        match c.create_session(keyed("h")).await {
            Ok(s) => held.push(s.into_inner()),
            Err(e) => refusals.push(e),
        }
    }
    assert_eq!(held.len(), 4);
    let e = &refusals[0];
    assert_eq!(e.code(), Code::ResourceExhausted);
    assert!(e.message().contains("--quota-sessions"), "{}", e.message());
    assert_eq!(quota_of(e), ("sessions:key:hostile".to_string(), None), "waiting does not help");
    // Another key goes on creating meanwhile.
    let theirs = c.create_session(keyed("o")).await.unwrap().into_inner();

    // The create rate: a burst of 120 a minute, then one every 0.5 s.
    let del = |s: &pb::CreateSessionResponse| {
        authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.owner_token)
    };
    let mut rate_refusal = None;
    for _ in 0..200 {
        let s = match c.create_session(keyed("h")).await {
            Ok(s) => s.into_inner(),
            Err(e) if e.message().contains("--quota-sessions") => {
                let gone = held.pop().unwrap();
                c.delete_session(del(&gone)).await.unwrap();
                continue;
            }
            Err(e) => {
                rate_refusal = Some(e);
                break;
            }
        };
        c.delete_session(del(&s)).await.unwrap();
    }
    let e = rate_refusal.expect("the create rate never refused");
    assert!(e.message().contains("--quota-creates-per-minute"), "{}", e.message());
    let (subject, hint) = quota_of(&e);
    assert_eq!(subject, "create_rate:key:hostile");
    let hint = hint.expect("a rate's refusal says when to retry");
    assert!((1..=500).contains(&hint), "{hint} ms");
    // clay-client waits for the hint, then the create passes.
    let route = Route::new(
        Replicas::new([format!("http://{}", server.addr)]).unwrap(),
        format!("http://{}", server.addr),
        RoutePolicy::new(Duration::from_secs(10)),
    );
    let mut r = route.clone();
    while let Some(gone) = held.pop() {
        c.delete_session(del(&gone)).await.unwrap();
    }
    let t0 = Instant::now();
    let mut retried = 0;
    let mut passed = 0;
    // Three creates in a row on an empty bucket: each after its wait.
    while passed < 3 {
        let out = r
            .call("create", Repeat::OnlyIfRefused, |mut c| {
                retried += 1;
                async move { c.create_session(keyed("h")).await }
            })
            .await
            .unwrap()
            .into_inner();
        held.push(out);
        passed += 1;
    }
    assert!(retried > 3, "the client was refused and sent the call again");
    assert!(t0.elapsed() >= Duration::from_millis(500), "it waited: {:?}", t0.elapsed());

    // The command rate: unary calls past the burst are refused with the hint.
    let s = &theirs;
    let cmds = |n: u64| (0..n).map(|k| press_down("", 100 + k, 0)).collect::<Vec<_>>();
    let apply = |n: u64| {
        authed(pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: cmds(n) }, &s.owner_token)
    };
    let e = c.apply_strokes(apply(11)).await.unwrap_err();
    assert_eq!((e.code(), quota_of(&e).1), (Code::ResourceExhausted, None), "more than the burst: never by waiting");
    c.apply_strokes(apply(10)).await.unwrap();
    let e = c.apply_strokes(apply(1)).await.unwrap_err();
    assert_eq!(quota_of(&e).0, "command_rate:key:other");
    assert!(quota_of(&e).1.is_some());
    // A stroke stream is paced, not refused: 30 commands at 10 a second.
    let (tx, rx) = tokio::sync::mpsc::channel(64);
    let t0 = Instant::now();
    let mut acks =
        c.stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token)).await.unwrap().into_inner();
    for k in 0..30 {
        tx.send(press_down(&s.session_id, 1000 + k, 0)).await.unwrap();
    }
    drop(tx);
    let mut n = 0;
    while let Some(a) = acks.next().await {
        a.unwrap();
        n += 1;
    }
    assert_eq!(n, 30);
    assert!(t0.elapsed() >= Duration::from_secs(2), "paced to the rate: {:?}", t0.elapsed());
    server.shutdown().await;
}

#[tokio::test]
async fn bad_tls_and_key_files_stop_the_server_naming_the_file() {
    let pki = Pki::new("ca");
    let dir = tempfile::tempdir().unwrap();
    let leaf = pki.leaf("clayd");
    let (cert, key) = write_leaf(dir.path(), &leaf);
    let serve = |config: ServerConfig| async move {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let r =
            tokio::time::timeout(Duration::from_secs(10), clay_server::serve(listener, config, std::future::pending()))
                .await
                .expect("a bad configuration stops clayd at once");
        r.unwrap_err().to_string()
    };
    let with = |cert: &Path, key: &Path, ca: Option<&Path>| {
        let mut c = ServerConfig::default();
        c.security.tls = Some(TlsFiles { cert: cert.into(), key: key.into(), client_ca: ca.map(Into::into) });
        c
    };
    let missing = dir.path().join("missing.pem");
    let garbage = dir.path().join("garbage.pem");
    std::fs::write(&garbage, "-----BEGIN CERTIFICATE-----\nnot base64\n-----END CERTIFICATE-----\n").unwrap();
    let other_key = dir.path().join("other-key.pem");
    std::fs::write(&other_key, pki.leaf("x").key_pem).unwrap();
    for (config, flag, file) in [
        (with(&missing, &key, None), "--tls-cert", &missing),
        (with(&cert, &missing, None), "--tls-key", &missing),
        (with(&garbage, &key, None), "--tls-cert", &garbage),
        (with(&cert, &garbage, None), "--tls-key", &garbage),
        (with(&cert, &other_key, None), "--tls-key", &other_key),
        (with(&cert, &key, Some(&garbage)), "--tls-client-ca", &garbage),
        (with(&cert, &key, Some(&missing)), "--tls-client-ca", &missing),
    ] {
        let e = serve(config).await;
        assert!(e.contains(flag) && e.contains(&file.display().to_string()), "{flag}: {e}");
    }
    let mut c = ServerConfig::default();
    c.security.create_keys = Some(garbage.clone());
    let e = serve(c).await;
    assert!(e.contains("--create-tokens") && e.contains("line 1"), "{e}");
}

/// NATS over TLS with a user and password, or an nkey: clayd's store
/// connects with the CA and the credentials, and wrong ones stop it with an
/// error naming the store (or the file).
#[tokio::test]
async fn the_store_connects_to_nats_over_tls_with_credentials_and_wrong_ones_are_named() {
    use clay_server::config::{JetStreamConfig, NatsAuth};
    use clay_server::store::jetstream::JetStreamStore;
    let Some(bin) = crate::replicas::nats_or_skip("nats_tls") else { return };
    let pki = Pki::new("nats CA");
    let dir = tempfile::tempdir().unwrap();
    let leaf = pki.leaf("nats");
    let (cert, key) = write_leaf(dir.path(), &leaf);
    let ca = dir.path().join("ca.pem");
    std::fs::write(&ca, &pki.ca_pem).unwrap();
    // A second user, known by its nkey: clayd holds its seed in a file.
    let nkey = nkeys::KeyPair::new_user();
    let seed_file = dir.path().join("clayd.nk");
    std::fs::write(&seed_file, nkey.seed().unwrap() + "\n").unwrap();
    let nats = crate::replicas::Nats::start_with(
        bin,
        format!(
            "tls {{ cert_file: \"{}\", key_file: \"{}\" }}\n\
             authorization {{ users: [ {{ user: clayd, password: \"s3cret pass\" }}, {{ nkey: {} }} ] }}\n",
            cert.display(),
            key.display(),
            nkey.public_key(),
        ),
    );
    let url = format!("tls://127.0.0.1:{}", nats.port());
    let config = |auth: NatsAuth| JetStreamConfig {
        advertise: "a:1".into(),
        ca: Some(ca.clone()),
        auth,
        ..JetStreamConfig::new(url.clone())
    };
    let connect = |c: JetStreamConfig| tokio::task::spawn_blocking(move || JetStreamStore::connect(c).map(|_| ()));
    let good = NatsAuth::UserPassword { user: "clayd".into(), password: "s3cret pass".into() };
    connect(config(good.clone())).await.unwrap().unwrap();
    connect(config(NatsAuth::NkeyFile(seed_file.clone()))).await.unwrap().unwrap();
    let stranger = dir.path().join("stranger.nk");
    std::fs::write(&stranger, nkeys::KeyPair::new_user().seed().unwrap()).unwrap();
    let e = connect(config(NatsAuth::NkeyFile(stranger))).await.unwrap().unwrap_err().to_string();
    assert!(e.contains(&url) && e.to_lowercase().contains("author"), "{e}");
    let not_a_seed = dir.path().join("garbage.nk");
    std::fs::write(&not_a_seed, "SUnot-a-seed").unwrap();
    let e = connect(config(NatsAuth::NkeyFile(not_a_seed))).await.unwrap().unwrap_err().to_string();
    assert!(e.contains("--store-nkey-file") && e.contains("garbage.nk"), "{e}");
    let wrong = NatsAuth::UserPassword { user: "clayd".into(), password: "guess".into() };
    let e = connect(config(wrong)).await.unwrap().unwrap_err().to_string();
    assert!(e.contains(&url) && e.to_lowercase().contains("author"), "{e}");
    let e = connect(config(NatsAuth::None)).await.unwrap().unwrap_err().to_string();
    assert!(e.contains(&url), "{e}");
    // Without the CA, the server's certificate is not trusted.
    let e = connect(JetStreamConfig { ca: None, ..config(good.clone()) }).await.unwrap().unwrap_err().to_string();
    assert!(e.contains(&url), "{e}");
    let e =
        connect(JetStreamConfig { ca: Some(dir.path().join("nope.pem")), ..config(good) }).await.unwrap().unwrap_err();
    assert!(e.to_string().contains("--store-ca") && e.to_string().contains("nope.pem"), "{e}");
}
