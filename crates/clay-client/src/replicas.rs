//! The replicas a client may call: their addresses (as given, and holders
//! learnt since) and one lazily connected channel per address, shared by
//! every caller that clones the handle. Where one caller goes next is its
//! [`Route`](crate::Route)'s business (this module knows nothing of routes).
//!
//! Addresses are kept as given (`http://127.0.0.1:50051` or `127.0.0.1:50051`);
//! two are the same replica when their URLs ([`url`]) are equal.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use tonic::transport::{Channel, Endpoint};

use crate::{Client, ClientError};

/// The largest message the client reads (a whole 3D frame or export chunk).
pub const MAX_MESSAGE_BYTES: usize = 256 << 20;

/// How long a connection attempt may take.
pub const CONNECT_TIMEOUT: Duration = Duration::from_secs(2);

/// An address as a URL: with its scheme, `http://` if it has none.
pub fn url(addr: &str) -> String {
    if addr.contains("://") { addr.to_owned() } else { format!("http://{addr}") }
}

fn endpoint(addr: &str) -> Result<Endpoint, ClientError> {
    Endpoint::from_shared(url(addr))
        .map_err(|e| ClientError::Address { addr: addr.to_owned(), source: Some(e) })
        .map(|e| e.connect_timeout(CONNECT_TIMEOUT))
}

fn client_of(ch: Channel) -> Client {
    Client::new(ch).max_decoding_message_size(MAX_MESSAGE_BYTES)
}

/// A client of one server, connected now (an error if it does not answer).
pub async fn connect(addr: &str) -> Result<Client, ClientError> {
    let ch =
        endpoint(addr)?.connect().await.map_err(|source| ClientError::Connect { addrs: addr.to_owned(), source })?;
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
        Ok(Replicas { inner: Arc::new(Shared { addrs: Mutex::new(addrs), channels: Mutex::default() }) })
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
                let ch = endpoint(addr)?.connect_lazy();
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
            match endpoint(addr)?.connect().await {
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
            let want = url(h);
            if let Some(known) = addrs.iter().find(|a| url(a) == want) {
                return known.clone();
            }
            if learn {
                addrs.push(want.clone());
                return want;
            }
        }
        let at = addrs.iter().position(|a| a == from).map_or(0, |i| i + 1);
        addrs[at % addrs.len()].clone()
    }
}
