//! The embedded store's committer: appends logged in the write-ahead log
//! (`store::wal`), applied to the database without a sync, checkpointed;
//! and the replay of the log when the store opens (`redb` module notes).

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, RecvTimeoutError};
use parking_lot::{Mutex, RwLock};
use redb::{Database, Durability, ReadableTable, StorageBackend};

use super::{FORMAT_CLOSED, LOG, META, Reply, Request, SNAPSHOT_REFS, UNDONE, WAL_LSN, drop_refs};
use crate::data::LogEntry;
use crate::store::StoreError;
use crate::store::wal::{Encoded, Record, Wal, WalError};

/// When the committer checkpoints: after `idle` with no append since the
/// last one, or `every` after the first record the log holds, or once it
/// holds `bytes`. redb frees pages only in commits that sync, so this
/// also bounds the database file's growth.
#[derive(Clone, Copy, Debug)]
pub struct Checkpoints {
    pub idle: Duration,
    pub every: Duration,
    pub bytes: u64,
}

impl Default for Checkpoints {
    fn default() -> Self {
        Checkpoints { idle: Duration::from_secs(1), every: Duration::from_secs(5), bytes: 16 << 20 }
    }
}

/// Why the store stopped taking writes, shared by the committer (which
/// sets it) and every writer (`RedbStore::begin_write`, which refuses).
pub(super) type Broken = Arc<Mutex<Option<StoreError>>>;

/// Held (written) by the committer from the moment it answers a group's
/// appends until their entries are in the database; the store's readers
/// (`RedbStore::{load, load_one, list_stored}`) take it (read) first. So
/// a reader never misses an acknowledged append, although the answers
/// leave before the database's commit, to keep that commit off the acks'
/// path.
pub(super) type Applying = Arc<RwLock<()>>;

/// The most appends one record holds: a record stays far below what
/// `wal` reads back, whatever waits at once.
const MAX_BATCH: usize = 4096;

/// Writes `appends` (in order) into `tx`: each discards the redo branch
/// an undo left (and its snapshot references, whose files are pushed on
/// `stale`, to delete once `tx` committed), then logs its entries.
fn apply_appends<'a>(
    tx: &redb::WriteTransaction,
    appends: impl Iterator<Item = (&'a str, &'a [Encoded])>,
    stale: &mut Vec<String>,
) -> Result<(), StoreError> {
    let mut log = tx.open_table(LOG)?;
    let mut refs = tx.open_table(SNAPSHOT_REFS)?;
    let mut undone = tx.open_table(UNDONE)?;
    for (id, entries) in appends {
        let Some(first) = entries.first() else { continue };
        // A redo branch left by an undo, now discarded.
        if undone.remove(id)?.is_some() {
            log.retain_in((id, first.seq)..=(id, u64::MAX), |_, _| false)?;
            stale.extend(drop_refs(&mut refs, id, first.seq..u64::MAX)?);
        }
        for e in entries {
            log.insert((id, e.seq), e.bytes.as_slice())?;
        }
    }
    Ok(())
}

/// Brings the database up to the write-ahead log on `storage` (module
/// notes: the records past its durable `wal_lsn`, replayed in order, in
/// one commit that syncs), then empties the log.
pub(super) fn recover(db: &Database, snapshots: &Path, storage: Box<dyn StorageBackend>) -> Result<Wal, StoreError> {
    let (mut wal, records) = Wal::open(storage).map_err(wal_error)?;
    let tx = db.begin_write()?;
    let held = tx.open_table(META)?.get(WAL_LSN)?.map_or(0, |v| v.value());
    let pending: Vec<&Record> = records.iter().filter(|r| r.lsn > held).collect();
    if let Some(first) = pending.first()
        && first.lsn != held + 1
    {
        return Err(StoreError::Corrupt(format!(
            "the write-ahead log starts at record {} but the database holds records up to {held} only",
            first.lsn
        )));
    }
    let mut stale = Vec::new();
    for r in &pending {
        let encoded: Vec<(&str, Vec<Encoded>)> =
            r.appends.iter().map(|(id, e)| (id.as_str(), Encoded::all(e))).collect();
        apply_appends(&tx, encoded.iter().map(|(id, e)| (*id, e.as_slice())), &mut stale)?;
    }
    if let Some(last) = pending.last() {
        tx.open_table(META)?.insert(WAL_LSN, last.lsn)?;
        let entries: usize = pending.iter().flat_map(|r| &r.appends).map(|(_, e)| e.len()).sum();
        tracing::info!(records = pending.len(), entries, "store: write-ahead log replayed");
    }
    tx.commit()?;
    for f in stale {
        let _ = std::fs::remove_file(snapshots.join(f));
    }
    wal.continue_after(held);
    wal.clear();
    Ok(wal)
}

fn wal_error(e: WalError) -> StoreError {
    match e {
        WalError::Io(io) | WalError::Write(io) | WalError::Sync(io) => StoreError::io(io),
        e @ WalError::Unreadable { .. } => StoreError::Corrupt(format!("the write-ahead log: {e}")),
    }
}

/// A commit that syncs, then the log emptied: everything logged so far is
/// durable in the database. `closing`: the store's last, which leaves it
/// at [`FORMAT_CLOSED`].
fn checkpoint(db: &Database, wal: &mut Wal, closing: bool) -> Result<(), StoreError> {
    let tx = db.begin_write()?;
    {
        let mut meta = tx.open_table(META)?;
        meta.insert(WAL_LSN, wal.last_lsn())?;
        if closing {
            meta.insert("format", FORMAT_CLOSED)?;
        }
    }
    tx.commit()?;
    metrics::counter!("clay_store_checkpoints_total").increment(1);
    wal.clear();
    Ok(())
}

/// Stops the store's writes for `e` (module notes of `redb`).
fn break_store(broken: &Broken, e: StoreError, what: &str) {
    tracing::error!(error = %e, "store: {what}; the store takes no writes until a restart");
    broken.lock().get_or_insert(e);
}

/// A [`checkpoint`] unless the store is broken; a failed one breaks it.
/// Returns whether it checkpointed.
fn checkpoint_or_break(db: &Database, wal: &mut Wal, broken: &Broken) -> bool {
    if broken.lock().is_some() {
        return false;
    }
    match checkpoint(db, wal, false) {
        Ok(()) => true,
        Err(e) => {
            break_store(broken, e, "a checkpoint failed");
            false
        }
    }
}

/// An append of the group being committed; `reply` is taken when it is
/// answered.
struct Waiting {
    id: String,
    entries: Vec<LogEntry>,
    reply: Option<Reply>,
}

/// Each append of `group` as the log and the database take it: its
/// session's id and its entries, `encoded` once for both.
fn appends<'a>(
    group: &'a [Waiting],
    encoded: &'a [Vec<Encoded>],
) -> impl ExactSizeIterator<Item = (&'a str, &'a [Encoded])> {
    group.iter().zip(encoded).map(|(w, e)| (w.id.as_str(), e.as_slice()))
}

/// Answers each append of `group` not answered yet with `result`, and
/// keeps `last` (the last committed seq of each session) by it.
fn answer(group: &mut [Waiting], result: &Result<(), StoreError>, last: &mut HashMap<String, u64>) {
    for w in group {
        let Some(reply) = w.reply.take() else { continue };
        reply.send(result.clone().map_err(|e| match e {
            StoreError::Unconfirmed { cause, .. } => StoreError::unconfirmed(&w.id, *cause),
            e => e,
        }));
        match (result, w.entries.first(), w.entries.last()) {
            (Ok(()), _, Some(e)) => {
                last.insert(w.id.clone(), e.seq);
            }
            // Not committed: whatever comes next must start at or
            // before this one's first seq.
            (Err(_), Some(f), _) => {
                let l = last.entry(w.id.clone()).or_insert(f.seq - 1);
                *l = (*l).min(f.seq - 1);
            }
            _ => {}
        }
    }
}

/// The committer: takes the appends waiting now (at most [`MAX_BATCH`]),
/// logs them in one record of the write-ahead log (synced), answers each,
/// then writes them in one transaction that does not sync (other writers
/// and, by `applying`, readers wait for it); checkpoints by
/// `checkpoints`, and once more when the store closes.
pub(super) fn group_commit(
    db: &Database,
    snapshots: &Path,
    requests: Receiver<Request>,
    mut wal: Wal,
    checkpoints: Checkpoints,
    broken: &Broken,
    applying: &Applying,
) {
    // The last committed seq of each session seen: a later append must
    // follow it (or go back, after an undo), never skip past it.
    let mut last: HashMap<String, u64> = HashMap::new();
    // When the last batch came, and the first record the log holds.
    let mut last_batch = Instant::now();
    let mut oldest: Option<Instant> = None;
    loop {
        let first = if wal.len() == 0 || broken.lock().is_some() {
            requests.recv().map_err(|_| RecvTimeoutError::Disconnected)
        } else {
            requests.recv_timeout(checkpoints.idle.saturating_sub(last_batch.elapsed()))
        };
        let first = match first {
            Ok(r) => r,
            Err(RecvTimeoutError::Timeout) => {
                if checkpoint_or_break(db, &mut wal, broken) {
                    oldest = None;
                }
                continue;
            }
            Err(RecvTimeoutError::Disconnected) => break,
        };
        last_batch = Instant::now();
        // Each append must follow the last committed one of its session,
        // or the one before it in this transaction.
        let mut batch = Vec::new();
        let mut next: HashMap<String, u64> = HashMap::new();
        let stopped = broken.lock().clone();
        for r in std::iter::once(first).chain(requests.try_iter().take(MAX_BATCH - 1)) {
            let Request::Append { id, entries, reply } = r;
            let bound = next.get(&id).copied().or_else(|| last.get(&id).map(|l| l + 1));
            match (entries.first(), entries.last(), &stopped) {
                (Some(_), _, Some(e)) => reply.send(Err(StoreError::stopped(e.clone()))),
                (Some(f), Some(l), None) if bound.is_none_or(|b| f.seq <= b) => {
                    next.insert(id.clone(), l.seq + 1);
                    batch.push(Waiting { id, entries, reply: Some(reply) });
                }
                (Some(_), _, None) => reply.send(Err(StoreError::OutOfOrder(id))),
                _ => reply.send(Ok(())),
            }
        }
        if batch.is_empty() {
            continue;
        }
        // Each entry encoded once, for the log and the database.
        let encoded: Vec<Vec<Encoded>> = batch.iter().map(|w| Encoded::all(&w.entries)).collect();
        // Logged: durable, whatever happens to the database's commit.
        let t0 = Instant::now();
        metrics::histogram!("clay_store_batch_appends").record(batch.len() as f64);
        let mut logged = wal.append(appends(&batch, &encoded));
        if logged.as_ref().is_err_and(Wal::is_full) && wal.len() > 0 && checkpoint_or_break(db, &mut wal, broken) {
            // The log's own file may be what is full: the checkpoint
            // emptied it, and the record goes to its start.
            oldest = None;
            logged = wal.append(appends(&batch, &encoded));
        }
        let result = match logged {
            Ok(lsn) => {
                let t1 = Instant::now();
                metrics::histogram!("clay_store_log_seconds").record((t1 - t0).as_secs_f64());
                oldest.get_or_insert(t1);
                let mut stale = Vec::new();
                // Durable: answered now, and written to the database after.
                // The database's one write transaction is opened first, so
                // every other writer (a snapshot, an undo mark, a delete)
                // waits until these entries are in: an undo mark, say, must
                // come after the appends it undoes. Readers wait on
                // `applying` from the answers on (not while this waits for
                // another writer's commit).
                let tx = db.begin_write();
                let gate = applying.write();
                answer(&mut batch, &Ok(()), &mut last);
                let applied = (|| {
                    let mut tx = tx?;
                    tx.set_durability(Durability::None)?;
                    apply_appends(&tx, appends(&batch, &encoded), &mut stale)?;
                    tx.open_table(META)?.insert(WAL_LSN, lsn)?;
                    Ok(tx.commit()?)
                })();
                drop(gate);
                metrics::histogram!("clay_store_apply_seconds").record(t1.elapsed().as_secs_f64());
                match applied {
                    Ok(()) => {
                        for f in stale {
                            let _ = std::fs::remove_file(snapshots.join(f));
                        }
                    }
                    // Durable in the log, which a restart replays; but the
                    // database no longer follows it.
                    Err(e) => break_store(broken, e, "a logged append did not reach the database"),
                }
                Ok(())
            }
            // Not durable: at most a torn part is in the file, where the
            // next record goes.
            Err(WalError::Write(e)) => Err(StoreError::io(e)),
            Err(e) => {
                // A failed sync: not knowing what reached the disk, and a
                // later sync would not tell (the kernel may have dropped
                // the pages), so no record may follow.
                let e = wal_error(e);
                break_store(broken, e.clone(), "the write-ahead log failed");
                Err(StoreError::unconfirmed("(every session of the batch)", e))
            }
        };
        metrics::counter!("clay_store_commits_total").increment(1);
        // A logged group was answered before its database commit.
        answer(&mut batch, &result, &mut last);
        if (oldest.is_some_and(|t| t.elapsed() >= checkpoints.every) || wal.len() >= checkpoints.bytes)
            && checkpoint_or_break(db, &mut wal, broken)
        {
            oldest = None;
        }
    }
    // Closing: the last checkpoint leaves the store at the format an older
    // clayd reads, its log empty.
    if broken.lock().is_none()
        && let Err(e) = checkpoint(db, &mut wal, true)
    {
        tracing::warn!(error = %e, "store: the closing checkpoint failed; the next start replays the log");
    }
}
