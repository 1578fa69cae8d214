//! Durable sessions: the one small trait the actor writes through, and its
//! embedded implementation on `redb` (pure Rust, ACID, fsync on commit).
//!
//! Layout of `DATA_DIR/`:
//! - `clayd.redb` with tables
//!   - `meta`: `"format"` → the store's format version ([`FORMAT`]);
//!   - `sessions`: session id → its record (JSON: params, sides, threads,
//!     creation time, token *hashes* — never the tokens);
//!   - `log`: (session id, seq) → the operation's step (8 bytes LE) and the
//!     operation (a `clay.v1.ToolCommand`, protobuf);
//!   - `snapshots`: session id → the newest snapshot's (seq, step, file);
//! - `snapshots/<id>-<seq>.npz`: state files (`clay_core::npz`, tools kept).
//!
//! Invariants:
//! - An operation is acknowledged only after the transaction holding it
//!   committed (redb fsyncs on commit). Appends from all sessions that wait
//!   at the same moment share one transaction (group commit).
//! - A snapshot is the state right after operation `seq` was applied,
//!   before any step after it; its file is written to a temporary name,
//!   fsynced, renamed and the directory fsynced before its reference is
//!   committed, and the file it replaces is removed only after that. So
//!   recovery (the newest snapshot, then the log after it) always finds
//!   what the reference names, and replays a tail bounded by the snapshot
//!   interval.
//! - The log holds every acknowledged operation after the snapshot, in seq
//!   order; deleting a session removes its record, log, reference and files.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use clay_core::{Operation, Scene};
use crossbeam_channel::{Receiver, Sender, unbounded};
use redb::{Database, ReadableDatabase, ReadableTable, TableDefinition};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The store's format version: a store written by a newer clayd is refused.
pub const FORMAT: u64 = 1;

const META: TableDefinition<&str, u64> = TableDefinition::new("meta");
const SESSIONS: TableDefinition<&str, &[u8]> = TableDefinition::new("sessions");
const LOG: TableDefinition<(&str, u64), &[u8]> = TableDefinition::new("log");
const SNAPSHOTS: TableDefinition<&str, &[u8]> = TableDefinition::new("snapshots");

#[derive(Debug, Error, Clone)]
pub enum StoreError {
    /// The disk is full: commands are refused as RESOURCE_EXHAUSTED.
    #[error("the store is full: {0}")]
    Full(String),
    /// Anything else that failed writing: UNAVAILABLE.
    #[error("the store failed: {0}")]
    Failed(String),
    /// The store cannot be used at all (corrupt, newer format, unwritable).
    #[error("{0}")]
    Unusable(String),
}

fn failed(e: impl std::fmt::Display) -> StoreError {
    let text = e.to_string();
    if text.contains("No space left") || text.contains("os error 28") || text.contains("quota") {
        StoreError::Full(text)
    } else {
        StoreError::Failed(text)
    }
}

/// What is kept of a session besides its log.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct SessionRecord {
    pub id: String,
    pub rule: u32,
    pub threshold: u32,
    pub alpha_q16: u32,
    pub seed: u64,
    pub threads: usize,
    pub sides: Vec<u32>,
    pub created_unix_ms: u64,
    pub owner_hash: String,
    pub viewer_hash: String,
}

/// One logged operation.
#[derive(Clone, Debug)]
pub struct LogEntry {
    pub seq: u64,
    pub step: u64,
    pub op: Operation,
}

/// A session as recovery finds it.
pub struct StoredSession {
    pub record: SessionRecord,
    /// The state right after operation `snapshot_seq` (0: the initial
    /// state), at `snapshot_step`.
    pub snapshot: Scene,
    pub snapshot_seq: u64,
    pub snapshot_step: u64,
    /// The operations after the snapshot, in order.
    pub tail: Vec<LogEntry>,
}

/// A stored session, or the id of one that cannot be read and why.
pub type Loaded = Result<StoredSession, (String, String)>;

/// Where sessions are kept. The actor calls it from its own thread; every
/// call is blocking and returns once the data is durable.
pub trait Store: Send + Sync + 'static {
    /// Stores a new session whose initial state is `initial` at `step`.
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError>;
    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError>;
    fn snapshot(&self, id: &str, seq: u64, step: u64, scene: &Scene) -> Result<(), StoreError>;
    fn delete(&self, id: &str) -> Result<(), StoreError>;
    /// Every stored session; one that cannot be read comes back as its id
    /// and the reason, without stopping the others.
    fn load(&self) -> Result<Vec<Loaded>, StoreError>;
}

enum Request {
    Append { id: String, entries: Vec<LogEntry>, reply: Sender<Result<(), StoreError>> },
}

/// The embedded store.
pub struct RedbStore {
    db: Arc<Database>,
    dir: PathBuf,
    /// `None` only while dropping: closing it ends the committer.
    appends: Option<Sender<Request>>,
    committer: Option<std::thread::JoinHandle<()>>,
}

impl Drop for RedbStore {
    fn drop(&mut self) {
        // The committer holds the database open: let it finish first, so
        // that the file is closed when the store is gone.
        self.appends.take();
        if let Some(t) = self.committer.take() {
            let _ = t.join();
        }
    }
}

fn encode_op(e: &LogEntry) -> Vec<u8> {
    use prost::Message;
    let mut out = e.step.to_le_bytes().to_vec();
    crate::convert::operation_to_pb(&e.op).encode(&mut out).expect("a Vec grows");
    out
}

fn decode_op(seq: u64, bytes: &[u8]) -> Result<LogEntry, String> {
    use prost::Message;
    if bytes.len() < 8 {
        return Err(format!("log entry {seq} is truncated"));
    }
    let step = u64::from_le_bytes(bytes[..8].try_into().expect("8 bytes"));
    let cmd = clay_proto::v1::ToolCommand::decode(&bytes[8..]).map_err(|e| format!("log entry {seq}: {e}"))?;
    let op = crate::convert::operation(&cmd, usize::MAX).map_err(|e| format!("log entry {seq}: {e}"))?;
    Ok(LogEntry { seq, step, op })
}

fn sync_dir(dir: &Path) -> std::io::Result<()> {
    File::open(dir)?.sync_all()
}

impl RedbStore {
    /// Opens (or creates) the store in `dir`. A corrupt file, a newer
    /// format or an unwritable directory is refused with a message naming
    /// the file.
    pub fn open(dir: &Path) -> Result<RedbStore, StoreError> {
        let unusable =
            |what: &Path, e: &dyn std::fmt::Display| StoreError::Unusable(format!("{}: {e}", what.display()));
        std::fs::create_dir_all(dir.join("snapshots")).map_err(|e| unusable(dir, &e))?;
        let probe = dir.join(".write-probe");
        std::fs::write(&probe, b"").map_err(|e| unusable(dir, &format!("not writable: {e}")))?;
        let _ = std::fs::remove_file(&probe);
        let file = dir.join("clayd.redb");
        let db = Database::create(&file).map_err(|e| unusable(&file, &format!("cannot open the store: {e}")))?;
        let tx = db.begin_write().map_err(|e| unusable(&file, &e))?;
        {
            let mut meta = tx.open_table(META).map_err(|e| unusable(&file, &e))?;
            let format = meta.get("format").map_err(|e| unusable(&file, &e))?.map(|v| v.value());
            match format {
                Some(f) if f > FORMAT => {
                    return Err(unusable(
                        &file,
                        &format!("store format {f} is newer than this clayd's ({FORMAT}); use a newer clayd"),
                    ));
                }
                Some(_) => {}
                None => {
                    meta.insert("format", FORMAT).map_err(|e| unusable(&file, &e))?;
                }
            }
            tx.open_table(SESSIONS).map_err(|e| unusable(&file, &e))?;
            tx.open_table(LOG).map_err(|e| unusable(&file, &e))?;
            tx.open_table(SNAPSHOTS).map_err(|e| unusable(&file, &e))?;
        }
        tx.commit().map_err(|e| unusable(&file, &e))?;
        let db = Arc::new(db);
        let (appends, requests) = unbounded();
        let committer = db.clone();
        let committer = std::thread::Builder::new()
            .name("clayd-store".into())
            .spawn(move || group_commit(&committer, requests))
            .map_err(|e| unusable(dir, &e))?;
        Ok(RedbStore { db, dir: dir.to_path_buf(), appends: Some(appends), committer: Some(committer) })
    }

    fn snapshot_path(&self, id: &str, seq: u64) -> PathBuf {
        self.dir.join("snapshots").join(format!("{id}-{seq}.npz"))
    }

    fn write_snapshot_file(&self, id: &str, seq: u64, scene: &Scene) -> Result<String, StoreError> {
        let bytes = clay_core::npz::scene_to_bytes(scene).map_err(failed)?;
        let path = self.snapshot_path(id, seq);
        let tmp = path.with_extension("npz.tmp");
        let mut f = File::create(&tmp).map_err(failed)?;
        f.write_all(&bytes).map_err(failed)?;
        f.sync_all().map_err(failed)?;
        std::fs::rename(&tmp, &path).map_err(failed)?;
        sync_dir(&self.dir.join("snapshots")).map_err(failed)?;
        Ok(path.file_name().expect("a file name").to_string_lossy().into_owned())
    }

    fn snapshot_ref(seq: u64, step: u64, file: &str) -> Vec<u8> {
        let mut v = seq.to_le_bytes().to_vec();
        v.extend_from_slice(&step.to_le_bytes());
        v.extend_from_slice(file.as_bytes());
        v
    }

    fn parse_ref(v: &[u8]) -> Option<(u64, u64, String)> {
        (v.len() > 16).then(|| {
            (
                u64::from_le_bytes(v[..8].try_into().expect("8")),
                u64::from_le_bytes(v[8..16].try_into().expect("8")),
                String::from_utf8_lossy(&v[16..]).into_owned(),
            )
        })
    }

    fn set_snapshot(&self, id: &str, seq: u64, step: u64, scene: &Scene) -> Result<(), StoreError> {
        let file = self.write_snapshot_file(id, seq, scene)?;
        let tx = self.db.begin_write().map_err(failed)?;
        let old = {
            let mut snaps = tx.open_table(SNAPSHOTS).map_err(failed)?;
            let old = snaps.get(id).map_err(failed)?.and_then(|v| Self::parse_ref(v.value()));
            snaps.insert(id, Self::snapshot_ref(seq, step, &file).as_slice()).map_err(failed)?;
            // The log before the snapshot is no longer needed for recovery.
            let mut log = tx.open_table(LOG).map_err(failed)?;
            log.retain_in((id, 0)..=(id, seq), |_, _| false).map_err(failed)?;
            old
        };
        tx.commit().map_err(failed)?;
        if let Some((_, _, old_file)) = old
            && old_file != file
        {
            let _ = std::fs::remove_file(self.dir.join("snapshots").join(old_file));
        }
        Ok(())
    }
}

/// The committer: takes every append waiting now, writes them in one
/// transaction, commits (fsync), then answers each.
fn group_commit(db: &Database, requests: Receiver<Request>) {
    while let Ok(first) = requests.recv() {
        let mut batch = vec![first];
        batch.extend(requests.try_iter());
        let result = (|| {
            let tx = db.begin_write().map_err(failed)?;
            {
                let mut log = tx.open_table(LOG).map_err(failed)?;
                for Request::Append { id, entries, .. } in &batch {
                    for e in entries {
                        log.insert((id.as_str(), e.seq), encode_op(e).as_slice()).map_err(failed)?;
                    }
                }
            }
            tx.commit().map_err(failed)
        })();
        metrics::counter!("clay_store_commits_total").increment(1);
        for Request::Append { reply, .. } in batch {
            let _ = reply.send(result.clone());
        }
    }
}

impl Store for RedbStore {
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError> {
        self.set_snapshot(&record.id, 0, step, initial)?;
        let tx = self.db.begin_write().map_err(failed)?;
        {
            let mut sessions = tx.open_table(SESSIONS).map_err(failed)?;
            let json = serde_json::to_vec(record).map_err(failed)?;
            sessions.insert(record.id.as_str(), json.as_slice()).map_err(failed)?;
        }
        tx.commit().map_err(failed)
    }

    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError> {
        if entries.is_empty() {
            return Ok(());
        }
        let (reply, rx) = crossbeam_channel::bounded(1);
        self.appends
            .as_ref()
            .ok_or_else(|| StoreError::Failed("the store is closing".into()))?
            .send(Request::Append { id: id.to_string(), entries, reply })
            .map_err(|_| StoreError::Failed("the store's committer stopped".into()))?;
        rx.recv().map_err(|_| StoreError::Failed("the store's committer stopped".into()))?
    }

    fn snapshot(&self, id: &str, seq: u64, step: u64, scene: &Scene) -> Result<(), StoreError> {
        self.set_snapshot(id, seq, step, scene)
    }

    fn delete(&self, id: &str) -> Result<(), StoreError> {
        let tx = self.db.begin_write().map_err(failed)?;
        let snap = {
            let mut sessions = tx.open_table(SESSIONS).map_err(failed)?;
            sessions.remove(id).map_err(failed)?;
            let mut log = tx.open_table(LOG).map_err(failed)?;
            log.retain_in((id, 0)..=(id, u64::MAX), |_, _| false).map_err(failed)?;
            let mut snaps = tx.open_table(SNAPSHOTS).map_err(failed)?;
            snaps.remove(id).map_err(failed)?.and_then(|v| Self::parse_ref(v.value()))
        };
        tx.commit().map_err(failed)?;
        if let Some((_, _, file)) = snap {
            let _ = std::fs::remove_file(self.dir.join("snapshots").join(file));
        }
        Ok(())
    }

    fn load(&self) -> Result<Vec<Loaded>, StoreError> {
        let tx = self.db.begin_read().map_err(failed)?;
        let sessions = tx.open_table(SESSIONS).map_err(failed)?;
        let log = tx.open_table(LOG).map_err(failed)?;
        let snaps = tx.open_table(SNAPSHOTS).map_err(failed)?;
        let mut out = Vec::new();
        for row in sessions.iter().map_err(failed)? {
            let (k, v) = row.map_err(failed)?;
            let id = k.value().to_string();
            let one = (|| -> Result<StoredSession, String> {
                let record: SessionRecord =
                    serde_json::from_slice(v.value()).map_err(|e| format!("session record: {e}"))?;
                let (seq, step, file) = snaps
                    .get(id.as_str())
                    .map_err(|e| e.to_string())?
                    .and_then(|v| Self::parse_ref(v.value()))
                    .ok_or("no snapshot reference")?;
                let path = self.dir.join("snapshots").join(&file);
                let cells = record.sides.iter().map(|&s| s as usize).product::<usize>();
                let scene = clay_core::npz::load_limited(&path, cells.max(1))
                    .and_then(|f| f.into_scene())
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                let mut tail = Vec::new();
                for row in log.range((id.as_str(), seq + 1)..=(id.as_str(), u64::MAX)).map_err(|e| e.to_string())? {
                    let (k, v) = row.map_err(|e| e.to_string())?;
                    tail.push(decode_op(k.value().1, v.value())?);
                }
                Ok(StoredSession { record, snapshot: scene, snapshot_seq: seq, snapshot_step: step, tail })
            })();
            out.push(one.map_err(|why| (id, why)));
        }
        Ok(out)
    }
}
