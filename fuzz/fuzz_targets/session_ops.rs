//! A session under arbitrary operations: a small lattice (2D or 3D), any
//! parameters, 1–4 worker threads, and a sequence of tool operations with
//! arbitrary — including absurd — coordinates and sizes, interleaved with
//! runs, on `clay_engine::Engine`. After every operation: mass changes by
//! exactly what deposit/carve report (and not at all otherwise), a refused
//! operation changes nothing, obstacle cells hold 0. At the end the
//! history replayed sequentially gives the engine's scene bit for bit, and
//! the scene written as `.npz` and read back (`scene_to_bytes`,
//! `from_bytes_limited`, `into_scene`) has the same lattice and the same
//! tools at the same positions.

#![no_main]

use arbitrary::Arbitrary;
use clay_core::lattice::FREE;
use clay_core::npz;
use clay_core::{AlphaQ16, Axis, Dims, Direction, Lattice, OpOutcome, Operation, Params, Rule, Scene, Shape, ToolId};
use clay_engine::{Engine, PoolConfig};
use libfuzzer_sys::fuzz_target;

/// The most steps one input runs.
const STEP_BUDGET: u64 = 600;

const EXTREMES: [i64; 10] =
    [i64::MIN, i64::MIN + 1, -(1 << 62), -(1 << 32), -1_000_000, 1_000_000, 1 << 32, 1 << 62, i64::MAX - 1, i64::MAX];

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Coord {
    Near(i8),
    Inside(u8),
    Edge(bool),
    Extreme(u8),
    Any(i64),
}

impl Coord {
    fn value(self, side: usize) -> i64 {
        match self {
            Coord::Near(v) => v as i64 % 24,
            Coord::Inside(v) => (v as usize % side) as i64,
            Coord::Edge(high) => {
                if high {
                    side as i64
                } else {
                    -1
                }
            }
            Coord::Extreme(i) => EXTREMES[i as usize % EXTREMES.len()],
            Coord::Any(v) => v,
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
struct Point([Coord; 3]);

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Extent {
    Small(u8),
    Absurd(u8),
}

impl Extent {
    fn size(self) -> u64 {
        const ABSURD: [u64; 10] =
            [0, u64::MAX, 1 << 63, i64::MAX as u64, 1 << 62, 1 << 40, 1 << 32, u32::MAX as u64, 1 << 26, 1 << 27];
        match self {
            Extent::Small(v) => v as u64 % 9,
            Extent::Absurd(i) => ABSURD[i as usize % ABSURD.len()],
        }
    }
    fn radius(self) -> u32 {
        const ABSURD: [u32; 4] = [u32::MAX, u32::MAX / 2, 1 << 20, 1 << 16];
        match self {
            Extent::Small(v) => v as u32 % 6,
            Extent::Absurd(i) => ABSURD[i as usize % ABSURD.len()],
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum ShapeIn {
    Box { min: Point, size: [Extent; 3] },
    Sphere { center: Point, radius: Extent },
    Cylinder { axis: u8, center: Point, radius: Extent, length: Extent },
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Id {
    Few(u8),
    Any(u8),
}

impl Id {
    fn id(self) -> ToolId {
        match self {
            Id::Few(v) => ToolId(v % 4),
            Id::Any(v) => ToolId(v),
        }
    }
}

#[derive(Arbitrary, Debug, Clone)]
enum Act {
    Place { tool: Id, shape: ShapeIn },
    Move { tool: Id, axis: u8, positive: bool },
    Stroke { tool: Id, path: Vec<Point> },
    Remove { tool: Id },
    Deposit { shape: ShapeIn, amount: u32, small: bool },
    Carve { shape: ShapeIn },
    Run { steps: u8 },
    RunUntilStable { cap: u8 },
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Threshold {
    Small(u8),
    Mid(u16),
    Any(u32),
}

#[derive(Arbitrary, Debug)]
struct Input {
    three_d: bool,
    sides: [u8; 3],
    cells: Vec<u8>,
    mass_shift: u8,
    rule: u8,
    threshold: Threshold,
    alpha: u16,
    seed: u64,
    threads: u8,
    acts: Vec<Act>,
}

fn point(p: Point, dims: &Dims) -> [i64; 3] {
    let s = dims.sides();
    let mut c = [p.0[0].value(s[0]), p.0[1].value(s[1]), p.0[2].value(s[2])];
    if dims.rank() == 2 && matches!(p.0[2], Coord::Near(_) | Coord::Inside(_)) {
        c[2] = 0; // mostly legal 2D points, sometimes not
    }
    c
}

fn shape(s: ShapeIn, dims: &Dims) -> Shape {
    match s {
        ShapeIn::Box { min, size } => {
            Shape::Box { min: point(min, dims), size: [size[0].size(), size[1].size(), size[2].size()] }
        }
        ShapeIn::Sphere { center, radius } => Shape::Sphere { center: point(center, dims), radius: radius.radius() },
        ShapeIn::Cylinder { axis, center, radius, length } => Shape::Cylinder {
            axis: Axis::from_index(axis as usize % 3).expect("axis < 3"),
            center: point(center, dims),
            radius: radius.radius(),
            length: length.size(),
        },
    }
}

fn lattice(input: &Input) -> Lattice {
    let s = |i: usize, max: u8| (input.sides[i] % max) as usize + 1;
    let dims = if input.three_d { Dims::new3(s(0, 7), s(1, 7), s(2, 8)) } else { Dims::new2(s(0, 16), s(1, 16)) }
        .expect("small sides");
    let shift = input.mass_shift % 24;
    let mut mass = vec![0u32; dims.len()];
    let mut walls = vec![0u8; dims.len()];
    for (i, &c) in input.cells.iter().take(dims.len()).enumerate() {
        if c % 23 == 22 {
            walls[i] = 1;
        } else {
            mass[i] = (c as u32) << shift;
        }
    }
    Lattice::from_parts(dims, mass.clone(), Some(walls.clone())).unwrap_or_else(|_| {
        // The total passed u32: the same cells, unshifted.
        let mass = mass.iter().map(|&m| m >> shift).collect();
        Lattice::from_parts(dims, mass, Some(walls)).expect("at most 255 a cell fits")
    })
}

fn total(l: &Lattice) -> u64 {
    l.mass().iter().map(|&m| m as u64).sum()
}

/// Names an act in a failure message (formatted only on failure).
struct What<'a>(usize, &'a Act);

impl std::fmt::Display for What<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "act {} {:?}", self.0, self.1)
    }
}

fn check_obstacles(l: &Lattice, after: &What) {
    for (i, (&m, &o)) in l.mass().iter().zip(l.owner()).enumerate() {
        assert!(o == FREE || m == 0, "after {after}: obstacle cell {:?} holds {m}", l.dims().coords(i));
    }
    assert!(total(l) <= u32::MAX as u64, "after {after}: total mass {}", total(l));
}

fuzz_target!(|input: Input| {
    let initial = lattice(&input);
    let dims = initial.dims();
    let threshold = match input.threshold {
        Threshold::Small(t) => t as u32,
        Threshold::Mid(t) => t as u32,
        Threshold::Any(t) => t,
    };
    let alpha = AlphaQ16::new((input.alpha as u32).clamp(1, 65535)).expect("alpha in 1..=65535");
    let rule = Rule::ALL[input.rule as usize % 4];
    let params = Params::new(rule, threshold).with_alpha(alpha).with_seed(input.seed);
    let threads = input.threads as usize % 4 + 1;
    let mut engine = Engine::new(Scene::new(initial), params, PoolConfig::new(threads)).expect("a pool of 1-4 workers");
    // Steps per input, all runs together: with more workers than free cores
    // a step is a few context switches, and a long run finds nothing more.
    let mut budget = STEP_BUDGET;
    let mut steps = |want: u64| {
        let n = want.min(budget);
        budget -= n;
        n
    };
    for (k, act) in input.acts.iter().take(32).enumerate() {
        let before = engine.scene().clone();
        let mass = total(before.lattice());
        let what = What(k, act);
        let op = match act {
            Act::Run { steps: n } => {
                engine.run(steps(*n as u64 % 33)).expect("run");
                assert_eq!(total(engine.lattice()), mass, "{what}: steps conserve mass");
                check_obstacles(engine.lattice(), &what);
                continue;
            }
            Act::RunUntilStable { cap } => {
                engine.run_until_stable(steps(*cap as u64)).expect("run until stable");
                assert_eq!(total(engine.lattice()), mass, "{what}: steps conserve mass");
                check_obstacles(engine.lattice(), &what);
                continue;
            }
            Act::Place { tool, shape: s } => Operation::Place { tool: tool.id(), shape: shape(*s, &dims) },
            Act::Move { tool, axis, positive } => Operation::Move {
                tool: tool.id(),
                direction: Direction { axis: Axis::from_index(*axis as usize % 3).expect("axis"), positive: *positive },
            },
            Act::Stroke { tool, path } => {
                Operation::Stroke { tool: tool.id(), path: path.iter().take(6).map(|&p| point(p, &dims)).collect() }
            }
            Act::Remove { tool } => Operation::Remove { tool: tool.id() },
            Act::Deposit { shape: s, amount, small } => {
                Operation::Deposit { shape: shape(*s, &dims), amount: if *small { amount % 300 } else { *amount } }
            }
            Act::Carve { shape: s } => Operation::Carve { shape: shape(*s, &dims) },
        };
        match engine.apply(op) {
            Ok(outcome) => {
                let after = total(engine.lattice());
                match outcome {
                    OpOutcome::Deposited { added } => assert_eq!(after, mass + added, "{what}: {outcome:?}"),
                    OpOutcome::Carved { removed } => assert_eq!(after + removed, mass, "{what}: {outcome:?}"),
                    _ => assert_eq!(after, mass, "{what}: {outcome:?} changed the mass"),
                }
            }
            Err(e) => {
                assert!(*engine.scene() == before, "{what}: refused ({e}) but the scene changed");
            }
        }
        check_obstacles(engine.lattice(), &what);
    }
    let (replayed, _) = engine.history().replay(engine.step_index()).expect("the history replays");
    assert!(replayed.lattice() == engine.lattice(), "replay differs from the engine's lattice");
    assert!(replayed == *engine.scene(), "replay differs from the engine's scene (tools)");

    // Exports keep the tools.
    let scene = engine.scene();
    let bytes = npz::scene_to_bytes(scene).expect("any scene can be written");
    let back = npz::from_bytes_limited(&bytes, dims.len())
        .expect("and read back")
        .into_scene()
        .unwrap_or_else(|e| panic!("an export restores ({e})"));
    assert!(back.lattice() == scene.lattice(), "the export's lattice differs");
    let tools = |s: &Scene| -> Vec<(ToolId, [i64; 3], Vec<usize>)> {
        s.tools().map(|(id, t)| (id, t.position(), moved(t.shape(), t.position()).cells_in(&dims).unwrap())).collect()
    };
    assert_eq!(tools(&back), tools(scene), "the export's tools differ");
});

/// `shape` with its anchor moved to `to`.
fn moved(shape: &Shape, to: [i64; 3]) -> Shape {
    match shape.clone() {
        Shape::Box { size, .. } => Shape::Box { min: to, size },
        Shape::Sphere { radius, .. } => Shape::Sphere { center: to, radius },
        Shape::Cylinder { axis, radius, length, .. } => Shape::Cylinder { axis, center: to, radius, length },
    }
}
