//! The worker pool: p persistent threads that run the token net of `net` on
//! a lattice lent to them for one run.
//!
//! Hot path per step and worker: at most one token receive, one
//! `step_layers` per band, one token send, one ledger report. No lock, no
//! barrier, no allocation. Between runs the workers block on their job
//! channel and use no CPU.
//!
//! A worker waiting for a token polls for a while, then parks; how long it
//! polls adapts (`Spin`): halved after a wait that outlasted the poll by
//! far (the neighbour was off its CPU: polling only took a core from it),
//! doubled after a wait the poll caught.
//!
//! With more than one worker, a run is a chain of chunks of a few
//! milliseconds, each measured, and the pool uses fewer workers (a coarser
//! split, the same bits) while its workers do not get their cores: the
//! policy is in `width`.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use clay_core::step::{Activity, step_layers_tracked};
use clay_core::{Automaton, ClayError, Lattice, Params, Stabilization};
use crossbeam_channel::{Receiver, Sender, bounded, unbounded};

use crate::changes::ChangeLog;
use crate::error::{EngineError, Result};
use crate::ledger::{MAX_WORKERS, StepLedger};
use crate::net::{Side, Split, initial_token_with_upper, shared_boundary};
use crate::shared::{Lent, SharedLattice, lend};
use crate::thread_clock::ThreadClock;
use crate::width::{Change, Sample, WidthPolicy, WindowStats};

/// How a pool behaves; the defaults suit production.
#[derive(Clone, Debug)]
pub struct PoolConfig {
    /// Worker threads: the most workers a run uses.
    pub threads: usize,
    /// Run on fewer workers while they do not get their cores (`width`
    /// module); on by default. Needs the scheduler's per-thread account
    /// (Linux); without it, and with `fault` set, the width stays fixed.
    pub adapt: bool,
    /// Where the pool publishes how many workers it runs on. Pools made
    /// from clones of one config share it: a session that keeps a clone
    /// reads the width of whatever pool its engine runs now.
    pub gauge: WorkerGauge,
    /// Test hook: yield or sleep at random between transitions.
    pub jitter: bool,
    /// Test hook: worker `.0` panics when it reaches step `.1`.
    pub fault: Option<(usize, u64)>,
    /// Test hook: a fixed chain of chunks instead of the policy.
    pub schedule: Option<Schedule>,
    /// Split the lattice so that each worker gets a similar share of the
    /// work, again at every chunk boundary: the work each worker's layers
    /// took in the chunks before, or, until a chunk has run on several
    /// workers, what the activity estimates (`Activity::work_per_layer`).
    /// Only where the pool picks the split; the same bits either way.
    pub follow_activity: bool,
}

impl PoolConfig {
    pub fn new(threads: usize) -> PoolConfig {
        PoolConfig {
            threads,
            adapt: true,
            gauge: WorkerGauge::new(threads),
            jitter: false,
            fault: None,
            schedule: None,
            follow_activity: true,
        }
    }
}

/// A test hook: runs are cut into chunks of `chunk_steps` steps, the `k`-th
/// chunk of the pool's life on `widths[k % widths.len()]` workers (clamped to
/// what the split allows; the split coarsened to that many layers).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    pub chunk_steps: u64,
    pub widths: Vec<usize>,
}

/// How many workers a pool runs on now (see [`PoolConfig::gauge`]).
#[derive(Clone, Debug)]
pub struct WorkerGauge(Arc<AtomicUsize>);

impl WorkerGauge {
    pub fn new(workers: usize) -> WorkerGauge {
        WorkerGauge(Arc::new(AtomicUsize::new(workers)))
    }
    /// Workers the pool's next run uses (a lattice with few layers may
    /// allow fewer).
    pub fn effective(&self) -> usize {
        self.0.load(Ordering::Relaxed)
    }
    fn set(&self, workers: usize) {
        self.0.store(workers, Ordering::Relaxed);
    }
}

/// Wall time of a chunk whose split follows the activity: short enough
/// that the split keeps up with activity moving through the lattice (a
/// press2d run to stability lasts 1–10 ms), long against a chunk's fixed
/// cost (waking the workers, 10–40 µs).
const FOLLOW_CHUNK_NS: u64 = 1_000_000;

/// Wall time per step below which a split run is not worth its handoffs:
/// each step of a split run passes a token across cores and touches rows
/// the neighbour wrote, which cost about as much as such a step's work.
/// Measured on the 2-core host (free cores, p = 2 against p = 1): press2d
/// bingham at 0.86 µs a step on two workers took 2.2x one worker's time,
/// arata at 2 µs about the same; cube-big-plate bingham at 9 µs was 1.25x
/// faster on two. A pool back on one worker splits again once a chunk
/// takes twice this a step.
const MIN_SPLIT_STEP_NS: u64 = 3_000;

/// How much faster a new split's slowest worker must be (by the measured
/// work) than the last split's before the pool moves its boundaries.
const RESPLIT_GAIN: f64 = 0.10;

/// The split of the next chunk that follows the work, `measured` per
/// layer: the one whose layers carry equal shares of it, unless the
/// `last` one's slowest worker would be at most [`RESPLIT_GAIN`] slower
/// than that split's. Measurements are noisy (a dense step's halves
/// measure a few percent apart from chunk to chunk), and boundaries that
/// move with each of them gain nothing and move rows between caches.
fn resplit(measured: &[f64], last: Option<&Split>, width: usize) -> Split {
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

/// Whether the policy's chunks run on one worker because split steps do
/// not pay, and how long one worker's steps must grow before the pool
/// splits again.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ShortSteps {
    short: bool,
    /// The pool split again after short steps, and no chunk has said yet
    /// whether that paid.
    returned: bool,
    /// One worker's steps at least this long (ns) split again: twice
    /// [`MIN_SPLIT_STEP_NS`] (hysteresis), doubled after each return to a
    /// split that did not pay, up to [`SPLIT_AGAIN_MAX_NS`]; back to twice
    /// the line after a split that paid.
    split_again_ns: u64,
}

/// The most one worker's steps must take before the pool splits again.
const SPLIT_AGAIN_MAX_NS: u64 = 64 * MIN_SPLIT_STEP_NS;

impl ShortSteps {
    const NEW: ShortSteps = ShortSteps { short: false, returned: false, split_again_ns: 2 * MIN_SPLIT_STEP_NS };

    /// The state after a chunk on `workers` workers that took `per_step_ns`
    /// a step and in which the workers were not waiting for tokens `busy`
    /// walls' worth of time. A split goes to one worker below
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
    fn after(self, workers: usize, per_step_ns: u64, busy: f64) -> ShortSteps {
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

/// Chunk lengths for a split that follows the activity: the steps that
/// took [`FOLLOW_CHUNK_NS`] in the last chunk.
#[derive(Clone, Copy, Debug, Default)]
struct FollowChunks {
    ns_per_step: Option<f64>,
}

impl FollowChunks {
    fn record(&mut self, steps: u64, wall_ns: u64) {
        if steps > 0 {
            self.ns_per_step = Some(wall_ns as f64 / steps as f64);
        }
    }
    fn chunk_steps(&self, remaining: u64) -> u64 {
        let n = self.ns_per_step.map_or(16, |ns| ((FOLLOW_CHUNK_NS as f64 / ns.max(1.0)) as u64).clamp(2, 1 << 20));
        if remaining <= n + n / 2 { remaining } else { n }
    }
}

/// Token polls before a waiting worker parks, at most (about 20 µs) and at
/// least.
const SPIN_MAX: u32 = 4096;
const SPIN_MIN: u32 = 64;
/// Polls before a waiting worker starts yielding its CPU between polls
/// (a handoff between workers on CPUs of their own comes within them).
const SPIN_ALONE: u32 = 256;
/// A park longer than this means the token's sender was not running: the
/// next wait polls half as long.
const LONG_PARK: Duration = Duration::from_micros(200);

/// What one run does: steps `start .. end`, or fewer when `until_stable`
/// and the lattice turns stable (SPEC §3) first; `changes`, if given, learns
/// which row bands each step changed.
#[derive(Clone, Copy, Debug)]
pub struct RunRequest<'a> {
    pub params: &'a Params,
    pub start: u64,
    pub end: u64,
    pub until_stable: bool,
    /// With `until_stable`: step `start − 1` ran quiet in the same run to
    /// stability (an earlier slice), so a quiet `start` already ends it.
    pub quiet_before: bool,
    pub changes: Option<&'a ChangeLog>,
    /// What the caller knows of quiet block lines (`clay_core::activity`),
    /// kept across runs: the caller tells it every write to the lattice
    /// between runs. `None`: nothing is known, every line is scanned at
    /// its first step of the run (the safe default).
    pub activity: Option<&'a Activity>,
}

/// What a run did, with what the next slice of the same run to stability
/// needs to know.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunOutcome {
    pub steps: u64,
    pub stable: bool,
    /// Whether the last step run moved no block (meaningful with
    /// `until_stable`; always true when `stable`).
    pub last_quiet: bool,
}

impl RunOutcome {
    pub fn stabilization(self) -> Stabilization {
        Stabilization { steps: self.steps, stable: self.stable }
    }
}

impl<'a> RunRequest<'a> {
    /// Exactly `count` steps from `start`.
    pub fn steps(params: &'a Params, start: u64, count: u64) -> RunRequest<'a> {
        RunRequest {
            params,
            start,
            end: start.saturating_add(count),
            until_stable: false,
            quiet_before: false,
            changes: None,
            activity: None,
        }
    }
    /// From `start` until stable, at most `max_steps` steps.
    pub fn until_stable(params: &'a Params, start: u64, max_steps: u64) -> RunRequest<'a> {
        RunRequest { until_stable: true, ..RunRequest::steps(params, start, max_steps) }
    }
    /// Records the changed row bands in `changes`.
    pub fn tracking(self, changes: &'a ChangeLog) -> RunRequest<'a> {
        RunRequest { changes: Some(changes), ..self }
    }
    /// Skips the lines `activity` knows quiet, and keeps it up to date.
    pub fn with_activity(self, activity: &'a Activity) -> RunRequest<'a> {
        RunRequest { activity: Some(activity), ..self }
    }
}

/// A token: "boundary done with step `.0`".
#[derive(Clone, Copy, Debug)]
struct Token(u64);

/// What one run asks of the workers, lent to them for the run (`shared::lend`).
struct RunSpec {
    shared: SharedLattice,
    dims: clay_core::Dims,
    params: Params,
    split: Split,
    start: u64,
    ledger: StepLedger,
    detect_stability: bool,
    /// Read the workers' scheduler accounts for the width policy.
    measure: bool,
}

/// A run lent to a worker.
type Job = Lent<RunSpec>;

struct Report {
    worker: usize,
    outcome: std::result::Result<(), (u64, String)>,
    stats: WorkerStats,
}

/// One worker's account of one run.
#[derive(Clone, Copy, Debug, Default)]
struct WorkerStats {
    on_cpu_ns: u64,
    queued_ns: u64,
    spin_ns: u64,
    parked_ns: u64,
}

/// Time a worker spent waiting for tokens in one run, and how long it polls.
struct Waits {
    spin_rounds: u32,
    spin_ns: u64,
    parked_ns: u64,
}

struct Worker {
    jobs: Sender<Job>,
    thread: Option<JoinHandle<()>>,
}

/// Per worker: token channels to and from each neighbour, and the wake-up
/// that says the run's stop point moved (stability seen, or a failure).
struct Ports {
    from_below: Receiver<Token>,
    from_above: Receiver<Token>,
    to_below: Sender<Token>,
    to_above: Sender<Token>,
    stop: Receiver<()>,
}

pub struct Pool {
    config: PoolConfig,
    workers: Vec<Worker>,
    reports: Receiver<Report>,
    /// Per boundary `w` (between workers `w − 1` and `w`, `1..p`): the up
    /// channel (to worker `w`) and the down channel (to worker `w − 1`).
    up: Vec<(Sender<Token>, Receiver<Token>)>,
    down: Vec<(Sender<Token>, Receiver<Token>)>,
    stops: Vec<(Sender<()>, Receiver<()>)>,
    failed: Option<String>,
    /// The busy-cores policy; `None`: every run on every worker it allows.
    policy: Option<WidthPolicy>,
    /// The policy's clock.
    origin: Instant,
    /// Chunks run so far (for the test schedule).
    chunks: u64,
    /// Width changes so far: (shrinks, trials, trials kept).
    changes: (u64, u64, u64),
    /// One-worker runs happen on the calling thread (no handoff, no
    /// wake-ups): its ports (never used: one worker shares no boundary),
    /// jitter state and scheduler account.
    inline_ports: Ports,
    inline_rng: u64,
    caller_clock: Option<(std::thread::ThreadId, ThreadClock)>,
    /// The activity of runs whose caller keeps none, reused from run to run.
    scratch: Option<Activity>,
    /// Work per layer as the activity estimates it, for the split that
    /// follows the work.
    weights: Vec<u32>,
    /// Work per layer as the last chunks measured it (ns per step, spread
    /// evenly over each worker's layers; 0: never measured): the activity
    /// at a chunk's start shows where the work starts, not where it goes
    /// (a run begins with only the rows an operation wrote active, and a
    /// short run is one chunk), so splits follow what the workers met.
    measured: Vec<f64>,
    /// The split the last chunk that followed the work ran on.
    followed: Option<Split>,
    /// Per worker of the last chunk: time it waited for tokens.
    worker_waits: Vec<u64>,
    /// Whether split steps did not pay (the last chunk on several workers
    /// took less than [`MIN_SPLIT_STEP_NS`] a step or kept its workers
    /// waiting, and those on one worker since were short): then the
    /// policy's chunks run on one worker.
    short_steps: ShortSteps,
    /// How long the chunks of a split that follows the activity are.
    follow: FollowChunks,
    /// Runnable threads other than the caller when the pool was made
    /// ([`other_runnable_threads`]), for the width of its first run.
    others_at_creation: Option<usize>,
}

impl Pool {
    pub fn new(config: PoolConfig) -> Result<Pool> {
        let p = config.threads;
        if p == 0 || p > MAX_WORKERS {
            return Err(EngineError::param("threads", format!("{p} is outside 1..={MAX_WORKERS}")));
        }
        // Boundary channels; index 0 and p are unused ends.
        let up: Vec<_> = (0..=p).map(|_| bounded(2)).collect();
        let down: Vec<_> = (0..=p).map(|_| bounded(2)).collect();
        let stops: Vec<_> = (0..p).map(|_| bounded(1)).collect();
        let (report_tx, reports) = unbounded();
        let adaptive = config.adapt && config.fault.is_none() && p > 1 && ThreadClock::open().read().is_some();
        // Read before the workers start: a thread just spawned is runnable
        // until it first waits, and would count as another's.
        let others_at_creation = if adaptive { other_runnable_threads() } else { None };
        // A one-worker run happens on the calling thread: a pool of one
        // starts no thread at all.
        let spawned = if p > 1 { p } else { 0 };
        let mut workers = Vec::with_capacity(spawned);
        for w in 0..spawned {
            let (jobs, job_rx) = unbounded::<Job>();
            let ports = Ports {
                from_below: up[w].1.clone(),
                from_above: down[w + 1].1.clone(),
                to_below: down[w].0.clone(),
                to_above: up[w + 1].0.clone(),
                stop: stops[w].1.clone(),
            };
            let report_tx = report_tx.clone();
            let cfg = config.clone();
            let thread = std::thread::Builder::new()
                .name(format!("clay-worker-{w}"))
                .spawn(move || worker_loop(w, ports, job_rx, report_tx, cfg))
                .map_err(|e| EngineError::param("threads", format!("cannot start worker thread: {e}")))?;
            workers.push(Worker { jobs, thread: Some(thread) });
        }
        config.gauge.set(p);
        Ok(Pool {
            policy: adaptive.then(|| WidthPolicy::new(p)),
            others_at_creation,
            config,
            workers,
            reports,
            up,
            down,
            stops,
            failed: None,
            origin: Instant::now(),
            chunks: 0,
            changes: (0, 0, 0),
            inline_ports: Ports {
                from_below: bounded(1).1,
                from_above: bounded(1).1,
                to_below: bounded(1).0,
                to_above: bounded(1).0,
                stop: bounded(1).1,
            },
            inline_rng: 0x9E37_79B9_7F4A_7C15,
            caller_clock: None,
            scratch: None,
            weights: Vec::new(),
            measured: Vec::new(),
            followed: None,
            worker_waits: Vec::new(),
            short_steps: ShortSteps::NEW,
            follow: FollowChunks::default(),
        })
    }

    /// The configured worker threads.
    pub fn threads(&self) -> usize {
        self.config.threads
    }

    /// Workers the next run uses: `threads()`, or fewer while the busy-cores
    /// policy has shrunk the pool (a lattice with few layers may allow
    /// fewer still).
    pub fn effective_workers(&self) -> usize {
        match &self.policy {
            Some(_) if self.short_steps.short => 1,
            Some(policy) => policy.width(),
            None => self.config.threads,
        }
    }

    /// Whether the pool adapts its width (see [`PoolConfig::adapt`]).
    pub fn adapts(&self) -> bool {
        self.policy.is_some()
    }

    /// How often the width changed so far: (shrinks, trials of more
    /// workers, trials kept).
    pub fn width_changes(&self) -> (u64, u64, u64) {
        self.changes
    }

    /// The busy-cores policy's last measured window, if any.
    pub fn last_window(&self) -> Option<WindowStats> {
        self.policy.as_ref().and_then(WidthPolicy::last_window)
    }

    /// Runs `req` on `lattice` with the balanced split.
    pub fn run(&mut self, lattice: &mut Lattice, req: RunRequest<'_>) -> Result<Stabilization> {
        self.run_outcome(lattice, req).map(RunOutcome::stabilization)
    }

    /// [`Pool::run`], also telling whether the last step was quiet.
    pub fn run_outcome(&mut self, lattice: &mut Lattice, req: RunRequest<'_>) -> Result<RunOutcome> {
        self.run_split_outcome(lattice, req, None)
    }

    /// [`Pool::run`] with a given split (at most `threads` layers). A
    /// shrunk pool runs it coarsened ([`Split::coarsen`]).
    pub fn run_split(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: Split) -> Result<Stabilization> {
        self.run_split_outcome(lattice, req, Some(split)).map(RunOutcome::stabilization)
    }

    /// Runs `req` as a chain of chunks (one chunk when the width is fixed):
    /// each chunk is a run of its own, the next one starting where it
    /// ended, carrying whether its last step was quiet — so the chain ends
    /// at the step and with the bits of one run (the same argument as the
    /// engine's time slices).
    fn run_split_outcome(
        &mut self,
        lattice: &mut Lattice,
        req: RunRequest<'_>,
        split: Option<Split>,
    ) -> Result<RunOutcome> {
        if let Some(why) = &self.failed {
            return Err(EngineError::Poisoned(why.clone()));
        }
        let dims = lattice.dims();
        let layers = dims.layers();
        if let Some(split) = &split
            && (split.layers() != layers || split.workers() > self.config.threads)
        {
            return Err(EngineError::param(
                "split",
                format!("{:?} does not fit this lattice and pool", split.bounds()),
            ));
        }
        if let Some(a) = req.activity
            && a.dims() != dims
        {
            return Err(EngineError::param("activity", "describes a lattice of another shape"));
        }
        if req.end <= req.start {
            return Ok(RunOutcome { steps: 0, stable: false, last_quiet: req.quiet_before });
        }
        if req.end - req.start >= 1 << 31 {
            return Err(EngineError::param("steps", "a run is limited to 2^31 steps"));
        }
        if req.activity.is_some() {
            return self.run_chain(lattice, req, split);
        }
        // Nobody told the pool what changed since its last run: its own
        // activity starts knowing nothing, and learns for this run only.
        let own = match self.scratch.take() {
            Some(a) if a.dims() == dims => {
                a.touch_all();
                a
            }
            _ => Activity::new(&dims),
        };
        let out = self.run_chain(lattice, RunRequest { activity: Some(&own), ..req }, split);
        self.scratch = Some(own);
        out
    }

    /// [`Pool::run_split_outcome`] once the run has an activity.
    fn run_chain(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: Option<Split>) -> Result<RunOutcome> {
        let layers = lattice.dims().layers();
        let activity = req.activity.expect("run_split_outcome gives every run an activity");
        let balanced = |w: usize| Split::balanced(layers, w);
        let cap = split.as_ref().map_or_else(|| balanced(self.config.threads).workers(), Split::workers);
        // Layers follow the active lines only where the pool picks the split.
        let follow = self.config.follow_activity && split.is_none() && cap > 1;
        if self.policy.is_none() && self.config.schedule.is_none() && !follow {
            let split = split.unwrap_or_else(|| balanced(self.config.threads));
            return self.run_chunk(lattice, req, &split).map(|(out, _)| out);
        }
        self.start_on_free_cores();
        let mut at = req.start;
        let mut quiet_before = req.quiet_before;
        loop {
            let remaining = req.end - at;
            let (width, mut steps) = match (&self.config.schedule, &self.policy) {
                (Some(s), _) => {
                    let w = s.widths.get(self.chunks as usize % s.widths.len().max(1)).copied().unwrap_or(cap);
                    (w, s.chunk_steps.clamp(1, remaining))
                }
                (None, Some(policy)) if self.short_steps.short => {
                    // Short chunks, so that the pool splits again soon
                    // once the steps grow (chunks on one worker cost no
                    // wake-ups).
                    (1, policy.chunk_steps(remaining).min(self.follow.chunk_steps(remaining)))
                }
                (None, Some(policy)) => (policy.width(), policy.chunk_steps(remaining)),
                (None, None) => (cap, remaining),
            };
            self.chunks += 1;
            let width = width.clamp(1, cap);
            let chunk_split = match &split {
                Some(given) => given.coarsen(width),
                None if follow && width > 1 => {
                    if activity.active_lines() == activity.lines() {
                        // Nothing known yet: two steps (one of each parity)
                        // find the quiet lines, then the split follows them.
                        steps = steps.min(2);
                    } else {
                        steps = steps.min(self.follow.chunk_steps(remaining));
                    }
                    if self.measured.len() == layers {
                        resplit(&self.measured, self.followed.as_ref(), width)
                    } else {
                        activity.work_per_layer(req.params.threshold, &mut self.weights);
                        Split::weighted(layers, width, |l| self.weights[l] as u64 + 1)
                    }
                }
                None => balanced(width),
            };
            let chunk = RunRequest { start: at, end: at + steps, quiet_before, ..req };
            let t0 = Instant::now();
            let (out, mut sample) = self.run_chunk(lattice, chunk, &chunk_split)?;
            sample.wall_ns = t0.elapsed().as_nanos() as u64;
            if follow && chunk_split.workers() > 1 && out.steps > 0 {
                self.measure_work(layers, &chunk_split, sample.wall_ns, out.steps);
                self.followed = Some(chunk_split.clone());
            }
            // A chunk kept on one worker for its short steps says nothing
            // of how the policy's width fares: the policy does not see it.
            let seen_by_policy = self.config.schedule.is_some()
                || self.policy.as_ref().is_some_and(|p| chunk_split.workers() == p.width().clamp(1, cap));
            if self.policy.is_some() && self.config.schedule.is_none() && out.steps > 0 {
                let per_step = sample.wall_ns / out.steps;
                let workers = chunk_split.workers();
                let waited: u64 = self.worker_waits.iter().take(workers).sum();
                let busy = if workers > 1 && sample.wall_ns > 0 {
                    (workers as f64 * sample.wall_ns as f64 - waited as f64) / sample.wall_ns as f64
                } else {
                    1.0
                };
                let next = self.short_steps.after(workers, per_step, busy);
                let changed = next.short != self.short_steps.short;
                self.short_steps = next;
                if changed {
                    tracing::debug!(
                        short = next.short,
                        per_step_ns = per_step,
                        busy,
                        split_again_ns = next.split_again_ns,
                        "pool: split steps do not pay"
                    );
                    self.config.gauge.set(self.effective_workers());
                }
            }
            sample.cap = cap;
            self.follow.record(sample.steps, sample.wall_ns);
            if let Some(policy) = &mut self.policy
                && seen_by_policy
                && let Some(change) = policy.record(sample, self.origin.elapsed().as_nanos() as u64)
            {
                log_change(&change);
                match change {
                    Change::Shrink { .. } => self.changes.0 += 1,
                    Change::Try { .. } => self.changes.1 += 1,
                    Change::Keep { .. } => self.changes.2 += 1,
                    Change::Revert { .. } | Change::Start { .. } => {}
                }
                self.config.gauge.set(policy.width());
            }
            at += out.steps;
            if out.stable || at >= req.end {
                return Ok(RunOutcome { steps: at - req.start, ..out });
            }
            quiet_before = out.last_quiet;
        }
    }

    /// Before the policy's first chunk: fits its width to the cores that
    /// other runnable threads leave free ([`WidthPolicy::start`]), by the
    /// lesser of two counts, one when the pool was made and one now. Each
    /// count is of one instant, and a thread that runs for a millisecond
    /// (a process starting beside ours: the rest of a shell pipeline) is
    /// seen in one count of two taken milliseconds apart; threads that
    /// hold the cores are seen in both.
    fn start_on_free_cores(&mut self) {
        let Some(policy) = &mut self.policy else { return };
        if policy.started() {
            return;
        }
        let (Some(then), Some(now)) = (self.others_at_creation, other_runnable_threads()) else { return };
        let Ok(cores) = std::thread::available_parallelism() else { return };
        // One other thread is forgiven: on an idle machine an instant's
        // count reads one about as often as none.
        let free = (cores.get() + 1).saturating_sub(then.min(now)).min(cores.get());
        if let Some(change) = policy.start(free, self.origin.elapsed().as_nanos() as u64) {
            log_change(&change);
            self.changes.0 += 1;
            self.config.gauge.set(policy.width());
        }
    }

    /// Folds the chunk just run on `split` into [`Pool::measured`]: each
    /// worker's time not spent waiting for tokens, per step, spread over
    /// its layers, averaged with what was known.
    fn measure_work(&mut self, layers: usize, split: &Split, wall_ns: u64, steps: u64) {
        if self.measured.len() != layers {
            self.measured = vec![0.0; layers];
        }
        let bounds = split.bounds();
        for (w, waited) in self.worker_waits.iter().enumerate().take(split.workers()) {
            let work = wall_ns.saturating_sub(*waited) as f64 / steps as f64;
            let region = bounds[w]..bounds[w + 1];
            let per_layer = work / region.len() as f64;
            for m in &mut self.measured[region] {
                *m = if *m == 0.0 { per_layer } else { (*m + per_layer) / 2.0 };
            }
        }
    }

    /// One run on `split` exactly, with the workers' accounts summed.
    fn run_chunk(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: &Split) -> Result<(RunOutcome, Sample)> {
        let RunRequest { params, start, end, until_stable: detect_stability, quiet_before, changes, activity } = req;
        let activity = activity.expect("run_split_outcome gives every run an activity");
        let split = split.clone();
        let p = split.workers();
        // Workers are idle: drain stale tokens, then lay the initial marking.
        for (_, rx) in self.up.iter().chain(&self.down) {
            while rx.try_recv().is_ok() {}
        }
        for (_, rx) in &self.stops {
            while rx.try_recv().is_ok() {}
        }
        for b in 1..p {
            let place = if initial_token_with_upper(start) { &self.up[b].0 } else { &self.down[b].0 };
            place.send(Token(start.wrapping_sub(1))).expect("pool holds both ends");
        }
        let dims = lattice.dims();
        let spec = RunSpec {
            shared: SharedLattice::new(lattice, changes, activity),
            dims,
            params: *params,
            split,
            start,
            ledger: StepLedger::continuing(
                start,
                end,
                p,
                self.stops[..p].iter().map(|(tx, _)| tx.clone()).collect(),
                detect_stability && quiet_before,
            ),
            detect_stability,
            measure: self.policy.is_some(),
        };
        let mut sample = Sample { workers: p, ..Sample::default() };
        let failure = if p == 1 {
            self.run_inline(&spec, &mut sample)
        } else {
            let mut waits = std::mem::take(&mut self.worker_waits);
            waits.clear();
            waits.resize(p, 0);
            let failure = self.run_on_workers(&spec, &mut sample, &mut waits);
            self.worker_waits = waits;
            failure
        };
        if let Some(e) = failure {
            self.failed = Some(e.to_string());
            return Err(e);
        }
        let out = match spec.ledger.stable_at() {
            Some(s) if detect_stability => RunOutcome { steps: s + 1 - start, stable: true, last_quiet: true },
            _ => RunOutcome {
                steps: end - start,
                stable: false,
                last_quiet: detect_stability && spec.ledger.step_was_quiet(end - 1),
            },
        };
        sample.steps = out.steps;
        Ok((out, sample))
    }

    /// A one-worker run on the calling thread.
    fn run_inline(&mut self, spec: &RunSpec, sample: &mut Sample) -> Option<EngineError> {
        let me = std::thread::current().id();
        if self.caller_clock.as_ref().is_none_or(|(id, _)| *id != me) {
            self.caller_clock = Some((me, ThreadClock::open()));
        }
        let clock = &self.caller_clock.as_ref().expect("just set").1;
        let before = if spec.measure { clock.read() } else { None };
        let mut waits = Waits { spin_rounds: SPIN_MIN, spin_ns: 0, parked_ns: 0 };
        let mut at = spec.start;
        let (ports, cfg, rng) = (&self.inline_ports, &self.config, &mut self.inline_rng);
        let outcome = catch_unwind(AssertUnwindSafe(|| run_worker(0, spec, ports, cfg, rng, &mut at, &mut waits)));
        if let Some(d) = before.and_then(|b| clock.read().map(|a| b.until(a))) {
            sample.on_cpu_ns += d.on_cpu_ns;
            sample.queued_ns += d.queued_ns;
        }
        match outcome {
            Ok(Ok(())) => None,
            Ok(Err(message)) => Some(EngineError::WorkerPanicked { worker: 0, step: at, message }),
            Err(panic) => Some(EngineError::WorkerPanicked { worker: 0, step: at, message: panic_message(&*panic) }),
        }
    }

    /// A run lent to `spec.split.workers()` worker threads.
    fn run_on_workers(&self, spec: &RunSpec, sample: &mut Sample, waits: &mut [u64]) -> Option<EngineError> {
        let p = spec.split.workers();
        let workers = &self.workers;
        let reports = &self.reports;
        lend(
            spec,
            p,
            |w, job| workers[w].jobs.send(job).map_err(|e| e.into_inner()),
            |delivered| {
                // Wait for every worker that got the job, whatever happens.
                let mut failure: Option<EngineError> = None;
                for _ in 0..delivered {
                    let report = reports.recv();
                    if let Ok(Report { worker, stats, .. }) = &report {
                        if let Some(w) = waits.get_mut(*worker) {
                            *w = stats.spin_ns + stats.parked_ns;
                        }
                        sample.on_cpu_ns += stats.on_cpu_ns;
                        sample.queued_ns += stats.queued_ns;
                        sample.spin_ns += stats.spin_ns;
                        sample.parked_ns += stats.parked_ns;
                    }
                    match report {
                        Ok(Report { outcome: Ok(()), .. }) => {}
                        Ok(Report { worker, outcome: Err((step, message)), .. }) => {
                            // Keep the root cause, not the neighbours it stopped.
                            if failure.is_none() || message.contains("injected") || !message.contains("stopped") {
                                failure = Some(EngineError::WorkerPanicked { worker, step, message });
                            }
                        }
                        Err(_) => {
                            failure = Some(EngineError::Poisoned("the workers' report channel closed".into()));
                            break;
                        }
                    }
                }
                if delivered < p && failure.is_none() {
                    failure = Some(EngineError::Poisoned("a worker thread is gone".into()));
                }
                failure
            },
        )
    }
}

/// Runnable threads of the machine other than the caller, the least of a
/// few readings taken at once (a thread that runs for microseconds, such
/// as a kernel worker, is seen in one of several). `None` where the
/// machine does not say.
fn other_runnable_threads() -> Option<usize> {
    let mut running = usize::MAX;
    for _ in 0..3 {
        running = running.min(crate::thread_clock::runnable_threads()?);
    }
    Some(running.saturating_sub(1))
}

fn log_change(change: &Change) {
    match *change {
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

impl Drop for Pool {
    fn drop(&mut self) {
        for w in &mut self.workers {
            // Closing the job channel ends the worker loop.
            let (dead, _) = unbounded();
            w.jobs = dead;
        }
        for w in &mut self.workers {
            if let Some(t) = w.thread.take() {
                let _ = t.join();
            }
        }
    }
}

impl Automaton for Pool {
    fn stabilize(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
    ) -> clay_core::Result<Stabilization> {
        self.run(lattice, RunRequest::until_stable(p, start, max_steps))
            .map_err(|e| ClayError::Automaton(e.to_string()))
    }

    fn stabilize_tracked(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
        activity: &Activity,
    ) -> clay_core::Result<Stabilization> {
        self.run(lattice, RunRequest::until_stable(p, start, max_steps).with_activity(activity))
            .map_err(|e| ClayError::Automaton(e.to_string()))
    }
}

fn panic_message(e: &(dyn Any + Send)) -> String {
    e.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| e.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

fn worker_loop(w: usize, ports: Ports, jobs: Receiver<Job>, reports: Sender<Report>, cfg: PoolConfig) {
    let mut rng = 0x9E37_79B9_7F4A_7C15u64 ^ w as u64;
    let clock = ThreadClock::open();
    let mut spin_rounds = SPIN_MAX;
    for job in jobs {
        let spec = job.get();
        let mut at = spec.start;
        let before = if spec.measure { clock.read() } else { None };
        let mut waits = Waits { spin_rounds, spin_ns: 0, parked_ns: 0 };
        let outcome =
            catch_unwind(AssertUnwindSafe(|| run_worker(w, spec, &ports, &cfg, &mut rng, &mut at, &mut waits)));
        spin_rounds = waits.spin_rounds;
        let sched = before.and_then(|b| clock.read().map(|a| b.until(a))).unwrap_or_default();
        let stats = WorkerStats {
            on_cpu_ns: sched.on_cpu_ns,
            queued_ns: sched.queued_ns,
            spin_ns: waits.spin_ns,
            parked_ns: waits.parked_ns,
        };
        let outcome = match outcome {
            Ok(Ok(())) => Ok(()),
            Ok(Err(message)) => Err((at, message)),
            Err(panic) => {
                // Stop the others: they would wait for this worker's tokens.
                spec.ledger.abort();
                Err((at, panic_message(&*panic)))
            }
        };
        drop(job);
        if reports.send(Report { worker: w, outcome, stats }).is_err() {
            return;
        }
    }
}

/// Waits for the token for step `s`; gives up if the run's stop point drops
/// to `s` or below meanwhile (the neighbour will not send it).
fn take_token(
    rx: &Receiver<Token>,
    stop: &Receiver<()>,
    s: u64,
    ledger: &StepLedger,
    waits: &mut Waits,
) -> std::result::Result<bool, String> {
    if let Ok(Token(done)) = rx.try_recv() {
        debug_assert_eq!(done.wrapping_add(1), s);
        return Ok(true);
    }
    // Poll a little first: on small or quiet lattices a step takes
    // microseconds, less than it takes to park a thread and wake it again.
    let t0 = Instant::now();
    for i in 0..waits.spin_rounds {
        if let Ok(Token(done)) = rx.try_recv() {
            debug_assert_eq!(done.wrapping_add(1), s);
            waits.spin_ns += t0.elapsed().as_nanos() as u64;
            waits.spin_rounds = (waits.spin_rounds * 2).min(SPIN_MAX);
            return Ok(true);
        }
        if i % 64 == 63 {
            if s >= ledger.stop_at() {
                waits.spin_ns += t0.elapsed().as_nanos() as u64;
                return Ok(false);
            }
            // The sender may be queued behind this thread on its CPU (the
            // scheduler put both workers there: seen after a run on one
            // worker, every step then waited out a whole poll, 110 µs a
            // step against 2.5): past a handoff's usual time, let it run.
            if i >= SPIN_ALONE {
                std::thread::yield_now();
            }
        }
        std::hint::spin_loop();
    }
    let t1 = Instant::now();
    waits.spin_ns += (t1 - t0).as_nanos() as u64;
    let parked = |waits: &mut Waits| {
        let d = t1.elapsed();
        waits.parked_ns += d.as_nanos() as u64;
        // A long park: the sender was off its CPU, and polling for it only
        // kept a core from it. A short one: polling longer would have
        // caught the token.
        waits.spin_rounds =
            if d > LONG_PARK { (waits.spin_rounds / 2).max(SPIN_MIN) } else { (waits.spin_rounds * 2).min(SPIN_MAX) };
    };
    loop {
        crossbeam_channel::select! {
            recv(rx) -> token => {
                parked(waits);
                match token {
                    Ok(Token(done)) => {
                        debug_assert_eq!(done.wrapping_add(1), s, "token for step {} arrived at step {s}", done.wrapping_add(1));
                        return Ok(true);
                    }
                    Err(_) => return Err("neighbour worker gone".into()),
                }
            },
            recv(stop) -> _ => {
                if s >= ledger.stop_at() {
                    parked(waits);
                    return Ok(false);
                }
            }
        }
    }
}

fn run_worker(
    w: usize,
    spec: &RunSpec,
    ports: &Ports,
    cfg: &PoolConfig,
    rng: &mut u64,
    at: &mut u64,
    waits: &mut Waits,
) -> std::result::Result<(), String> {
    let p = spec.split.workers();
    let mut s = spec.start;
    loop {
        *at = s;
        if s >= spec.ledger.stop_at() {
            return Ok(());
        }
        let side = shared_boundary(w, p, s);
        let rx = match side {
            Some(Side::Below) => Some(&ports.from_below),
            Some(Side::Above) => Some(&ports.from_above),
            None => None,
        };
        if let Some(rx) = rx
            && !take_token(rx, &ports.stop, s, &spec.ledger, waits)?
        {
            return Ok(());
        }
        if cfg.fault == Some((w, s)) {
            panic!("injected fault in worker {w} at step {s}");
        }
        if cfg.jitter {
            jitter(rng);
        }
        let odd = s % 2 == 1;
        let region = spec.split.region(w, odd);
        let ll = spec.dims.layer_len();
        let mut moved = false;
        {
            // The token of the one boundary this region shares is held (net
            // module docs), so no other worker claims these rows now.
            let rows = spec.shared.rows(region.clone());
            // Band by band only when someone wants to know which bands changed.
            for piece in ChangeLog::pieces(region.clone(), odd, spec.shared.changes().is_some()) {
                let local = (piece.start - region.start) * ll..(piece.end - region.start) * ll;
                let out = step_layers_tracked(
                    &spec.dims,
                    &spec.params,
                    s,
                    &mut rows.mass[local.clone()],
                    &rows.owner[local],
                    piece.start,
                    spec.shared.activity(),
                );
                if out.moved {
                    moved = true;
                    if let Some(log) = spec.shared.changes() {
                        log.mark(piece, s);
                    }
                }
            }
        }
        match side {
            Some(Side::Below) => ports.to_below.send(Token(s)).map_err(|_| "neighbour worker gone".to_string())?,
            Some(Side::Above) => ports.to_above.send(Token(s)).map_err(|_| "neighbour worker gone".to_string())?,
            None => {}
        }
        if spec.detect_stability {
            spec.ledger.report(s, moved);
        }
        if cfg.jitter {
            jitter(rng);
        }
        s += 1;
    }
}

fn jitter(rng: &mut u64) {
    *rng = clay_core::rule::splitmix64(*rng);
    match *rng % 8 {
        0 => std::thread::sleep(Duration::from_micros(*rng >> 60)),
        1..=3 => std::thread::yield_now(),
        _ => {}
    }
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
}
