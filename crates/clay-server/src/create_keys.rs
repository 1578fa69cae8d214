//! Create keys (`--create-tokens FILE`): the named API keys that may create
//! and fork sessions. The file holds no secret, only each key's SHA-256:
//!
//! ```text
//! # name   hash of the key
//! alice    sha256:5e884898da28047151d0e56f8dc6292773603d0d6aabbdd62a11ef721d1542d8
//! ```
//!
//! It is read again on demand ([`CreateKeys::reload`]: SIGHUP, or a change
//! to the file), so a key is revoked by deleting its line. A file that does
//! not parse keeps the keys in use.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use parking_lot::RwLock;

use crate::auth::{TokenHash, constant_time_eq, hash};

/// A create-key file that cannot be used; the message names the file and
/// the line.
#[derive(Debug, thiserror::Error)]
#[error("--create-tokens `{}`: {why}", path.display())]
pub struct KeysError {
    pub path: PathBuf,
    pub why: String,
}

/// The longest key name: names are labels on metrics and in listings.
pub const MAX_NAME: usize = 64;

/// A name is 1–64 of `A–Z a–z 0–9 . _ -`, so it is safe as a metric label
/// and in a log line.
pub fn valid_name(name: &str) -> bool {
    (1..=MAX_NAME).contains(&name.len())
        && name.bytes().all(|b| b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-'))
}

/// The file's line for a key named `name`: what `clayd hash-token` prints.
pub fn line(name: &str, key: &str) -> String {
    let hex: String = hash(key).iter().map(|b| format!("{b:02x}")).collect();
    format!("{name} sha256:{hex}")
}

/// The keys a file's text names, in order.
fn parse(text: &str) -> Result<Vec<(String, TokenHash)>, String> {
    let mut keys: Vec<(String, TokenHash)> = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let at = |why: String| format!("line {}: {why}", n + 1);
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut fields = line.split_whitespace();
        let (Some(name), Some(digest), None) = (fields.next(), fields.next(), fields.next()) else {
            return Err(at("expected `NAME sha256:HEX`".into()));
        };
        if !valid_name(name) {
            return Err(at(format!("the name `{name}` is not 1–{MAX_NAME} of A–Z a–z 0–9 . _ -")));
        }
        let hex = digest.strip_prefix("sha256:").ok_or_else(|| at("the hash must start `sha256:`".into()))?;
        if hex.len() != 64 || !hex.bytes().all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b)) {
            return Err(at("the hash must be 64 lower-case hex digits (the SHA-256 of the key)".into()));
        }
        let mut h = [0u8; 32];
        for (i, b) in h.iter_mut().enumerate() {
            *b = u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).expect("checked hex");
        }
        if keys.iter().any(|(k, _)| k == name) {
            return Err(at(format!("the name `{name}` is given twice")));
        }
        keys.push((name.to_owned(), h));
    }
    Ok(keys)
}

type Table = Arc<Vec<(String, TokenHash)>>;

/// The create keys in force, reloadable.
#[derive(Debug)]
pub struct CreateKeys {
    path: PathBuf,
    current: RwLock<(Table, String)>,
}

impl CreateKeys {
    /// Reads and parses the file; an error names the file (and line).
    pub fn load(path: &Path) -> Result<CreateKeys, KeysError> {
        let (table, text) = Self::read(path)?;
        Ok(CreateKeys { path: path.to_owned(), current: RwLock::new((table, text)) })
    }

    fn read(path: &Path) -> Result<(Table, String), KeysError> {
        let error = |why: String| KeysError { path: path.to_owned(), why };
        let text = std::fs::read_to_string(path).map_err(|e| error(e.to_string()))?;
        let keys = parse(&text).map_err(error)?;
        Ok((Arc::new(keys), text))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Reads the file again: `Ok(true)` when it changed (the keys it names
    /// now are the only ones), `Ok(false)` when it is as it was. On an
    /// error the keys in force stay.
    pub fn reload(&self) -> Result<bool, KeysError> {
        let (table, text) = Self::read(&self.path)?;
        let mut current = self.current.write();
        if current.1 == text {
            return Ok(false);
        }
        *current = (table, text);
        Ok(true)
    }

    /// The names in force.
    pub fn names(&self) -> Vec<String> {
        self.current.read().0.iter().map(|(n, _)| n.clone()).collect()
    }

    /// The name of the key among `presented`, if one is in force. Every
    /// presented hash is compared with every key, in constant time, so the
    /// timing tells nothing of which matched.
    pub fn find(&self, presented: &[TokenHash]) -> Option<String> {
        let table = self.current.read().0.clone();
        let mut found = None;
        for (name, h) in table.iter() {
            for p in presented {
                if constant_time_eq(p, h) && found.is_none() {
                    found = Some(name.clone());
                }
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_printed_line_parses_back_to_its_key() {
        let text = format!("# keys\n\n{}  # the first\n{}\n", line("alice", "s3cret"), line("bob.ci-1", "other"));
        let keys = parse(&text).unwrap();
        assert_eq!(keys.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["alice", "bob.ci-1"]);
        assert_eq!(keys[0].1, hash("s3cret"));
    }

    #[test]
    fn bad_lines_are_refused_with_their_number() {
        let good = line("a", "k");
        for (text, says) in [
            ("alice\n", "line 1: expected"),
            ("alice sha256:00\n", "line 1: the hash must be 64"),
            ("alice md5:00\n", "must start `sha256:`"),
            (&format!("{good}\n{good}\n") as &str, "line 2: the name `a` is given twice"),
            (&format!("{}\n", good.replace("a ", "a/b ")), "is not 1–64"),
            (&format!("{} extra\n", good), "expected"),
            (&good.to_uppercase().replace("SHA256", "sha256"), "lower-case"),
        ] {
            let e = parse(text).unwrap_err();
            assert!(e.contains(says), "{text:?}: {e}");
        }
    }

    #[test]
    fn a_reload_revokes_and_a_broken_file_keeps_the_keys_in_force() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("keys");
        std::fs::write(&path, format!("{}\n{}\n", line("a", "ka"), line("b", "kb"))).unwrap();
        let keys = CreateKeys::load(&path).unwrap();
        assert_eq!(keys.find(&[hash("nope"), hash("kb")]).as_deref(), Some("b"));
        assert!(!keys.reload().unwrap(), "unchanged");
        std::fs::write(&path, format!("{}\n", line("a", "ka"))).unwrap();
        assert!(keys.reload().unwrap());
        assert_eq!(keys.find(&[hash("kb")]), None, "b is revoked");
        std::fs::write(&path, "garbage\n").unwrap();
        let e = keys.reload().unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("keys"), "{e}");
        assert_eq!(keys.find(&[hash("ka")]).as_deref(), Some("a"), "the keys in force stay");
        std::fs::remove_file(&path).unwrap();
        assert!(keys.reload().is_err());
        assert_eq!(keys.names(), ["a"]);
    }
}
