//! The worker pool: p workers that run the token net of `net` on a lattice
//! lent to them for one run, on threads of its own or borrowed from a
//! shared crew (`crew`) chunk by chunk, and the run loop that drives them.
//!
//! A run is one chunk, or, with more than one worker, a chain of chunks of
//! a few milliseconds: the run loop asks the planner (`policy`) for each
//! chunk's width, steps and split, lays the net's initial marking, lends
//! the lattice to the chunk's workers (`shared::lend`), collects their
//! reports and hands the chunk's measurement back to the planner. A chunk
//! boundary is an ordinary run boundary, so the chain has the bits of one
//! run. What a worker does within a chunk is in `worker`.
//!
//! A one-worker chunk runs on the calling thread (no handoff, no wake-up);
//! a pool of one starts no thread at all.

mod crew;
mod worker;

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use clay_core::step::Activity;
use clay_core::{Automaton, ClayError, Lattice, Params, Stabilization};
use crossbeam_channel::{Receiver, Sender, bounded, unbounded};

use crate::changes::ChangeLog;
use crate::error::{EngineError, Result};
use crate::ledger::{MAX_RUN_STEPS, MAX_WORKERS, StepLedger};
use crate::net::{Split, initial_token_with_upper, sweep_depth};
pub use crate::policy::Schedule;
use crate::policy::width::{Sample, WindowStats, free_cores};
use crate::policy::{ChunkPlanner, WorkerTimes};
use crate::shared::{SharedLattice, lend};
use crate::thread_clock::{ThreadClock, other_runnable_threads};
use crew::Lease;
pub use crew::{Crew, CrewCounts, KEEP_ALIVE, MAX_CREW};
use worker::{Assignment, Hooks, JITTER_SEED, Ports, Report, RunSpec, Token, WorkerStats};

/// How a pool behaves; the defaults suit production.
#[derive(Clone, Debug)]
pub struct PoolConfig {
    /// Worker threads: the most workers a run uses.
    pub threads: usize,
    /// Run on fewer workers while they do not get their cores
    /// (`policy::width`); on by default. Needs the scheduler's per-thread account
    /// (Linux); without it, and with `fault` set, the width stays fixed.
    pub adapt: bool,
    /// Where the pool publishes how many workers it runs on. Pools made
    /// from clones of one config share it: a session that keeps a clone
    /// reads the width of whatever pool its engine runs now.
    pub gauge: WorkerGauge,
    /// Where the workers' threads come from: `None`, the pool's own
    /// `threads` threads, kept while it lives; or a crew shared with other
    /// pools (a server's), which lends each chunk the threads it has free,
    /// at most `threads` (fewer: the chunk runs on fewer workers, the same
    /// bits).
    pub crew: Option<Crew>,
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
            crew: None,
            jitter: false,
            fault: None,
            schedule: None,
            follow_activity: true,
        }
    }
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

/// The threads a pool's chunks run on.
enum Threads {
    /// A pool of one: every chunk on the calling thread.
    None,
    /// Its own crew, lent to it for good.
    Own(Lease),
    /// A crew it shares, which lends each chunk what it has free.
    Shared(Crew),
}

pub struct Pool {
    config: PoolConfig,
    threads: Threads,
    /// Worker `w`'s token channels and stop wake-up, handed to the thread
    /// that carries it in each chunk.
    ports: Arc<[Ports]>,
    /// Per boundary `w` (between workers `w − 1` and `w`, `1..p`): the up
    /// channel (to worker `w`) and the down channel (to worker `w − 1`).
    up: Vec<(Sender<Token>, Receiver<Token>)>,
    down: Vec<(Sender<Token>, Receiver<Token>)>,
    stops: Vec<(Sender<()>, Receiver<()>)>,
    failed: Option<String>,
    /// What each chunk runs on: the policies and what they learnt.
    planner: ChunkPlanner,
    /// The policies' clock.
    origin: Instant,
    /// One-worker runs happen on the calling thread (no handoff, no
    /// wake-ups): its ports (never used: one worker shares no boundary),
    /// jitter state and scheduler account.
    inline_ports: Ports,
    inline_rng: u64,
    caller_clock: Option<(std::thread::ThreadId, ThreadClock)>,
    /// The activity of runs whose caller keeps none, reused from run to run.
    scratch: Option<Activity>,
    /// Per worker of the last chunk on several workers: time it waited
    /// for tokens, and time it worked.
    worker_times: Vec<WorkerTimes>,
    /// The workers' time and token waits over every run so far.
    waits: TokenWaits,
    /// Runnable threads other than the caller when the pool was made
    /// ([`other_runnable_threads`]), for the width of its first run.
    others_at_creation: Option<usize>,
}

/// Workers' time on a pool's runs, and how much of it they spent waiting
/// for a neighbour's token (polling or parked): what the hand-off costs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TokenWaits {
    /// Each worker's time from its start on a chunk to its end, summed.
    pub worker_ns: u64,
    /// The part of it spent waiting for tokens.
    pub waited_ns: u64,
}

impl TokenWaits {
    /// The share of the workers' time spent waiting (0 with no time).
    pub fn share(&self) -> f64 {
        if self.worker_ns == 0 { 0.0 } else { self.waited_ns as f64 / self.worker_ns as f64 }
    }

    /// What was added since `earlier`, a reading of the same pool.
    pub fn since(&self, earlier: TokenWaits) -> TokenWaits {
        TokenWaits {
            worker_ns: self.worker_ns.saturating_sub(earlier.worker_ns),
            waited_ns: self.waited_ns.saturating_sub(earlier.waited_ns),
        }
    }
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
        let adaptive = config.adapt && config.fault.is_none() && p > 1 && ThreadClock::open().read().is_some();
        // Read before the workers start: a thread just spawned is runnable
        // until it first waits, and would count as another's.
        let others_at_creation = if adaptive { other_runnable_threads() } else { None };
        // A one-worker run happens on the calling thread: a pool of one
        // starts no thread at all.
        let threads = match &config.crew {
            _ if p == 1 => Threads::None,
            Some(crew) => Threads::Shared(crew.clone()),
            None => {
                let own = Crew::private(p)?;
                let lease = own.lease(p);
                if lease.len() < p {
                    return Err(EngineError::param("threads", "cannot start the worker threads"));
                }
                Threads::Own(lease)
            }
        };
        let ports: Arc<[Ports]> = (0..if p > 1 { p } else { 0 })
            .map(|w| Ports {
                from_below: up[w].1.clone(),
                from_above: down[w + 1].1.clone(),
                to_below: down[w].0.clone(),
                to_above: up[w + 1].0.clone(),
                stop: stops[w].1.clone(),
            })
            .collect();
        config.gauge.set(p);
        Ok(Pool {
            planner: ChunkPlanner::new(p, config.schedule.clone(), config.follow_activity, adaptive),
            others_at_creation,
            config,
            threads,
            ports,
            up,
            down,
            stops,
            failed: None,
            origin: Instant::now(),
            inline_ports: Ports {
                from_below: bounded(1).1,
                from_above: bounded(1).1,
                to_below: bounded(1).0,
                to_above: bounded(1).0,
                stop: bounded(1).1,
            },
            inline_rng: JITTER_SEED,
            caller_clock: None,
            scratch: None,
            worker_times: Vec::new(),
            waits: TokenWaits::default(),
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
        self.planner.effective_workers()
    }

    /// Whether the pool adapts its width (see [`PoolConfig::adapt`]).
    pub fn adapts(&self) -> bool {
        self.planner.adapts()
    }

    /// How often the width changed so far: (shrinks, trials of more
    /// workers, trials kept).
    pub fn width_changes(&self) -> (u64, u64, u64) {
        self.planner.width_changes()
    }

    /// The busy-cores policy's last measured window, if any.
    pub fn last_window(&self) -> Option<WindowStats> {
        self.planner.last_window()
    }

    /// The workers' time and their waits for tokens, summed over every run
    /// of this pool so far (one worker's runs count their time and never
    /// wait).
    pub fn token_waits(&self) -> TokenWaits {
        self.waits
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

    /// Checks `req` and gives it an activity, then runs it
    /// ([`Pool::run_chain`]).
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
        if req.end - req.start >= MAX_RUN_STEPS {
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

    /// Runs `req` as a chain of chunks (one chunk when no policy is asked):
    /// each chunk is a run of its own, the next one starting where it
    /// ended, carrying whether its last step was quiet — so the chain ends
    /// at the step and with the bits of one run (the same argument as the
    /// engine's time slices).
    fn run_chain(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: Option<Split>) -> Result<RunOutcome> {
        let activity = req.activity.expect("run_split_outcome gives every run an activity");
        let shape = self.planner.shape(lattice.dims().layers(), lattice.dims().layer_len(), split.as_ref());
        if let Some(split) = self.planner.single_chunk(&shape) {
            let depth = sweep_depth(&split, lattice.dims().layer_len(), activity);
            return self.run_chunk(lattice, req, &split, depth).map(|(out, ..)| out);
        }
        self.start_on_free_cores();
        let mut at = req.start;
        let mut quiet_before = req.quiet_before;
        loop {
            let chunk = self.planner.next_chunk(&shape, req.end - at, activity, req.params.threshold, at == req.start);
            let run = RunRequest { start: at, end: at + chunk.steps, quiet_before, ..req };
            let t0 = Instant::now();
            // On the split it ran on: coarser than the plan's where a
            // shared crew lent fewer threads.
            let (out, mut sample, ran) = self.run_chunk(lattice, run, &chunk.split, chunk.depth)?;
            sample.wall_ns = t0.elapsed().as_nanos() as u64;
            let now_ns = self.origin.elapsed().as_nanos() as u64;
            if let Some(width) = self.planner.record(&shape, &ran, sample, &self.worker_times, now_ns) {
                self.config.gauge.set(width);
            }
            at += out.steps;
            if out.stable || at >= req.end {
                return Ok(RunOutcome { steps: at - req.start, ..out });
            }
            quiet_before = out.last_quiet;
        }
    }

    /// Before the policy's first chunk: tells it the cores that other
    /// runnable threads leave free, by the lesser of two counts, one when
    /// the pool was made and one now ([`free_cores`]).
    fn start_on_free_cores(&mut self) {
        if !self.planner.wants_free_cores() {
            return;
        }
        let (Some(then), Some(now)) = (self.others_at_creation, other_runnable_threads()) else { return };
        let Ok(cores) = std::thread::available_parallelism() else { return };
        let free = free_cores(cores.get(), then, now);
        if let Some(width) = self.planner.start_on_free_cores(free, self.origin.elapsed().as_nanos() as u64) {
            self.config.gauge.set(width);
        }
    }

    /// One run on `split` — or, where a shared crew lends fewer threads
    /// than it has layers, on it coarsened to those (returned with the
    /// outcome) — in sweeps of `depth` steps, with the workers' accounts
    /// summed.
    fn run_chunk(
        &mut self,
        lattice: &mut Lattice,
        req: RunRequest<'_>,
        split: &Split,
        depth: u64,
    ) -> Result<(RunOutcome, Sample, Split)> {
        let RunRequest { params, start, end, until_stable: detect_stability, quiet_before, changes, activity } = req;
        let activity = activity.expect("run_split_outcome gives every run an activity");
        let mut split = split.clone();
        let lease = match &self.threads {
            Threads::Shared(crew) if split.workers() > 1 => {
                let lease = crew.lease(split.workers());
                if lease.len() < split.workers() {
                    split = split.coarsen(lease.len());
                }
                // Fewer than two: the chunk runs on this thread.
                (lease.len() > 1).then_some(lease)
            }
            _ => None,
        };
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
            split: split.clone(),
            depth,
            start,
            ledger: StepLedger::continuing(
                start,
                end,
                p,
                self.stops[..p].iter().map(|(tx, _)| tx.clone()).collect(),
                detect_stability && quiet_before,
            ),
            detect_stability,
            measure: self.planner.adapts(),
        };
        let mut sample = Sample { workers: p, ..Sample::default() };
        let failure = if p == 1 {
            self.run_inline(&spec, &mut sample)
        } else {
            let mut times = std::mem::take(&mut self.worker_times);
            times.clear();
            times.resize(p, WorkerTimes::default());
            let failure = self.run_on_workers(&spec, &mut sample, &mut times, lease.as_ref());
            for t in &times {
                self.waits.waited_ns += t.waited_ns;
                self.waits.worker_ns += t.waited_ns + t.worked_ns;
            }
            self.worker_times = times;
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
        Ok((out, sample, split))
    }

    /// A one-worker run on the calling thread.
    fn run_inline(&mut self, spec: &RunSpec, sample: &mut Sample) -> Option<EngineError> {
        let me = std::thread::current().id();
        if self.caller_clock.as_ref().is_none_or(|(id, _)| *id != me) {
            self.caller_clock = Some((me, ThreadClock::open()));
        }
        let clock = &self.caller_clock.as_ref().expect("just set").1;
        let (outcome, stats) =
            worker::run_on_caller(spec, &self.inline_ports, worker_hooks(&self.config), &mut self.inline_rng, clock);
        self.waits.worker_ns += stats.elapsed_ns;
        add_stats(sample, &stats);
        outcome.err().map(|(step, message)| EngineError::WorkerPanicked { worker: 0, step, message })
    }

    /// A run lent to `spec.split.workers()` worker threads: those of
    /// `lease`, or the pool's own.
    fn run_on_workers(
        &self,
        spec: &RunSpec,
        sample: &mut Sample,
        times: &mut [WorkerTimes],
        lease: Option<&Lease>,
    ) -> Option<EngineError> {
        let p = spec.split.workers();
        let lease = match (lease, &self.threads) {
            (Some(lease), _) | (None, Threads::Own(lease)) => lease,
            _ => return Some(EngineError::Poisoned("a chunk on several workers with no thread lent".into())),
        };
        let hooks = worker_hooks(&self.config);
        // A channel per chunk, its senders only in the assignments (the
        // last one takes the original; `lend` sends to every worker): a
        // thread that died without reporting closes it, and the wait ends.
        let (report_tx, reports) = unbounded();
        let mut report_tx = Some(report_tx);
        let reports = &reports;
        lend(
            spec,
            p,
            |w, job| {
                let tx = if w + 1 == p { report_tx.take() } else { report_tx.clone() };
                let tx = tx.expect("the last worker takes the sender, after every other");
                let a = Assignment { w, job, ports: self.ports.clone(), reports: tx, hooks };
                lease.send(w, a).map_err(|a| a.job)
            },
            |delivered| {
                // Wait for every worker that got the job, whatever happens.
                let mut failure: Option<EngineError> = None;
                for _ in 0..delivered {
                    let report = reports.recv();
                    if let Ok(Report { worker, stats, .. }) = &report {
                        if let Some(t) = times.get_mut(*worker) {
                            let waited_ns = stats.spin_ns + stats.parked_ns;
                            *t = WorkerTimes { waited_ns, worked_ns: stats.elapsed_ns.saturating_sub(waited_ns) };
                        }
                        add_stats(sample, stats);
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

/// The test hooks of `config` that the workers obey.
fn worker_hooks(config: &PoolConfig) -> Hooks {
    Hooks { jitter: config.jitter, fault: config.fault }
}

/// Adds one worker's times to a chunk's sample.
fn add_stats(sample: &mut Sample, stats: &WorkerStats) {
    sample.on_cpu_ns += stats.on_cpu_ns;
    sample.queued_ns += stats.queued_ns;
    sample.spin_ns += stats.spin_ns;
    sample.parked_ns += stats.parked_ns;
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
