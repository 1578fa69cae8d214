//! A run to stability cut into slices (SPEC §8: however the run was sliced
//! in time or across threads) ends at the same step with the same bits as
//! one uninterrupted run: the quiet step at the end of a slice counts
//! toward the two that the next slice may complete.

use clay_core::rule::{Params, Rule};
use clay_core::{Dims, Scene, step};
use clay_engine::{Engine, PoolConfig};
use proptest::prelude::*;

use crate::{fixed, random_lattice};

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    #[test]
    fn sliced_runs_end_where_one_run_ends(
        nx in 1usize..=20, ny in 1usize..=30, rule in 0u32..4, t in 1u32..=60, seed in any::<u64>(),
        threads in 1usize..=4, slices in prop::collection::vec(1u64..=5, 1..64),
    ) {
        let dims = Dims::new2(nx, ny).unwrap();
        let p = Params::new(Rule::from_number(rule).unwrap(), t);
        let lattice = random_lattice(dims, t, seed, true);
        let cap = 400;
        let mut want = lattice.clone();
        let whole = step::stabilize(&mut want, &p, 0, cap);

        let mut engine = Engine::new(Scene::new(lattice), p, fixed(threads)).unwrap();
        let (mut ran, mut quiet, mut stable) = (0u64, false, false);
        let mut k = 0;
        while ran < cap && !stable {
            let n = slices[k % slices.len()].min(cap - ran);
            k += 1;
            let out = engine.run_slice(n, quiet).unwrap();
            ran += out.steps;
            quiet = out.last_quiet;
            stable = out.stable;
        }
        prop_assert_eq!(stable, whole.stable);
        prop_assert_eq!(ran, whole.steps);
        prop_assert_eq!(engine.step_index(), whole.steps);
        prop_assert_eq!(engine.lattice().mass(), want.mass());
    }
}

#[test]
fn a_lattice_at_rest_rewinds_to_step_zero() {
    let dims = Dims::new2(16, 16).unwrap();
    let p = Params::new(Rule::Bingham, 100);
    let mut lattice = clay_core::Lattice::new(dims);
    lattice.set_mass([3, 3, 0], 100).unwrap();
    let mut engine = Engine::new(Scene::new(lattice.clone()), p, fixed(2)).unwrap();
    let first = engine.run_slice(1, false).unwrap();
    assert!(!first.stable && first.last_quiet);
    let second = engine.run_slice(1, true).unwrap();
    assert!(second.stable);
    engine.rewind_initial_quiet_steps().unwrap();
    assert_eq!(engine.step_index(), 0);
    assert_eq!(engine.lattice(), &lattice);
    // Once anything moved, there is no going back.
    lattice.set_mass([3, 3, 0], 300).unwrap();
    let mut moving = Engine::new(Scene::new(lattice), p, PoolConfig::new(1)).unwrap();
    moving.run_slice(100, false).unwrap();
    assert!(moving.rewind_initial_quiet_steps().is_err());
}
