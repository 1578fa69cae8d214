//! The `.npy` format read from an untrusted stream: the header is parsed
//! here, field by field, and nothing is allocated from what it declares
//! before the caller has checked it.
//!
//! An `.npy` file is the magic `\x93NUMPY`, a major and minor version, a
//! little-endian header length (2 bytes in version 1, 4 in versions 2 and 3),
//! a header that is a Python dict literal such as
//! `{'descr': '<u4', 'fortran_order': False, 'shape': (3, 2), }` padded with
//! spaces and a newline, and then the data, exactly `product(shape)` elements.

use std::io::{ErrorKind, Read};

/// The longest header accepted. NumPy writes headers of a few dozen bytes
/// (and refuses to read ones over 10 000 by default).
pub const MAX_HEADER_LEN: usize = 64 * 1024;

/// The most axes a shape may list (NumPy's own limit).
const MAX_RANK: usize = 64;

/// The element types state files use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    U8,
    Bool,
    U32,
    I64,
}

impl Kind {
    pub fn size(self) -> usize {
        match self {
            Kind::U8 | Kind::Bool => 1,
            Kind::U32 => 4,
            Kind::I64 => 8,
        }
    }
}

/// A parsed `.npy` header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    /// The dtype as written, for messages.
    pub descr: String,
    /// The element type, if it is one state files use.
    pub kind: Option<Kind>,
    pub little_endian: bool,
    pub fortran_order: bool,
    /// As declared; nothing has been checked against it yet.
    pub shape: Vec<u64>,
}

impl Header {
    /// The shape as NumPy prints it, `(3, 2)`.
    pub fn shape_text(&self) -> String {
        shape_text(&self.shape)
    }
}

pub fn shape_text(shape: &[u64]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!("({})", shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

fn io_reason(e: std::io::Error) -> String {
    if e.kind() == ErrorKind::UnexpectedEof { "the data ends early".to_string() } else { e.to_string() }
}

/// Reads the magic, the version, the header length and the header, and
/// parses the header. Reads at most `12 + MAX_HEADER_LEN` bytes.
pub fn read_header(r: &mut impl Read) -> Result<Header, String> {
    let mut magic = [0u8; 8];
    r.read_exact(&mut magic).map_err(|e| format!("not an .npy array: {}", io_reason(e)))?;
    if &magic[..6] != b"\x93NUMPY" {
        return Err("not an .npy array (bad magic)".to_string());
    }
    let (major, minor) = (magic[6], magic[7]);
    let len = match major {
        1 => {
            let mut b = [0u8; 2];
            r.read_exact(&mut b).map_err(|e| format!("header length: {}", io_reason(e)))?;
            u16::from_le_bytes(b) as usize
        }
        2 | 3 => {
            let mut b = [0u8; 4];
            r.read_exact(&mut b).map_err(|e| format!("header length: {}", io_reason(e)))?;
            u32::from_le_bytes(b) as usize
        }
        _ => return Err(format!("unsupported .npy version {major}.{minor} (known: 1.0, 2.0, 3.0)")),
    };
    if len > MAX_HEADER_LEN {
        return Err(format!("the .npy header claims {len} bytes, more than the limit of {MAX_HEADER_LEN}"));
    }
    let mut text = vec![0u8; len];
    r.read_exact(&mut text).map_err(|e| format!("header: {}", io_reason(e)))?;
    parse_header(&text)
}

/// Parses the dict literal of a header.
pub fn parse_header(text: &[u8]) -> Result<Header, String> {
    let mut p = Parser { s: text, i: 0 };
    let header = p.dict().map_err(|e| format!("malformed .npy header: {e}"))?;
    p.ws();
    if p.i != text.len() {
        return Err(format!("malformed .npy header: unexpected text after the dict at byte {}", p.i));
    }
    Ok(header)
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

enum Value {
    Str(String),
    Bool(bool),
    Tuple(Vec<u64>),
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }
    fn ws(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.i += 1;
        }
    }
    fn expect(&mut self, c: u8) -> Result<(), String> {
        self.ws();
        if self.peek() == Some(c) {
            self.i += 1;
            Ok(())
        } else {
            Err(format!("expected `{}` at byte {}", c as char, self.i))
        }
    }
    /// Skips whitespace and takes `c` if it comes next.
    fn take(&mut self, c: u8) -> bool {
        self.ws();
        if self.peek() == Some(c) {
            self.i += 1;
            true
        } else {
            false
        }
    }

    fn dict(&mut self) -> Result<Header, String> {
        self.expect(b'{')?;
        let (mut descr, mut fortran, mut shape) = (None, None, None);
        loop {
            if self.take(b'}') {
                break;
            }
            let key = self.string()?;
            if !matches!(key.as_str(), "descr" | "fortran_order" | "shape") {
                return Err(format!("unknown key `{key}`"));
            }
            self.expect(b':')?;
            let value = self.value()?;
            let slot_taken = match (key.as_str(), value) {
                ("descr", Value::Str(s)) => descr.replace(s).is_some(),
                ("fortran_order", Value::Bool(b)) => fortran.replace(b).is_some(),
                ("shape", Value::Tuple(t)) => shape.replace(t).is_some(),
                _ => return Err(format!("`{key}` has the wrong type")),
            };
            if slot_taken {
                return Err(format!("`{key}` is given twice"));
            }
            if !self.take(b',') {
                self.expect(b'}')?;
                break;
            }
        }
        let descr = descr.ok_or("no `descr`")?;
        let fortran_order = fortran.ok_or("no `fortran_order`")?;
        let shape = shape.ok_or("no `shape`")?;
        let (kind, little_endian) = dtype(&descr);
        Ok(Header { descr, kind, little_endian, fortran_order, shape })
    }

    fn string(&mut self) -> Result<String, String> {
        self.ws();
        let quote = match self.peek() {
            Some(q @ (b'\'' | b'"')) => q,
            _ => return Err(format!("expected a string at byte {}", self.i)),
        };
        self.i += 1;
        let start = self.i;
        while let Some(c) = self.peek() {
            if c == quote {
                let s = std::str::from_utf8(&self.s[start..self.i]).map_err(|_| "a string is not UTF-8")?;
                self.i += 1;
                return Ok(s.to_string());
            }
            if c == b'\\' {
                return Err(format!("escapes in strings are not supported (byte {})", self.i));
            }
            self.i += 1;
        }
        Err("unterminated string".to_string())
    }

    fn value(&mut self) -> Result<Value, String> {
        self.ws();
        match self.peek() {
            Some(b'\'' | b'"') => Ok(Value::Str(self.string()?)),
            Some(b'(') => self.tuple(),
            _ if self.s[self.i..].starts_with(b"True") => {
                self.i += 4;
                Ok(Value::Bool(true))
            }
            _ if self.s[self.i..].starts_with(b"False") => {
                self.i += 5;
                Ok(Value::Bool(false))
            }
            _ => Err(format!("expected a string, True, False or a tuple at byte {}", self.i)),
        }
    }

    fn tuple(&mut self) -> Result<Value, String> {
        self.expect(b'(')?;
        let mut out = Vec::new();
        loop {
            if self.take(b')') {
                break;
            }
            if out.len() == MAX_RANK {
                return Err(format!("a shape of more than {MAX_RANK} axes"));
            }
            out.push(self.integer()?);
            if !self.take(b',') {
                self.expect(b')')?;
                break;
            }
        }
        Ok(Value::Tuple(out))
    }

    fn integer(&mut self) -> Result<u64, String> {
        self.ws();
        let start = self.i;
        let mut v: u64 = 0;
        while let Some(c @ b'0'..=b'9') = self.peek() {
            v = v
                .checked_mul(10)
                .and_then(|v| v.checked_add((c - b'0') as u64))
                .ok_or_else(|| format!("a dimension at byte {start} does not fit in 64 bits"))?;
            self.i += 1;
        }
        if self.i == start {
            return Err(format!("expected a non-negative integer at byte {start}"));
        }
        if self.peek() == Some(b'L') {
            self.i += 1; // Python 2's long suffix, written by old NumPy
        }
        Ok(v)
    }
}

/// The element type and byte order of a dtype string such as `<u4`.
fn dtype(descr: &str) -> (Option<Kind>, bool) {
    let b = descr.as_bytes();
    if b.len() < 2 {
        return (None, true);
    }
    let little = match b[0] {
        b'<' => true,
        b'>' => false,
        b'|' | b'=' => cfg!(target_endian = "little"),
        _ => return (None, true),
    };
    let kind = match &descr[1..] {
        "u1" => Some(Kind::U8),
        "b1" => Some(Kind::Bool),
        "u4" => Some(Kind::U32),
        "i8" => Some(Kind::I64),
        _ => None,
    };
    // `|` means "byte order does not apply": only for one-byte types.
    let kind = kind.filter(|k| b[0] != b'|' || k.size() == 1);
    (kind, little)
}

/// Bytes decoded per read: bounds the buffer, and how far the output may
/// run ahead of the data actually present.
const CHUNK: usize = 64 * 1024;

/// Reads exactly `count` elements of `size` bytes each and then checks that
/// the stream ends there. The output grows with the data that really
/// arrives (never beyond `count` elements), so a header that declares more
/// data than the stream holds costs no more memory than the data present.
/// Reads at most `count·size + 1` bytes of the stream.
pub fn read_values<T>(
    r: &mut impl Read,
    count: usize,
    size: usize,
    decode: impl Fn(&[u8]) -> T,
) -> Result<Vec<T>, String> {
    debug_assert!(CHUNK.is_multiple_of(size));
    let mut out: Vec<T> = Vec::new();
    let mut buf = vec![0u8; CHUNK.min(count.saturating_mul(size)).max(1)];
    while out.len() < count {
        let n = (count - out.len()).min(CHUNK / size);
        let bytes = &mut buf[..n * size];
        r.read_exact(bytes).map_err(|e| match e.kind() {
            ErrorKind::UnexpectedEof => {
                format!("the data ends early: fewer than the {count} values its shape declares")
            }
            _ => format!("reading the data: {e}"),
        })?;
        if out.capacity() - out.len() < n {
            // Doubling, capped at the declared count.
            out.reserve_exact((count - out.len()).min(out.len().max(n)));
        }
        out.extend(bytes.chunks_exact(size).map(&decode));
    }
    let mut extra = [0u8; 1];
    loop {
        match r.read(&mut extra) {
            Ok(0) => return Ok(out),
            Ok(_) => return Err(format!("more data than the {count} values its shape declares")),
            Err(e) if e.kind() == ErrorKind::Interrupted => continue,
            Err(e) => return Err(format!("reading the data: {e}")),
        }
    }
}

/// Reorders values stored in Fortran (column-major) order into C order.
pub fn fortran_to_c<T: Copy>(values: Vec<T>, shape: &[usize]) -> Vec<T> {
    if shape.len() < 2 {
        return values;
    }
    // Fortran strides: axis 0 fastest.
    let mut strides = vec![1usize; shape.len()];
    for a in 1..shape.len() {
        strides[a] = strides[a - 1] * shape[a - 1];
    }
    let mut out = Vec::with_capacity(values.len());
    let mut idx = vec![0usize; shape.len()];
    for _ in 0..values.len() {
        out.push(values[idx.iter().zip(&strides).map(|(i, s)| i * s).sum::<usize>()]);
        // Next C-order index: last axis fastest.
        for a in (0..shape.len()).rev() {
            idx[a] += 1;
            if idx[a] < shape[a] {
                break;
            }
            idx[a] = 0;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_numpy_writes_parse() {
        let h = parse_header(b"{'descr': '<u4', 'fortran_order': False, 'shape': (3, 2), }          \n").unwrap();
        assert_eq!((h.kind, h.little_endian, h.fortran_order, h.shape), (Some(Kind::U32), true, false, vec![3, 2]));
        let h = parse_header(b"{\"descr\":\"|b1\",\"fortran_order\":True,\"shape\":(5,)}").unwrap();
        assert_eq!((h.kind, h.fortran_order, h.shape), (Some(Kind::Bool), true, vec![5]));
        let h = parse_header(b"{'descr': '>i8', 'fortran_order': False, 'shape': (2L, 11L)}").unwrap();
        assert_eq!((h.kind, h.little_endian, h.shape), (Some(Kind::I64), false, vec![2, 11]));
        assert_eq!(parse_header(b"{'descr': '<f8', 'fortran_order': False, 'shape': ()}").unwrap().kind, None);
        assert_eq!(parse_header(b"{'descr': '|u4', 'fortran_order': False, 'shape': ()}").unwrap().kind, None);
    }

    #[test]
    fn bad_headers_are_refused() {
        for bad in [
            &b""[..],
            b"{",
            b"{'descr': '<u4', 'fortran_order': False}",
            b"{'descr': '<u4', 'fortran_order': False, 'shape': (1,), 'x': 1}",
            b"{'descr': '<u4', 'descr': '<u4', 'fortran_order': False, 'shape': (1,)}",
            b"{'descr': '<u4', 'fortran_order': 0, 'shape': (1,)}",
            b"{'descr': '<u4', 'fortran_order': False, 'shape': (-1,)}",
            b"{'descr': '<u4', 'fortran_order': False, 'shape': (99999999999999999999,)}",
            b"{'descr': '<u4', 'fortran_order': False, 'shape': (1,)} x",
            b"{'descr': '<\\u4', 'fortran_order': False, 'shape': (1,)}",
        ] {
            assert!(parse_header(bad).is_err(), "{}", String::from_utf8_lossy(bad));
        }
    }

    #[test]
    fn fortran_order_is_transposed() {
        // shape (2, 3): C order [[0, 1, 2], [3, 4, 5]] is stored column by column.
        assert_eq!(fortran_to_c(vec![0, 3, 1, 4, 2, 5], &[2, 3]), vec![0, 1, 2, 3, 4, 5]);
    }

    #[test]
    fn values_are_read_exactly() {
        let data = [1u8, 0, 0, 0, 2, 0, 0, 0];
        let le = |b: &[u8]| u32::from_le_bytes(b.try_into().unwrap());
        assert_eq!(read_values(&mut &data[..], 2, 4, le).unwrap(), vec![1, 2]);
        assert!(read_values(&mut &data[..], 1, 4, le).unwrap_err().contains("more data"));
        assert!(read_values(&mut &data[..], 3, 4, le).unwrap_err().contains("ends early"));
    }
}
