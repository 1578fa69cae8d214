//! Tools (SPEC §4): placing, pushing, refusing, strokes, deposit and carve.

use clay_core::lattice::{Dims, Lattice};
use clay_core::tool::{Axis, Direction, OpOutcome, Operation, Scene, Shape, ToolId, rasterize};
use proptest::prelude::*;

use crate::lattice;

const DOWN: Direction = Direction::DOWN_2D;

fn bx(min: [i64; 3], size: [u64; 3]) -> Shape {
    Shape::Box { min, size }
}

fn column(mass: &[u32]) -> Scene {
    Scene::new(lattice(&[1, mass.len()], mass, None))
}

#[test]
fn a_plate_pushes_the_clay_ahead_of_it() {
    // A 1×6 column: clay 50 at y = 0..3, the plate at y = 4.
    let mut scene = column(&[50, 50, 50, 50, 0, 0]);
    assert!(scene.place(ToolId(0), bx([0, 3, 0], [1, 1, 1])).is_err(), "cannot place on clay");
    scene.place(ToolId(0), bx([0, 4, 0], [1, 2, 1])).unwrap();
    scene.unit_move(ToolId(0), DOWN).unwrap();
    assert_eq!(scene.lattice().mass(), &[50, 50, 100, 0, 0, 0]);
    assert_eq!(scene.lattice().obstacle_flags(), vec![0, 0, 0, 1, 1, 0]);
    scene.unit_move(ToolId(0), DOWN).unwrap();
    assert_eq!(scene.lattice().mass(), &[50, 150, 0, 0, 0, 0]);
    scene.unit_move(ToolId(0), DOWN).unwrap();
    assert_eq!(scene.lattice().mass(), &[200, 0, 0, 0, 0, 0]);
    // Next the clay at y = 0 would leave the lattice: refused, nothing changes.
    let before = scene.clone();
    assert!(scene.unit_move(ToolId(0), DOWN).is_err());
    assert_eq!(scene, before);
}

#[test]
fn walls_and_other_tools_block() {
    let walls = [1u8, 0, 0, 0, 0, 0];
    let mut scene = Scene::new(lattice(&[1, 6], &[0, 30, 0, 0, 0, 0], Some(&walls)));
    scene.place(ToolId(0), bx([0, 2, 0], [1, 1, 1])).unwrap();
    let before = scene.clone();
    let err = scene.unit_move(ToolId(0), DOWN).unwrap_err().to_string();
    assert!(err.contains("static obstacle"), "{err}");
    assert_eq!(scene, before);
    scene.place(ToolId(1), bx([0, 4, 0], [1, 1, 1])).unwrap();
    scene.unit_move(ToolId(1), DOWN).unwrap();
    let err = scene.unit_move(ToolId(1), DOWN).unwrap_err().to_string();
    assert!(err.contains("belongs to tool 0"), "{err}");
    assert!(scene.place(ToolId(2), bx([0, 3, 0], [1, 1, 1])).unwrap_err().to_string().contains("tool 1"));
    assert!(scene.place(ToolId(2), bx([0, 0, 0], [1, 1, 1])).unwrap_err().to_string().contains("static"));
    assert!(scene.place(ToolId(2), bx([5, 5, 0], [1, 1, 1])).unwrap_err().to_string().contains("no cell"));
    assert!(scene.place(ToolId(0), bx([0, 5, 0], [1, 1, 1])).unwrap_err().to_string().contains("already"));
}

#[test]
fn a_tool_may_leave_the_lattice_in_part_but_not_wholly() {
    let mut scene = column(&[0, 0, 0]);
    scene.place(ToolId(0), bx([0, 1, 0], [1, 2, 1])).unwrap();
    scene.unit_move(ToolId(0), Direction { axis: Axis::Y, positive: true }).unwrap();
    assert_eq!(scene.lattice().obstacle_flags(), vec![0, 0, 1]);
    assert!(scene.unit_move(ToolId(0), Direction { axis: Axis::Y, positive: true }).is_err());
    // The shape keeps its extent: coming back covers both cells again.
    scene.unit_move(ToolId(0), DOWN).unwrap();
    assert_eq!(scene.lattice().obstacle_flags(), vec![0, 1, 1]);
}

#[test]
fn rasterize_orders_unit_moves_by_time_with_ties_in_axis_order() {
    let x = |p| Direction { axis: Axis::X, positive: p };
    let y = |p| Direction { axis: Axis::Y, positive: p };
    let z = |p| Direction { axis: Axis::Z, positive: p };
    // x at 1/4, 3/4; y at 1/2.
    assert_eq!(rasterize([2, 1, 0]), vec![x(true), y(true), x(true)]);
    // Ties at 1/2: x, then y, then z.
    assert_eq!(rasterize([-1, 1, -1]), vec![x(false), y(true), z(false)]);
    // x at 1/6, 1/2, 5/6; y at 1/4, 3/4: x y x y x, the tie at 1/2 is x's alone.
    assert_eq!(rasterize([3, -2, 0]), vec![x(true), y(false), x(true), y(false), x(true)]);
    assert!(rasterize([0, 0, 0]).is_empty());
}

#[test]
fn a_stroke_stops_at_the_first_refused_move() {
    let mut scene = Scene::new(Lattice::new(Dims::new2(5, 5).unwrap()));
    scene.place(ToolId(0), Shape::Sphere { center: [2, 2, 0], radius: 0 }).unwrap();
    let out = scene.stroke(ToolId(0), &[[4, 2, 0], [4, 9, 0]]).unwrap();
    match out {
        OpOutcome::Moved { unit_moves, refused } => {
            assert_eq!(unit_moves, 4); // 2 along x, then y 2→4; y = 5 is outside
            assert!(refused.unwrap().contains("out of the lattice"));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(scene.tool(ToolId(0)).unwrap().position(), [4, 4, 0]);
}

#[test]
fn shapes_cover_cells_whose_centres_lie_inside() {
    let disk = Shape::Sphere { center: [0, 0, 0], radius: 1 }.cells(2).unwrap();
    assert_eq!(disk.len(), 5);
    let ball = Shape::Sphere { center: [0, 0, 0], radius: 1 }.cells(3).unwrap();
    assert_eq!(ball.len(), 7);
    let cyl = Shape::Cylinder { axis: Axis::Z, center: [0, 0, 0], radius: 1, length: 3 }.cells(3).unwrap();
    assert_eq!(cyl.len(), 15);
    assert!(cyl.iter().all(|c| (0..3).contains(&c[2])));
    assert!(Shape::Cylinder { axis: Axis::X, center: [0, 0, 0], radius: 1, length: 3 }.cells(2).is_err());
    assert!(bx([0, 0, 0], [0, 1, 1]).cells(3).is_err());
}

#[test]
fn deposit_and_carve_report_exactly_what_they_change() {
    let mut scene = Scene::new(lattice(&[3, 1], &[5, 0, 0], Some(&[0, 1, 0])));
    assert_eq!(scene.deposit(&bx([0, 0, 0], [3, 1, 1]), 10).unwrap(), OpOutcome::Deposited { added: 20 });
    assert_eq!(scene.lattice().mass(), &[15, 0, 10]);
    assert_eq!(scene.carve(&bx([0, 0, 0], [1, 1, 1])).unwrap(), OpOutcome::Carved { removed: 15 });
    assert_eq!(scene.lattice().total_mass(), 10);
    let before = scene.clone();
    assert!(scene.deposit(&bx([0, 0, 0], [3, 1, 1]), u32::MAX / 2).is_err());
    assert_eq!(scene, before);
}

#[test]
fn removing_a_tool_frees_its_cells() {
    let mut scene = column(&[0, 0]);
    scene.place(ToolId(3), bx([0, 0, 0], [1, 2, 1])).unwrap();
    assert_eq!(scene.apply(&Operation::Remove { tool: ToolId(3) }).unwrap(), OpOutcome::Removed);
    assert_eq!(scene.lattice().obstacle_flags(), vec![0, 0]);
    assert!(scene.apply(&Operation::Remove { tool: ToolId(3) }).is_err());
}

fn arb_op(rank: usize) -> impl Strategy<Value = Operation> {
    let point =
        move || (-2i64..8, -2i64..8, if rank == 3 { -2i64..8 } else { 0i64..1 }).prop_map(|(x, y, z)| [x, y, z]);
    let shape = move || {
        prop_oneof![
            (point(), (1u64..4, 1u64..4, 1u64..4)).prop_map(|(min, (a, b, c))| Shape::Box { min, size: [a, b, c] }),
            (point(), 0u32..3).prop_map(|(center, radius)| Shape::Sphere { center, radius }),
        ]
    };
    let tool = || (0u8..3).prop_map(ToolId);
    let axes: usize = if rank == 3 { 3 } else { 2 };
    prop_oneof![
        1 => (tool(), shape()).prop_map(|(tool, shape)| Operation::Place { tool, shape }),
        3 => (tool(), 0..axes, any::<bool>()).prop_map(|(tool, a, positive)| Operation::Move {
            tool,
            direction: Direction { axis: Axis::from_index(a).unwrap(), positive }
        }),
        1 => (tool(), prop::collection::vec(point(), 1..3)).prop_map(|(tool, path)| Operation::Stroke { tool, path }),
        1 => tool().prop_map(|tool| Operation::Remove { tool }),
        1 => (shape(), 0u32..300).prop_map(|(shape, amount)| Operation::Deposit { shape, amount }),
        1 => shape().prop_map(|shape| Operation::Carve { shape }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// SPEC §5: refused operations change nothing; pushes conserve mass;
    /// deposit and carve change it by what they report; obstacles stay empty.
    #[test]
    fn operations_keep_the_invariants(
        ops in prop::collection::vec(arb_op(3), 1..40),
        (lattice, _) in crate::props::arb_lattice(),
    ) {
        let mut scene = Scene::new(lattice);
        for op in ops {
            let before = scene.clone();
            let total = scene.lattice().total_mass() as i64;
            match scene.apply(&op) {
                Err(_) => prop_assert_eq!(&scene, &before),
                Ok(OpOutcome::Deposited { added }) => prop_assert_eq!(scene.lattice().total_mass() as i64, total + added as i64),
                Ok(OpOutcome::Carved { removed }) => prop_assert_eq!(scene.lattice().total_mass() as i64, total - removed as i64),
                Ok(_) => prop_assert_eq!(scene.lattice().total_mass() as i64, total),
            }
            let l = scene.lattice();
            for i in 0..l.mass().len() {
                if l.is_obstacle(i) {
                    prop_assert_eq!(l.mass()[i], 0);
                }
            }
        }
    }
}

#[test]
fn operations_report_the_span_they_wrote() {
    let mut scene = Scene::new(Lattice::new(Dims::new2(8, 8).unwrap()));
    assert_eq!(scene.take_touched(), None);
    scene.deposit(&bx([2, 3, 0], [2, 2, 1]), 5).unwrap();
    let d = scene.lattice().dims();
    assert_eq!(scene.take_touched(), Some((d.index([2, 3, 0]), d.index([3, 4, 0]))));
    assert_eq!(scene.take_touched(), None, "taking forgets");
    // A refused operation writes nothing.
    assert!(scene.place(ToolId(0), bx([2, 3, 0], [1, 1, 1])).is_err());
    assert_eq!(scene.take_touched(), None);
    // A push writes the tool's old and new cells and the pushed clay's target.
    scene.place(ToolId(0), bx([2, 5, 0], [2, 1, 1])).unwrap();
    scene.take_touched();
    scene.unit_move(ToolId(0), DOWN).unwrap();
    let (lo, hi) = scene.take_touched().unwrap();
    assert!(lo <= d.index([2, 3, 0]) && hi >= d.index([3, 5, 0]), "{lo}..={hi}");
}

/// Hostile operations: each is refused (an error, or a stroke stopped before
/// its first move) with a reason naming what is wrong, and changes nothing.
/// None may panic, wrap, or run long: the reach and coordinate checks come
/// before any cell is listed or any move is made.
#[test]
fn hostile_operations_are_refused_with_a_reason_and_change_nothing() {
    const MIN: i64 = i64::MIN;
    const MAX: i64 = i64::MAX;
    let sphere = |center: [i64; 3], radius: u32| Shape::Sphere { center, radius };
    let cylinder =
        |axis: Axis, center: [i64; 3], radius: u32, length: u64| Shape::Cylinder { axis, center, radius, length };
    let place = |tool: u8, shape: Shape| Operation::Place { tool: ToolId(tool), shape };
    let stroke = |tool: u8, path: &[[i64; 3]]| Operation::Stroke { tool: ToolId(tool), path: path.to_vec() };
    let step = |tool: u8, axis: Axis, positive: bool| Operation::Move {
        tool: ToolId(tool),
        direction: Direction { axis, positive },
    };

    // 64²: clay in the lower rows; tool 0 a plate; tools 1 and 2 rows as
    // wide as i64, one touching i64::MAX, one touching i64::MIN.
    let flat = {
        let mut scene = Scene::new(Lattice::new(Dims::new2(64, 64).unwrap()));
        scene.deposit(&bx([8, 0, 0], [40, 30, 1]), 50).unwrap();
        scene.place(ToolId(0), bx([4, 40, 0], [48, 2, 1])).unwrap();
        scene.place(ToolId(1), bx([MIN + 1, 63, 0], [u64::MAX, 1, 1])).unwrap();
        scene.place(ToolId(2), bx([MIN, 62, 0], [u64::MAX, 1, 1])).unwrap();
        scene
    };
    let solid = {
        let mut scene = Scene::new(Lattice::new(Dims::new3(16, 16, 16).unwrap()));
        scene.deposit(&bx([0, 0, 0], [16, 16, 4]), 7).unwrap();
        scene.place(ToolId(0), cylinder(Axis::Z, [8, 8, 10], 3, 2)).unwrap();
        scene
    };
    let reach = 4 * (64 + 64 + 1);
    let cases: Vec<(&str, &Scene, Operation, &str)> = vec![
        ("stroke to (MIN, MIN)", &flat, stroke(0, &[[MIN, MIN, 0]]), "path"),
        ("stroke to (MAX, MAX)", &flat, stroke(0, &[[MAX, MAX, 0]]), "path"),
        ("stroke via MIN and back", &flat, stroke(0, &[[5, 40, 0], [MIN, 40, 0], [4, 40, 0]]), "path"),
        ("stroke one cell past the reach", &flat, stroke(0, &[[4 + reach + 1, 40, 0]]), "more than 516"),
        ("stroke in z on a 2D lattice", &flat, stroke(0, &[[4, 40, MAX]]), "z ≠ 0"),
        ("3D stroke to (MIN, MAX, MIN)", &solid, stroke(0, &[[MIN, MAX, MIN]]), "path"),
        ("box of u64::MAX sides", &flat, place(3, bx([0, 0, 0], [u64::MAX, u64::MAX, 1])), "shape.size"),
        ("box past i64::MAX", &flat, place(3, bx([MAX, 0, 0], [2, 1, 1])), "outside the i64"),
        ("box of u64::MAX sides, 3D", &solid, place(1, bx([MIN, MIN, 0], [u64::MAX; 3])), "shape.size"),
        (
            "deposit box of u64::MAX sides",
            &flat,
            Operation::Deposit { shape: bx([1, 1, 0], [u64::MAX, 2, 1]), amount: 1 },
            "shape.size",
        ),
        (
            "carve box of u64::MAX sides",
            &solid,
            Operation::Carve { shape: bx([0, 0, 0], [1, 1, u64::MAX]) },
            "shape.size",
        ),
        ("empty box", &flat, place(3, bx([0, 0, 0], [0, 1, 1])), "at least 1"),
        ("sphere at i64::MAX", &flat, place(3, sphere([MAX, 0, 0], 1)), "shape.radius"),
        ("sphere of u32::MAX radius at MIN", &flat, place(3, sphere([MIN, 5, 0], u32::MAX)), "shape.radius"),
        ("sphere of u32::MAX radius on clay", &flat, place(3, sphere([32, 32, 0], u32::MAX)), "holds clay"),
        (
            "deposit sphere of u32::MAX radius",
            &flat,
            Operation::Deposit { shape: sphere([0, 0, 0], u32::MAX), amount: u32::MAX },
            "exceeds",
        ),
        ("cylinder of u64::MAX length", &solid, place(1, cylinder(Axis::Z, [0, 0, 0], 1, u64::MAX)), "shape.length"),
        (
            "cylinder of u64::MAX length at -1",
            &solid,
            place(1, cylinder(Axis::X, [-1, 0, 0], 1, u64::MAX)),
            "shape.length",
        ),
        (
            "cylinder of u32::MAX radius at MAX",
            &solid,
            place(1, cylinder(Axis::Y, [0, 0, MAX], u32::MAX, 1)),
            "shape.radius",
        ),
        ("cylinder in 2D", &flat, place(3, cylinder(Axis::X, [0, 0, 0], 1, 1)), "3D"),
        ("empty cylinder", &solid, place(1, cylinder(Axis::X, [0, 0, 0], 1, 0)), "at least 1"),
        ("move past i64::MAX", &flat, step(1, Axis::X, true), "i64 coordinate range"),
        ("move past i64::MIN", &flat, step(2, Axis::X, false), "i64 coordinate range"),
        ("stroke past i64::MAX", &flat, stroke(1, &[[MIN + 3, 63, 0]]), "i64 coordinate range"),
        ("z move on a 2D lattice", &flat, step(0, Axis::Z, true), "no z axis"),
        ("tool id past the limit", &flat, place(u8::MAX, bx([0, 50, 0], [1, 1, 1])), "past the limit"),
    ];
    for (name, scene, op, needle) in cases {
        let mut scene = scene.clone();
        scene.take_touched();
        let before = scene.clone();
        let reason = match scene.apply(&op) {
            Err(e) => e.to_string(),
            Ok(OpOutcome::Moved { unit_moves: 0, refused: Some(reason) }) if name.starts_with("stroke") => reason,
            Ok(other) => panic!("{name}: accepted: {other:?}"),
        };
        assert!(reason.contains(needle), "{name}: {needle:?} not in {reason:?}");
        assert_eq!(scene, before, "{name}: the scene changed");
        assert_eq!(scene.take_touched(), None, "{name}: a refused operation wrote");
    }
}

#[test]
fn a_tool_as_wide_as_i64_moves_up_to_the_edge_of_the_range() {
    let mut scene = Scene::new(Lattice::new(Dims::new2(8, 8).unwrap()));
    scene.place(ToolId(0), bx([i64::MIN, 7, 0], [u64::MAX, 1, 1])).unwrap();
    let right = Direction { axis: Axis::X, positive: true };
    scene.unit_move(ToolId(0), right).unwrap();
    assert_eq!(scene.tool(ToolId(0)).unwrap().position(), [i64::MIN + 1, 7, 0]);
    let err = scene.unit_move(ToolId(0), right).unwrap_err().to_string();
    assert!(err.contains("i64 coordinate range"), "{err}");
    // The way back is open; the row stays covered throughout.
    scene.unit_move(ToolId(0), Direction { axis: Axis::X, positive: false }).unwrap();
    assert_eq!(scene.tool(ToolId(0)).unwrap().cells_in(&scene.lattice().dims()), (56..64).collect::<Vec<_>>());
}
