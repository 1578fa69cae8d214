//! The credentials a gRPC request presents: `authorization: Bearer <token>`
//! entries, read as token hashes and checked against a session's tokens.

use tonic::metadata::MetadataMap;

use crate::auth::{Access, TokenHash, Tokens, hash};
use crate::error::ServiceError;

/// The bearer tokens a request presents (every `authorization` entry), as
/// hashes. Entries that are not `Bearer <token>` are an error, so a typo
/// is not silently an anonymous request.
pub fn presented(metadata: &MetadataMap) -> Result<Vec<TokenHash>, ServiceError> {
    let mut out = Vec::new();
    for value in metadata.get_all("authorization") {
        let value = value.to_str().map_err(|_| ServiceError::Unauthenticated("`authorization` is not ASCII".into()))?;
        let token = value
            .strip_prefix("Bearer ")
            .ok_or_else(|| ServiceError::Unauthenticated("`authorization` must be `Bearer <token>`".into()))?
            .trim();
        out.push(hash(token));
    }
    if out.is_empty() {
        return Err(ServiceError::Unauthenticated("missing `authorization: Bearer <token>` metadata".into()));
    }
    Ok(out)
}

/// Checks the request's `authorization: Bearer <token>` against `need`.
pub fn check(tokens: &Tokens, metadata: &MetadataMap, need: Access) -> Result<Access, ServiceError> {
    let have = presented(metadata)?
        .iter()
        .filter_map(|h| tokens.access(h))
        .max()
        .ok_or_else(|| ServiceError::Unauthenticated("the token is not valid for this session".into()))?;
    if have < need {
        return Err(ServiceError::PermissionDenied(
            "the viewer token may watch, read and export, not change the session".into(),
        ));
    }
    Ok(have)
}
