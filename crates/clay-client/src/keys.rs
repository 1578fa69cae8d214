//! Idempotency keys: a command that carries one is applied once however
//! often it is sent (the server keeps the keys in the session's history,
//! across restarts and failovers), so a client may send it again after an
//! unclear failure. A run of commands shares a prefix; command `k` is
//! `PREFIX-k`.

/// A key prefix for this run's commands: `given` if any, else one made
/// from the clock and the process id (unique among this client's runs).
pub fn key_prefix(given: Option<&str>) -> String {
    if let Some(k) = given {
        return k.to_owned();
    }
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64);
    let mixed = clay_core::rule::splitmix64(nanos ^ (u64::from(std::process::id()) << 32));
    format!("clay-{mixed:016x}")
}

/// The key of command `k` of a run with `prefix`.
pub fn command_key(prefix: &str, k: u64) -> String {
    format!("{prefix}-{k}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_the_given_prefix_or_unique() {
        assert_eq!(key_prefix(Some("job-7")), "job-7");
        let (a, b) = (key_prefix(None), key_prefix(None));
        assert!(a.starts_with("clay-") && a.len() == 21, "{a}");
        assert_ne!(a, b);
        assert_eq!(command_key("job-7", 3), "job-7-3");
    }
}
