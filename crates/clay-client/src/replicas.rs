//! The replicas a client may call: their addresses (as given, and holders
//! learnt since) and one lazily connected channel per address, shared by
//! every caller that clones the handle. Where one caller goes next is its
//! [`Route`](crate::Route)'s business (this module knows nothing of routes).
//!
//! Addresses are kept as given (`http://127.0.0.1:50051`, `https://…` or
//! `127.0.0.1:50051`); two are the same replica when their host and port
//! are. An address without a scheme is `https://` when the replicas have a
//! [`ClientTls`], `http://` otherwise.

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use tonic::transport::{Certificate, Channel, ClientTlsConfig, Endpoint, Identity};

use crate::{Client, ClientError};

/// How `https://` addresses are reached: the CA to trust (else the public
/// web PKI's roots) and a client certificate for servers that ask one
/// (mTLS).
#[derive(Clone, Default)]
pub struct ClientTls {
    /// PEM of the CA (or CAs) that signed the servers' certificates.
    pub ca_pem: Option<Vec<u8>>,
    /// PEM of this client's certificate chain and its private key.
    pub identity: Option<(Vec<u8>, Vec<u8>)>,
    /// The name to check the server's certificate against, when it is not
    /// the address's host.
    pub domain: Option<String>,
}

impl std::fmt::Debug for ClientTls {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClientTls")
            .field("ca", &self.ca_pem.is_some())
            .field("client_cert", &self.identity.is_some())
            .field("domain", &self.domain)
            .finish()
    }
}

impl ClientTls {
    /// From files: `--ca-cert`, `--client-cert` and `--client-key`. Each is
    /// read now; one that cannot be is an error naming it.
    pub fn from_files(ca: Option<&Path>, cert: Option<&Path>, key: Option<&Path>) -> Result<ClientTls, ClientError> {
        let read = |flag: &'static str, p: &Path| {
            std::fs::read(p).map_err(|e| ClientError::TlsFile { flag, path: p.display().to_string(), source: e })
        };
        let identity = match (cert, key) {
            (Some(c), Some(k)) => Some((read("--client-cert", c)?, read("--client-key", k)?)),
            (None, None) => None,
            _ => return Err(ClientError::TlsConfig("--client-cert and --client-key go together".into())),
        };
        Ok(ClientTls { ca_pem: ca.map(|p| read("--ca-cert", p)).transpose()?, identity, domain: None })
    }

    /// The options the flags (or keywords) give, `None` when none is
    /// given: an `https://` address alone needs none.
    pub fn from_options(
        ca: Option<&Path>,
        cert: Option<&Path>,
        key: Option<&Path>,
        domain: Option<String>,
    ) -> Result<Option<ClientTls>, ClientError> {
        if ca.is_none() && cert.is_none() && key.is_none() && domain.is_none() {
            return Ok(None);
        }
        Ok(Some(ClientTls { domain, ..ClientTls::from_files(ca, cert, key)? }))
    }

    fn config(&self) -> ClientTlsConfig {
        let mut c = ClientTlsConfig::new();
        c = match &self.ca_pem {
            Some(ca) => c.ca_certificate(Certificate::from_pem(ca)),
            None => c.with_webpki_roots(),
        };
        if let Some((cert, key)) = &self.identity {
            c = c.identity(Identity::from_pem(cert, key));
        }
        if let Some(d) = &self.domain {
            c = c.domain_name(d.clone());
        }
        c
    }
}

/// The largest message the client reads (a whole 3D frame or export chunk).
pub const MAX_MESSAGE_BYTES: usize = 256 << 20;

/// How long a connection attempt may take.
pub const CONNECT_TIMEOUT: Duration = Duration::from_secs(2);

/// An address as a URL: with its scheme, `http://` if it has none.
pub fn url(addr: &str) -> String {
    url_for(addr, false)
}

/// An address as a URL: with its scheme, `https://` (with `tls`) or
/// `http://` if it has none.
pub fn url_for(addr: &str, tls: bool) -> String {
    match (addr.contains("://"), tls) {
        (true, _) => addr.to_owned(),
        (false, true) => format!("https://{addr}"),
        (false, false) => format!("http://{addr}"),
    }
}

/// The host and port of an address: what makes two addresses one replica.
fn authority(addr: &str) -> &str {
    addr.split_once("://").map_or(addr, |(_, rest)| rest).trim_end_matches('/')
}

fn endpoint(addr: &str, tls: Option<&ClientTls>) -> Result<Endpoint, ClientError> {
    let url = url_for(addr, tls.is_some());
    let e = Endpoint::from_shared(url.clone())
        .map_err(|e| ClientError::Address { addr: addr.to_owned(), source: Some(e) })?
        .connect_timeout(CONNECT_TIMEOUT);
    match (url.starts_with("https://"), tls) {
        (true, tls) => e
            .tls_config(tls.cloned().unwrap_or_default().config())
            .map_err(|e| ClientError::Address { addr: addr.to_owned(), source: Some(e) }),
        (false, Some(_)) => Err(ClientError::TlsConfig(format!(
            "`{addr}` is plaintext (http://) but TLS options were given: use https://"
        ))),
        (false, None) => Ok(e),
    }
}

fn client_of(ch: Channel) -> Client {
    Client::new(ch).max_decoding_message_size(MAX_MESSAGE_BYTES)
}

/// A client of one server, connected now (an error if it does not answer).
pub async fn connect(addr: &str) -> Result<Client, ClientError> {
    connect_with(addr, None).await
}

/// [`connect`], with TLS options for an `https://` address.
pub async fn connect_with(addr: &str, tls: Option<&ClientTls>) -> Result<Client, ClientError> {
    let ch = endpoint(addr, tls)?
        .connect()
        .await
        .map_err(|source| ClientError::Connect { addrs: addr.to_owned(), source })?;
    Ok(client_of(ch))
}

/// The replicas of one store a client may call; cheap to clone (the clones
/// share the list and the channels).
#[derive(Clone)]
pub struct Replicas {
    inner: Arc<Shared>,
}

struct Shared {
    addrs: Mutex<Vec<String>>,
    channels: Mutex<HashMap<String, Channel>>,
    tls: Option<ClientTls>,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic elsewhere leaves a list of strings or channels intact.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Replicas {
    /// The replicas at `addrs` (at least one).
    pub fn new<S: Into<String>>(addrs: impl IntoIterator<Item = S>) -> Result<Replicas, ClientError> {
        let addrs: Vec<String> = addrs.into_iter().map(Into::into).collect();
        if addrs.is_empty() {
            return Err(ClientError::Address { addr: "no address given".into(), source: None });
        }
        Ok(Replicas { inner: Arc::new(Shared { addrs: Mutex::new(addrs), channels: Mutex::default(), tls: None }) })
    }

    /// The same addresses, reached with `tls` (addresses without a scheme
    /// become `https://`). Channels are made anew.
    pub fn with_tls(self, tls: Option<ClientTls>) -> Replicas {
        let addrs = self.addrs();
        Replicas { inner: Arc::new(Shared { addrs: Mutex::new(addrs), channels: Mutex::default(), tls }) }
    }

    /// The TLS options calls use, if any.
    pub fn tls(&self) -> Option<&ClientTls> {
        self.inner.tls.as_ref()
    }

    /// The replicas of a comma-separated list (`--addr a,b,c`).
    pub fn parse(list: &str) -> Result<Replicas, ClientError> {
        Replicas::new(list.split(',').map(str::trim).filter(|a| !a.is_empty()))
    }

    /// The addresses known now, in order.
    pub fn addrs(&self) -> Vec<String> {
        lock(&self.inner.addrs).clone()
    }

    /// Replaces the addresses (replicas restarted elsewhere, a new set);
    /// channels already open stay for whoever still calls them.
    pub fn set(&self, addrs: Vec<String>) {
        *lock(&self.inner.addrs) = addrs;
    }

    /// A client of the replica at `addr` (its channel connects on first use
    /// and reconnects by itself).
    pub fn client(&self, addr: &str) -> Result<Client, ClientError> {
        let mut channels = lock(&self.inner.channels);
        let ch = match channels.get(addr) {
            Some(ch) => ch.clone(),
            None => {
                let ch = endpoint(addr, self.tls())?.connect_lazy();
                channels.insert(addr.to_owned(), ch.clone());
                ch
            }
        };
        Ok(client_of(ch))
    }

    /// The first address that answers a connection now (its channel kept
    /// for the calls that follow). Not retried: an address that never
    /// answered is most likely a wrong one, and says so at once.
    pub async fn first_answering(&self) -> Result<String, ClientError> {
        let addrs = self.addrs();
        let mut last = None;
        for addr in &addrs {
            match endpoint(addr, self.tls())?.connect().await {
                Ok(ch) => {
                    lock(&self.inner.channels).insert(addr.clone(), ch);
                    return Ok(addr.clone());
                }
                Err(e) => last = Some(e),
            }
        }
        let source = last.expect("at least one address was tried");
        Err(ClientError::Connect { addrs: addrs.join(", "), source })
    }

    /// The address to try after a failure at `from`: the holder an answer
    /// named if known (or, with `learn`, added to the list), else the one
    /// after `from` in the list (the first if `from` is not in it).
    pub(crate) fn next_after(&self, from: &str, holder: Option<&str>, learn: bool) -> String {
        let mut addrs = lock(&self.inner.addrs);
        if addrs.is_empty() {
            return from.to_owned();
        }
        if let Some(h) = holder {
            if let Some(known) = addrs.iter().find(|a| authority(a) == authority(h)) {
                return known.clone();
            }
            if learn {
                let want = url_for(h, self.inner.tls.is_some());
                addrs.push(want.clone());
                return want;
            }
        }
        let at = addrs.iter().position(|a| a == from).map_or(0, |i| i + 1);
        addrs[at % addrs.len()].clone()
    }
}
