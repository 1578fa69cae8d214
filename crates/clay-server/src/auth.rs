//! Session tokens: random, compared in constant time.

use rand::RngExt;
use tonic::metadata::MetadataMap;

use crate::error::ServiceError;

/// What a request may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Access {
    View,
    Own,
}

/// A session's two tokens.
#[derive(Clone)]
pub struct Tokens {
    owner: String,
    viewer: String,
}

fn new_token() -> String {
    let bytes: [u8; 24] = rand::rng().random();
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Equal strings, in time that depends only on their lengths.
pub fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

impl Tokens {
    pub fn generate() -> Tokens {
        Tokens { owner: new_token(), viewer: new_token() }
    }
    pub fn owner(&self) -> &str {
        &self.owner
    }
    pub fn viewer(&self) -> &str {
        &self.viewer
    }

    /// Checks the request's `authorization: Bearer <token>` against `need`.
    pub fn check(&self, metadata: &MetadataMap, need: Access) -> Result<Access, ServiceError> {
        let value = metadata
            .get("authorization")
            .ok_or_else(|| ServiceError::Unauthenticated("missing `authorization: Bearer <token>` metadata".into()))?;
        let value = value.to_str().map_err(|_| ServiceError::Unauthenticated("`authorization` is not ASCII".into()))?;
        let token = value
            .strip_prefix("Bearer ")
            .ok_or_else(|| ServiceError::Unauthenticated("`authorization` must be `Bearer <token>`".into()))?
            .trim();
        // Compare with both tokens, always, so timing tells nothing.
        let is_owner = constant_time_eq(token.as_bytes(), self.owner.as_bytes());
        let is_viewer = constant_time_eq(token.as_bytes(), self.viewer.as_bytes());
        let have = if is_owner {
            Access::Own
        } else if is_viewer {
            Access::View
        } else {
            return Err(ServiceError::Unauthenticated("the token is not valid for this session".into()));
        };
        if have < need {
            return Err(ServiceError::PermissionDenied(
                "the viewer token may watch, read and export, not change the session".into(),
            ));
        }
        Ok(have)
    }
}
