//! Tool geometry: the clipped enumeration equals a plain full enumeration
//! filtered to the lattice, for shapes, tools after moves and unit-move
//! orders; and shapes far larger than the lattice cost only the lattice.

use std::collections::BTreeSet;

use clay_core::lattice::{Dims, Lattice};
use clay_core::tool::{Axis, Direction, OpOutcome, Scene, Shape, ToolId, UnitMoves};
use proptest::prelude::*;

/// Every cell of a shape, unclipped, in the listing order: the enumeration
/// the core used before clipping (small shapes only).
fn reference_cells(shape: &Shape, rank: usize) -> Vec<[i64; 3]> {
    let span = |c: i64, r: u32| (c - r as i64)..=(c + r as i64);
    let mut out = Vec::new();
    match *shape {
        Shape::Box { min, size } => {
            let size = if rank == 2 { [size[0], size[1], 1] } else { size };
            let z0 = if rank == 2 { 0 } else { min[2] };
            for z in z0..z0 + size[2] as i64 {
                for y in min[1]..min[1] + size[1] as i64 {
                    for x in min[0]..min[0] + size[0] as i64 {
                        out.push([x, y, z]);
                    }
                }
            }
        }
        Shape::Sphere { center, radius } => {
            let r2 = (radius as i64).pow(2);
            let zs = if rank == 2 { 0..=0 } else { span(center[2], radius) };
            for z in zs {
                for y in span(center[1], radius) {
                    for x in span(center[0], radius) {
                        let dz = if rank == 2 { 0 } else { z - center[2] };
                        if (x - center[0]).pow(2) + (y - center[1]).pow(2) + dz.pow(2) <= r2 {
                            out.push([x, y, z]);
                        }
                    }
                }
            }
        }
        Shape::Cylinder { axis, center, radius, length } => {
            let a = axis.index();
            let (u, v) = ((a + 1) % 3, (a + 2) % 3);
            let r2 = (radius as i64).pow(2);
            for along in center[a]..center[a] + length as i64 {
                for cu in span(center[u], radius) {
                    for cv in span(center[v], radius) {
                        if (cu - center[u]).pow(2) + (cv - center[v]).pow(2) <= r2 {
                            let mut c = [0; 3];
                            c[a] = along;
                            c[u] = cu;
                            c[v] = cv;
                            out.push(c);
                        }
                    }
                }
            }
        }
    }
    out
}

/// The reference cells of `shape` moved by `shift`, clipped to the lattice.
fn reference_in(shape: &Shape, dims: &Dims, shift: [i64; 3]) -> Vec<usize> {
    reference_cells(shape, dims.rank())
        .into_iter()
        .filter_map(|c| dims.index_of([c[0] + shift[0], c[1] + shift[1], c[2] + shift[2]]))
        .collect()
}

/// The pre-iterator rasterization: every move listed, then sorted by time.
fn reference_rasterize(d: [i64; 3]) -> Vec<Direction> {
    let mut moves: Vec<(u64, u64, usize)> = Vec::new();
    for (a, &da) in d.iter().enumerate() {
        let n = da.unsigned_abs();
        for k in 1..=n {
            moves.push((2 * k - 1, 2 * n, a));
        }
    }
    moves.sort_by(|x, y| (x.0 as u128 * y.1 as u128).cmp(&(y.0 as u128 * x.1 as u128)).then(x.2.cmp(&y.2)));
    moves.into_iter().map(|(_, _, a)| Direction { axis: Axis::from_index(a).unwrap(), positive: d[a] > 0 }).collect()
}

fn arb_dims() -> impl Strategy<Value = Dims> {
    prop_oneof![
        (1usize..=10, 1usize..=10).prop_map(|(x, y)| Dims::new2(x, y).unwrap()),
        (1usize..=7, 1usize..=7, 1usize..=7).prop_map(|(x, y, z)| Dims::new3(x, y, z).unwrap()),
    ]
}

fn arb_shape() -> impl Strategy<Value = Shape> {
    let point = || (-5i64..12, -5i64..12, -5i64..12).prop_map(|(x, y, z)| [x, y, z]);
    let axis = (0usize..3).prop_map(|a| Axis::from_index(a).unwrap());
    prop_oneof![
        (point(), (1u64..7, 1u64..7, 1u64..7)).prop_map(|(min, (a, b, c))| Shape::Box { min, size: [a, b, c] }),
        (point(), 0u32..6).prop_map(|(center, radius)| Shape::Sphere { center, radius }),
        (axis, point(), 0u32..5, 1u64..7).prop_map(|(axis, center, radius, length)| Shape::Cylinder {
            axis,
            center,
            radius,
            length
        }),
    ]
}

fn direction(a: usize, positive: bool) -> Direction {
    Direction { axis: Axis::from_index(a).unwrap(), positive }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    /// The clipped listing is the full listing filtered to the lattice, in
    /// the same order; the unclipped listing and membership agree with it.
    #[test]
    fn clipped_cells_equal_the_full_enumeration_filtered(
        dims in arb_dims(), shape in arb_shape(),
        probes in prop::collection::vec((-8i64..16, -8i64..16, -8i64..16), 20),
    ) {
        let rank = dims.rank();
        if matches!(shape, Shape::Cylinder { .. }) && rank == 2 {
            prop_assert!(shape.cells_in(&dims).is_err());
            prop_assert!(!shape.contains(rank, [0, 0, 0]));
            return Ok(());
        }
        prop_assert_eq!(shape.cells_in(&dims).unwrap(), reference_in(&shape, &dims, [0; 3]));
        let full = reference_cells(&shape, rank);
        prop_assert_eq!(shape.cells(rank).unwrap(), full.clone());
        let set: BTreeSet<[i64; 3]> = full.into_iter().collect();
        for (x, y, z) in probes {
            let p = [x, y, if rank == 2 { 0 } else { z }];
            prop_assert_eq!(shape.contains(rank, p), set.contains(&p), "{:?}", p);
        }
    }

    /// A tool's cells after any accepted moves are its shape's full
    /// enumeration shifted by its displacement, clipped.
    #[test]
    fn a_tool_covers_its_shape_shifted_after_moves(
        dims in arb_dims(), shape in arb_shape(),
        moves in prop::collection::vec((0usize..3, any::<bool>()), 0..24),
    ) {
        let rank = dims.rank();
        let mut scene = Scene::new(Lattice::new(dims));
        let placed = scene.place(ToolId(0), shape.clone());
        let want = if matches!(shape, Shape::Cylinder { .. }) && rank == 2 { vec![] } else { reference_in(&shape, &dims, [0; 3]) };
        match placed {
            Ok(OpOutcome::Placed { cells }) => prop_assert_eq!(cells, want.len()),
            Ok(other) => prop_assert!(false, "{:?}", other),
            Err(_) => {
                prop_assert!(want.is_empty());
                return Ok(());
            }
        }
        let anchor = shape.anchor();
        for (a, positive) in moves {
            if a >= rank {
                continue;
            }
            let before = scene.clone();
            if scene.unit_move(ToolId(0), direction(a, positive)).is_err() {
                prop_assert_eq!(&scene, &before);
            }
            let tool = scene.tool(ToolId(0)).unwrap();
            let p = tool.position();
            let shift = [p[0] - anchor[0], p[1] - anchor[1], p[2] - anchor[2]];
            let mut want = reference_in(&shape, &dims, shift);
            prop_assert_eq!(tool.cells_in(&dims), want.clone());
            want.sort();
            let obstacles: Vec<usize> = (0..dims.len()).filter(|&i| scene.lattice().is_obstacle(i)).collect();
            prop_assert_eq!(obstacles, want);
        }
    }

    /// Unit moves generated one at a time come in the sorted order.
    #[test]
    fn unit_moves_come_in_time_order(d in (-25i64..25, -25i64..25, -25i64..25)) {
        let d = [d.0, d.1, d.2];
        prop_assert_eq!(UnitMoves::new(d).collect::<Vec<_>>(), reference_rasterize(d));
    }
}

/// Lattice cells `(x, y)` of a 2D lattice with `(x−cx)² + (y−cy)² ≤ r²`,
/// computed in i128 over the lattice only.
fn disk_cells(dims: &Dims, c: [i64; 2], r: i128) -> Vec<usize> {
    (0..dims.len())
        .filter(|&i| {
            let p = dims.coords(i);
            (p[0] as i128 - c[0] as i128).pow(2) + (p[1] as i128 - c[1] as i128).pow(2) <= r * r
        })
        .collect()
}

#[test]
fn shapes_far_larger_than_the_lattice_are_clipped_first() {
    let dims = Dims::new2(64, 64).unwrap();
    let huge = Shape::Box { min: [-(1 << 39), -(1 << 39), 0], size: [1 << 40, 1 << 40, 1] };
    let ball = Shape::Sphere { center: [32, 32, 0], radius: 1 << 30 };
    let mut scene = Scene::new(Lattice::new(dims));
    assert_eq!(scene.deposit(&huge, 3).unwrap(), OpOutcome::Deposited { added: 3 * 4096 });
    assert_eq!(scene.deposit(&ball, 2).unwrap(), OpOutcome::Deposited { added: 2 * 4096 });
    assert_eq!(scene.carve(&huge).unwrap(), OpOutcome::Carved { removed: 5 * 4096 });
    assert_eq!(scene.place(ToolId(0), huge.clone()).unwrap(), OpOutcome::Placed { cells: 4096 });
    // SPEC §4: a tool may not cover another's cells.
    assert!(scene.place(ToolId(1), ball.clone()).unwrap_err().to_string().contains("belongs to tool 0"));
    scene.remove(ToolId(0)).unwrap();
    assert_eq!(scene.place(ToolId(1), ball).unwrap(), OpOutcome::Placed { cells: 4096 });
    scene.remove(ToolId(1)).unwrap();

    // A rim of a disk of radius 2^30 over the top rows, pushed down a row:
    // its cells are the exact disk, before and after.
    let r = 1i64 << 30;
    let c = [20, r + 58];
    let rim = Shape::Sphere { center: [c[0], c[1], 0], radius: r as u32 };
    let placed = scene.place(ToolId(2), rim).unwrap();
    let want = disk_cells(&dims, c, r as i128);
    assert!(!want.is_empty() && want.len() < 4096);
    assert_eq!(placed, OpOutcome::Placed { cells: want.len() });
    assert_eq!(scene.tool(ToolId(2)).unwrap().cells_in(&dims), want);
    scene.unit_move(ToolId(2), Direction::DOWN_2D).unwrap();
    assert_eq!(scene.tool(ToolId(2)).unwrap().cells_in(&dims), disk_cells(&dims, [c[0], c[1] - 1], r as i128));

    // 3D: a cylinder of radius 2^30 and length 2^40 through a 16³ lattice.
    let dims3 = Dims::new3(16, 16, 16).unwrap();
    let mut scene = Scene::new(Lattice::new(dims3));
    let cyl = Shape::Cylinder { axis: Axis::X, center: [-(1 << 39), 8, 8], radius: 1 << 30, length: 1 << 40 };
    assert_eq!(scene.deposit(&cyl, 1).unwrap(), OpOutcome::Deposited { added: 4096 });
    let err = scene.place(ToolId(0), Shape::Sphere { center: [8, 8, 8], radius: u32::MAX }).unwrap_err();
    assert!(err.to_string().contains("holds clay"), "{err}");
}
