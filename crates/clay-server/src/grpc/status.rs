//! Service errors as gRPC statuses, in one place (the table is in
//! `crate::error`), and the one status tonic makes itself that our table
//! names differently.

use tonic::{Code, Status};

use crate::error::ServiceError;

/// The code each kind of error answers with.
pub fn code(e: &ServiceError) -> Code {
    match e {
        ServiceError::InvalidArgument(_) => Code::InvalidArgument,
        ServiceError::NotFound(_) | ServiceError::Deleted(_) => Code::NotFound,
        ServiceError::Unauthenticated(_) => Code::Unauthenticated,
        ServiceError::PermissionDenied(_) => Code::PermissionDenied,
        ServiceError::ResourceExhausted(_) | ServiceError::Quota(_) | ServiceError::StoreFull(_) => {
            Code::ResourceExhausted
        }
        ServiceError::FailedPrecondition(_) => Code::FailedPrecondition,
        ServiceError::Unavailable
        | ServiceError::NotStored(_)
        | ServiceError::Unconfirmed(_)
        | ServiceError::Held { .. }
        | ServiceError::LeaseLost { .. }
        | ServiceError::Contended(_) => Code::Unavailable,
        ServiceError::SessionFailed { .. }
        | ServiceError::StoreCorrupt(_)
        | ServiceError::Engine(_)
        | ServiceError::Cause(_)
        | ServiceError::Internal(_) => Code::Internal,
    }
}

impl From<ServiceError> for Status {
    fn from(e: ServiceError) -> Status {
        if let ServiceError::Quota(q) = &e {
            return quota_status(q);
        }
        let mut status = Status::new(code(&e), e.to_string());
        if let Some(holder) = e.holder()
            && let Ok(v) = holder.parse()
        {
            status.metadata_mut().insert("x-clay-holder", v);
        }
        status
    }
}

/// A quota's refusal: RESOURCE_EXHAUSTED with gRPC's standard retry hint,
/// `grpc-retry-pushback-ms` (only where waiting helps), and in the details
/// a `google.rpc.QuotaFailure` naming what was exceeded and, with the hint,
/// a `google.rpc.RetryInfo`.
fn quota_status(q: &crate::quota::Exceeded) -> Status {
    use tonic_types::{ErrorDetails, QuotaViolation, StatusExt};
    let mut details = ErrorDetails::with_quota_failure(vec![QuotaViolation::new(q.subject(), q.to_string())]);
    let mut metadata = tonic::metadata::MetadataMap::new();
    if let Some(wait) = q.retry_after {
        // Rounded up: a client that waits exactly this long passes.
        let ms = wait.as_nanos().div_ceil(1_000_000).max(1) as u64;
        metadata.insert("grpc-retry-pushback-ms", ms.into());
        details.set_retry_info(Some(std::time::Duration::from_millis(ms)));
    }
    Status::with_error_details_and_metadata(Code::ResourceExhausted, q.to_string(), details, metadata)
}

/// tonic refuses a message over the size limit with OUT_OF_RANGE before the
/// handler sees it; by our table that is RESOURCE_EXHAUSTED (as in gRPC's
/// own implementations). Rewrites such a trailers-only response. It is told
/// by its code alone: no error of ours maps to OUT_OF_RANGE ([`code`] has
/// none), so every OUT_OF_RANGE on the way out is tonic's size check.
pub fn oversize_as_resource_exhausted<B>(mut response: http::Response<B>) -> http::Response<B> {
    let headers = response.headers_mut();
    if headers.get("grpc-status").is_some_and(|v| v == "11") {
        headers.insert("grpc-status", http::HeaderValue::from_static("8"));
    }
    response
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::StoreError;

    #[test]
    fn store_errors_answer_by_their_kind() {
        let full = StoreError::io(std::io::Error::from(std::io::ErrorKind::StorageFull));
        assert_eq!(Status::from(ServiceError::from(full)).code(), Code::ResourceExhausted);
        let failed = StoreError::io(std::io::Error::from(std::io::ErrorKind::PermissionDenied));
        let status = Status::from(ServiceError::from(failed));
        assert_eq!(status.code(), Code::Unavailable);
        assert!(status.message().starts_with("not stored, not applied: "), "{}", status.message());
        assert_eq!(Status::from(ServiceError::from(StoreError::Corrupt("a gap".into()))).code(), Code::Internal);
        let held = Status::from(ServiceError::Held { holder: "127.0.0.1:7".into() });
        assert_eq!(held.metadata().get("x-clay-holder").unwrap(), "127.0.0.1:7");
        // What the store cannot confirm is never said to be not applied.
        let lost = StoreError::unconfirmed("s", StoreError::Closing);
        let status = Status::from(ServiceError::from(lost));
        assert_eq!(status.code(), Code::Unavailable);
        assert!(!status.message().contains("not applied"), "{}", status.message());
        assert!(status.message().contains("may have been applied"), "{}", status.message());
        // Unconfirmed twice is unconfirmed once.
        let twice = StoreError::unconfirmed("s", StoreError::unconfirmed("s", StoreError::Closing));
        assert!(matches!(&twice, StoreError::Unconfirmed { cause, .. } if matches!(**cause, StoreError::Closing)));
        // Refused by a store that stopped after an unconfirmed write: this
        // one was not made, whatever the earlier one's fate.
        let stopped = StoreError::stopped(StoreError::unconfirmed("other", StoreError::Closing));
        let status = Status::from(ServiceError::from(stopped));
        assert_eq!(status.code(), Code::Unavailable);
        assert!(
            status.message().contains("not applied") && status.message().contains("restarts"),
            "{}",
            status.message()
        );
        // A fence proves it: not applied, and who holds the session now.
        let fenced = StoreError::TakenOver { id: "s".into(), holder: Some("127.0.0.1:8".into()) };
        let status = Status::from(ServiceError::from(fenced));
        assert!(status.message().starts_with("not stored, not applied: "), "{}", status.message());
        assert_eq!(status.metadata().get("x-clay-holder").unwrap(), "127.0.0.1:8");
        let lost = Status::from(ServiceError::LeaseLost { id: "s".into(), holder: Some("127.0.0.1:9".into()) });
        assert_eq!(
            (lost.code(), lost.metadata().get("x-clay-holder").unwrap().to_str().unwrap()),
            (Code::Unavailable, "127.0.0.1:9")
        );
        assert!(lost.message().contains("lost the lease"), "{}", lost.message());
    }

    #[test]
    fn only_out_of_range_is_rewritten() {
        let answer = |status: &'static str| {
            let r = http::Response::builder().header("grpc-status", status).body(()).unwrap();
            oversize_as_resource_exhausted(r).headers()["grpc-status"].to_str().unwrap().to_string()
        };
        assert_eq!(answer("11"), "8");
        for other in ["0", "3", "8", "14"] {
            assert_eq!(answer(other), other);
        }
    }
}
