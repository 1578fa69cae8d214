//! Version 0 of the log: what clayd wrote before [`super`] existed, read so
//! that the stores can upgrade (redb, in place) or keep reading (JetStream
//! messages, which cannot be rewritten). Nothing writes it any more.
//!
//! Version 0 kept each operation as the protobuf encoding of a
//! `clay.v1.ToolCommand` (the operation and its idempotency key). It is
//! read here by hand, from the wire format, against that message's schema
//! frozen as it was — so the log depends on no generated code, and a later
//! change to `proto/` cannot change how old logs read. It accepts exactly
//! what clayd's conversion of such a message accepted (unknown fields
//! skipped, absent scalars zero, the last of a repeated scalar winning).
//!
//! The two framings around it:
//! - the embedded store (formats 2 and 3): the value under (session, seq)
//!   is `step u64 | run_steps u64 | run flags u8 | ToolCommand`;
//! - JetStream (record format 1): each entry of an operations record is
//!   `seq u64 | step u64 | run_steps u64 | run flags u8 | length u64 | ToolCommand`.

use clay_core::tool::{Direction, Operation, Shape};

use super::{CodecError, Reader, axis, landed_from, tool_id};
use crate::data::LogEntry;

/// One field of a message: its number and value.
enum Value<'a> {
    Varint(u64),
    Bytes(&'a [u8]),
    /// A fixed-width value (no field of the schema has one): skipped.
    Fixed,
}

fn varint(r: &mut Reader) -> Result<u64, CodecError> {
    let mut v: u64 = 0;
    for i in 0..10 {
        let b = r.u8("varint")?;
        v |= ((b & 0x7f) as u64) << (7 * i);
        if b & 0x80 == 0 {
            return Ok(v);
        }
    }
    Err(CodecError::Malformed { what: "varint", why: "longer than 10 bytes".into() })
}

/// The fields of one message, in order.
fn fields<'a>(bytes: &'a [u8]) -> Result<Vec<(u64, Value<'a>)>, CodecError> {
    let mut r = Reader::new(bytes);
    let mut out = Vec::new();
    while !r.rest().is_empty() {
        let tag = varint(&mut r)?;
        let value = match tag & 7 {
            0 => Value::Varint(varint(&mut r)?),
            1 => {
                r.take(8, "fixed64")?;
                Value::Fixed
            }
            2 => {
                let n = varint(&mut r)?;
                let n = usize::try_from(n).map_err(|_| CodecError::Truncated { what: "length-delimited field" })?;
                Value::Bytes(r.take(n, "length-delimited field")?)
            }
            5 => {
                r.take(4, "fixed32")?;
                Value::Fixed
            }
            w => return Err(CodecError::Invalid { what: "protobuf wire type", value: w }),
        };
        out.push((tag >> 3, value));
    }
    Ok(out)
}

/// A message's scalar field (absent: 0; the last one wins).
fn scalar(fields: &[(u64, Value)], number: u64) -> u64 {
    fields
        .iter()
        .rev()
        .find_map(|(n, v)| match v {
            Value::Varint(x) if *n == number => Some(*x),
            _ => None,
        })
        .unwrap_or(0)
}

/// A message's sub-message field, if present (the last one wins).
fn message<'a>(fields: &[(u64, Value<'a>)], number: u64) -> Option<&'a [u8]> {
    fields.iter().rev().find_map(|(n, v)| match v {
        Value::Bytes(b) if *n == number => Some(*b),
        _ => None,
    })
}

fn required<'a>(fields: &[(u64, Value<'a>)], number: u64, what: &'static str) -> Result<&'a [u8], CodecError> {
    message(fields, number).ok_or(CodecError::Malformed { what, why: "missing".into() })
}

/// The member of a oneof (its field numbers `members`; the last one set
/// wins) that a message sets, and that member's fields.
fn oneof<'a>(
    fields: &[(u64, Value<'a>)],
    members: std::ops::RangeInclusive<u64>,
    what: &'static str,
) -> Result<(u64, Vec<(u64, Value<'a>)>), CodecError> {
    let set = fields.iter().rev().find_map(|(n, v)| match v {
        Value::Bytes(b) if members.contains(n) => Some((*n, *b)),
        _ => None,
    });
    let (number, body) = set.ok_or(CodecError::Malformed { what, why: "missing".into() })?;
    Ok((number, self::fields(body)?))
}

/// `clay.v1.Point`: int64 x = 1, y = 2, z = 3.
fn point(bytes: &[u8]) -> Result<[i64; 3], CodecError> {
    let f = fields(bytes)?;
    Ok([scalar(&f, 1) as i64, scalar(&f, 2) as i64, scalar(&f, 3) as i64])
}

/// An enum `Axis` field: int32 on the wire.
fn axis_field(v: u64) -> Result<clay_core::tool::Axis, CodecError> {
    let a = v as i32;
    if a < 0 {
        return Err(CodecError::Invalid { what: "axis", value: v });
    }
    axis(a as u64)
}

fn tool_field(v: u64) -> Result<clay_core::tool::ToolId, CodecError> {
    tool_id(v as u32 as u64)
}

/// `clay.v1.Shape`: oneof box = 1 (min 1, size 2), sphere = 2 (center 1,
/// uint32 radius 2), cylinder = 3 (Axis axis 1, center 2, uint32 radius 3,
/// uint64 length 4).
fn shape(bytes: &[u8]) -> Result<Shape, CodecError> {
    let (kind, g) = oneof(&fields(bytes)?, 1..=3, "shape")?;
    Ok(match kind {
        1 => {
            let size = point(required(&g, 2, "box size")?)?;
            if size.iter().any(|&v| v < 0) {
                return Err(CodecError::Malformed { what: "box size", why: "sides must not be negative".into() });
            }
            Shape::Box { min: point(required(&g, 1, "box min")?)?, size: size.map(|v| v as u64) }
        }
        2 => Shape::Sphere { center: point(required(&g, 1, "sphere center")?)?, radius: scalar(&g, 2) as u32 },
        _ => Shape::Cylinder {
            axis: axis_field(scalar(&g, 1))?,
            center: point(required(&g, 2, "cylinder center")?)?,
            radius: scalar(&g, 3) as u32,
            length: scalar(&g, 4),
        },
    })
}

/// A `clay.v1.ToolCommand` as its operation and idempotency key (field 21).
pub fn tool_command(bytes: &[u8]) -> Result<(Operation, Option<String>), CodecError> {
    let f = fields(bytes)?;
    let (kind, g) = oneof(&f, 10..=15, "command")?;
    let op = match kind {
        // PlaceTool: tool 1, shape 2.
        10 => Operation::Place { tool: tool_field(scalar(&g, 1))?, shape: shape(required(&g, 2, "place shape")?)? },
        // MoveTool: tool 1, repeated Point path 2.
        11 => {
            let path = g
                .iter()
                .filter_map(|(n, v)| match v {
                    Value::Bytes(b) if *n == 2 => Some(point(b)),
                    _ => None,
                })
                .collect::<Result<Vec<_>, _>>()?;
            if path.is_empty() {
                return Err(CodecError::Malformed { what: "move path", why: "no points".into() });
            }
            Operation::Stroke { tool: tool_field(scalar(&g, 1))?, path }
        }
        // UnitMove: tool 1, Axis axis 2, bool positive 3.
        12 => Operation::Move {
            tool: tool_field(scalar(&g, 1))?,
            direction: Direction { axis: axis_field(scalar(&g, 2))?, positive: scalar(&g, 3) != 0 },
        },
        // RemoveTool: tool 1.
        13 => Operation::Remove { tool: tool_field(scalar(&g, 1))? },
        // Deposit: shape 1, uint32 amount 2.
        14 => Operation::Deposit { shape: shape(required(&g, 1, "deposit shape")?)?, amount: scalar(&g, 2) as u32 },
        // Carve: shape 1.
        _ => Operation::Carve { shape: shape(required(&g, 1, "carve shape")?)? },
    };
    let key = match message(&f, 21) {
        Some(k) => std::str::from_utf8(k).map_err(|e| CodecError::Malformed { what: "key", why: e.to_string() })?,
        None => "",
    };
    Ok((op, (!key.is_empty()).then(|| key.to_string())))
}

/// An embedded-store log value of formats 2 and 3, for operation `seq`.
pub fn redb_value(seq: u64, bytes: &[u8]) -> Result<LogEntry, CodecError> {
    let mut r = Reader::new(bytes);
    let step = r.u64("log entry")?;
    let run_steps = r.u64("log entry")?;
    let landed = landed_from(run_steps, r.u8("log entry")?)?;
    let (op, key) = tool_command(r.rest())?;
    Ok(LogEntry { seq, step, op, landed, key, command_id: 0 })
}

/// One entry of a JetStream operations record of format 1.
pub fn jetstream_entry(r: &mut Reader) -> Result<LogEntry, CodecError> {
    let seq = r.u64("entry")?;
    let step = r.u64("entry")?;
    let run_steps = r.u64("entry")?;
    let landed = landed_from(run_steps, r.u8("entry")?)?;
    let len = r.u64("entry")?;
    let len = usize::try_from(len).map_err(|_| CodecError::Truncated { what: "entry" })?;
    let (op, key) = tool_command(r.take(len, "entry")?)?;
    Ok(LogEntry { seq, step, op, landed, key, command_id: 0 })
}

#[cfg(test)]
mod tests {
    use super::super::tests::golden_pairs;
    use super::*;

    #[test]
    fn version_0_values_written_by_the_old_clayd_read_as_the_entries_it_wrote() {
        // Written by clayd's protobuf-era store (format 3) for these entries.
        let golden = include_bytes!("golden/redb-format3-log-values.bin");
        for (e, v) in golden_pairs(golden) {
            assert_eq!(redb_value(e.seq, v).unwrap(), e);
        }
    }

    #[test]
    fn cut_version_0_values_are_refused() {
        let golden = include_bytes!("golden/redb-format3-log-values.bin");
        for (e, v) in golden_pairs(golden) {
            for n in 0..v.len() {
                // A cut inside the message may still parse as a shorter
                // one; it must never panic or read past, and a cut of the
                // fixed head always fails.
                let r = redb_value(e.seq, &v[..n]);
                if n < 17 {
                    assert!(r.is_err(), "entry {} cut at {n}", e.seq);
                }
            }
        }
    }

    #[test]
    fn a_varint_longer_than_ten_bytes_is_refused() {
        assert!(tool_command(&[0x80; 11]).is_err());
        // A length past the end.
        assert!(matches!(tool_command(&[0x5a, 0x7f]), Err(CodecError::Truncated { .. })));
    }
}
