//! How long a chunk is: the one rule by which the policies (`width`,
//! `follow`) turn a target wall time and the last chunk's speed into steps,
//! and the most steps a chunk may have.

/// The most steps of one chunk a policy asks for.
pub(super) const MAX_CHUNK_STEPS: u64 = 1 << 20;

/// Steps of a chunk that aims at `target_ns` of wall time at `ns_per_step`
/// (the last chunk's speed; unknown: `first` steps), at least `min` and at
/// most [`MAX_CHUNK_STEPS`]; the whole rest of the run if that is less than
/// half a chunk more than the `remaining` steps.
pub(super) fn chunk_steps(target_ns: u64, ns_per_step: Option<f64>, min: u64, first: u64, remaining: u64) -> u64 {
    let n = ns_per_step.map_or(first, |ns| ((target_ns as f64 / ns.max(1.0)) as u64).clamp(min, MAX_CHUNK_STEPS));
    if remaining <= n + n / 2 { remaining } else { n }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunk_steps_aim_at_the_target_and_do_not_leave_a_short_rest() {
        assert_eq!(chunk_steps(1_000, None, 2, 16, 1000), 16);
        assert_eq!(chunk_steps(1_000, None, 2, 16, 24), 24, "half a chunk more is not cut off");
        assert_eq!(chunk_steps(1_000, None, 2, 16, 25), 16);
        assert_eq!(chunk_steps(1_000, Some(10.0), 2, 16, 1000), 100);
        assert_eq!(chunk_steps(1_000, Some(1e6), 2, 16, 1000), 2, "at least min");
        assert_eq!(chunk_steps(u64::MAX, Some(0.0), 2, 16, u64::MAX), MAX_CHUNK_STEPS);
    }
}
