//! Soak: many random histories (small 2D/3D lattices, walls, every rule,
//! thresholds small and large, random and hostile operations, fixed runs
//! and runs to stability) driven on engines of 1 to 8 threads, each checked
//! bit for bit against a sequential driver and its own history's replay,
//! and for SPEC §5 conservation after every operation and run.
//!
//! `CLAY_SOAK_HISTORIES` sets how many histories (default 200);
//! `CLAY_SOAK_SEED` the first history's seed (history `i` uses seed + i). A
//! failure names the seed and thread count that reproduce it:
//!
//! ```text
//! CLAY_SOAK_SEED=<seed> CLAY_SOAK_HISTORIES=1 cargo test --release -p clay-engine --test engine soak
//! ```
//!
//! Also here: a bounded history (limit 8) behind 1000 accepted operations
//! still replays the live lattice and still recovers it.

use clay_core::rule::{AlphaQ16, Params, Rule, splitmix64};
use clay_core::tool::{Axis, Direction, OpOutcome, Operation, Shape, ToolId};
use clay_core::{Dims, Lattice, Scene, Stabilization, step};
use clay_engine::{Engine, EngineError, PoolConfig};

use crate::fixed;

/// A small deterministic generator (splitmix64 over a counter).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(1);
        splitmix64(self.0)
    }
    /// Uniform enough in `lo..=hi` for tests.
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn chance(&mut self, one_in: u64) -> bool {
        self.below(one_in) == 0
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
}

fn env_u64(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => v.trim().parse().unwrap_or_else(|_| panic!("{name}={v:?} is not a number")),
        Err(_) => default,
    }
}

fn random_dims(rng: &mut Rng) -> Dims {
    if rng.chance(3) {
        Dims::new3(rng.range(1, 8) as usize, rng.range(1, 8) as usize, rng.range(1, 20) as usize).unwrap()
    } else {
        Dims::new2(rng.range(1, 24) as usize, rng.range(1, 40) as usize).unwrap()
    }
}

/// Thresholds around the rules' interesting places: small ones, the 2^20
/// boundary where the kernels change paths, and huge ones.
fn random_threshold(rng: &mut Rng) -> u32 {
    match rng.below(6) {
        0..=2 => rng.range(0, 150) as u32,
        3 => rng.pick(&[(1 << 20) - 1, 1 << 20, (1 << 20) + 1]),
        4 => rng.range(1 << 16, 1 << 26) as u32,
        _ => rng.pick(&[1 << 30, (1 << 31) - 1, 1 << 31]),
    }
}

fn random_params(rng: &mut Rng) -> Params {
    let rule = Rule::from_number(rng.below(4) as u32).unwrap();
    let alpha = AlphaQ16::new(rng.range(1, 65535) as u32).unwrap();
    Params::new(rule, random_threshold(rng)).with_alpha(alpha).with_seed(rng.next())
}

/// Masses around the threshold (a quarter of the cells over it), some
/// walls; the total stays below `u32::MAX` by a margin that deposits use.
fn random_lattice(rng: &mut Rng, dims: Dims, t: u32) -> Lattice {
    let walls = rng.chance(2);
    let mut left = u64::from(u32::MAX) - (1 << 26);
    let mut mass = vec![0u32; dims.len()];
    let mut wall = vec![0u8; dims.len()];
    for i in 0..dims.len() {
        if walls && rng.chance(9) {
            wall[i] = 1;
            continue;
        }
        let t = u64::from(t);
        let m = if rng.chance(4) { t + 1 + rng.below(t + 1) } else { rng.below(t + 1) };
        let m = m.min(left);
        left -= m;
        mass[i] = m as u32;
    }
    Lattice::from_parts(dims, mass, Some(wall)).unwrap()
}

fn random_point(rng: &mut Rng, dims: &Dims) -> [i64; 3] {
    let s = dims.sides();
    let mut p = [0i64; 3];
    for a in 0..dims.rank() {
        p[a] = rng.range(-2, s[a] as i64 + 1);
    }
    p
}

fn random_shape(rng: &mut Rng, dims: &Dims) -> Shape {
    let center = random_point(rng, dims);
    match rng.below(if dims.rank() == 3 { 3 } else { 2 }) {
        0 => Shape::Box { min: center, size: [rng.range(1, 5) as u64, rng.range(1, 4) as u64, rng.range(1, 3) as u64] },
        1 => Shape::Sphere { center, radius: rng.range(0, 3) as u32 },
        _ => Shape::Cylinder {
            axis: Axis::from_index(rng.below(3) as usize).unwrap(),
            center,
            radius: rng.range(0, 2) as u32,
            length: rng.range(1, 5) as u64,
        },
    }
}

/// Operations a hostile client might send: extreme points, sides, radii
/// and lengths, strokes across the i64 range.
fn hostile_op(rng: &mut Rng, dims: &Dims) -> Operation {
    let tool = ToolId(rng.below(3) as u8);
    let far = |rng: &mut Rng| rng.pick(&[i64::MIN, i64::MAX, i64::MIN + 1, i64::MAX - 1, -(1 << 40), 1 << 40]);
    match rng.below(7) {
        0 => {
            let z = if dims.rank() == 3 { far(rng) } else { 0 };
            Operation::Stroke { tool, path: vec![random_point(rng, dims), [far(rng), far(rng), z]] }
        }
        1 => Operation::Place { tool, shape: Shape::Box { min: [far(rng), 0, 0], size: [u64::MAX; 3] } },
        2 => Operation::Deposit {
            shape: Shape::Box { min: [-(1 << 39), -(1 << 39), -(1 << 39)], size: [1 << 40; 3] },
            amount: rng.pick(&[0, 1, 1000, u32::MAX]),
        },
        3 => Operation::Carve { shape: Shape::Sphere { center: random_point(rng, dims), radius: 1 << 30 } },
        4 => Operation::Place { tool, shape: Shape::Sphere { center: [far(rng), 1, 0], radius: u32::MAX } },
        5 => Operation::Place {
            tool,
            shape: Shape::Cylinder { axis: Axis::Z, center: [0, 0, far(rng)], radius: 1, length: u64::MAX },
        },
        _ => Operation::Deposit { shape: Shape::Sphere { center: [1, 1, 0], radius: u32::MAX }, amount: 1 },
    }
}

fn random_op(rng: &mut Rng, dims: &Dims) -> Operation {
    if rng.chance(8) {
        return hostile_op(rng, dims);
    }
    let tool = ToolId(rng.below(3) as u8);
    match rng.below(9) {
        0 | 1 => Operation::Place { tool, shape: random_shape(rng, dims) },
        2 | 3 => Operation::Move {
            tool,
            direction: Direction {
                axis: Axis::from_index(rng.below(dims.rank() as u64) as usize).unwrap(),
                positive: rng.chance(2),
            },
        },
        4 => {
            let len = rng.range(1, 3) as usize;
            Operation::Stroke { tool, path: (0..len).map(|_| random_point(rng, dims)).collect() }
        }
        5 => Operation::Remove { tool },
        6 | 7 => Operation::Deposit { shape: random_shape(rng, dims), amount: rng.range(0, 300) as u32 },
        _ => Operation::Carve { shape: random_shape(rng, dims) },
    }
}

/// One step of a script: an operation, then a fixed run or a run to
/// stability.
#[derive(Clone, Debug)]
struct Cmd {
    op: Operation,
    steps: u64,
    to_stability: bool,
}

/// Mostly short runs, now and then a long one: a step on 8 threads costs
/// token handoffs, and the soak's worth is in the number of histories.
fn random_script(rng: &mut Rng, dims: &Dims) -> Vec<Cmd> {
    (0..rng.range(1, 10))
        .map(|_| {
            let to_stability = rng.chance(2);
            let steps = match rng.below(20) {
                0 => rng.range(25, 200),
                1..=6 => rng.range(5, 24),
                _ => rng.range(0, if to_stability { 8 } else { 4 }),
            } as u64;
            Cmd { op: random_op(rng, dims), steps, to_stability }
        })
        .collect()
}

/// SPEC §5.1–2: the total changed by exactly what the operation reports,
/// and obstacle cells hold 0.
fn check_conservation(lattice: &Lattice, total_before: u32, outcome: Option<&OpOutcome>) -> Result<(), String> {
    let want = match outcome {
        Some(OpOutcome::Deposited { added }) => u64::from(total_before) + added,
        Some(OpOutcome::Carved { removed }) => u64::from(total_before) - removed,
        _ => u64::from(total_before),
    };
    if u64::from(lattice.total_mass()) != want {
        return Err(format!("total mass {} where {want} was due ({outcome:?})", lattice.total_mass()));
    }
    if let Some(i) = (0..lattice.mass().len()).find(|&i| lattice.is_obstacle(i) && lattice.mass()[i] != 0) {
        return Err(format!("obstacle cell {i} holds {}", lattice.mass()[i]));
    }
    Ok(())
}

/// What a sequential driver sees after each command: the scene and the
/// step counter.
struct Trace {
    states: Vec<(Scene, u64)>,
    accepted: Vec<bool>,
    runs: Vec<Option<Stabilization>>,
}

/// Runs `script` on the sequential core: the bits every engine must match.
/// Stability is tracked as the engine does: a run to stability ended
/// stable, and nothing was written or stepped since.
fn sequential(scene: &Scene, p: &Params, script: &[Cmd]) -> Result<Trace, String> {
    let mut scene = scene.clone();
    let mut s = 0u64;
    let mut trace = Trace { states: Vec::new(), accepted: Vec::new(), runs: Vec::new() };
    let mut stable = false;
    for cmd in script {
        let total = scene.lattice().total_mass();
        let before = scene.clone();
        scene.take_touched();
        let outcome = scene.apply(&cmd.op);
        if scene.take_touched().is_some() {
            stable = false;
        }
        match &outcome {
            Ok(o) => check_conservation(scene.lattice(), total, Some(o))?,
            Err(_) if scene != before => return Err(format!("refused {:?} changed the scene", cmd.op)),
            Err(_) => {}
        }
        trace.accepted.push(outcome.is_ok());
        if cmd.to_stability {
            let run = if stable {
                Stabilization { steps: 0, stable: true }
            } else {
                step::stabilize(scene.lattice_mut(), p, s, cmd.steps)
            };
            stable = run.stable;
            s += run.steps;
            trace.runs.push(Some(run));
        } else {
            step::run(scene.lattice_mut(), p, s, cmd.steps);
            s += cmd.steps;
            if cmd.steps > 0 {
                stable = false;
            }
            trace.runs.push(None);
        }
        check_conservation(scene.lattice(), scene.lattice().total_mass(), None)?;
        trace.states.push((scene.clone(), s));
    }
    Ok(trace)
}

/// Runs `script` on an engine of `threads` threads (with a history limit
/// if given) and compares it with the sequential trace after every command.
fn on_engine(
    scene: &Scene,
    p: &Params,
    script: &[Cmd],
    threads: usize,
    limit: Option<usize>,
    want: &Trace,
) -> Result<(), String> {
    let mut engine = Engine::new(scene.clone(), *p, fixed(threads)).map_err(|e| e.to_string())?;
    if let Some(limit) = limit {
        engine.set_history_limit(limit);
    }
    for (k, cmd) in script.iter().enumerate() {
        let total = engine.lattice().total_mass();
        let before = engine.scene().clone();
        let outcome = engine.apply(cmd.op.clone());
        if outcome.is_ok() != want.accepted[k] {
            return Err(format!("command {k}: {:?} accepted {} by the engine", cmd.op, outcome.is_ok()));
        }
        match &outcome {
            Ok(o) => check_conservation(engine.lattice(), total, Some(o))?,
            Err(EngineError::Clay(_)) if engine.scene() == &before => {}
            Err(e) => return Err(format!("command {k}: refused ({e}) and changed the scene, or not a refusal")),
        }
        if cmd.to_stability {
            let run = engine.run_until_stable(cmd.steps).map_err(|e| e.to_string())?;
            if Some(run) != want.runs[k] {
                return Err(format!("command {k}: run {run:?}, sequential {:?}", want.runs[k]));
            }
        } else {
            engine.run(cmd.steps).map_err(|e| e.to_string())?;
        }
        let (scene, s) = &want.states[k];
        if engine.step_index() != *s {
            return Err(format!("command {k}: at step {}, sequential at {s}", engine.step_index()));
        }
        if engine.scene() != scene {
            return Err(format!("command {k}: the engine's scene differs from the sequential one"));
        }
        check_conservation(engine.lattice(), engine.lattice().total_mass(), None)?;
        if let Some(limit) = limit
            && engine.history().len() > limit
        {
            return Err(format!("command {k}: {} entries kept over a limit of {limit}", engine.history().len()));
        }
    }
    let (replayed, _) = engine.history().replay(engine.step_index()).map_err(|e| e.to_string())?;
    if replayed != *engine.scene() {
        return Err("the history's replay differs from the live scene".into());
    }
    Ok(())
}

/// What the soak exercised, to show it is not vacuous.
#[derive(Default)]
struct Tally {
    commands: u64,
    accepted: u64,
    steps: u64,
}

/// One soak history: everything derived from `seed`, run on 1..=8 threads.
fn soak_history(seed: u64, tally: &mut Tally) -> Result<(), String> {
    let mut rng = Rng(seed);
    let dims = random_dims(&mut rng);
    let p = random_params(&mut rng);
    let scene = Scene::new(random_lattice(&mut rng, dims, p.threshold));
    let script = random_script(&mut rng, &dims);
    let want = sequential(&scene, &p, &script).map_err(|e| format!("sequential: {e}"))?;
    tally.commands += script.len() as u64;
    tally.accepted += want.accepted.iter().filter(|&&a| a).count() as u64;
    tally.steps += want.states.last().map_or(0, |(_, s)| *s);
    for threads in 1..=8 {
        // Every other engine keeps a short history, so folding is soaked too.
        let limit = (threads % 2 == 0).then(|| rng.range(0, 6) as usize);
        on_engine(&scene, &p, &script, threads, limit, &want)
            .map_err(|e| format!("{threads} threads, history limit {limit:?}, {dims} lattice, {p:?}: {e}"))?;
    }
    Ok(())
}

#[test]
fn soak_random_histories_on_1_to_8_threads() {
    let histories = env_u64("CLAY_SOAK_HISTORIES", 200);
    let first = env_u64("CLAY_SOAK_SEED", 0x5eed_c1a7);
    let started = std::time::Instant::now();
    let mut tally = Tally::default();
    for i in 0..histories {
        let seed = first.wrapping_add(i);
        if let Err(e) = soak_history(seed, &mut tally) {
            panic!(
                "soak history {i} failed: {e}\n  reproduce with \
                 CLAY_SOAK_SEED={seed} CLAY_SOAK_HISTORIES=1 cargo test --release -p clay-engine --test engine soak"
            );
        }
    }
    eprintln!(
        "soak: {histories} histories × 1..=8 threads from seed {first} passed in {:.1?}: \
         {} commands ({} accepted), {} steps per thread count",
        started.elapsed(),
        tally.commands,
        tally.accepted,
        tally.steps
    );
}

/// A scene for the bounded-history test: clay on the floor, two tools.
fn press_scene() -> Scene {
    let dims = Dims::new2(24, 32).unwrap();
    let mut lattice = Lattice::new(dims);
    for y in 0..8 {
        for x in 4..20 {
            lattice.set_mass([x, y, 0], 40 + (x * 7 + y) as u32 % 50).unwrap();
        }
    }
    Scene::new(lattice)
}

#[test]
fn a_bounded_history_replays_and_recovers_the_live_lattice_after_1000_operations() {
    const LIMIT: usize = 8;
    const FAULT_STEP: u64 = 20_000;
    let p = Params::new(Rule::Bingham, 100).with_seed(11);
    // Worker 3 fails at FAULT_STEP: past the scripted runs (kept below it),
    // reached on purpose at the end.
    let mut config = PoolConfig::new(4);
    config.fault = Some((3, FAULT_STEP));
    let mut engine = Engine::new(press_scene(), p, config).unwrap();
    engine.set_history_limit(LIMIT);
    let dims = engine.lattice().dims();
    let mut rng = Rng(7);
    let mut accepted = 0u64;
    let mut tried = 0;
    while accepted < 1000 {
        tried += 1;
        assert!(tried < 100_000, "too few operations accepted");
        let took = engine.apply(random_op(&mut rng, &dims)).is_ok();
        if took {
            accepted += 1;
            assert!(engine.history().len() <= LIMIT, "{} entries", engine.history().len());
            assert_eq!(engine.history().recorded(), accepted);
        }
        let room = engine.step_index() + 100 < FAULT_STEP;
        if room && rng.chance(3) {
            engine.run(rng.range(0, 6) as u64).unwrap();
        } else if room && rng.chance(4) {
            engine.run_until_stable(rng.range(0, 60) as u64).unwrap();
        }
        if took && accepted.is_multiple_of(97) {
            let (replayed, _) = engine.history().replay(engine.step_index()).unwrap();
            assert_eq!(replayed.lattice(), engine.lattice(), "after {accepted} operations");
        }
    }
    let history = engine.history();
    assert!(history.folded() >= 1000 - LIMIT as u64, "{} folded", history.folded());
    assert!(history.base_step() <= engine.step_index());
    let (replayed, _) = history.replay(engine.step_index()).unwrap();
    assert_eq!(&replayed, engine.scene(), "the replay from the folded base is the live scene");
    assert!(history.base_step() == 0 || history.replay(history.base_step() - 1).is_err(), "before the base");

    // A failure after folding: recovery replays from the base.
    let at = engine.step_index();
    let want = engine.scene().clone();
    let err = engine.run(FAULT_STEP - at + 10).unwrap_err();
    assert!(matches!(err, EngineError::WorkerPanicked { worker: 3, step: FAULT_STEP, .. }), "{err}");
    engine.recover().unwrap();
    assert_eq!(engine.step_index(), at);
    assert_eq!(engine.scene(), &want, "recovered to the last consistent boundary");
    // Two threads: worker 3 (and its fault) is gone; the session goes on.
    engine.set_threads(2).unwrap();
    let mut seq = want;
    for _ in 0..50 {
        let op = random_op(&mut rng, &dims);
        assert_eq!(engine.apply(op.clone()).is_ok(), seq.apply(&op).is_ok());
        engine.run(3).unwrap();
        step::run(seq.lattice_mut(), &p, engine.step_index() - 3, 3);
        assert_eq!(engine.scene(), &seq);
        assert!(engine.history().len() <= LIMIT);
    }
    let (replayed, _) = engine.history().replay(engine.step_index()).unwrap();
    assert_eq!(&replayed, engine.scene());
}
