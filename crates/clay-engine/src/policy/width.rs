//! How many of its workers a pool runs on: the busy-cores policy (shrink
//! while the workers do not get their cores, grow again by trials).
//!
//! The token net keeps neighbours within two steps of each other, so a run
//! goes only as fast as its workers are on a CPU *together*. When other
//! threads take the cores (other sessions, other processes), each worker
//! gets slices at random times and the pipeline spends them waiting for a
//! neighbour that is off the CPU; on two busy cores a two-worker `press2d`
//! took 4–5 times as long as one worker. Fewer workers with larger layers
//! (a coarser [`Split`](crate::net::Split), the same bits) then do better.
//!
//! The pool runs a long run as a chain of *chunks* (a few milliseconds of
//! steps each; a chunk boundary is an ordinary run boundary, so the bits
//! are those of one run) and measures each chunk: its wall time, and per
//! worker the scheduler's account of time on a CPU and time waiting for one
//! (`thread_clock`), and the time spent spinning for tokens. Over a window
//! of about 10 ms:
//!
//! - `busy_cores` = (on-CPU time − spinning) / wall: cores' worth of useful
//!   work. One worker on a core of its own reaches 1; two on two free cores
//!   about 1.7–1.97.
//! - `share` = on-CPU / (on-CPU + queued): how much of the time the workers
//!   wanted a core they had one.
//!
//! **Shrink** from `q` workers to `q / 2` when `busy_cores < share · q / 2`:
//! the `q` workers do less than half of them would with the same share of
//! a core and no waiting — for `q = 2`, less than one worker would do. Two
//! workers on free cores are far above that line (or, on a run whose work
//! sits in one layer, at it: then one worker loses nothing).
//! Only while `share < GROW_SHARE`, that is while the workers wait for a
//! core: on free cores the chunks are too short for the scheduler's
//! account (it advances at ticks and switches, so a chunk that neither
//! parks nor is preempted can read as 0 on a CPU; seen as a first window
//! of `busy_cores = 0.0` at `share = 1.0` that shrank a cube run whose two
//! workers were 1.25x faster than one), and the split that follows the
//! measured work keeps two workers from losing to one there.
//!
//! A window whose workers got less than [`QUICK_SHARE`] of the core time
//! they wanted decides once it holds `QUICK_WINDOW_NS` (1 ms) of wall time: the
//! full 10 ms at two workers behind CPU-bound threads cost a press2d run
//! about as much as all its work.
//!
//! **Start shrunk**: before its first chunk the pool is told how many cores
//! other runnable threads leave free (`WidthPolicy::start`); with at most
//! half its workers' worth free, it starts on no more workers than that, as
//! if it had shrunk. Its first chunk would
//! otherwise run split on taken cores before anything is measured (a
//! 2-step chunk of press2d at p = 2 took 5 ms behind two CPU-bound
//! threads).
//!
//! **Grow back** only by trying: when fewer workers than configured run,
//! their share (a moving average over at least [`STEADY_WINDOWS`] windows at
//! this width) is at least [`GROW_SHARE`] — they get their cores: there may
//! be a free one — and a back-off has passed, one window runs on twice as
//! many; it is kept if it ran [`GROW_GAIN`] times the steps per second of
//! the moving average before, else the pool goes back and the back-off
//! doubles (50 ms to 5 s). A width that was kept and shrinks again within a
//! second doubles the back-off too, so noise cannot make the pool flap at
//! the back-off's rate. While the machine stays oversubscribed the share
//! stays low and nothing is tried, so a shrunk pool pays nothing for the
//! chance to grow.
//!
//! The policy is a pure state machine over samples and a clock, so its
//! tests feed it numbers.

use std::time::Duration;

use super::chunk_len::chunk_steps;

/// Wall time over which a decision is made.
pub(crate) const WINDOW_NS: u64 = 10_000_000;
/// Wall time after which a window whose workers got less than
/// [`QUICK_SHARE`] of the CPU time they wanted decides at once: such
/// workers are far past the shrink line (on two busy cores they were
/// measured at shares of 0.003–0.01, each waiting behind other threads'
/// whole time slices), and every millisecond of the full window costs the
/// run about a millisecond of its work.
pub(crate) const QUICK_WINDOW_NS: u64 = 1_000_000;
/// The share below which a window decides early (`QUICK_WINDOW_NS`).
pub const QUICK_SHARE: f64 = 0.25;
/// Wall time a chunk aims at: long against a chunk's fixed cost (waking the
/// workers, about 10–40 µs), short against a window.
pub(crate) const TARGET_CHUNK_NS: u64 = 4_000_000;
/// Steps of a chunk at a width whose speed is not known yet.
pub(crate) const FIRST_CHUNK_STEPS: u64 = 4;
/// The share of a core the running workers need before more are tried.
pub const GROW_SHARE: f64 = 0.85;
/// How much more useful work a trial with more workers must do to be kept.
pub const GROW_GAIN: f64 = 1.15;
/// Windows at one width before its moving averages are trusted for a trial.
pub const STEADY_WINDOWS: u32 = 3;
/// Weight of the newest window in the moving averages.
const EWMA: f64 = 0.3;
const BACKOFF_MIN_NS: u64 = 50_000_000;
const BACKOFF_MAX_NS: u64 = 5_000_000_000;
/// A width kept after a trial that shrinks again within this is a flap.
const PROBATION_NS: u64 = 1_000_000_000;

/// One chunk measured: sums over its workers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Sample {
    /// Workers the chunk ran on.
    pub workers: usize,
    /// The most workers the chunk's lattice and split allowed.
    pub cap: usize,
    pub steps: u64,
    pub wall_ns: u64,
    pub on_cpu_ns: u64,
    pub queued_ns: u64,
    /// Wall time spent spinning for a token (on a CPU, doing nothing).
    pub spin_ns: u64,
    /// Wall time spent parked for a token.
    pub parked_ns: u64,
}

impl Sample {
    fn add(&mut self, s: &Sample) {
        self.cap = s.cap;
        self.steps += s.steps;
        self.wall_ns += s.wall_ns;
        self.on_cpu_ns += s.on_cpu_ns;
        self.queued_ns += s.queued_ns;
        self.spin_ns += s.spin_ns;
        self.parked_ns += s.parked_ns;
    }

    fn stats(&self) -> WindowStats {
        let wall = self.wall_ns.max(1) as f64;
        let runnable = (self.on_cpu_ns + self.queued_ns) as f64;
        WindowStats {
            workers: self.workers,
            steps: self.steps,
            wall: Duration::from_nanos(self.wall_ns),
            busy_cores: self.on_cpu_ns.saturating_sub(self.spin_ns) as f64 / wall,
            share: if runnable > 0.0 { self.on_cpu_ns as f64 / runnable } else { 1.0 },
            waiting: (self.spin_ns + self.parked_ns) as f64 / (wall * self.workers.max(1) as f64),
        }
    }
}

/// What a window of chunks measured (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowStats {
    /// Workers the window ran on.
    pub workers: usize,
    pub steps: u64,
    pub wall: Duration,
    /// Cores' worth of useful work: (on-CPU − spinning) / wall.
    pub busy_cores: f64,
    /// Of the time the workers were runnable, the fraction on a CPU.
    pub share: f64,
    /// Of the workers' wall time, the fraction spent waiting for a token.
    pub waiting: f64,
}

/// A change of width, for the pool to log.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Change {
    /// The workers did not get their cores together.
    Shrink { from: usize, to: usize, window: WindowStats },
    /// A trial with more workers begins.
    Try { from: usize, to: usize, window: WindowStats },
    /// The trial paid: its width stays.
    Keep { from: usize, to: usize, window: WindowStats },
    /// The trial did not pay: back to `to`, next trial after `backoff`.
    Revert { from: usize, to: usize, window: WindowStats, backoff: Duration },
    /// The pool's first run found only `free` cores free: it starts on `to`.
    Start { from: usize, to: usize, free: usize },
}

impl Change {
    /// Logs the change: shrinks and kept trials at `info`, the rest at `debug`.
    pub(crate) fn log(&self) {
        match *self {
            Change::Start { from, to, free } => {
                tracing::info!(from, to, free, "pool starts shrunk: other threads hold the cores")
            }
            Change::Shrink { from, to, window: w } => tracing::info!(
                from,
                to,
                busy_cores = w.busy_cores,
                share = w.share,
                waiting = w.waiting,
                "pool shrinks: its workers do not get their cores"
            ),
            Change::Try { from, to, window: w } => {
                tracing::debug!(from, to, busy_cores = w.busy_cores, share = w.share, "pool tries more workers")
            }
            Change::Keep { from, to, window: w } => tracing::info!(
                from,
                to,
                busy_cores = w.busy_cores,
                share = w.share,
                "pool grows: the workers get their cores again"
            ),
            Change::Revert { from, to, window: w, backoff } => tracing::debug!(
                from,
                to,
                busy_cores = w.busy_cores,
                share = w.share,
                backoff_ms = backoff.as_millis() as u64,
                "pool stays shrunk: more workers did not pay"
            ),
        }
    }
}

/// The cores free for a pool's first run ([`WidthPolicy::start`]) on a
/// machine of `cores`, from two counts of the runnable threads other than
/// the caller: `then` when the pool was made, `now` at its first run. The
/// lesser of the two: each count is of one instant, and a thread that runs
/// for a millisecond (a process starting beside ours: the rest of a shell
/// pipeline) is seen in one count of two taken milliseconds apart; threads
/// that hold the cores are seen in both. One other thread is forgiven: on
/// an idle machine an instant's count reads one about as often as none.
pub(crate) fn free_cores(cores: usize, then: usize, now: usize) -> usize {
    (cores + 1).saturating_sub(then.min(now)).min(cores)
}

#[derive(Clone, Copy, Debug)]
struct Trial {
    from: usize,
    /// Steps per second at `from` (moving average) before the trial.
    before: f64,
}

/// Moving averages over the windows at the current width.
#[derive(Clone, Copy, Debug, Default)]
struct Steady {
    windows: u32,
    share: f64,
    steps_per_s: f64,
}

impl Steady {
    fn add(&mut self, w: &WindowStats) {
        let rate = w.steps as f64 / w.wall.as_secs_f64().max(1e-9);
        if self.windows == 0 {
            (self.share, self.steps_per_s) = (w.share, rate);
        } else {
            self.share += EWMA * (w.share - self.share);
            self.steps_per_s += EWMA * (rate - self.steps_per_s);
        }
        self.windows += 1;
    }
}

/// The shrink line (module docs): the window's workers got less than
/// `share_below` of the core time they wanted, and did less useful work
/// than half of them would with that share and no waiting.
fn starved(w: &WindowStats, share_below: f64) -> bool {
    w.share < share_below && w.busy_cores < w.share * w.workers as f64 / 2.0
}

#[derive(Debug)]
pub(crate) struct WidthPolicy {
    configured: usize,
    width: usize,
    window: Sample,
    trial: Option<Trial>,
    steady: Steady,
    backoff_ns: u64,
    next_trial_ns: u64,
    /// When the last trial was kept.
    kept_ns: Option<u64>,
    /// When the width last changed.
    changed_ns: u64,
    /// Wall time per step at the current width, from the last chunk.
    ns_per_step: Option<f64>,
    last: Option<WindowStats>,
    /// Whether the width was already fitted to the free cores
    /// ([`WidthPolicy::start`]) or measured.
    started: bool,
}

impl WidthPolicy {
    pub(crate) fn new(configured: usize) -> WidthPolicy {
        WidthPolicy {
            configured,
            width: configured,
            window: Sample::default(),
            trial: None,
            steady: Steady::default(),
            backoff_ns: BACKOFF_MIN_NS,
            next_trial_ns: 0,
            kept_ns: None,
            changed_ns: 0,
            ns_per_step: None,
            last: None,
            started: false,
        }
    }

    /// Before the first chunk: `free` cores are free (the machine's cores
    /// less the runnable threads other than the caller). With at most half
    /// the configured width free (the line a measured window shrinks at),
    /// the pool starts on the largest power of two of workers they hold (at
    /// least one), as if it had shrunk, and grows by the usual trials once
    /// its workers get their cores. A split on cores that are taken costs
    /// its first window before any measurement can shrink it: milliseconds
    /// of waiting for time slices (a 2-step chunk of press2d at p = 2 took
    /// 5 ms behind two CPU-bound threads), against microseconds of work.
    /// With more than half free, it starts as configured: a 16-worker pool
    /// that a couple of other threads would halve would give up more than
    /// those threads take.
    pub(crate) fn start(&mut self, free: usize, now_ns: u64) -> Option<Change> {
        if std::mem::replace(&mut self.started, true) || free > self.width / 2 {
            return None;
        }
        let from = self.width;
        let to = 1 << free.clamp(1, from).ilog2();
        self.set_width(to, now_ns);
        self.next_trial_ns = now_ns + self.backoff_ns;
        Some(Change::Start { from, to, free })
    }

    /// Whether [`WidthPolicy::start`] has nothing left to decide.
    pub(crate) fn started(&self) -> bool {
        self.started
    }

    /// Workers the next chunk runs on (before the lattice's cap).
    pub(crate) fn width(&self) -> usize {
        self.width
    }

    pub(crate) fn last_window(&self) -> Option<WindowStats> {
        self.last
    }

    /// Steps of the next chunk, `remaining` steps being left in the run: as
    /// many as take about [`TARGET_CHUNK_NS`] at the last chunk's speed, and
    /// the whole rest if that is less than half a chunk more.
    pub(crate) fn chunk_steps(&self, remaining: u64) -> u64 {
        chunk_steps(TARGET_CHUNK_NS, self.ns_per_step, FIRST_CHUNK_STEPS, FIRST_CHUNK_STEPS, remaining)
    }

    /// Takes one chunk's measurement at `now_ns` (a monotonic clock); says
    /// if the width changes.
    pub(crate) fn record(&mut self, sample: Sample, now_ns: u64) -> Option<Change> {
        self.started = true;
        if sample.workers != self.window.workers {
            self.window = Sample { workers: sample.workers, ..Sample::default() };
        }
        self.window.add(&sample);
        if sample.steps > 0 {
            self.ns_per_step = Some(sample.wall_ns as f64 / sample.steps as f64);
        }
        if self.window.wall_ns < WINDOW_NS && !self.starved_early() {
            return None;
        }
        let window = self.window.stats();
        self.window = Sample { workers: sample.workers, ..Sample::default() };
        self.last = Some(window);
        let q = window.workers;
        if let Some(trial) = self.trial.take() {
            let rate = window.steps as f64 / window.wall.as_secs_f64().max(1e-9);
            if rate >= trial.before * GROW_GAIN {
                self.kept_ns = Some(now_ns);
                self.next_trial_ns = now_ns + self.backoff_ns;
                self.steady = Steady::default();
                self.steady.add(&window);
                return Some(Change::Keep { from: trial.from, to: q, window });
            }
            self.set_width(trial.from, now_ns);
            self.backoff_ns = (self.backoff_ns * 2).min(BACKOFF_MAX_NS);
            self.next_trial_ns = now_ns + self.backoff_ns;
            return Some(Change::Revert {
                from: q,
                to: trial.from,
                window,
                backoff: Duration::from_nanos(self.backoff_ns),
            });
        }
        if q > 1 && starved(&window, GROW_SHARE) {
            let to = (q / 2).max(1);
            if self.kept_ns.take().is_some_and(|k| now_ns < k + PROBATION_NS) {
                self.backoff_ns = (self.backoff_ns * 2).min(BACKOFF_MAX_NS);
            }
            self.set_width(to, now_ns);
            self.next_trial_ns = now_ns + self.backoff_ns;
            return Some(Change::Shrink { from: q, to, window });
        }
        self.steady.add(&window);
        if q == self.configured && now_ns >= self.changed_ns + BACKOFF_MAX_NS {
            // Long at full width: whatever made it flap is over.
            self.backoff_ns = BACKOFF_MIN_NS;
        }
        if q < self.configured
            && q < sample.cap
            && self.steady.windows >= STEADY_WINDOWS
            && self.steady.share >= GROW_SHARE
            && now_ns >= self.next_trial_ns
        {
            let to = (2 * q).min(self.configured).min(sample.cap);
            self.trial = Some(Trial { from: q, before: self.steady.steps_per_s });
            self.set_width(to, now_ns);
            return Some(Change::Try { from: q, to, window });
        }
        None
    }

    /// Whether the window so far, not yet [`WINDOW_NS`] long, already
    /// shows workers that do not get their cores ([`QUICK_WINDOW_NS`]);
    /// a trial's window always runs whole.
    fn starved_early(&self) -> bool {
        if self.trial.is_some() || self.window.workers < 2 || self.window.wall_ns < QUICK_WINDOW_NS {
            return false;
        }
        starved(&self.window.stats(), QUICK_SHARE)
    }

    fn set_width(&mut self, width: usize, now_ns: u64) {
        if width != self.width {
            self.width = width;
            self.ns_per_step = None;
            self.changed_ns = now_ns;
            if self.trial.is_none() {
                // A trial's window is judged against the width it left.
                self.steady = Steady::default();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: u64 = 1_000_000;

    /// A window's worth of one chunk: `workers` each on a CPU for `on_cpu`
    /// of the 10 ms (summed), queued for `queued`, spinning for `spin`.
    fn chunk(workers: usize, on_cpu: f64, queued: f64, spin: f64) -> Sample {
        steps(100, chunk_of(workers, on_cpu, queued, spin))
    }

    fn steps(steps: u64, s: Sample) -> Sample {
        Sample { steps, ..s }
    }

    fn chunk_of(workers: usize, on_cpu: f64, queued: f64, spin: f64) -> Sample {
        let w = WINDOW_NS as f64;
        Sample {
            workers,
            cap: 8,
            steps: 100,
            wall_ns: WINDOW_NS,
            on_cpu_ns: (on_cpu * w) as u64,
            queued_ns: (queued * w) as u64,
            spin_ns: (spin * w) as u64,
            parked_ns: 0,
        }
    }

    #[test]
    fn free_cores_keep_the_width() {
        let mut p = WidthPolicy::new(2);
        for i in 0..20 {
            assert_eq!(p.record(chunk(2, 1.8, 0.02, 0.1), i * 10 * MS), None);
        }
        assert_eq!(p.width(), 2);
        let w = p.last_window().unwrap();
        assert!((w.busy_cores - 1.7).abs() < 1e-9 && w.share > 0.98, "{w:?}");
    }

    #[test]
    fn workers_without_their_cores_shrink_and_stay_shrunk_while_busy() {
        let mut p = WidthPolicy::new(2);
        // Two workers, each on a CPU a third of the time, queued another
        // third: 0.4 cores of useful work, share 0.5.
        let c = p.record(chunk(2, 0.5, 0.5, 0.1), 0);
        assert!(matches!(c, Some(Change::Shrink { from: 2, to: 1, .. })), "{c:?}");
        assert_eq!(p.width(), 1);
        // One worker now gets 0.6 of a core: share 0.6 < GROW_SHARE, never tried.
        for i in 1..1000 {
            assert_eq!(p.record(chunk(1, 0.6, 0.4, 0.0), i * 10 * MS), None);
        }
        assert_eq!(p.width(), 1);
    }

    #[test]
    fn a_run_whose_work_is_in_one_layer_keeps_two_workers_above_the_line() {
        let mut p = WidthPolicy::new(2);
        // One worker busy, one mostly waiting (parked): 1.05 cores.
        assert_eq!(p.record(chunk(2, 1.1, 0.0, 0.05), 0), None);
        assert_eq!(p.width(), 2);
    }

    #[test]
    fn freed_cores_are_tried_and_kept_when_they_pay() {
        let mut p = WidthPolicy::new(4);
        assert!(matches!(p.record(chunk(4, 1.0, 1.0, 0.2), 0), Some(Change::Shrink { from: 4, to: 2, .. })));
        // Before the back-off (50 ms) and three windows, no trial even on free cores.
        for t in [10, 20, 30] {
            assert_eq!(p.record(chunk(2, 1.9, 0.0, 0.1), t * MS), None);
        }
        let c = p.record(chunk(2, 1.9, 0.0, 0.1), 60 * MS);
        assert!(matches!(c, Some(Change::Try { from: 2, to: 4, .. })), "{c:?}");
        assert_eq!(p.width(), 4);
        // Twice the steps per second: kept.
        let c = p.record(steps(200, chunk(4, 3.6, 0.0, 0.2)), 70 * MS);
        assert!(matches!(c, Some(Change::Keep { from: 2, to: 4, .. })), "{c:?}");
        assert_eq!(p.width(), 4);
    }

    #[test]
    fn a_trial_that_does_not_pay_backs_off_doubling() {
        let mut p = WidthPolicy::new(2);
        p.record(chunk(2, 0.5, 0.5, 0.1), 0);
        let mut now = 0;
        let mut backoffs = Vec::new();
        for _ in 0..12 {
            // Wait for the next trial.
            loop {
                now += 10 * MS;
                if let Some(c) = p.record(chunk(1, 0.95, 0.05, 0.0), now) {
                    assert!(matches!(c, Change::Try { from: 1, to: 2, .. }), "{c:?}");
                    break;
                }
            }
            now += 10 * MS;
            match p.record(chunk(2, 1.0, 0.3, 0.1), now) {
                Some(Change::Revert { to: 1, backoff, .. }) => backoffs.push(backoff.as_millis()),
                c => panic!("{c:?}"),
            }
        }
        assert_eq!(&backoffs[..4], &[100, 200, 400, 800]);
        assert_eq!(*backoffs.last().unwrap(), 5000);
    }

    #[test]
    fn one_lucky_window_neither_starts_a_trial_nor_keeps_flapping() {
        let mut p = WidthPolicy::new(2);
        p.record(chunk(2, 0.5, 0.5, 0.1), 0);
        // Shares 0.5, 0.5, then one window at 1.0: the average stays low.
        for (i, on) in [(1, 0.5), (2, 0.5), (3, 1.0), (4, 0.5)] {
            assert_eq!(p.record(chunk(1, on, 1.0 - on, 0.0), i * 100 * MS), None);
        }
        // A trial kept by luck that shrinks again at once doubles the back-off.
        let mut p = WidthPolicy::new(2);
        p.record(chunk(2, 0.5, 0.5, 0.1), 0);
        let mut now = 0;
        let c = loop {
            now += 10 * MS;
            if let Some(c) = p.record(chunk(1, 0.95, 0.05, 0.0), now) {
                break c;
            }
        };
        assert!(matches!(c, Change::Try { .. }));
        now += 10 * MS;
        assert!(matches!(p.record(steps(150, chunk(2, 1.2, 0.0, 0.1)), now), Some(Change::Keep { .. })));
        now += 10 * MS;
        assert!(matches!(p.record(chunk(2, 0.5, 0.5, 0.1), now), Some(Change::Shrink { .. })));
        assert_eq!(p.backoff_ns, 2 * BACKOFF_MIN_NS);
    }

    #[test]
    fn windows_accumulate_short_chunks_and_restart_when_the_width_changes() {
        let mut p = WidthPolicy::new(2);
        let small = Sample { wall_ns: WINDOW_NS / 4, ..chunk(2, 0.5, 0.5, 0.1) };
        let small = Sample {
            on_cpu_ns: small.on_cpu_ns / 4,
            queued_ns: small.queued_ns / 4,
            spin_ns: small.spin_ns / 4,
            ..small
        };
        for _ in 0..3 {
            assert_eq!(p.record(small, 0), None);
        }
        assert!(matches!(p.record(small, 0), Some(Change::Shrink { .. })));
        // A chunk at another width than the window's starts a new window.
        assert_eq!(p.record(Sample { workers: 1, ..small }, 0), None);
        assert_eq!(p.window.workers, 1);
        assert_eq!(p.window.steps, small.steps);
    }

    #[test]
    fn a_pool_starts_on_the_cores_that_are_free() {
        let mut p = WidthPolicy::new(8);
        assert!(matches!(p.start(3, 0), Some(Change::Start { from: 8, to: 2, free: 3 })));
        assert_eq!(p.width(), 2);
        assert_eq!(p.start(0, 0), None, "decided once");
        // Then it grows as a shrunk pool does: a trial once its workers get
        // their cores, after the back-off and three windows.
        for t in [10, 20, 30] {
            assert_eq!(p.record(chunk(2, 1.9, 0.0, 0.1), t * MS), None);
        }
        assert!(matches!(p.record(chunk(2, 1.9, 0.0, 0.1), 60 * MS), Some(Change::Try { from: 2, to: 4, .. })));
        // No core free: one worker. Enough free, or already measured: as
        // configured.
        let mut p = WidthPolicy::new(2);
        assert!(matches!(p.start(0, 0), Some(Change::Start { from: 2, to: 1, free: 0 })));
        let mut p = WidthPolicy::new(2);
        assert_eq!(p.start(2, 0), None);
        assert_eq!(p.width(), 2);
        // More than half free: as configured; half: halved.
        let mut p = WidthPolicy::new(16);
        assert_eq!(p.start(9, 0), None);
        assert_eq!(p.width(), 16);
        let mut p = WidthPolicy::new(16);
        assert!(matches!(p.start(8, 0), Some(Change::Start { from: 16, to: 8, free: 8 })));
        let mut p = WidthPolicy::new(2);
        p.record(chunk(2, 1.8, 0.02, 0.1), 0);
        assert!(p.started());
        assert_eq!(p.start(0, 0), None);
        assert_eq!(p.width(), 2);
    }

    #[test]
    fn starved_workers_shrink_before_the_window_is_full() {
        // A millisecond's chunk at a share of 0.01, its time on a CPU spent
        // polling for tokens (as measured on two busy cores), decides at
        // once.
        let quick = |on_cpu: f64, queued: f64| {
            let c = chunk_of(2, on_cpu, queued, on_cpu);
            let tenth = |ns: u64| ns * QUICK_WINDOW_NS / WINDOW_NS;
            Sample {
                wall_ns: QUICK_WINDOW_NS,
                on_cpu_ns: tenth(c.on_cpu_ns),
                queued_ns: tenth(c.queued_ns),
                spin_ns: tenth(c.spin_ns),
                ..c
            }
        };
        let mut p = WidthPolicy::new(2);
        let c = p.record(quick(0.02, 1.98), 0);
        assert!(matches!(c, Some(Change::Shrink { from: 2, to: 1, .. })), "{c:?}");
        // Workers at half the share they wanted wait for the whole window,
        // as do those not measured for a millisecond yet.
        let mut p = WidthPolicy::new(2);
        assert_eq!(p.record(quick(0.5, 0.5), 0), None);
        let mut p = WidthPolicy::new(2);
        let short = Sample { wall_ns: QUICK_WINDOW_NS / 2, ..quick(0.02, 1.98) };
        assert_eq!(p.record(short, 0), None);
        assert!(matches!(p.record(short, 0), Some(Change::Shrink { .. })));
        // Free cores read as a share of 1 (even with no time on a CPU
        // counted yet): never a quick shrink.
        let mut p = WidthPolicy::new(2);
        assert_eq!(p.record(quick(0.0, 0.0), 0), None);
    }

    #[test]
    fn chunks_aim_at_a_few_milliseconds() {
        let mut p = WidthPolicy::new(2);
        assert_eq!(p.chunk_steps(1000), FIRST_CHUNK_STEPS);
        assert_eq!(p.chunk_steps(5), 5, "a short rest is not cut");
        p.record(Sample { workers: 2, cap: 2, steps: 100, wall_ns: 1_000_000, ..Sample::default() }, 0);
        assert_eq!(p.chunk_steps(1_000_000), 400);
        assert_eq!(p.chunk_steps(500), 500);
    }

    #[test]
    fn free_cores_take_the_lesser_count_and_forgive_one_thread() {
        assert_eq!(free_cores(2, 0, 0), 2);
        assert_eq!(free_cores(2, 1, 0), 2, "one other thread is forgiven");
        assert_eq!(free_cores(2, 2, 5), 1);
        assert_eq!(free_cores(2, 5, 3), 0);
        assert_eq!(free_cores(16, 9, 1), 16, "a thread seen in one count only");
    }

    #[test]
    fn the_lattice_caps_trials() {
        let mut p = WidthPolicy::new(4);
        p.record(chunk(4, 1.0, 1.0, 0.2), 0);
        let capped = Sample { cap: 2, ..chunk(2, 1.9, 0.0, 0.1) };
        assert_eq!(p.record(capped, 100 * MS), None, "no trial beyond what the lattice allows");
    }
}
