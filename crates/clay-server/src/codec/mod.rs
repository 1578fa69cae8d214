//! The operation log's one encoding, shared by both stores: how a
//! [`LogEntry`] (an operation, where it landed, the run it found, its
//! idempotency key) becomes bytes and back.
//!
//! It is our own, versioned, fixed-width little-endian layout, not the wire
//! protocol's: a change to `proto/` can never change what is on disk. Each
//! encoded entry opens with its version byte, so a reader knows what it
//! holds; [`VERSION`] is what this clayd writes.
//!
//! Version 2 (this clayd), after the version byte:
//!
//! ```text
//! seq u64 | step u64 | run_steps u64 | run flags u8 | operation | key | command_id u64
//! run flags  bit 0 the run's last step was quiet; bits 1-2: 0 running, 1 stable, 2 capped
//! operation  kind u8, then
//!            1 place   tool u8, shape
//!            2 move    tool u8, axis u8 (0 x, 1 y, 2 z), positive u8 (0 or 1)
//!            3 stroke  tool u8, points u32, points x (x i64, y i64, z i64)
//!            4 remove  tool u8
//!            5 deposit shape, amount u32
//!            6 carve   shape
//! shape      kind u8, then
//!            1 box      min (3 x i64), size (3 x u64)
//!            2 sphere   center (3 x i64), radius u32
//!            3 cylinder axis u8, center (3 x i64), radius u32, length u64
//! key        length u16 (0: none), then that many bytes of UTF-8
//! command_id the command's id as its client sent it
//! ```
//!
//! Version 1 is version 2 without `command_id` (read as 0): what clayd
//! wrote before the history named its commands.
//!
//! Version 0 is what clayd wrote before this codec existed: the operation
//! as a `clay.v1.ToolCommand` message. [`legacy`] reads it, by hand and
//! frozen, for the stores' upgrade paths; nothing writes it any more.
//! Golden files (`golden/`) pin every version: version-0 bytes written by
//! that clayd, version-1 bytes written by the clayd before this one, and
//! version-2 bytes this one writes.
//!
//! Decoding never trusts a length: every read is bounds-checked, counts
//! are checked against the bytes left before anything is allocated, and
//! every value is validated as the core would (tool ids, axes, UTF-8).

pub mod legacy;

use clay_core::tool::{Axis, Direction, MAX_TOOLS, Operation, Shape, ToolId};
use thiserror::Error;

use crate::data::{Landed, LogEntry, RunState};

/// The entry version this clayd writes.
pub const VERSION: u8 = 2;

/// Longest idempotency key, in bytes (what the service accepts; the codec
/// refuses more on either side).
pub const MAX_KEY_BYTES: usize = 128;

/// Why bytes are not a log entry.
#[derive(Debug, Clone, Error, PartialEq, Eq)]
pub enum CodecError {
    #[error("{what} is truncated")]
    Truncated { what: &'static str },
    #[error("entry version {0} is newer than this clayd's ({VERSION}); use a newer clayd")]
    Newer(u8),
    #[error("{what}: {value} is not one")]
    Invalid { what: &'static str, value: u64 },
    #[error("{what}: {why}")]
    Malformed { what: &'static str, why: String },
    #[error("{0} bytes follow the entry")]
    Trailing(usize),
}

/// A bounds-checked cursor over encoded bytes.
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes }
    }

    /// Bytes not read yet.
    pub fn rest(&self) -> &'a [u8] {
        self.bytes
    }

    pub fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], CodecError> {
        if self.bytes.len() < n {
            return Err(CodecError::Truncated { what });
        }
        let (a, b) = self.bytes.split_at(n);
        self.bytes = b;
        Ok(a)
    }

    pub fn u8(&mut self, what: &'static str) -> Result<u8, CodecError> {
        Ok(self.take(1, what)?[0])
    }

    pub fn u16(&mut self, what: &'static str) -> Result<u16, CodecError> {
        Ok(u16::from_le_bytes(self.take(2, what)?.try_into().expect("2 bytes")))
    }

    pub fn u32(&mut self, what: &'static str) -> Result<u32, CodecError> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }

    pub fn u64(&mut self, what: &'static str) -> Result<u64, CodecError> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }

    fn i64(&mut self, what: &'static str) -> Result<i64, CodecError> {
        Ok(self.u64(what)? as i64)
    }

    fn point(&mut self, what: &'static str) -> Result<[i64; 3], CodecError> {
        Ok([self.i64(what)?, self.i64(what)?, self.i64(what)?])
    }

    /// Fails unless every byte was read.
    pub fn finish(self) -> Result<(), CodecError> {
        if self.bytes.is_empty() { Ok(()) } else { Err(CodecError::Trailing(self.bytes.len())) }
    }
}

/// The run flags byte of a [`Landed`].
pub fn run_flags(l: &Landed) -> u8 {
    let state = match l.state {
        RunState::Running => 0,
        RunState::Stable => 1,
        RunState::Capped => 2,
    };
    u8::from(l.quiet) | (state << 1)
}

/// The run of a flags byte and a step count.
pub fn landed_from(run_steps: u64, flags: u8) -> Result<Landed, CodecError> {
    let state = match flags >> 1 {
        0 => RunState::Running,
        1 => RunState::Stable,
        2 => RunState::Capped,
        n => return Err(CodecError::Invalid { what: "run state", value: n as u64 }),
    };
    Ok(Landed { state, run_steps, quiet: flags & 1 == 1 })
}

pub fn tool_id(t: u64) -> Result<ToolId, CodecError> {
    if t >= MAX_TOOLS as u64 {
        return Err(CodecError::Invalid { what: "tool id", value: t });
    }
    Ok(ToolId(t as u8))
}

pub fn axis(a: u64) -> Result<Axis, CodecError> {
    match a {
        0 => Ok(Axis::X),
        1 => Ok(Axis::Y),
        2 => Ok(Axis::Z),
        _ => Err(CodecError::Invalid { what: "axis", value: a }),
    }
}

fn axis_code(a: Axis) -> u8 {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

fn put_point(out: &mut Vec<u8>, p: &[i64; 3]) {
    for v in p {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

fn put_shape(out: &mut Vec<u8>, s: &Shape) {
    match s {
        Shape::Box { min, size } => {
            out.push(1);
            put_point(out, min);
            for v in size {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
        Shape::Sphere { center, radius } => {
            out.push(2);
            put_point(out, center);
            out.extend_from_slice(&radius.to_le_bytes());
        }
        Shape::Cylinder { axis, center, radius, length } => {
            out.push(3);
            out.push(axis_code(*axis));
            put_point(out, center);
            out.extend_from_slice(&radius.to_le_bytes());
            out.extend_from_slice(&length.to_le_bytes());
        }
    }
}

fn read_shape(r: &mut Reader) -> Result<Shape, CodecError> {
    Ok(match r.u8("shape")? {
        1 => Shape::Box { min: r.point("box")?, size: [r.u64("box")?, r.u64("box")?, r.u64("box")?] },
        2 => Shape::Sphere { center: r.point("sphere")?, radius: r.u32("sphere")? },
        3 => Shape::Cylinder {
            axis: axis(r.u8("cylinder")? as u64)?,
            center: r.point("cylinder")?,
            radius: r.u32("cylinder")?,
            length: r.u64("cylinder")?,
        },
        k => return Err(CodecError::Invalid { what: "shape kind", value: k as u64 }),
    })
}

fn put_operation(out: &mut Vec<u8>, op: &Operation) {
    match op {
        Operation::Place { tool, shape } => {
            out.extend_from_slice(&[1, tool.0]);
            put_shape(out, shape);
        }
        Operation::Move { tool, direction } => {
            out.extend_from_slice(&[2, tool.0, axis_code(direction.axis), u8::from(direction.positive)]);
        }
        Operation::Stroke { tool, path } => {
            out.extend_from_slice(&[3, tool.0]);
            // A path longer than u32::MAX points cannot be sent (messages
            // are bounded far below that).
            out.extend_from_slice(&u32::try_from(path.len()).expect("a path fits u32").to_le_bytes());
            for p in path {
                put_point(out, p);
            }
        }
        Operation::Remove { tool } => out.extend_from_slice(&[4, tool.0]),
        Operation::Deposit { shape, amount } => {
            out.push(5);
            put_shape(out, shape);
            out.extend_from_slice(&amount.to_le_bytes());
        }
        Operation::Carve { shape } => {
            out.push(6);
            put_shape(out, shape);
        }
    }
}

/// Bytes of one stroke point.
const POINT_BYTES: usize = 24;

fn read_operation(r: &mut Reader) -> Result<Operation, CodecError> {
    Ok(match r.u8("operation")? {
        1 => Operation::Place { tool: tool_id(r.u8("place")? as u64)?, shape: read_shape(r)? },
        2 => {
            let tool = tool_id(r.u8("move")? as u64)?;
            let axis = axis(r.u8("move")? as u64)?;
            let positive = match r.u8("move")? {
                0 => false,
                1 => true,
                v => return Err(CodecError::Invalid { what: "move direction", value: v as u64 }),
            };
            Operation::Move { tool, direction: Direction { axis, positive } }
        }
        3 => {
            let tool = tool_id(r.u8("stroke")? as u64)?;
            let n = r.u32("stroke")? as usize;
            // Checked against what is there before anything is allocated.
            if n == 0 || n.checked_mul(POINT_BYTES).is_none_or(|b| b > r.rest().len()) {
                return Err(CodecError::Malformed { what: "stroke", why: format!("{n} points do not fit the entry") });
            }
            let mut path = Vec::with_capacity(n);
            for _ in 0..n {
                path.push(r.point("stroke point")?);
            }
            Operation::Stroke { tool, path }
        }
        4 => Operation::Remove { tool: tool_id(r.u8("remove")? as u64)? },
        5 => Operation::Deposit { shape: read_shape(r)?, amount: r.u32("deposit")? },
        6 => Operation::Carve { shape: read_shape(r)? },
        k => return Err(CodecError::Invalid { what: "operation kind", value: k as u64 }),
    })
}

/// Appends `e`, version byte first.
pub fn encode_entry(out: &mut Vec<u8>, e: &LogEntry) {
    out.push(VERSION);
    out.extend_from_slice(&e.seq.to_le_bytes());
    out.extend_from_slice(&e.step.to_le_bytes());
    out.extend_from_slice(&e.landed.run_steps.to_le_bytes());
    out.push(run_flags(&e.landed));
    put_operation(out, &e.op);
    let key = e.key.as_deref().unwrap_or_default().as_bytes();
    // The service refuses longer keys before anything is applied.
    assert!(key.len() <= MAX_KEY_BYTES, "an idempotency key of {} bytes", key.len());
    out.extend_from_slice(&(key.len() as u16).to_le_bytes());
    out.extend_from_slice(key);
    out.extend_from_slice(&e.command_id.to_le_bytes());
}

/// `e` encoded alone.
pub fn entry_bytes(e: &LogEntry) -> Vec<u8> {
    let mut out = Vec::with_capacity(64);
    encode_entry(&mut out, e);
    out
}

/// Reads one entry of version 1 or later from `r` (version-0 bytes have no
/// version byte: the stores know where they are and read them with
/// [`legacy`]).
pub fn decode_entry(r: &mut Reader) -> Result<LogEntry, CodecError> {
    let version = match r.u8("entry")? {
        v @ 1..=VERSION => v,
        v if v > VERSION => return Err(CodecError::Newer(v)),
        v => return Err(CodecError::Invalid { what: "entry version", value: v as u64 }),
    };
    let seq = r.u64("entry")?;
    let step = r.u64("entry")?;
    let run_steps = r.u64("entry")?;
    let landed = landed_from(run_steps, r.u8("entry")?)?;
    let op = read_operation(r)?;
    let key_len = r.u16("key")? as usize;
    if key_len > MAX_KEY_BYTES {
        return Err(CodecError::Invalid { what: "key length", value: key_len as u64 });
    }
    let key = std::str::from_utf8(r.take(key_len, "key")?)
        .map_err(|e| CodecError::Malformed { what: "key", why: e.to_string() })?;
    let key = (!key.is_empty()).then(|| key.to_string());
    let command_id = if version >= 2 { r.u64("command id")? } else { 0 };
    Ok(LogEntry { seq, step, op, landed, key, command_id })
}

/// Reads `bytes` as exactly one entry.
pub fn entry_from_bytes(bytes: &[u8]) -> Result<LogEntry, CodecError> {
    let mut r = Reader::new(bytes);
    let e = decode_entry(&mut r)?;
    r.finish()?;
    Ok(e)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// One entry of every kind, with the extremes of each field: the golden
    /// files hold these.
    pub fn golden_entries() -> Vec<LogEntry> {
        let l = |state, run_steps, quiet| Landed { state, run_steps, quiet };
        let y_down = Direction { axis: Axis::Y, positive: false };
        vec![
            LogEntry {
                seq: 1,
                step: 0,
                op: Operation::Place { tool: ToolId(0), shape: Shape::Box { min: [1, -2, 0], size: [4, 1, 1] } },
                landed: l(RunState::Stable, 0, true),
                key: None,
                command_id: 0,
            },
            LogEntry {
                seq: 2,
                step: 7,
                op: Operation::Move { tool: ToolId(0), direction: y_down },
                landed: l(RunState::Running, 3, false),
                key: Some("k-2".into()),
                command_id: 0,
            },
            LogEntry {
                seq: 3,
                step: 1 << 40,
                op: Operation::Move { tool: ToolId(3), direction: Direction { axis: Axis::Z, positive: true } },
                landed: l(RunState::Capped, 100_000, false),
                key: None,
                command_id: 0,
            },
            LogEntry {
                seq: 4,
                step: 99,
                op: Operation::Stroke {
                    tool: ToolId(1),
                    path: vec![[0, 0, 0], [-5, 7, 1 << 33], [i64::MIN, i64::MAX, -1]],
                },
                landed: l(RunState::Stable, 12, true),
                key: Some("ключ ✓".into()),
                command_id: 0,
            },
            LogEntry {
                seq: 5,
                step: 100,
                op: Operation::Remove { tool: ToolId(253) },
                landed: l(RunState::Running, 0, true),
                key: None,
                command_id: 0,
            },
            LogEntry {
                seq: 6,
                step: 101,
                op: Operation::Deposit { shape: Shape::Sphere { center: [3, 4, -5], radius: 6 }, amount: u32::MAX },
                landed: l(RunState::Stable, 2, true),
                key: Some("x".repeat(128)),
                command_id: 0,
            },
            LogEntry {
                seq: 7,
                step: u64::MAX,
                op: Operation::Carve {
                    shape: Shape::Cylinder { axis: Axis::X, center: [0, 1, 2], radius: 3, length: 4 },
                },
                landed: l(RunState::Capped, u64::MAX, true),
                key: None,
                command_id: 0,
            },
            LogEntry {
                seq: 8,
                step: 102,
                op: Operation::Deposit { shape: Shape::Box { min: [0, 0, 0], size: [0, 0, 0] }, amount: 0 },
                landed: l(RunState::Running, 1, false),
                key: None,
                command_id: 0,
            },
        ]
    }

    /// The golden entries with command ids (version 2 keeps them): the
    /// extremes, and 0 (a command sent without one).
    pub fn golden_entries_with_ids() -> Vec<LogEntry> {
        let ids = [1, 2, 0, u64::MAX, 5, 1 << 40, 7, 0x0102_0304_0506_0708];
        golden_entries().into_iter().zip(ids).map(|(e, command_id)| LogEntry { command_id, ..e }).collect()
    }

    /// The golden entries, each beside its value in a golden file of
    /// length-prefixed (u32 LE) values written for them, one for one.
    pub fn golden_pairs(bytes: &[u8]) -> Vec<(LogEntry, &[u8])> {
        let mut r = Reader::new(bytes);
        let mut values = Vec::new();
        while !r.rest().is_empty() {
            let n = r.u32("golden").unwrap() as usize;
            values.push(r.take(n, "golden").unwrap());
        }
        let entries = golden_entries();
        assert_eq!(values.len(), entries.len(), "one value per golden entry");
        entries.into_iter().zip(values).collect()
    }

    /// Written by the clayd before this one (no command ids): read as
    /// they were written, with command id 0.
    #[test]
    fn version_1_entries_read_as_they_were_written() {
        let golden = include_bytes!("golden/entries-v1.bin");
        for (e, v) in golden_pairs(golden) {
            assert_eq!(v[0], 1, "entry {} is a version-1 value", e.seq);
            assert_eq!(entry_from_bytes(v).unwrap(), e);
        }
    }

    #[test]
    fn version_2_entries_are_the_golden_bytes_and_read_back() {
        let golden = include_bytes!("golden/entries-v2.bin");
        let entries = golden_entries_with_ids();
        let values = golden_pairs(golden);
        for (e, (_, v)) in entries.iter().zip(values) {
            assert_eq!(entry_bytes(e), v, "entry {} encodes as it did when the format was fixed", e.seq);
            assert_eq!(&entry_from_bytes(v).unwrap(), e);
        }
    }

    #[test]
    fn every_cut_of_an_entry_is_refused_never_read_past() {
        for e in golden_entries() {
            let full = entry_bytes(&e);
            for n in 0..full.len() {
                assert!(entry_from_bytes(&full[..n]).is_err(), "entry {} cut at {n} bytes", e.seq);
            }
            let mut longer = full.clone();
            longer.push(0);
            assert_eq!(entry_from_bytes(&longer), Err(CodecError::Trailing(1)));
        }
    }

    #[test]
    fn bad_values_are_named() {
        let e = &golden_entries()[1];
        let mut newer = entry_bytes(e);
        newer[0] = VERSION + 1;
        assert_eq!(entry_from_bytes(&newer), Err(CodecError::Newer(VERSION + 1)));
        assert!(entry_from_bytes(&newer).unwrap_err().to_string().contains("newer"));
        // The flags byte sits after the version, seq, step and run steps.
        let mut bad_run = entry_bytes(e);
        bad_run[25] = 3 << 1;
        assert_eq!(entry_from_bytes(&bad_run), Err(CodecError::Invalid { what: "run state", value: 3 }));
        let mut bad_tool = entry_bytes(e);
        bad_tool[27] = 254;
        assert_eq!(entry_from_bytes(&bad_tool), Err(CodecError::Invalid { what: "tool id", value: 254 }));
        let mut bad_axis = entry_bytes(e);
        bad_axis[28] = 3;
        assert_eq!(entry_from_bytes(&bad_axis), Err(CodecError::Invalid { what: "axis", value: 3 }));
    }

    #[test]
    fn a_stroke_claiming_more_points_than_its_bytes_allocates_nothing() {
        let stroke = &golden_entries()[3];
        let mut bytes = entry_bytes(stroke);
        // The point count follows the kind and tool bytes.
        bytes[28..32].copy_from_slice(&u32::MAX.to_le_bytes());
        match entry_from_bytes(&bytes) {
            Err(CodecError::Malformed { what: "stroke", .. }) => {}
            other => panic!("{other:?}"),
        }
    }
}
