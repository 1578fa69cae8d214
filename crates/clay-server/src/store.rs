//! Durable sessions: the one small trait the actor writes through, and its
//! embedded implementation on `redb` (pure Rust, ACID, fsync on commit).
//!
//! Layout of `DATA_DIR/`:
//! - `clayd.redb` with tables
//!   - `meta`: `"format"` → the store's format version ([`FORMAT`]);
//!   - `sessions`: session id → its record (JSON: params, sides, threads,
//!     creation time, token *hashes* — never the tokens);
//!   - `log`: (session id, seq) → the operation's step (8 bytes LE), the
//!     run it found (steps 8 bytes LE, then a flags byte: bit 0 quiet,
//!     bits 1–2 running/stable/capped) and the operation (a
//!     `clay.v1.ToolCommand`, protobuf);
//!   - `snapshot_refs`: (session id, seq) → the step (8 bytes LE), for a
//!     snapshot cut later than right after operation `seq` (a drain's) the
//!     run it was cut in (`0xFF`, steps 8 bytes LE, the flags byte of `log`),
//!     then the file name (UTF-8, so never starting with `0xFF`);
//!   - `undone`: session id → the first undone seq (absent: none undone);
//! - `snapshots/<id>-<seq>.npz`: state files (`clay_core::npz`, tools kept).
//!
//! Invariants:
//! - An operation is acknowledged only after the transaction holding it
//!   committed (redb fsyncs on commit). Appends from all sessions that wait
//!   at the same moment share one transaction (group commit).
//! - A snapshot is the state right after operation `seq` was applied,
//!   before any step after it, or (a drain's, which says so with its run) the
//!   state at a later step of the run operation `seq` began, with no
//!   operation after `seq` applied; its file is written to a temporary name,
//!   fsynced, renamed and the directory fsynced before its reference is
//!   committed, and a file is removed only after the commit that dropped
//!   its reference. So recovery always finds what the references name.
//! - Kept per session: the newest snapshot from which the whole undo window
//!   replays (the *base*), every newer snapshot, and every logged operation
//!   after the base, undone ones included, in seq order. Recovery rebuilds
//!   the state from the newest snapshot before the undone operations plus
//!   the log after it (a tail bounded by the snapshot interval), and the
//!   undo window from the base.
//! - Appending operation `s` discards what is stored from `s` on (the redo
//!   branch an undo left) and the undo mark, in the same transaction; an
//!   undo or redo commits its mark before the session changes.
//! - Deleting a session removes its record, log, references, mark and files.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use clay_core::{Operation, Scene};
use crossbeam_channel::{Receiver, Sender, unbounded};

use crate::session::RunState;
use redb::{Database, ReadableDatabase, ReadableTable, TableDefinition};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The store's format version: a store written by a newer clayd is refused.
/// Format 1 (one snapshot per session, no run in the log) is upgraded in
/// place on open; format 2 (no run in snapshot references) is format 3
/// without drain snapshots, read as it is.
pub const FORMAT: u64 = 3;

const META: TableDefinition<&str, u64> = TableDefinition::new("meta");
const SESSIONS: TableDefinition<&str, &[u8]> = TableDefinition::new("sessions");
const LOG: TableDefinition<(&str, u64), &[u8]> = TableDefinition::new("log");
const SNAPSHOT_REFS: TableDefinition<(&str, u64), &[u8]> = TableDefinition::new("snapshot_refs");
const UNDONE: TableDefinition<&str, u64> = TableDefinition::new("undone");
/// Format 1's table: session id → the one snapshot's (seq, step, file).
const SNAPSHOTS_V1: TableDefinition<&str, &[u8]> = TableDefinition::new("snapshots");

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
    // ENOSPC, EDQUOT, and EFBIG (a file-size limit: full as far as we can tell).
    let full = ["No space left", "os error 28", "os error 122", "quota", "os error 27", "File too large"];
    if full.iter().any(|f| text.contains(f)) { StoreError::Full(text) } else { StoreError::Failed(text) }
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

/// The run an operation found when it landed (SPEC §8: undoing it returns
/// the session to this run, at rest or running); also the run a snapshot
/// was cut in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Landed {
    pub state: RunState,
    /// Steps that run had taken.
    pub run_steps: u64,
    /// Its last step moved nothing.
    pub quiet: bool,
}

/// One logged operation.
#[derive(Clone, Debug)]
pub struct LogEntry {
    pub seq: u64,
    pub step: u64,
    pub op: Operation,
    pub landed: Landed,
    /// The command's idempotency key, if it had one.
    pub key: Option<String>,
}

/// Where a snapshot was cut: right after operation `seq` (0: the initial
/// state), at `step`; or, with `run`, at a later `step` of the run that
/// operation began (the session stored as it stopped), in that run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cut {
    pub seq: u64,
    pub step: u64,
    pub run: Option<Landed>,
}

impl Cut {
    /// Right after operation `seq`, at `step`, before any step of its run.
    pub fn after(seq: u64, step: u64) -> Cut {
        Cut { seq, step, run: None }
    }

    /// Whether the session can go on from here given the operations logged
    /// after it: a cut later in a run must precede, in steps, every
    /// operation logged after its own (a former holder's late snapshot must
    /// never put the session past an operation).
    pub fn fits(&self, log: &[LogEntry]) -> bool {
        self.run.is_none() || log.iter().filter(|e| e.seq > self.seq).all(|e| e.step >= self.step)
    }
}

/// A stored state and where it was cut.
pub struct StoredSnapshot {
    pub cut: Cut,
    pub scene: Scene,
}

/// A session as recovery finds it.
pub struct StoredSession {
    pub record: SessionRecord,
    /// The oldest kept snapshot: the undo window starts after it.
    pub base: StoredSnapshot,
    /// The newest snapshot before the undone operations, when newer than
    /// the base: the state is rebuilt from it.
    pub latest: Option<StoredSnapshot>,
    /// Every kept operation after the base, in order, undone ones included.
    pub log: Vec<LogEntry>,
    /// The first undone seq, if an undo is in effect.
    pub undone_from: Option<u64>,
}

/// A stored session that cannot be rebuilt: it is shown failed, so that
/// its owner (if its record is readable) or an admin can see why and
/// delete it.
#[derive(Debug)]
pub struct Unreadable {
    pub id: String,
    pub record: Option<SessionRecord>,
    pub why: String,
}

/// A stored session, or one that cannot be read and why.
pub type Loaded = Result<StoredSession, Unreadable>;

/// Where sessions are kept. The actor calls it from its own thread; every
/// call is blocking and returns once the data is durable.
pub trait Store: Send + Sync + 'static {
    /// Stores a new session whose initial state is `initial` at `step`.
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError>;
    /// Stores operations with consecutive seqs. Appending seq `s` discards
    /// whatever is stored from `s` on and the undo mark (a new operation
    /// after an undo discards the redo branch).
    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError>;
    /// [`Store::append`] without waiting: the result comes on the receiver,
    /// so that a session can apply its next batch while this one commits.
    /// Appends of one session are committed in the order they are made; an
    /// append that does not follow the last committed one of its session
    /// (`seq` past last + 1, after a failed commit) is refused, so the log
    /// never has a hole.
    fn append_async(&self, id: &str, entries: Vec<LogEntry>) -> tokio::sync::oneshot::Receiver<Result<(), StoreError>> {
        let (tx, rx) = tokio::sync::oneshot::channel();
        let _ = tx.send(self.append(id, entries));
        rx
    }
    /// Stores `scene`, cut at `cut` (a cut later in a run only as the
    /// session stops: no later operation applied). It replaces a snapshot of
    /// the same seq. What replays operations `keep_from..` must stay; older
    /// snapshots and log entries may go.
    fn snapshot(&self, id: &str, cut: Cut, scene: &Scene, keep_from: u64) -> Result<(), StoreError>;
    /// Marks the operations from seq `from` on as undone (`None`: none).
    fn set_undone(&self, id: &str, from: Option<u64>) -> Result<(), StoreError>;
    fn delete(&self, id: &str) -> Result<(), StoreError>;
    /// Every stored session; one that cannot be read comes back as its id
    /// and the reason, without stopping the others.
    fn load(&self) -> Result<Vec<Loaded>, StoreError>;
}

enum Reply {
    Wait(Sender<Result<(), StoreError>>),
    Later(tokio::sync::oneshot::Sender<Result<(), StoreError>>),
}

impl Reply {
    fn send(self, r: Result<(), StoreError>) {
        match self {
            Reply::Wait(tx) => {
                let _ = tx.send(r);
            }
            Reply::Later(tx) => {
                let _ = tx.send(r);
            }
        }
    }
}

enum Request {
    Append { id: String, entries: Vec<LogEntry>, reply: Reply },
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

pub(crate) fn landed_flags(l: &Landed) -> u8 {
    let state = match l.state {
        RunState::Running => 0,
        RunState::Stable => 1,
        RunState::Capped => 2,
    };
    u8::from(l.quiet) | (state << 1)
}

/// The run of `landed_flags` and a step count.
pub(crate) fn landed_from(run_steps: u64, flags: u8) -> Result<Landed, String> {
    let state = match flags >> 1 {
        0 => RunState::Running,
        1 => RunState::Stable,
        2 => RunState::Capped,
        n => return Err(format!("run state {n} is not one")),
    };
    Ok(Landed { state, run_steps, quiet: flags & 1 == 1 })
}

fn encode_op(e: &LogEntry) -> Vec<u8> {
    use prost::Message;
    let mut out = Vec::with_capacity(64);
    out.extend_from_slice(&e.step.to_le_bytes());
    out.extend_from_slice(&e.landed.run_steps.to_le_bytes());
    out.push(landed_flags(&e.landed));
    crate::convert::logged_to_pb(&e.op, e.key.as_deref()).encode(&mut out).expect("a Vec grows");
    out
}

/// The part of a log value before the operation.
const ENTRY_HEAD: usize = 17;

fn decode_op(seq: u64, bytes: &[u8]) -> Result<LogEntry, String> {
    use prost::Message;
    if bytes.len() < ENTRY_HEAD {
        return Err(format!("log entry {seq} is truncated"));
    }
    let word = |at: usize| u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"));
    let landed = landed_from(word(8), bytes[16]).map_err(|e| format!("log entry {seq}: {e}"))?;
    let cmd = clay_proto::v1::ToolCommand::decode(&bytes[ENTRY_HEAD..]).map_err(|e| format!("log entry {seq}: {e}"))?;
    let op = crate::convert::operation(&cmd, usize::MAX).map_err(|e| format!("log entry {seq}: {e}"))?;
    Ok(LogEntry { seq, step: word(0), op, landed, key: crate::convert::logged_key(&cmd) })
}

fn sync_dir(dir: &Path) -> std::io::Result<()> {
    File::open(dir)?.sync_all()
}

/// Marks a reference that carries a run (no file name starts with it: it
/// is not UTF-8).
const RUN_MARK: u8 = 0xFF;

fn snapshot_ref(step: u64, run: Option<Landed>, file: &str) -> Vec<u8> {
    let mut v = step.to_le_bytes().to_vec();
    if let Some(run) = run {
        v.push(RUN_MARK);
        v.extend_from_slice(&run.run_steps.to_le_bytes());
        v.push(landed_flags(&run));
    }
    v.extend_from_slice(file.as_bytes());
    v
}

/// A reference's step, run and file name.
fn parse_ref(v: &[u8]) -> Result<(u64, Option<Landed>, String), String> {
    let short = || "is truncated".to_string();
    let step = u64::from_le_bytes(v.get(..8).ok_or_else(short)?.try_into().expect("8"));
    let (run, file) = match v.get(8) {
        Some(&RUN_MARK) => {
            let steps = u64::from_le_bytes(v.get(9..17).ok_or_else(short)?.try_into().expect("8"));
            let flags = *v.get(17).ok_or_else(short)?;
            (Some(landed_from(steps, flags)?), &v[18..])
        }
        _ => (None, &v[8..]),
    };
    if file.is_empty() {
        return Err(short());
    }
    Ok((step, run, String::from_utf8_lossy(file).into_owned()))
}

/// Format 1 → 2: the one snapshot reference per session moves to
/// `snapshot_refs`, and log entries get a run ("running, 0 steps": format 1
/// did not record it, so undoing to such an entry resumes a run there).
fn upgrade_from_v1(tx: &redb::WriteTransaction) -> Result<(), redb::Error> {
    {
        let old = tx.open_table(SNAPSHOTS_V1)?;
        let mut refs = tx.open_table(SNAPSHOT_REFS)?;
        for row in old.iter()? {
            let (k, v) = row?;
            let v = v.value();
            if v.len() > 16 {
                let seq = u64::from_le_bytes(v[..8].try_into().expect("8"));
                refs.insert((k.value(), seq), &v[8..])?;
            }
        }
    }
    tx.delete_table(SNAPSHOTS_V1)?;
    let mut log = tx.open_table(LOG)?;
    let rows: Vec<((String, u64), Vec<u8>)> = log
        .iter()?
        .map(|row| row.map(|(k, v)| ((k.value().0.to_string(), k.value().1), v.value().to_vec())))
        .collect::<Result<_, _>>()?;
    for ((id, seq), v) in rows {
        if v.len() >= 8 {
            let mut new = v[..8].to_vec();
            new.extend_from_slice(&[0; 9]);
            new.extend_from_slice(&v[8..]);
            log.insert((id.as_str(), seq), new.as_slice())?;
        }
    }
    Ok(())
}

impl RedbStore {
    /// Opens (or creates) the store in `dir`. A corrupt file, a newer
    /// format or an unwritable directory is refused with a message naming
    /// the file.
    pub fn open(dir: &Path) -> Result<RedbStore, StoreError> {
        Self::open_with(dir, |file| Database::create(file))
    }

    /// Opens the store with `open` making the database (a test gives it a
    /// storage backend of its own).
    pub fn open_with(
        dir: &Path,
        open: impl FnOnce(&Path) -> Result<Database, redb::DatabaseError>,
    ) -> Result<RedbStore, StoreError> {
        let unusable =
            |what: &Path, e: &dyn std::fmt::Display| StoreError::Unusable(format!("{}: {e}", what.display()));
        std::fs::create_dir_all(dir.join("snapshots")).map_err(|e| unusable(dir, &e))?;
        let probe = dir.join(".write-probe");
        std::fs::write(&probe, b"").map_err(|e| unusable(dir, &format!("not writable: {e}")))?;
        let _ = std::fs::remove_file(&probe);
        let file = dir.join("clayd.redb");
        let db = open(&file).map_err(|e| unusable(&file, &format!("cannot open the store: {e}")))?;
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
                Some(FORMAT) => {}
                // References without a run read as they are.
                Some(2) => {
                    meta.insert("format", FORMAT).map_err(|e| unusable(&file, &e))?;
                    tracing::info!(file = %file.display(), "store upgraded from format 2 to {FORMAT}");
                }
                Some(1) => {
                    upgrade_from_v1(&tx).map_err(|e| unusable(&file, &format!("upgrading from format 1: {e}")))?;
                    meta.insert("format", FORMAT).map_err(|e| unusable(&file, &e))?;
                    tracing::info!(file = %file.display(), "store upgraded from format 1 to {FORMAT}");
                }
                Some(f) => return Err(unusable(&file, &format!("store format {f} is not one this clayd reads"))),
                None => {
                    meta.insert("format", FORMAT).map_err(|e| unusable(&file, &e))?;
                }
            }
            tx.open_table(SESSIONS).map_err(|e| unusable(&file, &e))?;
            tx.open_table(LOG).map_err(|e| unusable(&file, &e))?;
            tx.open_table(SNAPSHOT_REFS).map_err(|e| unusable(&file, &e))?;
            tx.open_table(UNDONE).map_err(|e| unusable(&file, &e))?;
        }
        tx.commit().map_err(|e| unusable(&file, &e))?;
        let db = Arc::new(db);
        let (appends, requests) = unbounded();
        let committer = db.clone();
        let snapshots = dir.join("snapshots");
        let committer = std::thread::Builder::new()
            .name("clayd-store".into())
            .spawn(move || group_commit(&committer, &snapshots, requests))
            .map_err(|e| unusable(dir, &e))?;
        Ok(RedbStore { db, dir: dir.to_path_buf(), appends: Some(appends), committer: Some(committer) })
    }

    fn snapshots_dir(&self) -> PathBuf {
        self.dir.join("snapshots")
    }

    /// Writes a snapshot's file: `<id>-<seq>.npz`, or `<id>-<seq>-<step>.npz`
    /// for one cut later in a run, so that it never overwrites the file a
    /// committed reference of the same seq names.
    fn write_snapshot_file(&self, id: &str, seq: u64, later: Option<u64>, scene: &Scene) -> Result<String, StoreError> {
        let bytes = clay_core::npz::scene_to_bytes(scene).map_err(failed)?;
        let name = match later {
            None => format!("{id}-{seq}.npz"),
            Some(step) => format!("{id}-{seq}-{step}.npz"),
        };
        let path = self.snapshots_dir().join(name);
        let tmp = path.with_extension("npz.tmp");
        let mut f = File::create(&tmp).map_err(failed)?;
        f.write_all(&bytes).map_err(failed)?;
        f.sync_all().map_err(failed)?;
        std::fs::rename(&tmp, &path).map_err(failed)?;
        sync_dir(&self.snapshots_dir()).map_err(failed)?;
        Ok(path.file_name().expect("a file name").to_string_lossy().into_owned())
    }

    fn set_snapshot(
        &self,
        id: &str,
        Cut { seq, step, run }: Cut,
        scene: &Scene,
        keep_from: u64,
    ) -> Result<(), StoreError> {
        let file = self.write_snapshot_file(id, seq, run.map(|_| step), scene)?;
        let tx = self.db.begin_write().map_err(failed)?;
        let dropped = {
            let mut refs = tx.open_table(SNAPSHOT_REFS).map_err(failed)?;
            let replaced = refs
                .insert((id, seq), snapshot_ref(step, run, &file).as_slice())
                .map_err(failed)?
                .and_then(|old| parse_ref(old.value()).ok().map(|r| r.2));
            // The base: the newest snapshot that replays operation
            // `keep_from` on. What is older is no longer needed.
            let floor = refs
                .range((id, 0)..=(id, keep_from.saturating_sub(1).min(seq)))
                .map_err(failed)?
                .next_back()
                .transpose()
                .map_err(failed)?
                .map(|(k, _)| k.value().1);
            let mut dropped: Vec<String> = replaced.into_iter().collect();
            if let Some(floor) = floor {
                dropped.extend(drop_refs(&mut refs, id, 0..floor)?);
                let mut log = tx.open_table(LOG).map_err(failed)?;
                log.retain_in((id, 0)..=(id, floor), |_, _| false).map_err(failed)?;
            }
            dropped
        };
        tx.commit().map_err(failed)?;
        for name in dropped.into_iter().filter(|n| *n != file) {
            let _ = std::fs::remove_file(self.snapshots_dir().join(name));
        }
        Ok(())
    }
}

/// The snapshot references of session `id` with seqs in `seqs`, removed in
/// `tx`; returns their files, to delete once `tx` committed.
fn drop_refs(
    refs: &mut redb::Table<(&'static str, u64), &'static [u8]>,
    id: &str,
    seqs: std::ops::Range<u64>,
) -> Result<Vec<String>, StoreError> {
    let mut gone = Vec::new();
    for row in refs.range((id, seqs.start)..(id, seqs.end)).map_err(failed)? {
        let (k, v) = row.map_err(failed)?;
        gone.push((k.value().1, parse_ref(v.value()).ok().map(|r| r.2)));
    }
    for (seq, _) in &gone {
        refs.remove((id, *seq)).map_err(failed)?;
    }
    Ok(gone.into_iter().filter_map(|(_, f)| f).collect())
}

/// The committer: takes every append waiting now, writes them in one
/// transaction, commits (fsync), then answers each.
fn group_commit(db: &Database, snapshots: &Path, requests: Receiver<Request>) {
    // The last committed seq of each session seen: a later append must
    // follow it (or go back, after an undo), never skip past it.
    let mut last: std::collections::HashMap<String, u64> = std::collections::HashMap::new();
    while let Ok(first) = requests.recv() {
        // Each append must follow the last committed one of its session,
        // or the one before it in this transaction.
        let mut batch = Vec::new();
        let mut next: std::collections::HashMap<String, u64> = std::collections::HashMap::new();
        for r in std::iter::once(first).chain(requests.try_iter()) {
            let Request::Append { id, entries, reply } = r;
            let bound = next.get(&id).copied().or_else(|| last.get(&id).map(|l| l + 1));
            match (entries.first(), entries.last()) {
                (Some(f), Some(l)) if bound.is_none_or(|b| f.seq <= b) => {
                    next.insert(id.clone(), l.seq + 1);
                    batch.push(Request::Append { id, entries, reply });
                }
                (Some(_), _) => reply.send(Err(StoreError::Failed(format!(
                    "session {id}: an append after a failed one is refused until the session takes it back"
                )))),
                _ => reply.send(Ok(())),
            }
        }
        if batch.is_empty() {
            continue;
        }
        let mut stale = Vec::new();
        let result = (|| {
            let tx = db.begin_write().map_err(failed)?;
            {
                let mut log = tx.open_table(LOG).map_err(failed)?;
                let mut refs = tx.open_table(SNAPSHOT_REFS).map_err(failed)?;
                let mut undone = tx.open_table(UNDONE).map_err(failed)?;
                for Request::Append { id, entries, .. } in &batch {
                    let Some(first) = entries.first() else { continue };
                    let id = id.as_str();
                    // A redo branch left by an undo, now discarded.
                    if undone.remove(id).map_err(failed)?.is_some() {
                        log.retain_in((id, first.seq)..=(id, u64::MAX), |_, _| false).map_err(failed)?;
                        stale.extend(drop_refs(&mut refs, id, first.seq..u64::MAX)?);
                    }
                    for e in entries {
                        log.insert((id, e.seq), encode_op(e).as_slice()).map_err(failed)?;
                    }
                }
            }
            tx.commit().map_err(failed)
        })();
        metrics::counter!("clay_store_commits_total").increment(1);
        if result.is_ok() {
            for f in stale {
                let _ = std::fs::remove_file(snapshots.join(f));
            }
        }
        for Request::Append { id, entries, reply } in batch {
            match (&result, entries.first(), entries.last()) {
                (Ok(()), _, Some(e)) => {
                    last.insert(id, e.seq);
                }
                // Not committed: whatever comes next must start at or
                // before this one's first seq.
                (Err(_), Some(f), _) => {
                    let l = last.entry(id).or_insert(f.seq - 1);
                    *l = (*l).min(f.seq - 1);
                }
                _ => {}
            }
            reply.send(result.clone());
        }
    }
}

impl RedbStore {
    fn load_snapshot(&self, id: &str, seq: u64, v: &[u8], cells: usize) -> Result<StoredSnapshot, String> {
        let (step, run, file) = parse_ref(v).map_err(|e| format!("snapshot reference {seq} {e}"))?;
        let path = self.snapshots_dir().join(&file);
        if !file.starts_with(id) || file.contains('/') {
            return Err(format!("snapshot reference {seq} names `{file}`, not one of this session's files"));
        }
        let scene = clay_core::npz::load_limited(&path, cells.max(1))
            .and_then(|f| f.into_scene())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(StoredSnapshot { cut: Cut { seq, step, run }, scene })
    }
}

impl Store for RedbStore {
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError> {
        self.set_snapshot(&record.id, Cut::after(0, step), initial, 1)?;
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
            .send(Request::Append { id: id.to_string(), entries, reply: Reply::Wait(reply) })
            .map_err(|_| StoreError::Failed("the store's committer stopped".into()))?;
        rx.recv().map_err(|_| StoreError::Failed("the store's committer stopped".into()))?
    }

    fn append_async(&self, id: &str, entries: Vec<LogEntry>) -> tokio::sync::oneshot::Receiver<Result<(), StoreError>> {
        let (tx, rx) = tokio::sync::oneshot::channel();
        if entries.is_empty() {
            let _ = tx.send(Ok(()));
            return rx;
        }
        let request = Request::Append { id: id.to_string(), entries, reply: Reply::Later(tx) };
        match self.appends.as_ref() {
            Some(appends) => {
                if let Err(e) = appends.send(request) {
                    let Request::Append { reply, .. } = e.into_inner();
                    reply.send(Err(StoreError::Failed("the store's committer stopped".into())));
                }
            }
            None => {
                let Request::Append { reply, .. } = request;
                reply.send(Err(StoreError::Failed("the store is closing".into())));
            }
        }
        rx
    }

    fn snapshot(&self, id: &str, cut: Cut, scene: &Scene, keep_from: u64) -> Result<(), StoreError> {
        self.set_snapshot(id, cut, scene, keep_from)
    }

    fn set_undone(&self, id: &str, from: Option<u64>) -> Result<(), StoreError> {
        let tx = self.db.begin_write().map_err(failed)?;
        {
            let mut undone = tx.open_table(UNDONE).map_err(failed)?;
            match from {
                Some(seq) => undone.insert(id, seq).map_err(failed)?,
                None => undone.remove(id).map_err(failed)?,
            };
        }
        tx.commit().map_err(failed)
    }

    fn delete(&self, id: &str) -> Result<(), StoreError> {
        let tx = self.db.begin_write().map_err(failed)?;
        let files = {
            let mut sessions = tx.open_table(SESSIONS).map_err(failed)?;
            sessions.remove(id).map_err(failed)?;
            let mut log = tx.open_table(LOG).map_err(failed)?;
            log.retain_in((id, 0)..=(id, u64::MAX), |_, _| false).map_err(failed)?;
            let mut undone = tx.open_table(UNDONE).map_err(failed)?;
            undone.remove(id).map_err(failed)?;
            let mut refs = tx.open_table(SNAPSHOT_REFS).map_err(failed)?;
            drop_refs(&mut refs, id, 0..u64::MAX)?
        };
        tx.commit().map_err(failed)?;
        for file in files {
            let _ = std::fs::remove_file(self.snapshots_dir().join(file));
        }
        Ok(())
    }

    fn load(&self) -> Result<Vec<Loaded>, StoreError> {
        let tx = self.db.begin_read().map_err(failed)?;
        let sessions = tx.open_table(SESSIONS).map_err(failed)?;
        let log = tx.open_table(LOG).map_err(failed)?;
        let refs = tx.open_table(SNAPSHOT_REFS).map_err(failed)?;
        let undone = tx.open_table(UNDONE).map_err(failed)?;
        let mut out = Vec::new();
        for row in sessions.iter().map_err(failed)? {
            let (k, v) = row.map_err(failed)?;
            let id = k.value().to_string();
            let record: SessionRecord = match serde_json::from_slice(v.value()) {
                Ok(r) => r,
                Err(e) => {
                    out.push(Err(Unreadable { id, record: None, why: format!("session record: {e}") }));
                    continue;
                }
            };
            let one = (|| -> Result<StoredSession, String> {
                let record = record.clone();
                let cells = record.sides.iter().map(|&s| s as usize).product::<usize>();
                let undone_from = undone.get(id.as_str()).map_err(|e| e.to_string())?.map(|v| v.value());
                let mut kept = Vec::new();
                for row in refs.range((id.as_str(), 0)..=(id.as_str(), u64::MAX)).map_err(|e| e.to_string())? {
                    let (k, v) = row.map_err(|e| e.to_string())?;
                    kept.push((k.value().1, v.value().to_vec()));
                }
                let (base_seq, base_ref) = kept.first().ok_or("no snapshot reference")?;
                let base = self.load_snapshot(&id, *base_seq, base_ref, cells)?;
                let latest = kept
                    .iter()
                    .rev()
                    .find(|(seq, _)| *seq > base.cut.seq && undone_from.is_none_or(|u| *seq < u))
                    .map(|(seq, v)| self.load_snapshot(&id, *seq, v, cells))
                    .transpose()?;
                let mut entries = Vec::new();
                for row in
                    log.range((id.as_str(), base.cut.seq + 1)..=(id.as_str(), u64::MAX)).map_err(|e| e.to_string())?
                {
                    let (k, v) = row.map_err(|e| e.to_string())?;
                    entries.push(decode_op(k.value().1, v.value())?);
                }
                if let Some(gap) = entries.iter().zip(base.cut.seq + 1..).find(|(e, seq)| e.seq != *seq) {
                    return Err(format!("the log misses operation {} (it goes on at {})", gap.1, gap.0.seq));
                }
                Ok(StoredSession { record, base, latest, log: entries, undone_from })
            })();
            out.push(one.map_err(|why| Unreadable { id, record: Some(record), why }));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapshot_references_round_trip_and_format_2_ones_read_as_right_after_their_operation() {
        let run = Landed { state: RunState::Capped, run_steps: 7, quiet: true };
        for (r, file) in [(None, "abc-12.npz"), (Some(run), "abc-12-40.npz")] {
            assert_eq!(parse_ref(&snapshot_ref(40, r, file)).unwrap(), (40, r, file.to_string()));
        }
        // Format 2 wrote the step and the file name only.
        let mut v2 = 9u64.to_le_bytes().to_vec();
        v2.extend_from_slice(b"abc-3.npz");
        assert_eq!(parse_ref(&v2).unwrap(), (9, None, "abc-3.npz".to_string()));
        // Truncated or empty references are refused, never read past.
        let full = snapshot_ref(40, Some(run), "f");
        for n in 0..full.len() {
            assert!(parse_ref(&full[..n]).is_err(), "{n} bytes");
        }
        let mut bad = snapshot_ref(1, Some(run), "f");
        bad[17] = 3 << 1;
        assert!(parse_ref(&bad).unwrap_err().contains("run state"));
    }

    #[test]
    fn a_snapshot_cut_later_in_a_run_fits_only_before_the_operations_after_it() {
        let op = |seq, step| LogEntry {
            seq,
            step,
            op: Operation::Move { tool: clay_core::ToolId(0), direction: clay_core::Direction::DOWN_2D },
            landed: Landed { state: RunState::Stable, run_steps: 2, quiet: true },
            key: None,
        };
        let run = Some(Landed { state: RunState::Stable, run_steps: 9, quiet: true });
        let cut = Cut { seq: 3, step: 30, run };
        assert!(cut.fits(&[op(1, 5), op(3, 21), op(4, 30), op(5, 44)]));
        assert!(!cut.fits(&[op(4, 29)]), "an operation logged after it landed before its step");
        assert!(Cut::after(3, 30).fits(&[op(4, 29)]));
    }
}
