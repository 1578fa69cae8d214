//! One worker of the pool: a thread (or, for a one-worker run, the calling
//! thread) that steps its region of each step in sweeps (`net::sweep`),
//! taking and handing on the boundary tokens of the net (`net`), and
//! reports each run back.
//!
//! Hot path per step: at most one token receive, one `step_layers_tracked`
//! per piece, one token send, one ledger report; per sweep, its moves into
//! a buffer kept for the run. No lock, no barrier, no allocation after a
//! run's first sweep. Between runs a crew thread (`crew`) blocks on its job channel and
//! uses no CPU.
//!
//! A worker waiting for a token polls for a while, then parks; how long it
//! polls adapts (`Waits::spin_rounds`): halved after a wait that outlasted
//! the poll by far (the neighbour was off its CPU: polling only took a core
//! from it), doubled after a wait the poll caught.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::{Duration, Instant};

use clay_core::step::step_layers_tracked;
use clay_core::{Dims, Params};
use crossbeam_channel::{Receiver, Sender};

use crate::changes::BAND_ROWS;
use crate::ledger::StepLedger;
use crate::net::{CELL_BYTES, MAX_SWEEP_STEPS, Move, Side, Split, WHOLE, sweep, sweeps_up};
use crate::shared::{Lent, SharedLattice};
use crate::thread_clock::ThreadClock;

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

/// Mass and owner bytes of one piece of a sweep (`piece_rows`): small
/// enough that the next step's pieces, which follow one piece behind,
/// find the rows still in the core's L1 or L2 cache.
const PIECE_BYTES: usize = 48 * 1024;

/// Seed of the jitter test hook's generator (worker `w` uses it XOR `w`).
pub(super) const JITTER_SEED: u64 = 0x9E37_79B9_7F4A_7C15;

/// A token: "boundary done with step `.0`".
#[derive(Clone, Copy, Debug)]
pub(super) struct Token(pub(super) u64);

/// What one run asks of the workers, lent to them for the run (`shared::lend`).
pub(super) struct RunSpec {
    pub(super) shared: SharedLattice,
    pub(super) dims: Dims,
    pub(super) params: Params,
    pub(super) split: Split,
    /// Steps of the workers' sweeps (`net::sweep_depth`), the same for all.
    pub(super) depth: u64,
    pub(super) start: u64,
    pub(super) ledger: StepLedger,
    pub(super) detect_stability: bool,
    /// Read the workers' scheduler accounts for the width policy.
    pub(super) measure: bool,
}

/// A run lent to a worker.
pub(super) type Job = Lent<RunSpec>;

/// The test hooks a worker obeys (`PoolConfig::{jitter, fault}`).
#[derive(Clone, Copy, Debug)]
pub(super) struct Hooks {
    /// Yield or sleep at random between transitions.
    pub(super) jitter: bool,
    /// Worker `.0` panics when it reaches step `.1`.
    pub(super) fault: Option<(usize, u64)>,
}

/// Per worker: token channels to and from each neighbour, and the wake-up
/// that says the run's stop point moved (stability seen, or a failure).
pub(super) struct Ports {
    pub(super) from_below: Receiver<Token>,
    pub(super) from_above: Receiver<Token>,
    pub(super) to_below: Sender<Token>,
    pub(super) to_above: Sender<Token>,
    pub(super) stop: Receiver<()>,
}

/// What became of a worker's part of a run: `Err((step, message))` if it
/// failed at that step.
pub(super) type Outcome = Result<(), (u64, String)>;

/// A worker's account of one run: what became of it and its times.
pub(super) struct Report {
    pub(super) worker: usize,
    pub(super) outcome: Outcome,
    pub(super) stats: WorkerStats,
}

/// One worker's times in one run.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct WorkerStats {
    pub(super) on_cpu_ns: u64,
    pub(super) queued_ns: u64,
    pub(super) spin_ns: u64,
    pub(super) parked_ns: u64,
    /// From the worker's start on the run to its end: not the chunk's
    /// wall time, which also holds the wake-up before and the wait for the
    /// slowest worker after.
    pub(super) elapsed_ns: u64,
}

/// Time a worker spent waiting for tokens in one run, and how long it polls.
struct Waits {
    spin_rounds: u32,
    spin_ns: u64,
    parked_ns: u64,
}

/// A chunk's part for one lent crew thread (`crew`): worker `w` of a
/// run, with the run's ports (`ports[w]` are its own), where to report, and
/// the pool's test hooks.
pub(super) struct Assignment {
    pub(super) w: usize,
    pub(super) job: Job,
    pub(super) ports: Arc<[Ports]>,
    pub(super) reports: Sender<Report>,
    pub(super) hooks: Hooks,
}

/// What a crew thread keeps from one assignment to the next: its jitter
/// generator, its scheduler account and how long it polls.
pub(super) struct ThreadState {
    rng: u64,
    clock: ThreadClock,
    spin_rounds: u32,
}

impl ThreadState {
    pub(super) fn new(slot: usize) -> ThreadState {
        ThreadState { rng: JITTER_SEED ^ slot as u64, clock: ThreadClock::open(), spin_rounds: SPIN_MAX }
    }
}

/// Runs one assignment on a crew thread and reports it.
pub(super) fn run_assignment(a: Assignment, state: &mut ThreadState) {
    let Assignment { w, job, ports, reports, hooks } = a;
    let spec = job.get();
    let (outcome, stats, rounds) = run_job(w, spec, &ports[w], hooks, &mut state.rng, &state.clock, state.spin_rounds);
    state.spin_rounds = rounds;
    // The lattice is given back before the report says so.
    drop(job);
    // The pool waits for every report while it lends the lattice, so the
    // channel is open; if not, nobody waits for this one.
    let _ = reports.send(Report { worker: w, outcome, stats });
}

/// A one-worker run on the calling thread: no handoff, no wake-up
/// (`ports` are never used: one worker shares no boundary).
pub(super) fn run_on_caller(
    spec: &RunSpec,
    ports: &Ports,
    hooks: Hooks,
    rng: &mut u64,
    clock: &ThreadClock,
) -> (Outcome, WorkerStats) {
    let (outcome, stats, _) = run_job(0, spec, ports, hooks, rng, clock, SPIN_MIN);
    (outcome, stats)
}

/// Runs worker `w`'s part of `spec`, catching a panic; returns the outcome,
/// the worker's times (scheduler account only if `spec.measure`) and its
/// poll length for the next run.
fn run_job(
    w: usize,
    spec: &RunSpec,
    ports: &Ports,
    hooks: Hooks,
    rng: &mut u64,
    clock: &ThreadClock,
    spin_rounds: u32,
) -> (Outcome, WorkerStats, u32) {
    let mut at = spec.start;
    let before = if spec.measure { clock.read() } else { None };
    let mut waits = Waits { spin_rounds, spin_ns: 0, parked_ns: 0 };
    let t0 = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| run_worker(w, spec, ports, hooks, rng, &mut at, &mut waits)));
    let elapsed_ns = t0.elapsed().as_nanos() as u64;
    let sched = before.and_then(|b| clock.read().map(|a| b.until(a))).unwrap_or_default();
    let stats = WorkerStats {
        on_cpu_ns: sched.on_cpu_ns,
        queued_ns: sched.queued_ns,
        spin_ns: waits.spin_ns,
        parked_ns: waits.parked_ns,
        elapsed_ns,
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
    (outcome, stats, waits.spin_rounds)
}

fn panic_message(e: &(dyn Any + Send)) -> String {
    e.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| e.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// Waits for the token for step `s`; gives up if the run's stop point drops
/// to `s` or below meanwhile (the neighbour will not send it).
fn take_token(
    rx: &Receiver<Token>,
    stop: &Receiver<()>,
    s: u64,
    ledger: &StepLedger,
    waits: &mut Waits,
) -> Result<bool, String> {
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

/// Rows of the pieces a sweep of `depth` steps cuts its regions in. A deep
/// sweep's: about [`PIECE_BYTES`] of mass and owners, a power of two from
/// 2 to 64 rows. A one-step sweep's: the whole region (nothing follows
/// behind). Either way cut at the change log's band boundaries (plus one
/// on odd steps) when the run keeps one, so that each piece marks the
/// bands its rows span, as the old whole-band pieces did.
fn piece_rows(layer_len: usize, depth: u64, tracking: bool) -> usize {
    match (depth > 1, tracking) {
        (true, _) => {
            let fit = (PIECE_BYTES / (CELL_BYTES * layer_len.max(1))).clamp(2, 64);
            let rows = 1usize << fit.ilog2();
            if tracking { rows.min(BAND_ROWS) } else { rows }
        }
        (false, true) => BAND_ROWS,
        (false, false) => WHOLE,
    }
}

/// Worker `w`'s steps of the run, from `spec.start` to the ledger's stop
/// point, in sweeps (`net::sweep`) of up to `sweep_depth` steps; `at`
/// tracks the step it is at (for a failure's report).
fn run_worker(
    w: usize,
    spec: &RunSpec,
    ports: &Ports,
    hooks: Hooks,
    rng: &mut u64,
    at: &mut u64,
    waits: &mut Waits,
) -> Result<(), String> {
    let ll = spec.dims.layer_len();
    let depth = spec.depth;
    let rows_per_piece = piece_rows(ll, depth, spec.shared.changes().is_some());
    let up = sweeps_up(w, depth);
    let mut moves = Vec::new();
    let mut s = spec.start;
    loop {
        *at = s;
        let stop = spec.ledger.stop_at();
        if s >= stop {
            return Ok(());
        }
        let k = (stop - s).min(depth);
        moves.clear();
        sweep(&spec.split, w, s, k, up, rows_per_piece, &mut moves);
        let mut moved = [false; MAX_SWEEP_STEPS as usize];
        for mv in &moves {
            // A step at or past the stop point is given up (the lattice
            // turned stable before it, so whatever part of it ran changed
            // nothing; or the run failed). The earlier steps' moves are
            // still made: the neighbours may wait for their tokens, and
            // the stop point drops only to a step every worker finished.
            let t = mv.step();
            if t >= spec.ledger.stop_at() {
                continue;
            }
            *at = t;
            match mv {
                Move::Take { side, step } => {
                    if hooks.jitter {
                        jitter(rng);
                    }
                    let rx = match side {
                        Side::Below => &ports.from_below,
                        Side::Above => &ports.from_above,
                    };
                    // False: the stop point dropped to this step or below,
                    // and the rest of it is skipped as above.
                    take_token(rx, &ports.stop, *step, &spec.ledger, waits)?;
                }
                Move::Step { step, rows } => {
                    if hooks.fault == Some((w, *step)) {
                        panic!("injected fault in worker {w} at step {step}");
                    }
                    // The net gives these rows to this worker alone now
                    // (module docs of `net`); the claim checks it.
                    let claimed = spec.shared.rows(rows.clone());
                    let out = step_layers_tracked(
                        &spec.dims,
                        &spec.params,
                        *step,
                        claimed.mass,
                        claimed.owner,
                        rows.start,
                        spec.shared.activity(),
                    );
                    if out.moved {
                        moved[(step - s) as usize] = true;
                        if let Some(log) = spec.shared.changes() {
                            log.mark(rows.clone(), *step);
                        }
                    }
                }
                Move::Give { side, step } => {
                    let tx = match side {
                        Side::Below => &ports.to_below,
                        Side::Above => &ports.to_above,
                    };
                    tx.send(Token(*step)).map_err(|_| "neighbour worker gone".to_string())?;
                }
                Move::Finish { step } => {
                    if spec.detect_stability {
                        spec.ledger.report(*step, moved[(step - s) as usize]);
                    }
                    if hooks.jitter {
                        jitter(rng);
                    }
                }
            }
        }
        s += k;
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
