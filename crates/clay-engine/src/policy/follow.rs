//! Splits that follow the work (`PoolConfig::follow_activity`): where the
//! pool picks the split, each chunk's layers are cut so that every worker
//! carries a similar share of the work, and the chunks are short enough
//! (from [`FOLLOW_CHUNK_NS`], while the cut moves) for the cut to keep up
//! with activity moving through the lattice.
//!
//! The share is measured ([`MeasuredWork`]: each worker's own time less its
//! waits for tokens, spread over its layers) once a chunk has run on
//! several workers; before that, the activity's estimate
//! (`Activity::work_per_layer`). The activity at a chunk's start shows
//! where the work starts, not where it goes (a run begins with only the
//! rows an operation wrote active, and a short run is one chunk), so
//! splits follow what the workers met. Boundaries move only for a real
//! gain ([`RESPLIT_GAIN`]), and while they stay, chunks grow (up to
//! [`MAX_FOLLOW_SCALE`] times): each chunk's end drains the token
//! pipeline, which a split that does not move does not need. Which split
//! runs never changes the bits.

use clay_core::step::Activity;

use super::WorkerTimes;
use super::chunk_len::chunk_steps;
use crate::net::Split;

/// Wall time of a chunk whose split follows the activity: short enough
/// that the split keeps up with activity moving through the lattice (a
/// press2d run to stability lasts 1–10 ms), long against a chunk's fixed
/// cost (waking the workers, 10–40 µs).
pub(crate) const FOLLOW_CHUNK_NS: u64 = 1_000_000;

/// Steps of a first chunk that follows the activity, before any speed is
/// known; at least [`MIN_FOLLOW_CHUNK_STEPS`] after.
const FIRST_FOLLOW_CHUNK_STEPS: u64 = 16;
const MIN_FOLLOW_CHUNK_STEPS: u64 = 2;

/// How many times longer than [`FOLLOW_CHUNK_NS`] (and
/// [`MIN_FOLLOW_CHUNK_STEPS`]) the chunks grow while the split stays: a
/// chunk's end lets the workers finish one by one and the next start
/// wakes them (on dense-256 at two workers, 2-step chunks ran at 0.7 of a
/// barrier per step), and at 32 steps a chunk that cost is a few percent.
/// Only fixed-width pools get that far: the busy-cores policy's own chunk
/// length (`width`, a few ms) caps a chunk where it runs.
pub(crate) const MAX_FOLLOW_SCALE: u64 = 16;

/// How much faster a new split's slowest worker must be (by the measured
/// work) than the last split's before the pool moves its boundaries.
pub(crate) const RESPLIT_GAIN: f64 = 0.10;

/// The split of the next chunk that follows the work, `measured` per
/// layer: the one whose layers carry equal shares of it, unless the
/// `last` one's slowest worker would be at most [`RESPLIT_GAIN`] slower
/// than that split's. Measurements are noisy (a dense step's halves
/// measure a few percent apart from chunk to chunk), and boundaries that
/// move with each of them gain nothing and move rows between caches.
pub(crate) fn resplit(measured: &[f64], last: Option<&Split>, width: usize) -> Split {
    let layers = measured.len();
    let wanted = Split::weighted(layers, width, |l| measured[l] as u64 + 1);
    match last {
        Some(last)
            if last.layers() == layers
                && last.workers() == wanted.workers()
                && slowest(measured, last) <= slowest(measured, &wanted) * (1.0 + RESPLIT_GAIN) =>
        {
            last.clone()
        }
        _ => wanted,
    }
}

/// The most measured work per step any worker of `split` carries.
fn slowest(measured: &[f64], split: &Split) -> f64 {
    split.bounds().windows(2).map(|b| measured[b[0]..b[1]].iter().sum::<f64>()).fold(0.0, f64::max)
}

/// Work per layer as the chunks so far found it, and the split the last
/// chunk that followed the work ran on.
#[derive(Debug, Default)]
pub(crate) struct MeasuredWork {
    /// Work per layer as the last chunks measured it (ns per step, spread
    /// evenly over each worker's layers; 0: never measured).
    per_layer: Vec<f64>,
    /// The split the last chunk that followed the work ran on.
    followed: Option<Split>,
    /// Work per layer as the activity estimates it (reused buffer).
    estimated: Vec<u32>,
}

impl MeasuredWork {
    /// The split of `layers` rows on `width` workers for the next chunk:
    /// [`resplit`] by the measured work once there is some for this
    /// lattice, else weighted by the activity's estimate.
    pub(crate) fn split(&mut self, layers: usize, width: usize, activity: &Activity, threshold: u32) -> Split {
        if self.per_layer.len() == layers {
            resplit(&self.per_layer, self.followed.as_ref(), width)
        } else {
            activity.work_per_layer(threshold, &mut self.estimated);
            Split::weighted(layers, width, |l| self.estimated[l] as u64 + 1)
        }
    }

    /// Whether a chunk on a lattice of `layers` layers was measured.
    pub(crate) fn measured(&self, layers: usize) -> bool {
        self.per_layer.len() == layers
    }

    /// Whether `split` is the one the last chunk that followed the work ran
    /// on (as it ran: coarsened where a shared crew lent fewer threads,
    /// which then reads as a moved split).
    pub(crate) fn follows(&self, split: &Split) -> bool {
        self.followed.as_ref() == Some(split)
    }

    /// Folds a chunk of `steps` steps just run on `split` into the
    /// measurement: each worker's work (`times[w].worked_ns`), per step,
    /// spread over its layers, averaged with what was known. `split`
    /// becomes the split to keep.
    pub(crate) fn record(&mut self, layers: usize, split: &Split, steps: u64, times: &[WorkerTimes]) {
        if self.per_layer.len() != layers {
            self.per_layer = vec![0.0; layers];
        }
        let bounds = split.bounds();
        for (w, t) in times.iter().enumerate().take(split.workers()) {
            let work = t.worked_ns as f64 / steps as f64;
            let region = bounds[w]..bounds[w + 1];
            let per_layer = work / region.len() as f64;
            for m in &mut self.per_layer[region] {
                *m = if *m == 0.0 { per_layer } else { (*m + per_layer) / 2.0 };
            }
        }
        self.followed = Some(split.clone());
    }
}

/// Chunk lengths for a split that follows the activity: the steps that
/// took [`FOLLOW_CHUNK_NS`] in the last chunk, times a scale that doubles
/// with each chunk after a run's first whose split stayed (up to
/// [`MAX_FOLLOW_SCALE`]), and is 1 again when a run starts, the split
/// moves or a chunk runs on one worker.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FollowChunks {
    ns_per_step: Option<f64>,
    scale: u64,
}

impl Default for FollowChunks {
    fn default() -> Self {
        FollowChunks { ns_per_step: None, scale: 1 }
    }
}

impl FollowChunks {
    pub(crate) fn record(&mut self, steps: u64, wall_ns: u64) {
        if steps > 0 {
            self.ns_per_step = Some(wall_ns as f64 / steps as f64);
        }
    }

    /// A run starts: where its work goes is not known yet.
    pub(crate) fn start_run(&mut self) {
        self.scale = 1;
    }

    /// The next chunk runs on the last one's split (`kept`) or on another.
    pub(crate) fn split_kept(&mut self, kept: bool) {
        self.scale = if kept { (self.scale * 2).min(MAX_FOLLOW_SCALE) } else { 1 };
    }

    /// Steps of the next chunk that follows the work.
    pub(crate) fn chunk_steps(&self, remaining: u64) -> u64 {
        let min = MIN_FOLLOW_CHUNK_STEPS * self.scale;
        chunk_steps(FOLLOW_CHUNK_NS * self.scale, self.ns_per_step, min, FIRST_FOLLOW_CHUNK_STEPS, remaining)
    }

    /// Steps of a chunk of [`FOLLOW_CHUNK_NS`], whatever the scale: how
    /// soon a run kept on one worker looks at its steps again.
    pub(crate) fn shortest_steps(&self, remaining: u64) -> u64 {
        chunk_steps(FOLLOW_CHUNK_NS, self.ns_per_step, MIN_FOLLOW_CHUNK_STEPS, FIRST_FOLLOW_CHUNK_STEPS, remaining)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_move_only_for_a_real_gain() {
        // 64 layers, even work: the balanced cut is where equal shares are.
        let even = vec![100.0; 64];
        let balanced = Split::balanced(64, 2);
        assert_eq!(resplit(&even, None, 2), balanced);
        // Worker 0's half measured 20 % heavier: equal shares would cut at
        // 30, for a slowest worker 6 % faster; not worth a move.
        let mut noisy = even.clone();
        noisy[..32].iter_mut().for_each(|m| *m = 120.0);
        assert_eq!(resplit(&noisy, Some(&balanced), 2), balanced);
        // Without a last split to keep, the cut goes where shares are equal.
        assert_eq!(resplit(&noisy, None, 2).bounds(), &[0, 30, 64]);
        // Three times heavier: the cut moves towards the heavy half.
        let mut heavy = even.clone();
        heavy[..32].iter_mut().for_each(|m| *m = 300.0);
        let moved = resplit(&heavy, Some(&balanced), 2);
        assert!(moved.bounds()[1] < 32, "{moved:?}");
        // A last split of another width is no guide.
        assert_eq!(resplit(&noisy, Some(&Split::balanced(64, 4)), 2), resplit(&noisy, None, 2));
    }

    #[test]
    fn measured_work_is_spread_over_each_workers_layers_and_averaged() {
        let mut work = MeasuredWork::default();
        let split = Split::from_bounds(8, vec![0, 2, 8]).unwrap();
        // 10 steps; worker 0 worked 60 µs, worker 1 100 µs.
        let worked =
            |ns: &[u64]| ns.iter().map(|&worked_ns| WorkerTimes { waited_ns: 0, worked_ns }).collect::<Vec<_>>();
        work.record(8, &split, 10, &worked(&[60_000, 100_000]));
        assert_eq!(
            work.per_layer,
            [
                3_000.0,
                3_000.0,
                10_000.0 / 6.0,
                10_000.0 / 6.0,
                10_000.0 / 6.0,
                10_000.0 / 6.0,
                10_000.0 / 6.0,
                10_000.0 / 6.0
            ]
        );
        assert!(work.follows(&split));
        assert!(!work.follows(&Split::balanced(8, 2)));
        // The next chunk's measurement is averaged in.
        work.record(8, &split, 10, &worked(&[0, 0]));
        assert_eq!(work.per_layer[0], 1_500.0);
        // Another lattice starts over.
        work.record(4, &Split::balanced(4, 2), 1, &worked(&[10, 10]));
        assert_eq!(work.per_layer, [5.0; 4]);
    }

    #[test]
    fn follow_chunks_aim_at_a_millisecond() {
        let mut c = FollowChunks::default();
        assert_eq!(c.chunk_steps(1000), FIRST_FOLLOW_CHUNK_STEPS);
        assert_eq!(c.chunk_steps(20), 20, "a short rest is not cut");
        c.record(100, 1_000_000);
        assert_eq!(c.chunk_steps(1_000_000), 100);
        c.record(1, 10_000_000);
        assert_eq!(c.chunk_steps(1_000_000), MIN_FOLLOW_CHUNK_STEPS);
        c.record(0, 0);
        assert_eq!(c.chunk_steps(1_000_000), MIN_FOLLOW_CHUNK_STEPS, "a chunk of no steps says nothing");
    }

    #[test]
    fn follow_chunks_grow_while_the_split_stays() {
        let mut c = FollowChunks::default();
        c.record(100, 1_000_000);
        let lengths: Vec<u64> = (0..6)
            .map(|_| {
                c.split_kept(true);
                c.chunk_steps(u64::MAX)
            })
            .collect();
        assert_eq!(lengths, [200, 400, 800, 1_600, 1_600, 1_600]);
        assert_eq!(c.shortest_steps(u64::MAX), 100, "a one-worker run's chunks do not grow");
        // Long steps: the least steps grow too.
        c.record(1, 10_000_000);
        assert_eq!(c.chunk_steps(u64::MAX), MIN_FOLLOW_CHUNK_STEPS * MAX_FOLLOW_SCALE);
        // A split that moves, or a new run, starts over.
        c.split_kept(false);
        assert_eq!(c.chunk_steps(u64::MAX), MIN_FOLLOW_CHUNK_STEPS);
        c.split_kept(true);
        c.start_run();
        assert_eq!(c.chunk_steps(u64::MAX), MIN_FOLLOW_CHUNK_STEPS);
    }
}
