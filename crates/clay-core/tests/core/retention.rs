//! Bounded histories: at most `max_entries` kept, the rest folded into the
//! base, and `replay(until)` exact for every `until` from the base step on.

use clay_core::history::History;
use clay_core::lattice::{Dims, Lattice};
use clay_core::rule::{Params, Rule};
use clay_core::step;
use clay_core::tool::{Axis, Direction, Operation, Scene, Shape, ToolId};
use proptest::prelude::*;

fn arb_op() -> impl Strategy<Value = Operation> {
    let point = || (-1i64..11, -1i64..13).prop_map(|(x, y)| [x, y, 0]);
    let shape = move || {
        prop_oneof![
            (point(), 1u64..4, 1u64..3).prop_map(|(min, w, h)| Shape::Box { min, size: [w, h, 1] }),
            (point(), 0u32..3).prop_map(|(center, radius)| Shape::Sphere { center, radius }),
        ]
    };
    let tool = || (0u8..2).prop_map(ToolId);
    prop_oneof![
        (tool(), shape()).prop_map(|(tool, shape)| Operation::Place { tool, shape }),
        (tool(), 0usize..2, any::<bool>()).prop_map(|(tool, a, positive)| Operation::Move {
            tool,
            direction: Direction { axis: Axis::from_index(a).unwrap(), positive }
        }),
        (tool(), point()).prop_map(|(tool, p)| Operation::Stroke { tool, path: vec![p] }),
        (shape(), 0u32..200).prop_map(|(shape, amount)| Operation::Deposit { shape, amount }),
        shape().prop_map(|shape| Operation::Carve { shape }),
    ]
}

fn scene() -> Scene {
    let mut lattice = Lattice::new(Dims::new2(10, 12).unwrap());
    for x in 2..8 {
        lattice.set_mass([x, 0, 0], 150).unwrap();
    }
    Scene::new(lattice)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, ..ProptestConfig::default() })]

    /// A bounded history (fed with the live scene, or replaying for its
    /// checkpoints) replays like the unbounded one from its base step on,
    /// and keeps at most its limit.
    #[test]
    fn a_bounded_history_replays_like_the_whole_one(
        limit in 0usize..10, replaying in any::<bool>(),
        script in prop::collection::vec((arb_op(), 0u64..6), 1..60),
    ) {
        let p = Params::new(Rule::Bingham, 60).with_seed(3);
        let mut live = scene();
        let mut whole = History::new(live.clone(), p);
        let mut bounded = History::new(live.clone(), p).with_limit(limit);
        let mut s = 0u64;
        let mut accepted = 0u64;
        let mut stops = vec![0u64];
        for (op, steps) in script {
            if live.apply(&op).is_ok() {
                whole.record(s, op.clone());
                if replaying {
                    bounded.record(s, op);
                } else {
                    bounded.record_applied(s, op, &live);
                }
                accepted += 1;
                prop_assert!(bounded.len() <= limit, "{} entries over {}", bounded.len(), limit);
                prop_assert_eq!(bounded.recorded(), accepted);
                prop_assert_eq!(bounded.folded() + bounded.len() as u64, accepted);
            }
            step::run(live.lattice_mut(), &p, s, steps);
            s += steps;
            stops.push(s);
        }
        let base = bounded.base_step();
        prop_assert!(base <= s);
        prop_assert_eq!(&bounded.entries[..], &whole.entries[whole.entries.len() - bounded.len()..]);
        let (now, _) = bounded.replay(s).unwrap();
        prop_assert_eq!(&now, &live);
        for until in stops.into_iter().filter(|&u| u >= base && whole.entries.last().is_none_or(|e| e.step <= u)) {
            prop_assert_eq!(bounded.replay(until).unwrap().0, whole.replay(until).unwrap().0, "until {}", until);
        }
        if base > 0 {
            prop_assert!(bounded.replay(base - 1).is_err());
        }
    }
}

#[test]
fn a_history_folds_about_half_its_limit_at_a_time() {
    let p = Params::new(Rule::Sorted, 10);
    let mut live = scene();
    let mut history = History::new(live.clone(), p).with_limit(4);
    let op = Operation::Deposit { shape: Shape::Box { min: [0, 5, 0], size: [1, 1, 1] }, amount: 1 };
    let mut kept = Vec::new();
    for s in 0..20 {
        live.apply(&op).unwrap();
        history.record_applied(s, op.clone(), &live);
        kept.push(history.len());
        step::run(live.lattice_mut(), &p, s, 1);
    }
    // About half the limit is folded at a time: 2 to 4 entries remain.
    assert_eq!(kept, [1, 2, 3, 4, 3, 4, 2, 3, 4, 3, 4, 2, 3, 4, 3, 4, 2, 3, 4, 3]);
    assert_eq!(history.folded(), 17);
    assert_eq!(history.base_step(), 16);
    let err = history.replay(15).unwrap_err().to_string();
    assert!(err.contains("oldest this history replays"), "{err}");
    assert_eq!(history.replay(20).unwrap().0, live);
    // Entries past the end of a replay are an error, not a panic.
    assert!(history.replay(18).unwrap_err().to_string().contains("past the replay end"));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, ..ProptestConfig::default() })]

    /// A history bounded in bytes (and maybe in entries too) replays like
    /// the whole one from its base on, and its retained operations weigh at
    /// most the bound after every record — strokes of long paths included.
    #[test]
    fn a_history_bounded_in_bytes_replays_like_the_whole_one_and_keeps_within_its_bytes(
        max_bytes in 0usize..4000, limit in prop::option::of(1usize..12),
        script in prop::collection::vec((arb_op(), 0usize..40, 0u64..4), 1..60),
    ) {
        use clay_core::history::entry_bytes;
        let p = Params::new(Rule::Prorata, 60).with_seed(5);
        let mut live = scene();
        let mut whole = History::new(live.clone(), p);
        let mut bounded = History::new(live.clone(), p);
        bounded.set_byte_limit(max_bytes);
        if let Some(l) = limit {
            bounded.set_limit(l);
        }
        let mut s = 0u64;
        for (op, long, steps) in script {
            // A stroke back and forth: a long path that ends where it began.
            let op = match op {
                Operation::Stroke { tool, path } if long > 0 => {
                    let there = path[0];
                    let back = live.tool(tool).map(|t| t.shape().anchor()).unwrap_or(there);
                    Operation::Stroke { tool, path: (0..long).map(|k| if k % 2 == 0 { there } else { back }).collect() }
                }
                op => op,
            };
            if live.apply(&op).is_ok() {
                whole.record(s, op.clone());
                bounded.record_applied(s, op, &live);
                let weight: usize = bounded.entries.iter().map(entry_bytes).sum();
                prop_assert_eq!(weight, bounded.bytes());
                prop_assert!(weight <= max_bytes, "{} bytes retained, over {}", weight, max_bytes);
                prop_assert!(limit.is_none_or(|l| bounded.len() <= l));
            }
            step::run(live.lattice_mut(), &p, s, steps);
            s += steps;
        }
        prop_assert_eq!(&bounded.entries[..], &whole.entries[whole.entries.len() - bounded.len()..]);
        prop_assert_eq!(&bounded.replay(s).unwrap().0, &live);
        let base = bounded.base_step();
        if whole.entries.last().is_none_or(|e| e.step <= base) {
            prop_assert_eq!(bounded.replay(base.max(s)).unwrap().0, whole.replay(base.max(s)).unwrap().0);
        }
    }
}

#[test]
fn a_byte_bound_folds_about_half_its_weight_at_a_time() {
    use clay_core::history::entry_bytes;
    let p = Params::new(Rule::Sorted, 10);
    let mut live = scene();
    let op = Operation::Stroke { tool: ToolId(0), path: vec![[5, 5, 0]; 100] };
    let place = Operation::Place { tool: ToolId(0), shape: Shape::Box { min: [5, 5, 0], size: [1, 1, 1] } };
    live.apply(&place).unwrap();
    let one = entry_bytes(&clay_core::history::Entry { step: 0, op: op.clone() });
    let mut history = History::new(live.clone(), p);
    history.set_byte_limit(4 * one);
    let mut kept = Vec::new();
    for s in 0..12 {
        live.apply(&op).unwrap();
        history.record_applied(s, op.clone(), &live);
        kept.push(history.len());
        step::run(live.lattice_mut(), &p, s, 1);
    }
    // The same rhythm as four entries of a count bound.
    assert_eq!(kept, [1, 2, 3, 4, 3, 4, 2, 3, 4, 3, 4, 2]);
    assert_eq!(history.bytes(), 2 * one);
    assert_eq!(history.replay(12).unwrap().0, live);
}
