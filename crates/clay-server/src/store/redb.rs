//! The embedded store (`--data-dir`): redb (pure Rust, ACID), the
//! write-ahead log of its appends, and the state files beside it.
//!
//! Layout of `DATA_DIR/`:
//! - `clayd.redb` with tables
//!   - `meta`: `"format"` → the store's format version ([`FORMAT`]);
//!   - `sessions`: session id → its record (JSON: params, sides, threads,
//!     creation time, token *hashes* — never the tokens);
//!   - `log`: (session id, seq) → the operation's entry in `codec`'s
//!     encoding (its version byte first);
//!   - `snapshot_refs`: (session id, seq) → the step (8 bytes LE), for a
//!     snapshot cut later than right after operation `seq` (a drain's) the
//!     run it was cut in (`0xFF`, steps 8 bytes LE, the run flags byte of
//!     `codec`), then the file name (UTF-8, so never starting with `0xFF`);
//!   - `undone`: session id → the first undone seq (absent: none undone);
//!   - `last_used`: session id → when a call last named it (Unix ms;
//!     written as it hibernates or stops, and by the lifecycle sweep at
//!     most once a minute for the sessions in use; absent: its creation
//!     time stands). Added within format 4: an older store gets it, empty,
//!     when it is opened, and an older clayd ignores it;
//! - `clayd.wal`: the write-ahead log of appends (`wal`), emptied at
//!   each checkpoint; `meta["wal_lsn"]` is the last of its records the
//!   database holds;
//! - `snapshots/<id>-<seq>.npz`: state files (`clay_core::npz`, tools kept).
//!
//! Formats: 5 (this clayd, while the store is open or after a crash:
//! `clayd.wal` may hold records the database lacks) and 4 (the same
//! tables, the log empty: a store closed cleanly is left at 4, so that a
//! clayd of format 4, which knows no log, can be rolled back to; one that
//! crashed is refused by it) keep log values in `codec` versions 1 and 2
//! (each value says which; version 2 adds the command id). Older
//! stores are upgraded in place when opened, in one transaction: format 3
//! (log values of `codec::legacy`), format 2 (the same, without drain
//! snapshots), format 1 (one snapshot per session and no run in the log:
//! moved to `snapshot_refs`, entries given a run). A newer format is
//! refused.
//!
//! Invariants:
//! - An operation is acknowledged only after it is durable: its group
//!   commit's record synced in the write-ahead log (`wal`). The answers
//!   leave then, and the appends go into the database right after (a
//!   commit that does not sync), unless that commit fails, which stops the
//!   store's writes (below). Until it is in, the committer holds the
//!   database's one write transaction, so every other write comes after
//!   it, and the readers' gate (`commit::Applying`), so every read sees
//!   what was acknowledged.
//!   Appends from all sessions that wait at the same moment share one
//!   record and one transaction (group commit). A checkpoint (a commit
//!   that syncs: [`Checkpoints`]) makes them durable in the database and
//!   empties the log; opening the store replays the records the database
//!   lacks. Every other write (create, snapshot, undo mark, delete,
//!   touch) commits and syncs at once.
//! - After a record whose sync failed (it may be on the disk) or that did
//!   not reach the database, the store takes no write of any kind until a
//!   restart: the record's replay at the next start must meet the
//!   database as it was when the record was written.
//! - A snapshot is the state right after operation `seq` was applied,
//!   before any step after it, or (a drain's, which says so with its run) the
//!   state at a later step of the run operation `seq` began, with no
//!   operation after `seq` applied; its file is written to a temporary name,
//!   fsynced, renamed and the directory fsynced before its reference is
//!   committed, and a file is removed only after the commit that dropped
//!   its reference (for an append's, one that does not sync: a crash
//!   before the checkpoint replays the append, which drops the reference
//!   again). So recovery always finds what the references name.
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

use clay_core::Scene;
use crossbeam_channel::{Sender, unbounded};
use redb::{Database, ReadableDatabase, ReadableTable, StorageBackend, TableDefinition};

use super::{Appended, Store, StoreError};
use crate::codec::{self, CodecError, landed_from, run_flags};
use crate::data::{Cut, Landed, Listed, Loaded, LogEntry, SessionRecord, StoredSession, StoredSnapshot, Unreadable};
pub use commit::Checkpoints;
use commit::{Applying, Broken, group_commit, recover};

mod commit;

/// The store's format version: a store written by a newer clayd is
/// refused, an older one upgraded (module notes).
pub const FORMAT: u64 = 5;

/// The format a store is left at when it closes cleanly, its write-ahead
/// log empty: what a clayd of format 4 (which knows no log) reads as its
/// own. While open, or after a crash, a store is at [`FORMAT`], which
/// such a clayd refuses rather than miss the log's records.
pub const FORMAT_CLOSED: u64 = 4;

const META: TableDefinition<&str, u64> = TableDefinition::new("meta");
const SESSIONS: TableDefinition<&str, &[u8]> = TableDefinition::new("sessions");
const LOG: TableDefinition<(&str, u64), &[u8]> = TableDefinition::new("log");
const SNAPSHOT_REFS: TableDefinition<(&str, u64), &[u8]> = TableDefinition::new("snapshot_refs");
const UNDONE: TableDefinition<&str, u64> = TableDefinition::new("undone");
const LAST_USED: TableDefinition<&str, u64> = TableDefinition::new("last_used");
/// `meta`'s key of the last write-ahead log record the database holds.
const WAL_LSN: &str = "wal_lsn";

/// Format 1's table: session id → the one snapshot's (seq, step, file).
const SNAPSHOTS_V1: TableDefinition<&str, &[u8]> = TableDefinition::new("snapshots");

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
    /// Why the store stopped taking writes, if it did (`commit::Broken`).
    broken: Broken,
    /// Held by the committer from a group's answers until its entries are
    /// in the database (`commit::Applying`): the readers wait on it.
    applying: Applying,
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
        v.push(run_flags(&run));
    }
    v.extend_from_slice(file.as_bytes());
    v
}

/// A reference's step, run and file name.
fn parse_ref(v: &[u8]) -> Result<(u64, Option<Landed>, String), CodecError> {
    let mut r = codec::Reader::new(v);
    let step = r.u64("snapshot reference")?;
    let run = match r.rest().first() {
        Some(&RUN_MARK) => {
            r.u8("snapshot reference")?;
            let steps = r.u64("snapshot reference")?;
            Some(landed_from(steps, r.u8("snapshot reference")?)?)
        }
        _ => None,
    };
    let file = r.rest();
    if file.is_empty() {
        return Err(CodecError::Truncated { what: "snapshot reference" });
    }
    Ok((step, run, String::from_utf8_lossy(file).into_owned()))
}

/// A log row: (session id, seq) and its value.
type LogRow = ((String, u64), Vec<u8>);

/// Every log row, read whole (the upgrades rewrite them in place).
fn log_rows(tx: &redb::WriteTransaction) -> Result<Vec<LogRow>, StoreError> {
    let log = tx.open_table(LOG)?;
    let mut rows = Vec::new();
    for row in log.iter()? {
        let (k, v) = row?;
        rows.push(((k.value().0.to_string(), k.value().1), v.value().to_vec()));
    }
    Ok(rows)
}

/// Format 1 → 2: the one snapshot reference per session moves to
/// `snapshot_refs`, and log entries get a run ("running, 0 steps": format 1
/// did not record it, so undoing to such an entry resumes a run there).
fn upgrade_from_1(tx: &redb::WriteTransaction) -> Result<(), StoreError> {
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
    let rows = log_rows(tx)?;
    let mut log = tx.open_table(LOG)?;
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

/// Formats 2 and 3 → 4: every log value from `codec::legacy` to `codec`.
/// A value that does not read stays as it was: its session is shown
/// failed, naming why, as it would have been before.
fn upgrade_from_3(tx: &redb::WriteTransaction) -> Result<u64, StoreError> {
    let rows = log_rows(tx)?;
    let mut log = tx.open_table(LOG)?;
    let mut rewritten = 0;
    for ((id, seq), v) in rows {
        match codec::legacy::redb_value(seq, &v) {
            Ok(e) => {
                log.insert((id.as_str(), seq), codec::entry_bytes(&e).as_slice())?;
                rewritten += 1;
            }
            Err(e) => tracing::warn!(session = %id, seq, error = %e, "a log entry that does not read is kept as it is"),
        }
    }
    Ok(rewritten)
}

/// A log value as the entry of operation `seq`.
fn read_entry(seq: u64, bytes: &[u8]) -> Result<LogEntry, String> {
    let e = codec::entry_from_bytes(bytes).map_err(|e| format!("log entry {seq}: {e}"))?;
    if e.seq != seq {
        return Err(format!("log entry {seq} holds operation {}", e.seq));
    }
    Ok(e)
}

impl RedbStore {
    /// Opens (or creates) the store in `dir`. A corrupt file, a newer
    /// format or an unwritable directory is refused with a message naming
    /// the file.
    pub fn open(dir: &Path) -> Result<RedbStore, StoreError> {
        Self::open_with(dir, |file| Database::create(file))
    }

    /// Opens the store with `open` making the database (a test gives it a
    /// storage backend of its own); the write-ahead log is `clayd.wal`.
    pub fn open_with(
        dir: &Path,
        open: impl FnOnce(&Path) -> Result<Database, redb::DatabaseError>,
    ) -> Result<RedbStore, StoreError> {
        let file = dir.join("clayd.wal");
        let wal = (|| {
            std::fs::create_dir_all(dir)?;
            let wal = std::fs::OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&file)?;
            // Its name durable before any record is (a new file's entry is
            // the directory's, which `fdatasync` of the file does not sync).
            sync_dir(dir)?;
            Ok::<_, std::io::Error>(wal)
        })()
        .map_err(|e| StoreError::unusable(file.display(), e))?;
        Self::open_with_log(dir, open, Box::new(redb::backends::FileBackend::new(wal)), Checkpoints::default())
    }

    /// Opens the store with `open` making the database and the write-ahead
    /// log kept on `wal`, checkpointing by `checkpoints` (a test gives
    /// both storage of its own, and checkpoints far more often).
    pub fn open_with_log(
        dir: &Path,
        open: impl FnOnce(&Path) -> Result<Database, redb::DatabaseError>,
        wal: Box<dyn StorageBackend>,
        checkpoints: Checkpoints,
    ) -> Result<RedbStore, StoreError> {
        let dir_name = dir.display();
        std::fs::create_dir_all(dir.join("snapshots")).map_err(|e| StoreError::unusable(&dir_name, e))?;
        let probe = dir.join(".write-probe");
        std::fs::write(&probe, b"").map_err(|e| StoreError::unusable(&dir_name, format!("not writable: {e}")))?;
        let _ = std::fs::remove_file(&probe);
        let file = dir.join("clayd.redb");
        let file_name = file.display();
        let db = open(&file).map_err(|e| StoreError::unusable(&file_name, format!("cannot open the store: {e}")))?;
        Self::upgrade(&db).map_err(|e| match e {
            e @ StoreError::Unusable { .. } => e,
            e => StoreError::unusable(&file_name, e),
        })?;
        let snapshots = dir.join("snapshots");
        let wal = recover(&db, &snapshots, wal)
            .map_err(|e| StoreError::unusable(&dir_name, format!("replaying clayd.wal into clayd.redb: {e}")))?;
        let db = Arc::new(db);
        let (appends, requests) = unbounded();
        let broken = Broken::default();
        let applying = Applying::default();
        let (committer, on_break, gate) = (db.clone(), broken.clone(), applying.clone());
        let committer = std::thread::Builder::new()
            .name("clayd-store".into())
            .spawn(move || group_commit(&committer, &snapshots, requests, wal, checkpoints, &on_break, &gate))
            .map_err(|e| StoreError::unusable(&dir_name, e))?;
        Ok(RedbStore {
            db,
            dir: dir.to_path_buf(),
            broken,
            applying,
            appends: Some(appends),
            committer: Some(committer),
        })
    }

    /// Brings the store to [`FORMAT`], in one transaction (module notes).
    fn upgrade(db: &Database) -> Result<(), StoreError> {
        let tx = db.begin_write()?;
        {
            let mut meta = tx.open_table(META)?;
            let format = meta.get("format")?.map(|v| v.value());
            match format {
                Some(f) if f > FORMAT => {
                    return Err(StoreError::Corrupt(format!(
                        "store format {f} is newer than this clayd's ({FORMAT}); use a newer clayd"
                    )));
                }
                Some(FORMAT | FORMAT_CLOSED) | None => {}
                Some(f @ 1..=3) => {
                    if f == 1 {
                        upgrade_from_1(&tx)?;
                    }
                    // Format 2's references without a run read as they are.
                    let entries = upgrade_from_3(&tx)?;
                    tracing::info!(from = f, to = FORMAT, entries, "store upgraded");
                }
                Some(f) => return Err(StoreError::Corrupt(format!("store format {f} is not one this clayd reads"))),
            }
            meta.insert("format", FORMAT)?;
            tx.open_table(SESSIONS)?;
            tx.open_table(LOG)?;
            tx.open_table(SNAPSHOT_REFS)?;
            tx.open_table(UNDONE)?;
            tx.open_table(LAST_USED)?;
        }
        tx.commit()?;
        Ok(())
    }

    /// A write transaction, unless the store stopped taking writes: after
    /// a record of the write-ahead log whose fate is unknown (a failed
    /// sync) or that did not reach the database, a write now could be
    /// undone by that record's replay at the next start (an undo mark it
    /// removes, a deleted session it brings back rows of).
    fn begin_write(&self) -> Result<redb::WriteTransaction, StoreError> {
        if let Some(e) = self.broken.lock().clone() {
            return Err(StoreError::stopped(e));
        }
        Ok(self.db.begin_write()?)
    }

    fn snapshots_dir(&self) -> PathBuf {
        self.dir.join("snapshots")
    }

    /// Writes a snapshot's file: `<id>-<seq>.npz`, or `<id>-<seq>-<step>.npz`
    /// for one cut later in a run, so that it never overwrites the file a
    /// committed reference of the same seq names.
    fn write_snapshot_file(&self, id: &str, seq: u64, later: Option<u64>, scene: &Scene) -> Result<String, StoreError> {
        let bytes = clay_core::npz::scene_to_bytes(scene)?;
        let name = match later {
            None => format!("{id}-{seq}.npz"),
            Some(step) => format!("{id}-{seq}-{step}.npz"),
        };
        let path = self.snapshots_dir().join(name);
        let tmp = path.with_extension("npz.tmp");
        let mut f = File::create(&tmp)?;
        f.write_all(&bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, &path)?;
        sync_dir(&self.snapshots_dir())?;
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
        let tx = self.begin_write()?;
        let dropped = {
            let mut refs = tx.open_table(SNAPSHOT_REFS)?;
            let replaced = refs
                .insert((id, seq), snapshot_ref(step, run, &file).as_slice())?
                .and_then(|old| parse_ref(old.value()).ok().map(|r| r.2));
            // The base: the newest snapshot that replays operation
            // `keep_from` on. What is older is no longer needed.
            let floor = refs
                .range((id, 0)..=(id, keep_from.saturating_sub(1).min(seq)))?
                .next_back()
                .transpose()?
                .map(|(k, _)| k.value().1);
            let mut dropped: Vec<String> = replaced.into_iter().collect();
            if let Some(floor) = floor {
                dropped.extend(drop_refs(&mut refs, id, 0..floor)?);
                let mut log = tx.open_table(LOG)?;
                log.retain_in((id, 0)..=(id, floor), |_, _| false)?;
            }
            dropped
        };
        tx.commit()?;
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
    for row in refs.range((id, seqs.start)..(id, seqs.end))? {
        let (k, v) = row?;
        gone.push((k.value().1, parse_ref(v.value()).ok().map(|r| r.2)));
    }
    for (seq, _) in &gone {
        refs.remove((id, *seq))?;
    }
    Ok(gone.into_iter().filter_map(|(_, f)| f).collect())
}

/// Commits `tx`, a write of session `id`. A commit that fails past its
/// first fsync may have reached the disk all the same: only a lack of space
/// (met writing pages, before anything is committed) proves it did not.
fn commit(tx: redb::WriteTransaction, id: &str) -> Result<(), StoreError> {
    tx.commit().map_err(|e| match StoreError::from(e) {
        e if e.is_full() => e,
        e => StoreError::unconfirmed(id, e),
    })
}

impl RedbStore {
    fn load_snapshot(&self, id: &str, seq: u64, v: &[u8], cells: usize) -> Result<StoredSnapshot, String> {
        let (step, run, file) = parse_ref(v).map_err(|e| format!("snapshot {seq}: {e}"))?;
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
        let tx = self.begin_write()?;
        {
            let mut sessions = tx.open_table(SESSIONS)?;
            let json = serde_json::to_vec(record).expect("a session record encodes");
            sessions.insert(record.id.as_str(), json.as_slice())?;
        }
        commit(tx, &record.id)
    }

    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError> {
        if entries.is_empty() {
            return Ok(());
        }
        let (reply, rx) = crossbeam_channel::bounded(1);
        self.appends
            .as_ref()
            .ok_or(StoreError::Closing)?
            .send(Request::Append { id: id.to_string(), entries, reply: Reply::Wait(reply) })
            .map_err(|_| StoreError::Closing)?;
        rx.recv().map_err(|_| StoreError::dropped(id))?
    }

    fn append_async(&self, id: &str, entries: Vec<LogEntry>) -> Appended {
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
                    reply.send(Err(StoreError::Closing));
                }
            }
            None => {
                let Request::Append { reply, .. } = request;
                reply.send(Err(StoreError::Closing));
            }
        }
        rx
    }

    fn snapshot(&self, id: &str, cut: Cut, scene: &Scene, keep_from: u64) -> Result<(), StoreError> {
        self.set_snapshot(id, cut, scene, keep_from)
    }

    fn set_undone(&self, id: &str, from: Option<u64>) -> Result<(), StoreError> {
        let tx = self.begin_write()?;
        {
            let mut undone = tx.open_table(UNDONE)?;
            match from {
                Some(seq) => undone.insert(id, seq)?,
                None => undone.remove(id)?,
            };
        }
        commit(tx, id)
    }

    fn delete(&self, id: &str) -> Result<(), StoreError> {
        let tx = self.begin_write()?;
        let files = {
            let mut sessions = tx.open_table(SESSIONS)?;
            sessions.remove(id)?;
            let mut log = tx.open_table(LOG)?;
            log.retain_in((id, 0)..=(id, u64::MAX), |_, _| false)?;
            let mut undone = tx.open_table(UNDONE)?;
            undone.remove(id)?;
            tx.open_table(LAST_USED)?.remove(id)?;
            let mut refs = tx.open_table(SNAPSHOT_REFS)?;
            drop_refs(&mut refs, id, 0..u64::MAX)?
        };
        tx.commit()?;
        for file in files {
            let _ = std::fs::remove_file(self.snapshots_dir().join(file));
        }
        Ok(())
    }

    fn load(&self) -> Result<Vec<Loaded>, StoreError> {
        let _applied = self.applying.read();
        let tx = self.db.begin_read()?;
        let tables = Tables::open(&tx)?;
        let mut out = Vec::new();
        for row in tables.sessions.iter()? {
            let (k, v) = row?;
            out.push(self.load_session(&tables, k.value(), v.value())?);
        }
        Ok(out)
    }

    fn load_one(&self, id: &str) -> Result<Option<Loaded>, StoreError> {
        let _applied = self.applying.read();
        let tx = self.db.begin_read()?;
        let tables = Tables::open(&tx)?;
        let Some(v) = tables.sessions.get(id)? else { return Ok(None) };
        Ok(Some(self.load_session(&tables, id, v.value())?))
    }

    fn list_stored(&self) -> Result<Vec<Listed>, StoreError> {
        let _applied = self.applying.read();
        let tx = self.db.begin_read()?;
        let tables = Tables::open(&tx)?;
        let mut out = Vec::new();
        for row in tables.sessions.iter()? {
            let (k, v) = row?;
            let id = k.value();
            let record: SessionRecord = match serde_json::from_slice(v.value()) {
                Ok(r) => r,
                Err(e) => {
                    tracing::warn!(session = %id, error = %e, "an unreadable session record is left out of the list");
                    continue;
                }
            };
            let newest = match tables.refs.range((id, 0)..=(id, u64::MAX))?.next_back() {
                Some(row) => {
                    let (k, v) = row?;
                    parse_ref(v.value()).ok().map(|(step, run, _)| Cut { seq: k.value().1, step, run })
                }
                None => None,
            };
            let last_used_ms = tables.last_used.get(id)?.map_or(record.created_unix_ms, |v| v.value());
            out.push(Listed { record, newest, holder: None, last_used_ms });
        }
        Ok(out)
    }

    fn touch(&self, used: &[(String, u64)]) -> Result<(), StoreError> {
        if used.is_empty() {
            return Ok(());
        }
        let tx = self.begin_write()?;
        {
            let sessions = tx.open_table(SESSIONS)?;
            let mut last_used = tx.open_table(LAST_USED)?;
            for (id, ms) in used {
                // A session deleted meanwhile is not brought back as a row.
                if sessions.get(id.as_str())?.is_some() {
                    last_used.insert(id.as_str(), *ms)?;
                }
            }
        }
        tx.commit()?;
        Ok(())
    }
}

/// The tables a read of stored sessions needs, open in one transaction.
struct Tables {
    sessions: redb::ReadOnlyTable<&'static str, &'static [u8]>,
    log: redb::ReadOnlyTable<(&'static str, u64), &'static [u8]>,
    refs: redb::ReadOnlyTable<(&'static str, u64), &'static [u8]>,
    undone: redb::ReadOnlyTable<&'static str, u64>,
    last_used: redb::ReadOnlyTable<&'static str, u64>,
}

impl Tables {
    fn open(tx: &redb::ReadTransaction) -> Result<Tables, StoreError> {
        Ok(Tables {
            sessions: tx.open_table(SESSIONS)?,
            log: tx.open_table(LOG)?,
            refs: tx.open_table(SNAPSHOT_REFS)?,
            undone: tx.open_table(UNDONE)?,
            last_used: tx.open_table(LAST_USED)?,
        })
    }
}

impl RedbStore {
    /// One stored session from its record's bytes: rebuilt as recovery
    /// needs it, or why it cannot be.
    fn load_session(&self, t: &Tables, id: &str, record: &[u8]) -> Result<Loaded, StoreError> {
        let id = id.to_string();
        let record: SessionRecord = match serde_json::from_slice(record) {
            Ok(r) => r,
            Err(e) => return Ok(Err(Unreadable { id, record: None, why: format!("session record: {e}") })),
        };
        let one = (|| -> Result<StoredSession, String> {
            let record = record.clone();
            let cells = record.sides.iter().map(|&s| s as usize).product::<usize>();
            let undone_from = t.undone.get(id.as_str()).map_err(|e| e.to_string())?.map(|v| v.value());
            let mut kept = Vec::new();
            for row in t.refs.range((id.as_str(), 0)..=(id.as_str(), u64::MAX)).map_err(|e| e.to_string())? {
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
                t.log.range((id.as_str(), base.cut.seq + 1)..=(id.as_str(), u64::MAX)).map_err(|e| e.to_string())?
            {
                let (k, v) = row.map_err(|e| e.to_string())?;
                entries.push(read_entry(k.value().1, v.value())?);
            }
            if let Some(gap) = entries.iter().zip(base.cut.seq + 1..).find(|(e, seq)| e.seq != *seq) {
                return Err(format!("the log misses operation {} (it goes on at {})", gap.1, gap.0.seq));
            }
            Ok(StoredSession { record, base, latest, log: entries, undone_from })
        })();
        Ok(one.map_err(|why| Unreadable { id, record: Some(record), why }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::RunState;

    /// A 16 × 16 session's record, as the golden stores hold it.
    fn record_16x16(id: &str) -> SessionRecord {
        SessionRecord {
            id: id.into(),
            rule: 1,
            threshold: 100,
            alpha_q16: 32768,
            seed: 0,
            threads: 1,
            sides: vec![16, 16],
            created_unix_ms: 1,
            owner_hash: "ab".repeat(32),
            viewer_hash: "cd".repeat(32),
            creator: String::new(),
        }
    }

    /// The committer answers a group once it is logged, before its
    /// database commit: a reader that comes right after the answer (a
    /// session woken from its hibernation, the list of stored sessions)
    /// still finds it. Without the committer's `applying` gate, readers
    /// here come in the middle of that commit and miss the append.
    #[test]
    fn an_acknowledged_append_is_in_what_the_readers_read() {
        use clay_core::{Dims, Lattice, Operation, Shape};
        let dir = tempfile::tempdir().unwrap();
        let store = RedbStore::open(dir.path()).unwrap();
        store.create(&record_16x16("s"), &Scene::new(Lattice::new(Dims::new2(16, 16).unwrap())), 0).unwrap();
        for seq in 1..=300u64 {
            let op = Operation::Deposit { shape: Shape::Box { min: [1, 1, 0], size: [2, 2, 1] }, amount: 1 };
            let landed = Landed { state: RunState::Stable, run_steps: 1, quiet: true };
            store.append("s", vec![LogEntry { seq, step: seq, op, landed, key: None, command_id: seq }]).unwrap();
            let s = store.load_one("s").unwrap().expect("stored").unwrap();
            assert_eq!(s.log.last().map(|e| e.seq), Some(seq), "the reader missed acknowledged append {seq}");
        }
    }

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
        assert!(parse_ref(&bad).unwrap_err().to_string().contains("run state"));
    }

    fn copy_dir(from: &Path, to: &Path) {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_dir() {
                copy_dir(&e.path(), &to.join(e.file_name()));
            } else {
                std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
            }
        }
    }

    /// A format-1 store (one snapshot per session in the `snapshots`
    /// table; log values `step u64 | ToolCommand`, with no run), built here
    /// from the bytes the protobuf-era clayd wrote: it upgrades through
    /// format 2 and 3 to this one, its entries running with 0 steps (format
    /// 1 did not record the run).
    #[test]
    fn a_format_1_store_is_upgraded_through_every_format() {
        use crate::codec::tests::{golden_entries, golden_pairs};
        let dir = tempfile::tempdir().unwrap();
        let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/store/golden/store-format3");
        std::fs::create_dir_all(dir.path().join("snapshots")).unwrap();
        let file = "00c0ffee00c0ffee-0.npz";
        std::fs::copy(fixture.join("snapshots").join(file), dir.path().join("snapshots").join(file)).unwrap();
        let id = "00c0ffee00c0ffee";
        let record = record_16x16(id);
        {
            let db = Database::create(dir.path().join("clayd.redb")).unwrap();
            let tx = db.begin_write().unwrap();
            {
                tx.open_table(META).unwrap().insert("format", 1).unwrap();
                let json = serde_json::to_vec(&record).unwrap();
                tx.open_table(SESSIONS).unwrap().insert(id, json.as_slice()).unwrap();
                let mut one = 0u64.to_le_bytes().to_vec();
                one.extend_from_slice(&0u64.to_le_bytes());
                one.extend_from_slice(file.as_bytes());
                tx.open_table(SNAPSHOTS_V1).unwrap().insert(id, one.as_slice()).unwrap();
                let mut log = tx.open_table(LOG).unwrap();
                let golden = include_bytes!("../codec/golden/redb-format3-log-values.bin");
                for (e, v) in golden_pairs(golden) {
                    // Format 1: the step, then the command (no run).
                    let mut v1 = v[..8].to_vec();
                    v1.extend_from_slice(&v[17..]);
                    log.insert((id, e.seq), v1.as_slice()).unwrap();
                }
            }
            tx.commit().unwrap();
        }
        let store = RedbStore::open(dir.path()).unwrap();
        let s = store.load().unwrap().into_iter().next().unwrap().unwrap();
        assert_eq!(s.record, record);
        assert_eq!(s.base.cut, Cut::after(0, 0));
        let running = Landed { state: RunState::Running, run_steps: 0, quiet: false };
        let expected: Vec<LogEntry> = golden_entries().into_iter().map(|e| LogEntry { landed: running, ..e }).collect();
        assert_eq!(s.log, expected);
        drop(store);
        let db = Database::create(dir.path().join("clayd.redb")).unwrap();
        let tx = db.begin_read().unwrap();
        assert_eq!(
            tx.open_table(META).unwrap().get("format").unwrap().unwrap().value(),
            FORMAT_CLOSED,
            "closed cleanly"
        );
    }

    /// A store written by the protobuf-era clayd (format 3): a press2d 16²
    /// session with three unit moves (keys "a", none, "c"), a snapshot after
    /// the second, the third undone.
    #[test]
    fn a_format_3_store_is_upgraded_in_place_and_reads_as_it_was_written() {
        let dir = tempfile::tempdir().unwrap();
        copy_dir(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src/store/golden/store-format3"), dir.path());
        let mut cfg = clay_core::scenario::ScenarioConfig::new(
            clay_core::scenario::ScenarioKind::Press2d,
            clay_core::Rule::Bingham,
        );
        cfg.size = 16;
        let initial = clay_core::scenario::setup(&cfg).unwrap().scene;
        let down = |seq, step, key: Option<&str>| LogEntry {
            seq,
            step,
            op: clay_core::Operation::Move { tool: clay_core::ToolId(0), direction: clay_core::Direction::DOWN_2D },
            landed: Landed { state: RunState::Stable, run_steps: 5, quiet: true },
            key: key.map(String::from),
            command_id: 0,
        };
        for opening in 0..2 {
            let store = RedbStore::open(dir.path()).unwrap();
            let loaded = store.load().unwrap();
            assert_eq!(loaded.len(), 1, "opening {opening}");
            let s = loaded.into_iter().next().unwrap().unwrap();
            assert_eq!(s.record.id, "00c0ffee00c0ffee");
            assert_eq!((s.record.threshold, s.record.alpha_q16, s.record.seed, s.record.threads), (100, 32768, 7, 2));
            assert_eq!(s.record.sides, vec![16, 16]);
            assert_eq!(s.base.cut, Cut::after(0, 0));
            assert_eq!(s.base.scene.lattice().mass(), initial.lattice().mass());
            let latest = s.latest.expect("the snapshot after operation 2");
            assert_eq!(latest.cut, Cut::after(2, 61));
            assert_eq!(s.log, vec![down(1, 30, Some("a")), down(2, 61, None), down(3, 90, Some("c"))]);
            assert_eq!(s.undone_from, Some(3));
            drop(store);
            let db = Database::create(dir.path().join("clayd.redb")).unwrap();
            let tx = db.begin_read().unwrap();
            let format = tx.open_table(META).unwrap().get("format").unwrap().unwrap().value();
            assert_eq!(format, FORMAT_CLOSED, "upgraded in place, and closed cleanly");
        }
        // Appending after the upgrade writes the new encoding beside it.
        let store = RedbStore::open(dir.path()).unwrap();
        store.append("00c0ffee00c0ffee", vec![down(3, 95, Some("d"))]).unwrap();
        let s = store.load().unwrap().into_iter().next().unwrap().unwrap();
        assert_eq!(s.log.last(), Some(&down(3, 95, Some("d"))));
        assert_eq!(s.undone_from, None, "an append discards the redo branch");
    }
}
