//! Session tokens: random, kept only as SHA-256 hashes (the plain tokens
//! leave once, in the CreateSession response), compared in constant time.
//! How a request presents them is the service's (`grpc::credentials`).

use rand::RngExt;
use sha2::{Digest, Sha256};

/// What a request may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Access {
    View,
    Own,
}

/// A token's hash.
pub type TokenHash = [u8; 32];

/// A session's two tokens, as hashes.
#[derive(Clone)]
pub struct Tokens {
    owner: TokenHash,
    viewer: TokenHash,
}

/// Plain tokens, handed to the session's creator once.
pub struct PlainTokens {
    pub owner: String,
    pub viewer: String,
}

fn new_token() -> String {
    let bytes: [u8; 24] = rand::rng().random();
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

pub fn hash(token: &str) -> TokenHash {
    Sha256::digest(token.as_bytes()).into()
}

/// Equal byte strings, in time that depends only on their lengths.
pub fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

impl Tokens {
    pub fn generate() -> (Tokens, PlainTokens) {
        let plain = PlainTokens { owner: new_token(), viewer: new_token() };
        (Tokens { owner: hash(&plain.owner), viewer: hash(&plain.viewer) }, plain)
    }

    /// The tokens' hashes, as kept by the store (hex).
    pub fn hashes_hex(&self) -> (String, String) {
        let hex = |h: &TokenHash| h.iter().map(|b| format!("{b:02x}")).collect::<String>();
        (hex(&self.owner), hex(&self.viewer))
    }

    /// Tokens from the hashes the store kept.
    pub fn from_hashes_hex(owner: &str, viewer: &str) -> Option<Tokens> {
        let parse = |s: &str| -> Option<TokenHash> {
            if s.len() != 64 {
                return None;
            }
            let mut h = [0u8; 32];
            for (i, b) in h.iter_mut().enumerate() {
                *b = u8::from_str_radix(s.get(2 * i..2 * i + 2)?, 16).ok()?;
            }
            Some(h)
        };
        Some(Tokens { owner: parse(owner)?, viewer: parse(viewer)? })
    }

    /// What a token with this hash may do here, if anything.
    pub fn access(&self, presented: &TokenHash) -> Option<Access> {
        // Compare with both, always, so timing tells nothing.
        let is_owner = constant_time_eq(presented, &self.owner);
        let is_viewer = constant_time_eq(presented, &self.viewer);
        if is_owner {
            Some(Access::Own)
        } else if is_viewer {
            Some(Access::View)
        } else {
            None
        }
    }
}
