//! The messages of a session's JetStream subject: operations (in `codec`'s
//! encoding), an undo mark, or a replica's claim.
//!
//! A message is `format u8 | kind u8 | body`:
//! - kind 1, operations: `count u64`, then the entries. Format 2 (this
//!   clayd): `codec` entries, each with its version byte (version 1 from
//!   the clayd before this one, version 2 now: the record format did not
//!   change, its entries say what they are). Format 1 (the
//!   protobuf era, still read: messages are never rewritten):
//!   `codec::legacy::jetstream_entry`s.
//! - kind 2, undo mark: `from u64` (0: none undone).
//! - kind 3, claim: the claiming instance's id, UTF-8, to the end.

use crate::codec::{self, CodecError, Reader};
use crate::data::LogEntry;

/// The record format this clayd writes.
pub const FORMAT: u8 = 2;

/// One message of a session's subject.
#[derive(Debug, PartialEq, Eq)]
pub enum Record {
    /// Operations with consecutive seqs.
    Ops(Vec<LogEntry>),
    /// Entries from this seq on are undone (`None`: none).
    Undone(Option<u64>),
    /// A replica took the session over (its instance), moving the subject on.
    Claim(String),
}

/// Bytes of an operations record before its entries.
pub const OPS_HEAD: usize = 10;

/// An operations record built entry by entry, each entry encoded once:
/// how [`Record::Ops`] is encoded.
pub struct OpsRecord {
    bytes: Vec<u8>,
    count: u64,
    /// The seqs of its first and last entries.
    seqs: Option<(u64, u64)>,
}

impl Default for OpsRecord {
    fn default() -> Self {
        let mut bytes = Vec::with_capacity(256);
        bytes.extend_from_slice(&[FORMAT, 1]);
        bytes.extend_from_slice(&0u64.to_le_bytes());
        OpsRecord { bytes, count: 0, seqs: None }
    }
}

impl OpsRecord {
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// The record's size in bytes as it stands.
    pub fn len(&self) -> usize {
        self.bytes.len()
    }

    /// Adds `e` if the record stays within `max` bytes or is empty (an
    /// entry is never cut); otherwise `Err((full, next))`: this record as
    /// it was, and the next one holding `e`, already encoded.
    pub fn push(mut self, e: &LogEntry, max: usize) -> Result<OpsRecord, (OpsRecord, OpsRecord)> {
        let mark = self.bytes.len();
        codec::encode_entry(&mut self.bytes, e);
        if self.bytes.len() > max && !self.is_empty() {
            let mut next = OpsRecord::default();
            next.bytes.extend_from_slice(&self.bytes[mark..]);
            next.counted(e.seq);
            self.bytes.truncate(mark);
            return Err((self, next));
        }
        self.counted(e.seq);
        Ok(self)
    }

    /// Adds `e`, whatever the size.
    fn append(&mut self, e: &LogEntry) {
        codec::encode_entry(&mut self.bytes, e);
        self.counted(e.seq);
    }

    /// One more entry, of `seq`, is in the bytes.
    fn counted(&mut self, seq: u64) {
        self.count += 1;
        self.seqs = Some(self.seqs.map_or((seq, seq), |(a, _)| (a, seq)));
    }

    /// The seqs of the first and last entries (`None`: empty).
    pub fn seqs(&self) -> Option<(u64, u64)> {
        self.seqs
    }

    pub fn finish(mut self) -> Vec<u8> {
        self.bytes[2..OPS_HEAD].copy_from_slice(&self.count.to_le_bytes());
        self.bytes
    }
}

impl Record {
    pub fn encode(&self) -> Vec<u8> {
        let mut out = vec![FORMAT];
        match self {
            Record::Ops(entries) => {
                let mut record = OpsRecord::default();
                for e in entries {
                    record.append(e);
                }
                return record.finish();
            }
            Record::Undone(from) => {
                out.push(2);
                out.extend_from_slice(&from.unwrap_or(0).to_le_bytes());
            }
            Record::Claim(instance) => {
                out.push(3);
                out.extend_from_slice(instance.as_bytes());
            }
        }
        out
    }

    pub fn decode(bytes: &[u8]) -> Result<Record, CodecError> {
        let mut r = Reader::new(bytes);
        let format = r.u8("log record")?;
        if format > FORMAT {
            return Err(CodecError::Malformed {
                what: "log record",
                why: format!("format {format} is newer than this clayd's ({FORMAT}); use a newer clayd"),
            });
        }
        match r.u8("log record")? {
            1 => {
                let n = r.u64("log record")?;
                // Every entry takes more than one byte: a count past the
                // bytes left is a lie, refused before anything is allocated.
                if n > r.rest().len() as u64 {
                    return Err(CodecError::Malformed { what: "log record", why: format!("{n} entries do not fit") });
                }
                let mut entries = Vec::with_capacity(n as usize);
                for _ in 0..n {
                    entries.push(match format {
                        1 => codec::legacy::jetstream_entry(&mut r)?,
                        _ => codec::decode_entry(&mut r)?,
                    });
                }
                r.finish()?;
                Ok(Record::Ops(entries))
            }
            2 => {
                let from = r.u64("undo mark")?;
                r.finish()?;
                Ok(Record::Undone(Some(from).filter(|&f| f > 0)))
            }
            3 => Ok(Record::Claim(String::from_utf8_lossy(r.rest()).into_owned())),
            k => Err(CodecError::Invalid { what: "log record kind", value: k as u64 }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codec::tests::{golden_entries, golden_entries_with_ids};

    /// Written by the protobuf-era clayd (record format 1).
    #[test]
    fn format_1_records_read_as_they_were_written() {
        let ops = Record::decode(include_bytes!("golden/format1-ops.bin")).unwrap();
        assert_eq!(ops, Record::Ops(golden_entries()));
        assert_eq!(Record::decode(include_bytes!("golden/format1-undone-4.bin")).unwrap(), Record::Undone(Some(4)));
        assert_eq!(Record::decode(include_bytes!("golden/format1-undone-none.bin")).unwrap(), Record::Undone(None));
        assert_eq!(
            Record::decode(include_bytes!("golden/format1-claim.bin")).unwrap(),
            Record::Claim("b7c1e0d2a9f34c58".into())
        );
    }

    /// Written by the clayd before this one: format 2 with version-1
    /// entries (no command ids), read as they were written.
    #[test]
    fn format_2_records_of_version_1_entries_read_as_they_were_written() {
        let ops = Record::decode(include_bytes!("golden/format2-ops.bin")).unwrap();
        assert_eq!(ops, Record::Ops(golden_entries()));
    }

    #[test]
    fn format_2_records_are_the_golden_bytes_and_read_back() {
        for (record, golden) in [
            (Record::Ops(golden_entries_with_ids()), &include_bytes!("golden/format2-ops-v2.bin")[..]),
            (Record::Undone(Some(4)), &include_bytes!("golden/format2-undone-4.bin")[..]),
            (Record::Undone(None), &include_bytes!("golden/format2-undone-none.bin")[..]),
            (Record::Claim("b7c1e0d2a9f34c58".into()), &include_bytes!("golden/format2-claim.bin")[..]),
        ] {
            assert_eq!(record.encode(), golden, "{record:?}");
            assert_eq!(Record::decode(golden).unwrap(), record);
        }
    }

    /// Built entry by entry, a record is the bytes of `Record::Ops` of
    /// the same entries, and is cut before the entry that would take it
    /// past its size (never inside one, and never empty).
    #[test]
    fn operations_records_built_entry_by_entry_are_record_ops() {
        let entries = golden_entries_with_ids();
        let mut built = OpsRecord::default();
        for e in &entries {
            built = built.push(e, usize::MAX).unwrap_or_else(|_| panic!("no limit"));
        }
        assert_eq!(built.seqs(), Some((entries[0].seq, entries.last().unwrap().seq)));
        assert_eq!(built.finish(), Record::Ops(entries.clone()).encode());
        // A limit of one entry: each record holds exactly one.
        let mut records = Vec::new();
        let mut built = OpsRecord::default();
        for e in &entries {
            built = match built.push(e, OPS_HEAD + 1) {
                Ok(r) => r,
                Err((full, next)) => {
                    records.push(full.finish());
                    next
                }
            };
        }
        records.push(built.finish());
        let want: Vec<Vec<u8>> = entries.iter().map(|e| Record::Ops(vec![e.clone()]).encode()).collect();
        assert_eq!(records, want);
    }

    #[test]
    fn cut_or_lying_records_are_refused() {
        let ops = Record::Ops(golden_entries()).encode();
        for n in 0..ops.len() {
            assert!(Record::decode(&ops[..n]).is_err(), "cut at {n}");
        }
        let mut lying = ops.clone();
        lying[2..OPS_HEAD].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(Record::decode(&lying).is_err());
        let mut newer = ops;
        newer[0] = FORMAT + 1;
        assert!(Record::decode(&newer).unwrap_err().to_string().contains("newer"));
    }
}
