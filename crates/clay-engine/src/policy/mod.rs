//! The pool's scheduling decisions, apart from the threads that carry them
//! out: for each chunk of a run, how many workers it runs on, how many
//! steps it has and which split; and what each measured chunk teaches.
//!
//! With more than one worker a run is a chain of *chunks* (a chunk boundary
//! is an ordinary run boundary, so the chain has the bits of one run; the
//! same argument as the engine's time slices). The run loop (`pool`) asks
//! [`ChunkPlanner::next_chunk`] for each chunk, runs it, and hands its
//! measurement to [`ChunkPlanner::record`]. Nothing here starts a thread
//! or reads a clock: times come in as numbers, so every decision can be
//! tested by feeding it numbers. No decision changes the bits (any split,
//! any width: SPEC §5.3); they change only how fast a run goes.
//!
//! The policies, one to a module:
//! - [`width`]: the busy-cores policy — fewer workers while they do not get
//!   their cores, more again when trying them pays.
//! - `short_steps`: one worker while the steps are too short for a split
//!   to pay for its handoffs.
//! - `follow`: splits that follow the measured work, and the chunk
//!   lengths that let them keep up (short while the split moves, longer
//!   while it stays).
//! - [`Schedule`], a test hook: a fixed chain of chunks instead of them.
//!
//! `chunk_len` holds the one rule by which the policies size chunks.

mod chunk_len;
mod follow;
mod short_steps;
pub mod width;

use clay_core::step::Activity;

use crate::net::{Split, sweep_depth};
use follow::{FollowChunks, MeasuredWork};
use short_steps::{ShortSteps, busy_walls};
use width::{Sample, WidthPolicy, WindowStats};

/// A test hook: runs are cut into chunks of `chunk_steps` steps, the `k`-th
/// chunk of the pool's life on `widths[k % widths.len()]` workers (clamped to
/// what the split allows; the split coarsened to that many layers).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    pub chunk_steps: u64,
    pub widths: Vec<usize>,
}

/// What stays fixed over one run's chunks.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RunShape<'a> {
    layers: usize,
    /// Cells per layer: with the split, how deep the workers sweep
    /// (`net::sweep_depth`).
    layer_len: usize,
    /// The most workers a chunk may use: the given split's, or the
    /// balanced split's of the pool's threads.
    cap: usize,
    /// The caller's split (coarsened for chunks on fewer workers); `None`:
    /// the planner picks.
    given: Option<&'a Split>,
    /// Whether the chunks' splits follow the work: only where the planner
    /// picks the split.
    follow: bool,
}

/// One worker's times in a chunk, as the policies read them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct WorkerTimes {
    /// Time spent waiting for tokens, polling or parked.
    pub(crate) waited_ns: u64,
    /// The worker's own time on the chunk, less its waits: the work its
    /// layers cost it. Not the chunk's wall time less the waits, which
    /// also counts the wake-up before the worker started and, for all but
    /// the last worker to finish, the wait for that one after; with the
    /// short chunks of a split that follows the work, those made a
    /// worker's layers read as heavier the fewer they were.
    pub(crate) worked_ns: u64,
}

/// Times of workers that waited `ns` each and did no work (tests).
#[cfg(test)]
pub(crate) fn waited(ns: &[u64]) -> Vec<WorkerTimes> {
    ns.iter().map(|&waited_ns| WorkerTimes { waited_ns, worked_ns: 0 }).collect()
}

/// One chunk to run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Chunk {
    pub(crate) steps: u64,
    pub(crate) split: Split,
    /// Steps of the workers' sweeps (`net::sweep_depth`).
    pub(crate) depth: u64,
}

/// The pool's scheduling state: the policies, and what they learnt of the
/// chunks so far.
#[derive(Debug)]
pub(crate) struct ChunkPlanner {
    threads: usize,
    schedule: Option<Schedule>,
    follow_activity: bool,
    /// The busy-cores policy; `None`: every run on every worker it allows.
    width: Option<WidthPolicy>,
    /// Whether split steps did not pay (the last chunk on several workers
    /// took less than `MIN_SPLIT_STEP_NS` a step or kept its workers
    /// waiting, and those on one worker since were short): then the
    /// policy's chunks run on one worker.
    short_steps: ShortSteps,
    /// How long the chunks of a split that follows the activity are.
    follow_chunks: FollowChunks,
    /// The work per layer that the splits follow.
    work: MeasuredWork,
    /// Chunks planned so far (for the test schedule).
    chunks: u64,
    /// Width changes so far: (shrinks, trials, trials kept).
    changes: (u64, u64, u64),
}

impl ChunkPlanner {
    /// The planner of a pool of `threads` workers; `adaptive`: with the
    /// busy-cores policy (the pool can read its workers' scheduler accounts).
    pub(crate) fn new(threads: usize, schedule: Option<Schedule>, follow_activity: bool, adaptive: bool) -> Self {
        ChunkPlanner {
            threads,
            schedule,
            follow_activity,
            width: adaptive.then(|| WidthPolicy::new(threads)),
            short_steps: ShortSteps::NEW,
            follow_chunks: FollowChunks::default(),
            work: MeasuredWork::default(),
            chunks: 0,
            changes: (0, 0, 0),
        }
    }

    /// Whether the busy-cores policy runs (and wants the workers' accounts).
    pub(crate) fn adapts(&self) -> bool {
        self.width.is_some()
    }

    /// Workers the next run uses: all, or fewer while the busy-cores policy
    /// has shrunk the pool or the steps are short (a lattice with few
    /// layers may allow fewer still).
    pub(crate) fn effective_workers(&self) -> usize {
        match &self.width {
            Some(_) if self.short_steps.short => 1,
            Some(policy) => policy.width(),
            None => self.threads,
        }
    }

    /// How often the width changed so far: (shrinks, trials of more
    /// workers, trials kept).
    pub(crate) fn width_changes(&self) -> (u64, u64, u64) {
        self.changes
    }

    /// The busy-cores policy's last measured window, if any.
    pub(crate) fn last_window(&self) -> Option<WindowStats> {
        self.width.as_ref().and_then(WidthPolicy::last_window)
    }

    /// The shape of a run on a lattice of `layers` layers of `layer_len`
    /// cells, on `given` or on a split the planner picks.
    pub(crate) fn shape<'a>(&self, layers: usize, layer_len: usize, given: Option<&'a Split>) -> RunShape<'a> {
        let cap = given.map_or_else(|| Split::balanced(layers, self.threads).workers(), Split::workers);
        RunShape { layers, layer_len, cap, given, follow: self.follow_activity && given.is_none() && cap > 1 }
    }

    /// The split of a run that is one chunk — no policy to ask between
    /// chunks, none to follow the work — or `None`: the run is a chain.
    pub(crate) fn single_chunk(&self, shape: &RunShape<'_>) -> Option<Split> {
        (self.width.is_none() && self.schedule.is_none() && !shape.follow)
            .then(|| shape.given.cloned().unwrap_or_else(|| Split::balanced(shape.layers, self.threads)))
    }

    /// Whether the busy-cores policy still waits to be told the free cores
    /// ([`ChunkPlanner::start_on_free_cores`]).
    pub(crate) fn wants_free_cores(&self) -> bool {
        self.width.as_ref().is_some_and(|p| !p.started())
    }

    /// Before the policy's first chunk: fits its width to the `free` cores
    /// (`width::free_cores`; [`WidthPolicy::start`]). Returns the
    /// [`ChunkPlanner::effective_workers`] to publish if the width changed.
    pub(crate) fn start_on_free_cores(&mut self, free: usize, now_ns: u64) -> Option<usize> {
        let change = self.width.as_mut()?.start(free, now_ns)?;
        change.log();
        self.changes.0 += 1;
        Some(self.effective_workers())
    }

    /// The next chunk of a run of shape `shape` with `remaining` steps left
    /// (at least one), `activity` and `threshold` being the run's; `first`:
    /// the run's first chunk.
    pub(crate) fn next_chunk(
        &mut self,
        shape: &RunShape<'_>,
        remaining: u64,
        activity: &Activity,
        threshold: u32,
        first: bool,
    ) -> Chunk {
        let (width, mut steps) = match (&self.schedule, &self.width) {
            (Some(s), _) => {
                let w = s.widths.get(self.chunks as usize % s.widths.len().max(1)).copied().unwrap_or(shape.cap);
                (w, s.chunk_steps.clamp(1, remaining))
            }
            (None, Some(policy)) if self.short_steps.short => {
                // Short chunks, so that the pool splits again soon
                // once the steps grow (chunks on one worker cost no
                // wake-ups).
                (1, policy.chunk_steps(remaining).min(self.follow_chunks.shortest_steps(remaining)))
            }
            (None, Some(policy)) => (policy.width(), policy.chunk_steps(remaining)),
            (None, None) => (shape.cap, remaining),
        };
        self.chunks += 1;
        let width = width.clamp(1, shape.cap);
        if first {
            self.follow_chunks.start_run();
        }
        // The length a chunk that follows the work aims at, if this one
        // does (it holds a whole sweep, below).
        let mut follow_steps = None;
        let split = match shape.given {
            Some(given) => given.coarsen(width),
            None if shape.follow && width > 1 => {
                let split = self.work.split(shape.layers, width, activity, threshold);
                if !self.work.measured(shape.layers) && activity.active_lines() == activity.lines() {
                    // Nothing known of this lattice yet: two steps (one of
                    // each parity) find the quiet lines, then the split
                    // follows them. Only until a chunk was measured: on a
                    // dense lattice every line stays active, and two-step
                    // chunks would drain the pipeline every two steps (a
                    // server's runs come in slices, each a run of its own).
                    steps = steps.min(2);
                } else {
                    // A run's first chunk starts at the shortest length,
                    // but holds at least one whole sweep of the workers
                    // (within the busy-cores policy's own length, where it
                    // runs): a chunk's end cuts a sweep short, and deep
                    // sweeps are what make layers larger than a cache pay.
                    if !first {
                        self.follow_chunks.split_kept(self.work.follows(&split));
                    }
                    follow_steps = Some(self.follow_chunks.chunk_steps(remaining));
                }
                split
            }
            None => {
                if shape.follow {
                    // On one worker: whatever split comes next, its chunks
                    // start short.
                    self.follow_chunks.split_kept(false);
                }
                Split::balanced(shape.layers, width)
            }
        };
        let depth = sweep_depth(&split, shape.layer_len, activity);
        if let Some(follow) = follow_steps {
            steps = steps.min(follow.max(depth.min(remaining)));
        }
        Chunk { steps, split, depth }
    }

    /// Takes the measurement of a chunk just run on `split`: `sample`
    /// (`cap` is filled in here), `times` per worker (only the first
    /// `split.workers()` are this chunk's), `now_ns` on the policy's
    /// clock. Returns the [`ChunkPlanner::effective_workers`] to publish if
    /// they changed.
    pub(crate) fn record(
        &mut self,
        shape: &RunShape<'_>,
        split: &Split,
        mut sample: Sample,
        times: &[WorkerTimes],
        now_ns: u64,
    ) -> Option<usize> {
        let mut changed = false;
        if shape.follow && split.workers() > 1 && sample.steps > 0 {
            self.work.record(shape.layers, split, sample.steps, times);
        }
        // A chunk kept on one worker for its short steps says nothing
        // of how the policy's width fares: the policy does not see it.
        let seen_by_policy = self.schedule.is_some()
            || self.width.as_ref().is_some_and(|p| split.workers() == p.width().clamp(1, shape.cap));
        if self.width.is_some() && self.schedule.is_none() && sample.steps > 0 {
            let per_step = sample.wall_ns / sample.steps;
            let workers = split.workers();
            let busy = busy_walls(workers, sample.wall_ns, times);
            let next = self.short_steps.after(workers, per_step, busy);
            let short_changed = next.short != self.short_steps.short;
            self.short_steps = next;
            if short_changed {
                tracing::debug!(
                    short = next.short,
                    per_step_ns = per_step,
                    busy,
                    split_again_ns = next.split_again_ns,
                    "pool: split steps do not pay"
                );
                changed = true;
            }
        }
        sample.cap = shape.cap;
        self.follow_chunks.record(sample.steps, sample.wall_ns);
        if let Some(policy) = &mut self.width
            && seen_by_policy
            && let Some(change) = policy.record(sample, now_ns)
        {
            change.log();
            match change {
                width::Change::Shrink { .. } => self.changes.0 += 1,
                width::Change::Try { .. } => self.changes.1 += 1,
                width::Change::Keep { .. } => self.changes.2 += 1,
                width::Change::Revert { .. } | width::Change::Start { .. } => {}
            }
            changed = true;
        }
        changed.then(|| self.effective_workers())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clay_core::Dims;

    fn sample(workers: usize, steps: u64, wall_ns: u64) -> Sample {
        Sample { workers, steps, wall_ns, ..Sample::default() }
    }

    #[test]
    fn a_fixed_pool_on_the_balanced_split_runs_one_chunk() {
        let fixed = ChunkPlanner::new(4, None, false, false);
        let shape = fixed.shape(64, 1, None);
        assert_eq!(shape.cap, 4);
        assert_eq!(fixed.single_chunk(&shape), Some(Split::balanced(64, 4)));
        let given = Split::balanced(64, 2);
        assert_eq!(fixed.single_chunk(&fixed.shape(64, 1, Some(&given))), Some(given));
        // Following the work, a schedule or the busy-cores policy: a chain.
        let follows = ChunkPlanner::new(4, None, true, false);
        assert_eq!(follows.single_chunk(&follows.shape(64, 1, None)), None);
        // ... unless the lattice allows one worker only, or the split is given.
        assert!(follows.single_chunk(&follows.shape(3, 1, None)).is_some());
        assert!(follows.single_chunk(&follows.shape(64, 1, Some(&Split::balanced(64, 4)))).is_some());
        let scheduled = ChunkPlanner::new(4, Some(Schedule { chunk_steps: 3, widths: vec![1] }), false, false);
        assert_eq!(scheduled.single_chunk(&scheduled.shape(64, 1, None)), None);
        assert_eq!(ChunkPlanner::new(4, None, false, true).single_chunk(&shape), None);
    }

    #[test]
    fn a_schedule_cycles_through_its_widths_clamped_to_the_split() {
        let mut planner = ChunkPlanner::new(4, Some(Schedule { chunk_steps: 3, widths: vec![1, 8, 2] }), false, false);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        let shape = planner.shape(64, 1, None);
        let widths: Vec<_> =
            (0..4).map(|_| planner.next_chunk(&shape, 100, &activity, 100, false).split.workers()).collect();
        assert_eq!(widths, [1, 4, 2, 1]);
        // A given split is coarsened, and the last chunk takes what is left.
        let given = Split::balanced(64, 4);
        let shape = planner.shape(64, 1, Some(&given));
        assert_eq!(
            planner.next_chunk(&shape, 2, &activity, 100, false),
            Chunk { steps: 2, split: given.coarsen(8), depth: 1 }
        );
    }

    #[test]
    fn a_split_that_follows_the_work_first_finds_the_quiet_lines_then_the_measured_work() {
        let mut planner = ChunkPlanner::new(2, None, true, false);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        let shape = planner.shape(64, 1, None);
        // Nothing known of the activity: two steps, on the estimate's split.
        let first = planner.next_chunk(&shape, 1000, &activity, 100, true);
        assert_eq!(first.steps, 2);
        assert_eq!(first.split.workers(), 2);
        // Worker 0 worked a tenth of what worker 1 did: the next split
        // gives it more layers.
        let times =
            [WorkerTimes { waited_ns: 90_000, worked_ns: 10_000 }, WorkerTimes { waited_ns: 0, worked_ns: 100_000 }];
        assert_eq!(planner.record(&shape, &first.split, sample(2, 2, 100_000), &times, 0), None);
        let next = planner.next_chunk(&shape, 998, &activity, 100, false);
        assert!(next.split.bounds()[1] > first.split.bounds()[1], "{first:?} then {next:?}");
        assert!(next.steps > 2, "after the first chunk, chunks aim at a wall time: {next:?}");
    }

    #[test]
    fn chunks_that_follow_the_work_grow_while_the_split_stays_and_start_short_each_run() {
        let mut planner = ChunkPlanner::new(2, None, true, false);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        let shape = planner.shape(64, 1, None);
        let even = [WorkerTimes { waited_ns: 0, worked_ns: 50_000 }; 2];
        // 10 steps of 100 µs each: chunks of 1 ms are 10 steps.
        let run = |planner: &mut ChunkPlanner, first: bool| {
            let chunk = planner.next_chunk(&shape, 1_000_000, &activity, 100, first);
            planner.record(&shape, &chunk.split, sample(2, chunk.steps, chunk.steps * 100_000), &even, 0);
            chunk.steps
        };
        // The probe, then chunks that double while the even split stays
        // (the probe's split stayed too).
        let lengths: Vec<u64> = (0..7).map(|k| run(&mut planner, k == 0)).collect();
        assert_eq!(lengths, [2, 20, 40, 80, 160, 160, 160]);
        // A new run: no probe (this lattice was measured), the shortest chunk.
        assert_eq!(run(&mut planner, true), 10);
        assert_eq!(run(&mut planner, false), 20);
        // Work that moved: the split moves, and the chunks start short again.
        let skewed = [WorkerTimes { waited_ns: 0, worked_ns: 10_000 }, WorkerTimes { waited_ns: 0, worked_ns: 90_000 }];
        let chunk = planner.next_chunk(&shape, 1_000_000, &activity, 100, false);
        planner.record(&shape, &chunk.split, sample(2, chunk.steps, chunk.steps * 100_000), &skewed, 0);
        assert_eq!(planner.next_chunk(&shape, 1_000_000, &activity, 100, false).steps, 10);
    }

    #[test]
    fn a_chunk_on_layers_larger_than_a_cache_holds_a_whole_sweep() {
        use crate::net::{CELL_BYTES, DEEP_LAYER_BYTES, MAX_SWEEP_STEPS};
        let mut planner = ChunkPlanner::new(2, None, true, false);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        // 32 layers a worker, each an eighth of the deep threshold.
        let shape = planner.shape(64, DEEP_LAYER_BYTES / 8 / CELL_BYTES, None);
        let even = [WorkerTimes { waited_ns: 0, worked_ns: 5_000_000 }; 2];
        // The probe stays two steps; then steps of 10 ms, where chunks of
        // 1 ms would be the least two steps, hold a sweep.
        let probe = planner.next_chunk(&shape, 1000, &activity, 100, true);
        assert_eq!(probe.steps, 2);
        planner.record(&shape, &probe.split, sample(2, 2, 20_000_000), &even, 0);
        let deep = planner.next_chunk(&shape, 1000, &activity, 100, true);
        assert_eq!((deep.steps, deep.depth), (MAX_SWEEP_STEPS, MAX_SWEEP_STEPS));
        // A run shorter than a sweep is one chunk.
        assert_eq!(planner.next_chunk(&shape, 5, &activity, 100, true).steps, 5);
        // Small layers: the least two steps.
        let small = planner.shape(64, 1, None);
        assert_eq!(planner.next_chunk(&small, 1000, &activity, 100, true).steps, 2);
    }

    #[test]
    fn short_split_steps_send_the_policys_chunks_to_one_worker() {
        let mut planner = ChunkPlanner::new(2, None, false, true);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        let shape = planner.shape(64, 1, None);
        let chunk = planner.next_chunk(&shape, 1000, &activity, 100, true);
        assert_eq!(chunk.split.workers(), 2);
        // 1 µs a step on two workers: short. The pool publishes one worker.
        assert_eq!(planner.record(&shape, &chunk.split, sample(2, 4, 4_000), &waited(&[0, 0]), 0), Some(1));
        assert_eq!(planner.effective_workers(), 1);
        assert_eq!(planner.next_chunk(&shape, 1000, &activity, 100, false).split.workers(), 1);
    }

    #[test]
    fn the_published_width_is_what_the_next_chunk_runs_on() {
        const MS: u64 = 1_000_000;
        let mut planner = ChunkPlanner::new(2, None, false, true);
        let activity = Activity::new(&Dims::new2(4, 64).unwrap());
        let shape = planner.shape(64, 1, None);
        let split = Split::balanced(64, 2);
        // Short steps on two workers that do not get their cores: short, and shrunk.
        let starved = Sample { on_cpu_ns: 5 * MS, queued_ns: 5 * MS, spin_ns: MS, ..sample(2, 10_000, 10 * MS) };
        assert_eq!(planner.record(&shape, &split, starved, &waited(&[0, 0]), 0), Some(1));
        // One worker gets its core: the busy-cores policy tries two, but
        // the steps are still short, so the next chunk runs on one.
        let one = Split::balanced(64, 1);
        let free = Sample { on_cpu_ns: 9 * MS, queued_ns: MS / 2, ..sample(1, 10_000, 10 * MS) };
        let published = (1..100).find_map(|t| planner.record(&shape, &one, free, &[], t * 10 * MS));
        assert_eq!(planner.width_changes(), (1, 1, 0), "a shrink, then a trial");
        assert_eq!(published, Some(1));
        assert_eq!(planner.next_chunk(&shape, 1000, &activity, 100, false).split.workers(), 1);
    }
}
