//! The replicated store: sessions kept in NATS JetStream, so that any
//! replica can take a session over (`clayd --store nats://HOST:PORT`).
//!
//! Layout (all file-backed, replicated `--store-replicas` ways):
//! - stream `CLAY_OPS`, subject `clay.ops.<id>` per session: the operation
//!   log. The session's writer sends what queued while its last message
//!   was out (the actor's batches in flight) together, in as few messages
//!   of at most [`MAX_MESSAGE`] bytes as hold it; each is published with a message id
//!   (`<id>.<writer instance>.<expected>`, so a retried publish is
//!   deduplicated, and only the writer's own retry is) and with
//!   the subject's last sequence it expects (the fence: a replica that lost
//!   the session cannot append). A message is an [`Record`]: operations,
//!   an undo mark, or the claim a replica writes when it takes a session
//!   over (which moves the subject on, fencing the former holder); the
//!   operations are in `codec`'s encoding (record format 2; format 1
//!   messages of the protobuf era are read as they are).
//! - key-value bucket `clay-sessions`, key `<id>`: the session's [`Meta`]
//!   (its record with the token hashes, the newest snapshot's reference).
//!   Updated with compare-and-set on its revision.
//! - object store `clay-snapshots`, object `<id>/<seq>-<stream seq>`: state
//!   files (`clay_core::npz`), each the state right after operation `seq`;
//!   `<id>/<seq>-<stream seq>-<step>`: one cut later in the run operation
//!   `seq` began, as the holder stopped (its reference says which run).
//! - key-value bucket `clay-leases` ([`leases`]): who steps a session.
//!
//! Invariants:
//! - An append returns only once JetStream acknowledged every message of
//!   it (stored on a majority of the stream's replicas; `sync_interval:
//!   always` on the servers makes that an fsync).
//! - A snapshot's object is stored before the reference to it; the log
//!   before the message holding its operation is purged only after the
//!   reference is stored. So loading (the reference, its object, the
//!   subject from the reference's stream sequence on) always finds what it
//!   needs.
//! - A snapshot cut later in a run is stored only while the subject still
//!   ends where this replica last wrote or read it (no one else appended or
//!   claimed since), and recovery uses one only if every operation logged
//!   after it lands at its step or later, so a former holder's late
//!   snapshot can never move a session past an operation.
//! - A session's messages are appended only by the holder of its lease, at
//!   the position the holder last wrote or read; anything else is refused
//!   by JetStream (wrong last sequence) and the session is dropped here.
//! - A session has one message out at a time. A pipelined message would
//!   have to expect the stream sequence its predecessor gets, which the
//!   other sessions' messages in the stream make unknowable; and on a
//!   cluster, nats-server refuses a message whose expectation names a
//!   subject another checked message is still in process for (its
//!   `checkMsgHeadersPreClusteredProposal`). Sessions share NATS's round
//!   trips instead: their writers publish at the same time on one
//!   connection. (On one node with `sync_interval: always`, nats-server
//!   syncs each message alone, so its strokes/s are bounded by one
//!   client window per sync; docs/BENCHMARKS.md, issue 23 item 5.)
//! - A write cut across messages is acknowledged once all its messages
//!   landed; if a later one fails after an earlier landed, it is partly
//!   stored, and its client is told the write is unconfirmed, never that
//!   it was not applied.
//! - A publish without a clear answer (no acknowledgement, or `wrong last
//!   sequence`, which nats-server also gives a retry of one that landed)
//!   is settled by reading the subject's first message after the expected
//!   position, the only place it can land: ours (acknowledged), another's
//!   (refused: not applied), or none or no answer (unconfirmed: the caller
//!   is told it may have been applied, and the session is reloaded from
//!   the log before it is served again).
//!
//! Every method blocks its caller (the session's actor thread) and runs
//! its I/O on the store's own tokio runtime.

mod append;
pub mod leases;
pub mod record;

use std::collections::HashMap;
use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use async_nats::jetstream::{self, kv, object_store, stream};
use bytes::Bytes;
use clay_core::Scene;
use parking_lot::Mutex;
use serde::{Deserialize, Serialize};
use tokio::io::AsyncReadExt;
use tokio::sync::{mpsc, oneshot};

use self::append::{Appender, Write, publish};
use self::leases::{LEASE_BUCKET, Leases, TakeError};
use self::record::Record;
use super::{Appended, Store, StoreError};
pub use crate::config::JetStreamConfig;
use crate::data::{Cut, Landed, Listed, Loaded, LogEntry, SessionRecord, StoredSession, StoredSnapshot};

pub const STREAM: &str = "CLAY_OPS";
pub const META_BUCKET: &str = "clay-sessions";
/// When each session was last used (ms since the epoch, in decimal), for
/// `--session-ttl`: written at most once a minute a session, and when it
/// hibernates.
pub const USED_BUCKET: &str = "clay-used";
pub const SNAPSHOT_BUCKET: &str = "clay-snapshots";
/// Largest log message (NATS's default `max_payload` is 1 MiB).
pub const MAX_MESSAGE: usize = 512 << 10;
/// The format of the metadata (`Meta`, JSON); log messages have their own
/// ([`record::FORMAT`]).
const META_FORMAT: u8 = 1;

fn subject(id: &str) -> String {
    format!("clay.ops.{id}")
}

/// A snapshot's reference.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SnapshotRef {
    pub seq: u64,
    pub step: u64,
    pub object: String,
    /// The log is read from this stream sequence on (the message holding
    /// operation `seq`; 0 for the initial state).
    pub from: u64,
    /// Cut at `step` in this run, later than right after operation `seq`
    /// (absent: right after it, before any step).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<Landed>,
}

/// What the `clay-sessions` bucket keeps per session.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Meta {
    pub format: u8,
    pub record: SessionRecord,
    /// The kept snapshots, oldest (the base) first. One of an operation
    /// that a later append replaced (after an undo) is ignored on load.
    pub snapshots: Vec<SnapshotRef>,
}

/// At most this many sessions are listed from the store in one call (a
/// page of `list`).
pub const MAX_LISTED: usize = 10_000;

/// What this replica knows of a session it holds.
struct Held {
    meta: Meta,
    meta_revision: u64,
    /// The subject's last stream sequence, as this replica wrote or read it.
    last: u64,
    /// Messages of operations since the base snapshot: (stream seq, first
    /// op seq, last op seq), to find the message holding a snapshot's
    /// operation.
    recent: Vec<(u64, u64, u64)>,
    /// The undo mark as this replica last wrote or read it.
    undone: Option<u64>,
}

/// The JetStream store.
pub struct JetStreamStore {
    /// `None` only while dropping (a runtime is shut down in the background).
    runtime: Option<tokio::runtime::Runtime>,
    js: jetstream::Context,
    stream: stream::Stream,
    meta: kv::Store,
    used: kv::Store,
    snapshots: object_store::ObjectStore,
    leases: Arc<Leases>,
    appender: Appender,
    /// Per session, the queue of its appends: one task publishes them in
    /// order, so that the actor can go on while one commits.
    writers: Mutex<HashMap<String, mpsc::UnboundedSender<Write>>>,
    config: JetStreamConfig,
}

impl Drop for JetStreamStore {
    fn drop(&mut self) {
        if let Some(rt) = self.runtime.take() {
            rt.shutdown_background();
        }
    }
}

impl std::fmt::Debug for JetStreamStore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("JetStreamStore").field("url", &self.config.url).finish()
    }
}

/// The connection's TLS and credentials. Each file is read here first, so
/// that one that is missing or unreadable is named by its flag.
async fn nats_options(c: &JetStreamConfig) -> Result<async_nats::ConnectOptions, String> {
    use crate::config::NatsAuth;
    let readable = |flag: &str, path: &std::path::Path| {
        std::fs::metadata(path).map(|_| ()).map_err(|e| format!("{flag} `{}`: {e}", path.display()))
    };
    let mut o = match &c.auth {
        NatsAuth::None => async_nats::ConnectOptions::new(),
        NatsAuth::CredsFile(path) => {
            readable("--store-creds", path)?;
            async_nats::ConnectOptions::with_credentials_file(path)
                .await
                .map_err(|e| format!("--store-creds `{}`: {e}", path.display()))?
        }
        NatsAuth::NkeyFile(path) => {
            let seed =
                std::fs::read_to_string(path).map_err(|e| format!("--store-nkey-file `{}`: {e}", path.display()))?;
            let seed = seed.trim().to_owned();
            nkeys::KeyPair::from_seed(&seed)
                .map_err(|e| format!("--store-nkey-file `{}`: not an nkey seed: {e}", path.display()))?;
            async_nats::ConnectOptions::with_nkey(seed)
        }
        NatsAuth::UserPassword { user, password } => {
            async_nats::ConnectOptions::with_user_and_password(user.clone(), password.clone())
        }
    };
    if let Some(ca) = &c.ca {
        readable("--store-ca", ca)?;
        o = o.add_root_certificates(ca.clone()).require_tls(true);
    }
    if let Some((cert, key)) = &c.client_cert {
        readable("--store-client-cert", cert)?;
        readable("--store-client-key", key)?;
        o = o.add_client_certificate(cert.clone(), key.clone()).require_tls(true);
    }
    if c.url.split(',').any(|u| u.trim().starts_with("tls://")) {
        o = o.require_tls(true);
    }
    Ok(o)
}

impl JetStreamStore {
    /// Connects, and creates the stream and buckets if they are missing.
    /// NATS must be reachable now; later outages are ridden out (commands
    /// get UNAVAILABLE meanwhile).
    pub fn connect(config: JetStreamConfig) -> Result<JetStreamStore, StoreError> {
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .thread_name("clayd-nats")
            .enable_all()
            .build()
            .map_err(|e| StoreError::unusable("the store's runtime", e))?;
        let unusable = |e: &dyn std::fmt::Display| StoreError::unusable(&config.url, e);
        let c = config.clone();
        let (js, stream, meta, used, snapshots, leases) = runtime
            .block_on(async move {
                let client = nats_options(&c)
                    .await?
                    .name(format!("clayd {}", c.advertise))
                    .connection_timeout(Duration::from_secs(5))
                    .reconnect_delay_callback(|n| Duration::from_millis((100 * n as u64).min(1000)))
                    .max_reconnects(None)
                    // A cluster is given as its nodes' URLs, comma-separated.
                    .connect(c.url.split(',').map(str::trim).filter(|u| !u.is_empty()).collect::<Vec<_>>())
                    .await
                    .map_err(|e| format!("cannot connect: {e}"))?;
                let js = jetstream::ContextBuilder::new().timeout(c.ack_timeout).build(client);
                let stream = js
                    .get_or_create_stream(stream::Config {
                        name: STREAM.into(),
                        subjects: vec!["clay.ops.*".into()],
                        storage: stream::StorageType::File,
                        num_replicas: c.replicas,
                        duplicate_window: Duration::from_secs(120),
                        ..Default::default()
                    })
                    .await
                    .map_err(|e| format!("stream {STREAM}: {e}"))?;
                let bucket = |name: &str, max_age: Duration| kv::Config {
                    bucket: name.into(),
                    history: 1,
                    max_age,
                    storage: stream::StorageType::File,
                    num_replicas: c.replicas,
                    ..Default::default()
                };
                // A bucket as it is, or made.
                let kv_bucket = async |name: &str, max_age: Duration| match js.get_key_value(name).await {
                    Ok(kv) => Ok(kv),
                    Err(_) => {
                        js.create_key_value(bucket(name, max_age)).await.map_err(|e| format!("bucket {name}: {e}"))
                    }
                };
                let meta = kv_bucket(META_BUCKET, Duration::ZERO).await?;
                let used = kv_bucket(USED_BUCKET, Duration::ZERO).await?;
                let lease_kv = kv_bucket(LEASE_BUCKET, c.lease_ttl).await?;
                let snapshots = match js.get_object_store(SNAPSHOT_BUCKET).await {
                    Ok(o) => o,
                    Err(_) => js
                        .create_object_store(object_store::Config {
                            bucket: SNAPSHOT_BUCKET.into(),
                            storage: stream::StorageType::File,
                            num_replicas: c.replicas,
                            ..Default::default()
                        })
                        .await
                        .map_err(|e| format!("object store {SNAPSHOT_BUCKET}: {e}"))?,
                };
                let leases = Arc::new(Leases::new(lease_kv, c.advertise.clone(), c.lease_ttl));
                Ok::<_, String>((js, stream, meta, used, snapshots, leases))
            })
            .map_err(|e| unusable(&e))?;
        let renewing = Arc::downgrade(&leases);
        let every = config.lease_ttl / 4;
        runtime.spawn(async move {
            let mut tick = tokio::time::interval(every);
            tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
            loop {
                tick.tick().await;
                let Some(leases) = renewing.upgrade() else { return };
                leases.renew_all().await;
            }
        });
        let appender =
            Appender { js: js.clone(), stream: stream.clone(), leases: leases.clone(), held: Arc::default() };
        Ok(JetStreamStore {
            runtime: Some(runtime),
            js,
            stream,
            meta,
            used,
            snapshots,
            leases,
            appender,
            writers: Mutex::default(),
            config,
        })
    }

    pub fn url(&self) -> &str {
        &self.config.url
    }

    pub fn leases(&self) -> &Leases {
        &self.leases
    }

    /// Who holds the lease of `id` now if another replica does, as the
    /// bucket says (`None`: nobody, or NATS did not answer soon).
    pub fn holder_elsewhere(&self, id: &str) -> Option<String> {
        let (appender, key) = (self.appender.clone(), id.to_string());
        self.block(async move { appender.holder_elsewhere(&key).await })
    }

    /// Runs `f` on the store's runtime and waits for it: callable from any
    /// thread, including (inside `block_in_place`) the server's runtime.
    fn block<T: Send + 'static>(&self, f: impl Future<Output = T> + Send + 'static) -> T {
        let (tx, rx) = std::sync::mpsc::sync_channel(1);
        self.runtime.as_ref().expect("the runtime lives until drop").spawn(async move {
            let _ = tx.send(f.await);
        });
        rx.recv().expect("the store's runtime finishes what it started")
    }

    /// Takes `id` over: its lease, then its metadata, newest snapshot and
    /// the log after it, then a claim on its subject so that a former
    /// holder can no longer append. The session as the actor recovers it.
    pub fn take_over(&self, id: &str) -> Result<StoredSession, TakeError> {
        let (leases, meta) = (self.leases.clone(), self.meta.clone());
        let key = id.to_string();
        self.block(async move {
            // An unknown id costs one read, not a lease.
            match meta.entry(&key).await {
                Ok(Some(e)) if e.operation == kv::Operation::Put => {}
                Ok(_) => return Err(TakeError::NotFound(key)),
                Err(e) => return Err(StoreError::nats(e).into()),
            }
            leases.take(&key).await
        })?;
        match self.load_held(id) {
            Ok(s) => Ok(s),
            Err(e) => {
                let (leases, key) = (self.leases.clone(), id.to_string());
                self.block(async move { leases.release(&key).await });
                Err(e)
            }
        }
    }

    fn load_held(&self, id: &str) -> Result<StoredSession, TakeError> {
        let (meta_kv, stream, js, snapshots) =
            (self.meta.clone(), self.stream.clone(), self.js.clone(), self.snapshots.clone());
        let instance = self.leases.instance().to_string();
        let key = id.to_string();
        let loaded = self.block(async move {
            let entry = meta_kv.entry(&key).await.map_err(StoreError::nats)?;
            let Some(entry) = entry.filter(|e| e.operation == kv::Operation::Put) else {
                return Ok(Err(TakeError::NotFound(key)));
            };
            let meta: Meta = serde_json::from_slice(&entry.value)
                .map_err(|e| StoreError::Corrupt(format!("`{key}`'s metadata: {e}")))?;
            let base = meta.snapshots.first().ok_or_else(|| StoreError::Corrupt(format!("`{key}` has no snapshot")))?;
            // The subject from the base snapshot's message on, read at the
            // stream's leader.
            let mut records = Vec::new();
            let mut last = 0;
            let mut from = base.from.max(1);
            loop {
                let m = stream.raw_message_builder().sequence(from).next_by_subject(subject(&key)).send().await;
                match m {
                    Ok(m) => {
                        last = m.sequence;
                        from = m.sequence + 1;
                        let record = Record::decode(&m.payload)
                            .map_err(|e| StoreError::Corrupt(format!("`{key}`'s log message {}: {e}", m.sequence)))?;
                        records.push((m.sequence, record));
                    }
                    Err(e) if e.kind() == stream::RawMessageErrorKind::NoMessageFound => break,
                    Err(e) => return Err(StoreError::nats(e)),
                }
            }
            let mut objects = HashMap::new();
            for r in &meta.snapshots {
                let mut object = snapshots.get(&r.object).await.map_err(StoreError::nats)?;
                let mut bytes = Vec::new();
                object.read_to_end(&mut bytes).await?;
                objects.insert(r.object.clone(), bytes);
            }
            // The claim moves the subject on: a former holder is fenced.
            let claim: Bytes = Record::Claim(instance.clone()).encode().into();
            let claimed = match publish(&js, &stream, &instance, &key, last, claim, 3).await {
                Ok(seq) => seq,
                // Another message followed what was read: read it again.
                Err(StoreError::TakenOver { .. }) => return Ok(Err(TakeError::MovedOn(key))),
                // Whether the claim landed does not matter (a claim changes
                // no session): the takeover failed, and nothing was applied.
                Err(StoreError::Unconfirmed { cause, .. }) => return Err(*cause),
                Err(e) => return Err(e),
            };
            Ok(Ok((meta, entry.revision, objects, records, claimed)))
        });
        let (mut meta, meta_revision, mut objects, records, claimed) = loaded??;
        let base_seq = meta.snapshots[0].seq;
        // Replay the records: an append at seq s replaces what was logged
        // from s on and clears the undo mark; a snapshot of an operation so
        // replaced belongs to a discarded branch.
        let mut log: Vec<LogEntry> = Vec::new();
        let mut recent = Vec::new();
        let mut undone = None;
        for (stream_seq, r) in records {
            match r {
                Record::Ops(entries) => {
                    let (Some(first), Some(lastop)) = (entries.first(), entries.last()) else { continue };
                    let (a, b) = (first.seq, lastop.seq);
                    recent.push((stream_seq, a, b));
                    log.retain(|e| e.seq < a);
                    log.extend(entries.into_iter().filter(|e| e.seq > base_seq));
                    undone = None;
                    meta.snapshots.retain(|r| r.seq == base_seq || r.seq < a || r.from >= stream_seq);
                }
                Record::Undone(from) => undone = from,
                Record::Claim(_) => {}
            }
        }
        if let Some(gap) = log.iter().zip(base_seq + 1..).find(|(e, seq)| e.seq != *seq) {
            return Err(StoreError::Corrupt(format!(
                "the log of `{id}` misses operation {} (it goes on at {})",
                gap.1, gap.0.seq
            ))
            .into());
        }
        let cells = meta.record.sides.iter().map(|&s| s as usize).product::<usize>();
        let mut scene = |r: &SnapshotRef| -> Result<StoredSnapshot, StoreError> {
            let bytes = objects.remove(&r.object).unwrap_or_default();
            let scene = clay_core::npz::from_bytes_limited(&bytes, cells.max(1))
                .and_then(|f| f.into_scene())
                .map_err(|e| StoreError::Corrupt(format!("snapshot {}: {e}", r.object)))?;
            Ok(StoredSnapshot { cut: Cut { seq: r.seq, step: r.step, run: r.run }, scene })
        };
        let base = scene(&meta.snapshots[0])?;
        let latest = match meta.snapshots[1..].iter().rev().find(|r| undone.is_none_or(|u| r.seq < u)) {
            Some(r) => Some(scene(r)?),
            None => None,
        };
        let stored = StoredSession { record: meta.record.clone(), base, latest, log, undone_from: undone };
        tracing::info!(session = %id, base = base_seq, log = stored.log.len(), "session taken over");
        self.appender.held.lock().insert(id.to_string(), Held { meta, meta_revision, last: claimed, recent, undone });
        Ok(stored)
    }

    /// The stored sessions but those in `skip` (the ones running here)
    /// whose ids come after `after` (from the first: `None`), in id order,
    /// at most `limit`: each one's record, newest snapshot and holder. A
    /// page of `limit` may have more after its last id; a shorter one is
    /// the end. Metadata that cannot be read is skipped (and logged). The
    /// bucket's keys are read one by one, keeping only the `limit` first.
    pub fn list(
        &self,
        skip: std::collections::HashSet<String>,
        after: Option<String>,
        limit: usize,
    ) -> Result<Vec<Listed>, StoreError> {
        use tokio_stream::StreamExt;
        let (meta_kv, used_kv, leases) = (self.meta.clone(), self.used.clone(), self.leases.clone());
        self.block(async move {
            let mut first = std::collections::BTreeSet::new();
            let mut stream = meta_kv.keys().await.map_err(StoreError::nats)?;
            while let Some(k) = stream.next().await {
                let k = k.map_err(StoreError::nats)?;
                if skip.contains(&k) || after.as_ref().is_some_and(|a| k <= *a) {
                    continue;
                }
                first.insert(k);
                if first.len() > limit {
                    first.pop_last();
                }
            }
            let keys: Vec<String> = first.into_iter().collect();
            let mut out = Vec::with_capacity(keys.len());
            for key in keys {
                let Some(bytes) = meta_kv.get(&key).await.map_err(StoreError::nats)? else { continue };
                let meta: Meta = match serde_json::from_slice(&bytes) {
                    Ok(m) => m,
                    Err(e) => {
                        tracing::warn!(session = %key, error = %e, "unreadable session metadata left out of the list");
                        continue;
                    }
                };
                let holder = leases.holder_of(&key).await?;
                let newest = meta.snapshots.last().map(|r| Cut { seq: r.seq, step: r.step, run: r.run });
                // Never used since it was made: its creation.
                let last_used_ms = used_at(&used_kv, &key).await?.unwrap_or(meta.record.created_unix_ms);
                out.push(Listed { record: meta.record, newest, holder, last_used_ms });
            }
            Ok(out)
        })
    }

    /// When `id` was last used, as the `clay-used` bucket says: `None`
    /// where no replica wrote it (a session from before the bucket, never
    /// used since).
    pub fn last_used(&self, id: &str) -> Result<Option<u64>, StoreError> {
        let (used_kv, key) = (self.used.clone(), id.to_string());
        self.block(async move { used_at(&used_kv, &key).await })
    }

    /// Releases the lease of `id`, whose local copy has stopped (it
    /// hibernated): any replica may take it over at once.
    pub fn release(&self, id: &str) {
        let (leases, key) = (self.leases.clone(), id.to_string());
        self.block(async move { leases.release(&key).await });
        self.appender.held.lock().remove(id);
    }

    /// Releases every lease this replica holds (the sessions have stopped).
    pub fn release_all(&self) {
        let leases = self.leases.clone();
        self.block(async move {
            for id in leases.ids() {
                leases.release(&id).await;
            }
        });
        self.appender.held.lock().clear();
    }

    fn spawn_writer(&self, id: &str) -> mpsc::UnboundedSender<Write> {
        let (tx, mut rx) = mpsc::unbounded_channel::<Write>();
        let (appender, id) = (self.appender.clone(), id.to_string());
        self.runtime.as_ref().expect("the runtime lives until drop").spawn(async move {
            // What queued while the last messages were out goes out
            // together: for small batches one message (one sync at a
            // server with `sync_interval: always`) for the actor's whole
            // pipeline of batches.
            while let Some(w) = rx.recv().await {
                let mut writes = vec![w];
                while let Ok(w) = rx.try_recv() {
                    writes.push(w);
                }
                appender.append(&id, writes).await;
            }
        });
        tx
    }

    /// `id` is not held here: the refusal names who holds it.
    fn not_held(&self, id: &str) -> StoreError {
        let (appender, key) = (self.appender.clone(), id.to_string());
        self.block(async move { appender.not_held(&key).await })
    }
}

/// `key`'s last use in the `clay-used` bucket, if one was written.
async fn used_at(used_kv: &kv::Store, key: &str) -> Result<Option<u64>, StoreError> {
    let used = used_kv.get(key).await.map_err(StoreError::nats)?;
    Ok(used.and_then(|b| std::str::from_utf8(&b).ok().and_then(|s| s.parse().ok())))
}

impl Store for JetStreamStore {
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError> {
        let id = record.id.clone();
        let bytes = clay_core::npz::scene_to_bytes(initial)?;
        let object = format!("{id}/0-0");
        let meta = Meta {
            format: META_FORMAT,
            record: record.clone(),
            snapshots: vec![SnapshotRef { seq: 0, step, object: object.clone(), from: 0, run: None }],
        };
        let json: Bytes = serde_json::to_vec(&meta).expect("metadata encodes").into();
        let (leases, snapshots, meta_kv) = (self.leases.clone(), self.snapshots.clone(), self.meta.clone());
        let (key, name) = (id.clone(), object);
        let revision = self.block(async move {
            leases.take(&key).await.map_err(|e| match e {
                TakeError::Store(e) => e,
                other => StoreError::IdTaken { id: key.clone(), holder: other.to_string() },
            })?;
            snapshots.put(name.as_str(), &mut bytes.as_slice()).await.map_err(StoreError::nats)?;
            // The write that makes the session: one that got no answer may
            // have landed.
            meta_kv.create(&key, json).await.map_err(|e| StoreError::unconfirmed(&key, StoreError::nats(e)))
        })?;
        self.appender
            .held
            .lock()
            .insert(id, Held { meta, meta_revision: revision, last: 0, recent: Vec::new(), undone: None });
        Ok(())
    }

    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError> {
        self.append_async(id, entries).blocking_recv().unwrap_or_else(|_| Err(StoreError::dropped(id)))
    }

    /// Queued behind the session's earlier appends, published by its writer
    /// task in order. A failed message drops the session here: an append
    /// that shared it has its fate, and every append after it is refused
    /// (the log never has a hole).
    fn append_async(&self, id: &str, entries: Vec<LogEntry>) -> Appended {
        let (reply, rx) = oneshot::channel();
        if entries.is_empty() {
            let _ = reply.send(Ok(()));
            return rx;
        }
        let mut w = Write { entries, reply };
        let mut writers = self.writers.lock();
        for _ in 0..2 {
            let writer = writers.entry(id.to_string()).or_insert_with(|| self.spawn_writer(id));
            match writer.send(w) {
                Ok(()) => return rx,
                Err(back) => {
                    w = back.0;
                    writers.remove(id);
                }
            }
        }
        let _ = w.reply.send(Err(StoreError::Closing));
        rx
    }

    fn snapshot(&self, id: &str, Cut { seq, step, run }: Cut, scene: &Scene, keep_from: u64) -> Result<(), StoreError> {
        if run.is_some() && !self.leases.holds(id) {
            return Err(self.not_held(id));
        }
        let (mut meta, revision, from, last) = {
            let held = self.appender.held.lock();
            let Some(h) = held.get(id) else {
                drop(held);
                return Err(self.not_held(id));
            };
            // The message holding operation `seq`: one this replica wrote or
            // read, or the one a kept snapshot of it names (0: the start).
            let from = h
                .recent
                .iter()
                .rev()
                .find(|(_, a, b)| (*a..=*b).contains(&seq))
                .map(|r| r.0)
                .or_else(|| h.meta.snapshots.iter().find(|r| r.seq == seq).map(|r| r.from))
                .or((seq == 0).then_some(0))
                .ok_or_else(|| StoreError::NotInLog { id: id.to_string(), seq })?;
            (h.meta.clone(), h.meta_revision, from, h.last)
        };
        let bytes = clay_core::npz::scene_to_bytes(scene)?;
        let object = match run {
            None => format!("{id}/{seq}-{from}"),
            Some(_) => format!("{id}/{seq}-{from}-{step}"),
        };
        let replaced: Vec<String> =
            meta.snapshots.iter().filter(|r| r.seq == seq && r.object != object).map(|r| r.object.clone()).collect();
        meta.snapshots.retain(|r| r.seq != seq);
        meta.snapshots.push(SnapshotRef { seq, step, object: object.clone(), from, run });
        meta.snapshots.sort_by_key(|r| r.seq);
        // The base: the newest snapshot that replays operation `keep_from`
        // on; older snapshots and the log before its message may go.
        let floor = meta.snapshots.iter().rposition(|r| r.seq <= keep_from.saturating_sub(1).min(seq)).unwrap_or(0);
        let dropped: Vec<String> = meta.snapshots.drain(..floor).map(|r| r.object).chain(replaced).collect();
        let purge_before = meta.snapshots[0].from;
        let json: Bytes = serde_json::to_vec(&meta).expect("metadata encodes").into();
        let (snapshots, meta_kv, stream) = (self.snapshots.clone(), self.meta.clone(), self.stream.clone());
        let key = id.to_string();
        let new_revision = self.block(async move {
            if run.is_some() {
                // The fence for a state later than the log says: nobody
                // appended or claimed since this replica last wrote or read.
                let end = match stream.get_last_raw_message_by_subject(&subject(&key)).await {
                    Ok(m) => m.sequence,
                    Err(e) if e.kind() == stream::LastRawMessageErrorKind::NoMessageFound => 0,
                    Err(e) => return Err(StoreError::nats(e)),
                };
                if end != last {
                    return Err(StoreError::MovedOn { id: key, end, expected: last });
                }
            }
            snapshots.put(object.as_str(), &mut bytes.as_slice()).await.map_err(StoreError::nats)?;
            let revision = meta_kv.update(&key, json, revision).await.map_err(StoreError::nats)?;
            if purge_before > 1
                && let Err(e) = stream.purge().filter(subject(&key)).sequence(purge_before).await
            {
                tracing::debug!(session = %key, error = %e, "purging the old log failed");
            }
            for old in dropped {
                if let Err(e) = snapshots.delete(&old).await {
                    tracing::debug!(session = %key, error = %e, "deleting an old snapshot failed");
                }
            }
            Ok::<_, StoreError>(revision)
        })?;
        if let Some(h) = self.appender.held.lock().get_mut(id) {
            h.meta = meta;
            h.meta_revision = new_revision;
            h.recent.retain(|r| r.0 >= purge_before);
        }
        Ok(())
    }

    fn set_undone(&self, id: &str, from: Option<u64>) -> Result<(), StoreError> {
        let last = self.appender.held.lock().get(id).map(|h| h.last).filter(|_| self.leases.holds(id));
        let Some(last) = last else { return Err(self.not_held(id)) };
        let appender = self.appender.clone();
        let key = id.to_string();
        let payload: Bytes = Record::Undone(from).encode().into();
        let seq = self.block(async move {
            let published =
                publish(&appender.js, &appender.stream, appender.leases.instance(), &key, last, payload, 3).await;
            appender.published(&key, published).await
        })?;
        // The mark moved the subject on: the next write expects it there
        // (expecting the position before it, the replica's own next append
        // or mark would look fenced).
        if let Some(h) = self.appender.held.lock().get_mut(id) {
            h.last = seq;
            h.undone = from;
        }
        Ok(())
    }

    fn delete(&self, id: &str) -> Result<(), StoreError> {
        self.writers.lock().remove(id);
        let held = self.appender.held.lock().remove(id);
        let (snapshots, meta_kv, used_kv, stream, leases) =
            (self.snapshots.clone(), self.meta.clone(), self.used.clone(), self.stream.clone(), self.leases.clone());
        let key = id.to_string();
        self.block(async move {
            stream.purge().filter(subject(&key)).await.map_err(StoreError::nats)?;
            for r in held.map(|h| h.meta.snapshots).unwrap_or_default() {
                let _ = snapshots.delete(&r.object).await;
            }
            meta_kv.purge(&key).await.map_err(StoreError::nats)?;
            used_kv.purge(&key).await.map_err(StoreError::nats)?;
            leases.release(&key).await;
            Ok(())
        })
    }

    /// Sessions are not loaded at start: each is taken over by the first
    /// replica that gets a call for it ([`JetStreamStore::take_over`]).
    fn load(&self) -> Result<Vec<Loaded>, StoreError> {
        Ok(Vec::new())
    }

    /// Replicas bring sessions back by takeover, which takes the lease
    /// first; a load without it would step a session another may hold.
    fn load_one(&self, id: &str) -> Result<Option<Loaded>, StoreError> {
        Err(StoreError::unusable(
            format!("session {id}"),
            "on JetStream a session comes back by takeover (its lease first), not by a plain load",
        ))
    }

    fn list_stored(&self) -> Result<Vec<Listed>, StoreError> {
        // Page by page: the bucket's keys are read again for each, but a
        // page's worth is all that is held besides what is returned.
        let mut all: Vec<Listed> = Vec::new();
        loop {
            let after = all.last().map(|l| l.record.id.clone());
            let page = self.list(Default::default(), after, MAX_LISTED)?;
            let end = page.len() < MAX_LISTED;
            all.extend(page);
            if end {
                return Ok(all);
            }
        }
    }

    /// In the `clay-used` bucket, one put a session still stored (a
    /// minute apart at most: the registry batches them); not one
    /// transaction, and a delete racing a put may leave its key behind
    /// (read as nothing: a key without metadata lists no session).
    fn touch(&self, used: &[(String, u64)]) -> Result<(), StoreError> {
        let (meta_kv, used_kv, used) = (self.meta.clone(), self.used.clone(), used.to_vec());
        self.block(async move {
            for (id, ms) in used {
                if meta_kv.get(&id).await.map_err(StoreError::nats)?.is_none() {
                    continue;
                }
                used_kv.put(&id, ms.to_string().into_bytes().into()).await.map_err(StoreError::nats)?;
            }
            Ok(())
        })
    }
}
