//! The short-steps policy: a run whose steps are too short for a split to
//! pay runs on one worker, and splits again once one worker's steps grow.
//!
//! Each step of a split run passes a token across cores and touches rows
//! the neighbour wrote, which cost about as much as a short step's work;
//! below [`MIN_SPLIT_STEP_NS`] a step, or when the workers of a split
//! together did less than one wall of work (their handoffs cost more than
//! the second worker gave), one worker does better. The busy-cores policy
//! (`width`) does not see such chunks: they say nothing of how its width
//! fares on the cores.
//!
//! A pure state machine over per-chunk numbers; its tests feed it numbers.

use super::WorkerTimes;

/// Wall time per step below which a split run is not worth its handoffs:
/// each step of a split run passes a token across cores and touches rows
/// the neighbour wrote, which cost about as much as such a step's work.
/// Measured on the 2-core host (free cores, p = 2 against p = 1): press2d
/// bingham at 0.86 µs a step on two workers took 2.2x one worker's time,
/// arata at 2 µs about the same; cube-big-plate bingham at 9 µs was 1.25x
/// faster on two. A pool back on one worker splits again once a chunk
/// takes twice this a step.
pub(crate) const MIN_SPLIT_STEP_NS: u64 = 3_000;

/// The most one worker's steps must take before the pool splits again.
const SPLIT_AGAIN_MAX_NS: u64 = 64 * MIN_SPLIT_STEP_NS;

/// Whether the policy's chunks run on one worker because split steps do
/// not pay, and how long one worker's steps must grow before the pool
/// splits again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ShortSteps {
    pub(crate) short: bool,
    /// The pool split again after short steps, and no chunk has said yet
    /// whether that paid.
    returned: bool,
    /// One worker's steps at least this long (ns) split again: twice
    /// [`MIN_SPLIT_STEP_NS`] (hysteresis), doubled after each return to a
    /// split that did not pay, up to [`SPLIT_AGAIN_MAX_NS`]; back to twice
    /// the line after a split that paid.
    pub(crate) split_again_ns: u64,
}

impl ShortSteps {
    pub(crate) const NEW: ShortSteps =
        ShortSteps { short: false, returned: false, split_again_ns: 2 * MIN_SPLIT_STEP_NS };

    /// The state after a chunk on `workers` workers that took `per_step_ns`
    /// a step and in which the workers were not waiting for tokens `busy`
    /// walls' worth of time ([`busy_walls`]). A split goes to one worker below
    /// [`MIN_SPLIT_STEP_NS`] a step, and also whenever its workers together
    /// did less than one wall of work, however long its steps took: its
    /// handoffs cost more than the second worker gave, and its steps,
    /// inflated by them, would keep it split. (press2d arata at p = 2, in
    /// one run of two, went back to two workers at a move's first heavy
    /// steps, 6–9 µs each on one worker, then ran split chunks at 35–110 µs
    /// a step, busy 0.1–0.4, until the busy-cores policy shrank it: 0.07 s
    /// against 0.04; its split chunks that paid ran at busy 1.45–1.7,
    /// cube-big-plate's at 1.1–1.7.) Such a return costs a chunk, so each
    /// one that did not pay doubles the length that splits again.
    pub(crate) fn after(self, workers: usize, per_step_ns: u64, busy: f64) -> ShortSteps {
        if workers > 1 {
            let pays = per_step_ns >= MIN_SPLIT_STEP_NS && busy >= 1.0;
            let split_again_ns = if pays {
                Self::NEW.split_again_ns
            } else if self.returned {
                (self.split_again_ns * 2).min(SPLIT_AGAIN_MAX_NS)
            } else {
                self.split_again_ns
            };
            ShortSteps { short: !pays, returned: false, split_again_ns }
        } else if self.short && per_step_ns >= self.split_again_ns {
            ShortSteps { short: false, returned: true, ..self }
        } else {
            // On one worker for its short steps, or for another reason
            // (the busy-cores policy, a lattice too small to split).
            self
        }
    }
}

/// Walls' worth of time the `workers` of a chunk of `wall_ns` were not
/// waiting for tokens, `times` being each worker's (only the first
/// `workers` count); 1 for one worker.
pub(crate) fn busy_walls(workers: usize, wall_ns: u64, times: &[WorkerTimes]) -> f64 {
    let waited: u64 = times.iter().take(workers).map(|t| t.waited_ns).sum();
    if workers > 1 && wall_ns > 0 { (workers as f64 * wall_ns as f64 - waited as f64) / wall_ns as f64 } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_steps_go_to_one_worker_and_come_back_once_twice_as_long() {
        let m = MIN_SPLIT_STEP_NS;
        let new = ShortSteps::NEW;
        // On two workers: short below the line, not at or above it.
        assert!(new.after(2, m - 1, 1.5).short);
        assert!(!new.after(2, m, 1.5).short);
        // Workers that did less than one wall of work between them: to one
        // worker, however long the steps took.
        assert!(new.after(2, 100 * m, 0.99).short);
        assert!(!new.after(2, 100 * m, 1.0).short);
        // On one worker because of short steps: stays until twice the line,
        // then splits again.
        let short = new.after(2, m - 1, 1.5);
        assert!(short.after(1, 2 * m - 1, 1.0).short);
        let back = short.after(1, 2 * m, 1.0);
        assert!(!back.short && back.returned);
        // On one worker for another reason: never marked short.
        assert_eq!(new.after(1, 10, 1.0), new);
    }

    #[test]
    fn returns_to_a_split_that_does_not_pay_back_off() {
        let m = MIN_SPLIT_STEP_NS;
        let mut state = ShortSteps::NEW.after(2, m - 1, 1.5);
        let mut lengths = Vec::new();
        for _ in 0..8 {
            // One worker's steps reach the length that splits again; the
            // split keeps its workers waiting.
            state = state.after(1, state.split_again_ns, 1.0);
            assert!(!state.short);
            state = state.after(2, 50 * m, 0.3);
            assert!(state.short);
            lengths.push(state.split_again_ns / m);
        }
        assert_eq!(lengths, [4, 8, 16, 32, 64, 64, 64, 64]);
        // Steps shorter than that stay on one worker.
        assert!(state.after(1, 63 * m, 1.0).short);
        // A split that pays starts over.
        let paid = state.after(1, 64 * m, 1.0).after(2, 10 * m, 1.4);
        assert_eq!(paid, ShortSteps::NEW);
    }

    #[test]
    fn busy_walls_count_the_time_not_spent_waiting() {
        use crate::policy::waited;
        // Two workers over 10 µs, waiting 3 and 5 µs: 12 µs of work, 1.2 walls.
        assert!((busy_walls(2, 10_000, &waited(&[3_000, 5_000])) - 1.2).abs() < 1e-12);
        // Waits of workers beyond the chunk's (a wider chunk before) do not count.
        assert!((busy_walls(2, 10_000, &waited(&[3_000, 5_000, 9_000])) - 1.2).abs() < 1e-12);
        // One worker, or no wall time: 1.
        assert_eq!(busy_walls(1, 10_000, &waited(&[9_000])), 1.0);
        assert_eq!(busy_walls(2, 0, &[]), 1.0);
    }
}
