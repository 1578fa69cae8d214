//! The worker pool: p persistent threads that run the token net of `net` on
//! a lattice lent to them for one run.
//!
//! Hot path per step and worker: at most one token receive, one
//! `step_layers` per band, one token send, one ledger report. No lock, no
//! barrier, no allocation. Between runs the workers block on their job
//! channel and use no CPU.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::thread::JoinHandle;
use std::time::Duration;

use clay_core::step::step_layers;
use clay_core::{Automaton, ClayError, Lattice, Params, Stabilization};
use crossbeam_channel::{Receiver, Sender, bounded, unbounded};

use crate::changes::ChangeLog;
use crate::error::{EngineError, Result};
use crate::ledger::{MAX_WORKERS, StepLedger};
use crate::net::{Side, Split, initial_token_with_upper, shared_boundary};
use crate::shared::{Lent, SharedLattice, lend};

/// How a pool behaves; the defaults suit production.
#[derive(Clone, Debug)]
pub struct PoolConfig {
    pub threads: usize,
    /// Test hook: yield or sleep at random between transitions.
    pub jitter: bool,
    /// Test hook: worker `.0` panics when it reaches step `.1`.
    pub fault: Option<(usize, u64)>,
}

impl PoolConfig {
    pub fn new(threads: usize) -> PoolConfig {
        PoolConfig { threads, jitter: false, fault: None }
    }
}

/// Token polls before a waiting worker blocks (about 20 µs).
const SPIN_ROUNDS: u32 = 4096;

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
}

/// A run lent to a worker.
type Job = Lent<RunSpec>;

struct Report {
    worker: usize,
    outcome: std::result::Result<(), (u64, String)>,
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
        let mut workers = Vec::with_capacity(p);
        for w in 0..p {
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
        Ok(Pool { config, workers, reports, up, down, stops, failed: None })
    }

    pub fn threads(&self) -> usize {
        self.config.threads
    }

    /// Runs `req` on `lattice` with the balanced split.
    pub fn run(&mut self, lattice: &mut Lattice, req: RunRequest<'_>) -> Result<Stabilization> {
        self.run_outcome(lattice, req).map(RunOutcome::stabilization)
    }

    /// [`Pool::run`], also telling whether the last step was quiet.
    pub fn run_outcome(&mut self, lattice: &mut Lattice, req: RunRequest<'_>) -> Result<RunOutcome> {
        let split = Split::balanced(lattice.dims().layers(), self.config.threads);
        self.run_split_outcome(lattice, req, split)
    }

    /// [`Pool::run`] with a given split (at most `threads` layers).
    pub fn run_split(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: Split) -> Result<Stabilization> {
        self.run_split_outcome(lattice, req, split).map(RunOutcome::stabilization)
    }

    fn run_split_outcome(&mut self, lattice: &mut Lattice, req: RunRequest<'_>, split: Split) -> Result<RunOutcome> {
        let RunRequest { params, start, end, until_stable: detect_stability, quiet_before, changes } = req;
        if let Some(why) = &self.failed {
            return Err(EngineError::Poisoned(why.clone()));
        }
        if split.layers() != lattice.dims().layers() || split.workers() > self.workers.len() {
            return Err(EngineError::param(
                "split",
                format!("{:?} does not fit this lattice and pool", split.bounds()),
            ));
        }
        if end <= start {
            return Ok(RunOutcome { steps: 0, stable: false, last_quiet: quiet_before });
        }
        if end - start >= 1 << 31 {
            return Err(EngineError::param("steps", "a run is limited to 2^31 steps"));
        }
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
            shared: SharedLattice::new(lattice, changes),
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
        };
        let workers = &self.workers;
        let reports = &self.reports;
        let failure = lend(
            &spec,
            p,
            |w, job| workers[w].jobs.send(job).map_err(|e| e.into_inner()),
            |delivered| {
                // Wait for every worker that got the job, whatever happens.
                let mut failure: Option<EngineError> = None;
                for _ in 0..delivered {
                    match reports.recv() {
                        Ok(Report { outcome: Ok(()), .. }) => {}
                        Ok(Report { worker, outcome: Err((step, message)) }) => {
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
        );
        if let Some(e) = failure {
            self.failed = Some(e.to_string());
            return Err(e);
        }
        Ok(match spec.ledger.stable_at() {
            Some(s) if detect_stability => RunOutcome { steps: s + 1 - start, stable: true, last_quiet: true },
            _ => RunOutcome {
                steps: end - start,
                stable: false,
                last_quiet: detect_stability && spec.ledger.step_was_quiet(end - 1),
            },
        })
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
}

fn panic_message(e: &(dyn Any + Send)) -> String {
    e.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| e.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

fn worker_loop(w: usize, ports: Ports, jobs: Receiver<Job>, reports: Sender<Report>, cfg: PoolConfig) {
    let mut rng = 0x9E37_79B9_7F4A_7C15u64 ^ w as u64;
    for job in jobs {
        let spec = job.get();
        let mut at = spec.start;
        let outcome = catch_unwind(AssertUnwindSafe(|| run_worker(w, spec, &ports, &cfg, &mut rng, &mut at)));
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
        if reports.send(Report { worker: w, outcome }).is_err() {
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
) -> std::result::Result<bool, String> {
    // Spin a little first: on small or quiet lattices a step takes
    // microseconds, less than it takes to park a thread and wake it again.
    for i in 0..SPIN_ROUNDS {
        if let Ok(Token(done)) = rx.try_recv() {
            debug_assert_eq!(done.wrapping_add(1), s);
            return Ok(true);
        }
        if i % 64 == 63 && s >= ledger.stop_at() {
            return Ok(false);
        }
        std::hint::spin_loop();
    }
    loop {
        crossbeam_channel::select! {
            recv(rx) -> token => match token {
                Ok(Token(done)) => {
                    debug_assert_eq!(done.wrapping_add(1), s, "token for step {} arrived at step {s}", done.wrapping_add(1));
                    return Ok(true);
                }
                Err(_) => return Err("neighbour worker gone".into()),
            },
            recv(stop) -> _ => {
                if s >= ledger.stop_at() {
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
            && !take_token(rx, &ports.stop, s, &spec.ledger)?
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
                let out = step_layers(
                    &spec.dims,
                    &spec.params,
                    s,
                    &mut rows.mass[local.clone()],
                    &rows.owner[local],
                    piece.start,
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
