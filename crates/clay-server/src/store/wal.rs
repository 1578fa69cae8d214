//! The embedded store's write-ahead log (`DATA_DIR/clayd.wal`). An append
//! is acknowledged once its group commit's record is synced here: one
//! write and one `fdatasync` per group commit. The same appends reach
//! `clayd.redb` in a commit that does not sync (`Durability::None`); a
//! *checkpoint* (a redb commit that syncs) makes them durable there, and
//! the log starts over.
//!
//! Why: a redb commit that syncs writes B-tree pages and a commit slot all
//! over its file, about 7 writes and 25 KiB a commit, and its `fdatasync`
//! cost about 3× a raw one (docs/BENCHMARKS.md, "Issue 23, item 6").
//!
//! A record: the magic `CLW1`, the payload's length (u32 LE), the CRC-32 of
//! LSN and payload (u32 LE), the LSN (u64 LE), the payload. The payload is
//! the group commit's appends in order: a count (u32), then for each the
//! session id (u16 length, UTF-8) and its entries (u32 count, then for
//! each a u32 length and `codec::entry_bytes`).
//!
//! Invariants:
//! - Each record's LSN is one more than the one before it in the file, and
//!   the redb transaction that applies a record sets `meta["wal_lsn"]` to
//!   its LSN: the database says which records it holds.
//! - Only the committer commits without syncing, and only to apply a
//!   record. So any commit that syncs (a checkpoint, or any other write of
//!   the store: a snapshot, an undo mark, a delete) persists every record
//!   applied before it, with its LSN. The records after the durable
//!   `wal_lsn` were applied after the last synced commit, in file order,
//!   and replaying them in that order onto the durable state rebuilds what
//!   the crash lost.
//! - Reading stops at the first record that is torn, fails its checksum or
//!   does not carry the next LSN (bytes of an older, longer log that an
//!   emptying did not reach): no such record was acknowledged, because a
//!   record is acknowledged only after every byte up to its end was synced.
//! - The log is emptied only after a checkpoint committed. Emptying it
//!   writes nothing: the next record goes to the start of the file, over
//!   the old ones, which read as older LSNs than the database holds (so
//!   replay skips them) and end where the new records end (a torn old
//!   record, or one whose LSN does not follow).
//! - The file is grown in [`GROW`] steps of zeros, written and synced
//!   before any record goes there: a record then overwrites blocks the
//!   file already has, and its `fdatasync` writes no metadata (appending
//!   past the end made each one also commit the file's new size).

use redb::{BackendError, StorageBackend};

use super::StoreError;
use crate::codec::{self, Reader};
use crate::data::LogEntry;

const MAGIC: &[u8; 4] = b"CLW1";
const HEADER: usize = 4 + 4 + 4 + 8;
/// How much the file grows at a time, in zeros (module notes).
const GROW: u64 = 1 << 20;
/// The largest record read back: a group commit of every session's
/// appends is far below it; a length field above it is garbage.
const MAX_PAYLOAD: usize = 256 << 20;

/// One group commit's appends, as logged.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Record {
    pub(super) lsn: u64,
    pub(super) appends: Vec<(String, Vec<LogEntry>)>,
}

/// A log entry in `codec`'s encoding, with its seq: what the log and the
/// database both store, so the committer encodes each entry once.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Encoded {
    pub(super) seq: u64,
    pub(super) bytes: Vec<u8>,
}

impl Encoded {
    pub(super) fn all(entries: &[LogEntry]) -> Vec<Encoded> {
        entries.iter().map(|e| Encoded { seq: e.seq, bytes: codec::entry_bytes(e) }).collect()
    }
}

/// Why the log could not be read or written.
#[derive(Debug, thiserror::Error)]
pub(super) enum WalError {
    /// Reading or emptying the log.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// Writing a record: it is not durable (at most a torn part of it is
    /// in the file, which the next record overwrites).
    #[error("writing a record: {0}")]
    Write(std::io::Error),
    /// Syncing a record: it may be durable, or not.
    #[error("syncing a record: {0}")]
    Sync(std::io::Error),
    /// A record whose checksum holds but whose payload does not read: not
    /// a torn write but a log this clayd cannot read.
    #[error("record {lsn}: {why}")]
    Unreadable { lsn: u64, why: String },
}

impl From<BackendError> for WalError {
    fn from(e: BackendError) -> WalError {
        WalError::Io(io(e))
    }
}

fn io(e: BackendError) -> std::io::Error {
    match e {
        BackendError::Io(io) => io,
        other => std::io::Error::other(other.to_string()),
    }
}

/// The log: where the next record goes and which LSN it carries.
pub(super) struct Wal {
    storage: Box<dyn StorageBackend>,
    /// Bytes of records since the log was emptied: where the next goes.
    len: u64,
    /// The file's length: zeros or old records past `len`.
    allocated: u64,
    /// Whether to grow the file in zeros: not after a growth failed (a
    /// file-size limit or a full disk), when records just extend it.
    grows: bool,
    next_lsn: u64,
    /// A reused encoding buffer.
    buf: Vec<u8>,
}

impl Wal {
    /// Opens the log on `storage` and reads its records (module notes: up
    /// to the first that is torn or out of sequence).
    pub(super) fn open(storage: Box<dyn StorageBackend>) -> Result<(Wal, Vec<Record>), WalError> {
        let len = storage.len()?;
        let mut bytes = vec![0; usize::try_from(len).map_err(std::io::Error::other)?];
        storage.read(0, &mut bytes)?;
        let (records, valid) = read_records(&bytes)?;
        let next_lsn = records.last().map_or(1, |r| r.lsn + 1);
        Ok((Wal { storage, len: valid as u64, allocated: len, grows: true, next_lsn, buf: Vec::new() }, records))
    }

    /// Whether a record write failed for lack of space or a file-size limit.
    pub(super) fn is_full(e: &WalError) -> bool {
        matches!(e, WalError::Write(io) if StoreError::io(std::io::Error::from(io.kind())).is_full())
    }

    /// Bytes in the log (of records read or appended since it was emptied).
    pub(super) fn len(&self) -> u64 {
        self.len
    }

    /// Makes the next record carry an LSN past `lsn` (the database's, when
    /// the log holds none past it).
    pub(super) fn continue_after(&mut self, lsn: u64) {
        self.next_lsn = self.next_lsn.max(lsn + 1);
    }

    /// The LSN of the last record written (or of the database's last, if
    /// none was written since the log was opened).
    pub(super) fn last_lsn(&self) -> u64 {
        self.next_lsn - 1
    }

    /// Writes one record of `appends` after the last and syncs it; returns
    /// its LSN. A failed sync ([`WalError::Sync`]) leaves the record's
    /// fate unknown: the caller stops using the log.
    pub(super) fn append<'a>(
        &mut self,
        appends: impl ExactSizeIterator<Item = (&'a str, &'a [Encoded])>,
    ) -> Result<u64, WalError> {
        let lsn = self.next_lsn;
        encode(&mut self.buf, lsn, appends);
        if self.buf.len() - HEADER > MAX_PAYLOAD {
            // Reading would stop at it: refused, not acknowledged.
            let why = format!("a record of {} bytes, over the {MAX_PAYLOAD} a log reads back", self.buf.len());
            return Err(WalError::Write(std::io::Error::other(why)));
        }
        let end = self.len + self.buf.len() as u64;
        if end > self.allocated
            && self.grows
            && let Err(e) = self.grow(end)
        {
            tracing::warn!(error = %e, "store: the write-ahead log cannot grow ahead; records extend it from now on");
            self.grows = false;
        }
        self.storage.write(self.len, &self.buf).map_err(|e| WalError::Write(io(e)))?;
        self.allocated = self.allocated.max(end);
        self.storage.sync_data().map_err(|e| WalError::Sync(io(e)))?;
        self.len += self.buf.len() as u64;
        self.next_lsn += 1;
        Ok(lsn)
    }

    /// Empties the log (after a checkpoint): its records are all in the
    /// database. LSNs go on; the file keeps its length (module notes).
    pub(super) fn clear(&mut self) {
        self.len = 0;
    }

    /// Grows the file to hold `end` bytes, by [`GROW`] steps of zeros,
    /// synced. A failure leaves zeros at most (which end the log).
    fn grow(&mut self, end: u64) -> std::io::Result<()> {
        let to = end.div_ceil(GROW) * GROW;
        let zeros = vec![0u8; (to - self.allocated).min(GROW) as usize];
        let mut at = self.allocated;
        while at < to {
            let n = (to - at).min(zeros.len() as u64) as usize;
            self.storage.write(at, &zeros[..n]).map_err(io)?;
            at += n as u64;
        }
        self.storage.sync_data().map_err(io)?;
        self.allocated = to;
        Ok(())
    }
}

fn encode<'a>(buf: &mut Vec<u8>, lsn: u64, appends: impl ExactSizeIterator<Item = (&'a str, &'a [Encoded])>) {
    buf.clear();
    buf.extend_from_slice(MAGIC);
    buf.extend_from_slice(&[0; 8]);
    buf.extend_from_slice(&lsn.to_le_bytes());
    buf.extend_from_slice(&(appends.len() as u32).to_le_bytes());
    for (id, entries) in appends {
        // Session ids are the server's own short hex names.
        let id = &id.as_bytes()[..id.len().min(u16::MAX as usize)];
        buf.extend_from_slice(&(id.len() as u16).to_le_bytes());
        buf.extend_from_slice(id);
        buf.extend_from_slice(&(entries.len() as u32).to_le_bytes());
        for e in entries {
            buf.extend_from_slice(&(e.bytes.len() as u32).to_le_bytes());
            buf.extend_from_slice(&e.bytes);
        }
    }
    let payload = (buf.len() - HEADER) as u32;
    let crc = crc32fast::hash(&buf[12..]);
    buf[4..8].copy_from_slice(&payload.to_le_bytes());
    buf[8..12].copy_from_slice(&crc.to_le_bytes());
}

/// The records at the start of `bytes` that are whole, check and follow
/// each other's LSNs; and how many bytes they take.
fn read_records(bytes: &[u8]) -> Result<(Vec<Record>, usize), WalError> {
    let mut records: Vec<Record> = Vec::new();
    let mut at = 0;
    while let Some(header) = bytes.get(at..at + HEADER) {
        if &header[..4] != MAGIC {
            break;
        }
        let payload = u32::from_le_bytes(header[4..8].try_into().expect("4")) as usize;
        let crc = u32::from_le_bytes(header[8..12].try_into().expect("4"));
        let lsn = u64::from_le_bytes(header[12..20].try_into().expect("8"));
        if payload > MAX_PAYLOAD {
            break;
        }
        let Some(body) = bytes.get(at + HEADER..at + HEADER + payload) else { break };
        let mut hasher = crc32fast::Hasher::new();
        hasher.update(&header[12..20]);
        hasher.update(body);
        if hasher.finalize() != crc || records.last().is_some_and(|r| r.lsn + 1 != lsn) {
            break;
        }
        let appends = decode(body).map_err(|why| WalError::Unreadable { lsn, why })?;
        records.push(Record { lsn, appends });
        at += HEADER + payload;
    }
    Ok((records, at))
}

fn decode(body: &[u8]) -> Result<Vec<(String, Vec<LogEntry>)>, String> {
    let mut r = Reader::new(body);
    let what = "write-ahead log record";
    let count = r.u32(what).map_err(|e| e.to_string())?;
    let mut appends = Vec::new();
    for _ in 0..count {
        let id_len = r.u16(what).map_err(|e| e.to_string())?;
        let id = r.take(id_len as usize, what).map_err(|e| e.to_string())?;
        let id = String::from_utf8(id.to_vec()).map_err(|_| "a session id that is not UTF-8".to_string())?;
        let n = r.u32(what).map_err(|e| e.to_string())?;
        let mut entries = Vec::new();
        for _ in 0..n {
            let len = r.u32(what).map_err(|e| e.to_string())?;
            let bytes = r.take(len as usize, what).map_err(|e| e.to_string())?;
            entries.push(codec::entry_from_bytes(bytes).map_err(|e| format!("session {id}: {e}"))?);
        }
        appends.push((id, entries));
    }
    if !r.rest().is_empty() {
        return Err(format!("{} bytes after the last append", r.rest().len()));
    }
    Ok(appends)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::{Landed, RunState};
    use clay_core::{Operation, Shape};

    fn entry(seq: u64) -> LogEntry {
        LogEntry {
            seq,
            step: seq * 3,
            op: Operation::Deposit { shape: Shape::Box { min: [1, 1, 0], size: [2, 2, 1] }, amount: seq as u32 },
            landed: Landed { state: RunState::Stable, run_steps: 2, quiet: true },
            key: seq.is_multiple_of(2).then(|| format!("k{seq}")),
            command_id: seq,
        }
    }

    fn record(lsn: u64) -> (Vec<u8>, Record) {
        let a = vec![entry(lsn), entry(lsn + 1)];
        let b = vec![entry(7)];
        let mut buf = Vec::new();
        let (ea, eb) = (Encoded::all(&a), Encoded::all(&b));
        encode(&mut buf, lsn, [("aa", ea.as_slice()), ("b", eb.as_slice())].into_iter());
        (buf, Record { lsn, appends: vec![("aa".into(), a), ("b".into(), b)] })
    }

    #[test]
    fn records_round_trip_and_reading_stops_at_a_torn_or_stale_one() {
        let (one, r1) = record(5);
        let (two, r2) = record(6);
        let mut log = [one.clone(), two.clone()].concat();
        assert_eq!(read_records(&log).unwrap(), (vec![r1.clone(), r2.clone()], log.len()));
        // Torn anywhere in the second record: only the first reads.
        for cut in one.len()..log.len() {
            assert_eq!(read_records(&log[..cut]).unwrap(), (vec![r1.clone()], one.len()), "cut at {cut}");
        }
        // A flipped bit anywhere in the second record: the same.
        for i in one.len()..log.len() {
            let mut bad = log.clone();
            bad[i] ^= 0x10;
            assert_eq!(read_records(&bad).unwrap().0, vec![r1.clone()], "bit flipped at {i}");
        }
        // An older record behind a newer one (a log emptied and written
        // again, its old tail still there): not read.
        let (old, _) = record(2);
        log.extend_from_slice(&old);
        assert_eq!(read_records(&log).unwrap().0, vec![r1, r2]);
        // Zeros (a preallocated or extended file) end the log.
        assert_eq!(read_records(&[0; 64]).unwrap(), (vec![], 0));
    }

    /// A log on a plain file: emptied, it writes its next records over the
    /// old ones, and reading finds the new ones only.
    #[test]
    fn an_emptied_log_reads_back_only_what_was_written_since() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("wal");
        let open = || {
            let f =
                std::fs::OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).unwrap();
            Wal::open(Box::new(redb::backends::FileBackend::new(f))).unwrap()
        };
        let long: Vec<LogEntry> = (1..40).map(entry).collect();
        let short = vec![entry(1)];
        let (mut wal, none) = open();
        assert!(none.is_empty());
        let (long_encoded, short_encoded) = (Encoded::all(&long), Encoded::all(&short));
        for _ in 0..3 {
            wal.append([("s", long_encoded.as_slice())].into_iter()).unwrap();
        }
        assert_eq!(std::fs::metadata(&path).unwrap().len(), GROW, "grown in zeros ahead of the records");
        wal.clear();
        let lsn = wal.append([("t", short_encoded.as_slice())].into_iter()).unwrap();
        assert_eq!(lsn, 4);
        drop(wal);
        let (wal, records) = open();
        assert_eq!(records, vec![Record { lsn: 4, appends: vec![("t".into(), short)] }]);
        assert_eq!(wal.last_lsn(), 4);
    }

    #[test]
    fn a_record_whose_checksum_holds_but_does_not_read_is_refused() {
        let mut buf = Vec::new();
        encode(&mut buf, 1, std::iter::empty());
        // A count of one append with nothing after it, checksum fixed up.
        buf[HEADER..HEADER + 4].copy_from_slice(&1u32.to_le_bytes());
        let crc = crc32fast::hash(&buf[12..]);
        buf[8..12].copy_from_slice(&crc.to_le_bytes());
        let e = read_records(&buf).unwrap_err();
        assert!(matches!(e, WalError::Unreadable { lsn: 1, .. }), "{e}");
    }
}
