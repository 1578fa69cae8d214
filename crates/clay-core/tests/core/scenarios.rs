//! The paper's experiments at small sizes, and its qualitative claims.

use clay_core::Sequential;
use clay_core::rule::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, interior_density_stats, run_scenario, setup};

fn run(kind: ScenarioKind, rule: Rule, size: usize) -> clay_core::scenario::ScenarioReport {
    let mut cfg = ScenarioConfig::new(kind, rule);
    cfg.size = size;
    run_scenario(&cfg, &mut Sequential, |_, _| {}).unwrap()
}

#[test]
fn press2d_setup_matches_the_spec() {
    let cfg = ScenarioConfig { size: 24, ..ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham) };
    let s = setup(&cfg).unwrap();
    let l = s.scene.lattice();
    let d = l.dims();
    // Clay: width 8, height 12, left edge 8, mass 50.
    assert_eq!(l.total_mass(), 8 * 12 * 50);
    assert_eq!(l.mass()[d.index([8, 0, 0])], 50);
    assert_eq!(l.mass()[d.index([7, 0, 0])], 0);
    assert_eq!(l.mass()[d.index([15, 11, 0])], 50);
    // Plate: rows 12 and 13, from x = 8 - 6 = 2, 8 + 12 = 20 wide.
    assert!(l.is_obstacle(d.index([2, 12, 0])) && l.is_obstacle(d.index([21, 13, 0])));
    assert!(!l.is_obstacle(d.index([1, 12, 0])) && !l.is_obstacle(d.index([22, 12, 0])));
    assert_eq!(s.moves.len(), 6);
}

#[test]
fn cube_setups_match_the_spec() {
    let n = 24;
    let small =
        setup(&ScenarioConfig { size: n, ..ScenarioConfig::new(ScenarioKind::CubeSmallPlate, Rule::Bingham) }).unwrap();
    let l = small.scene.lattice();
    assert_eq!(l.total_mass(), 8 * 8 * 8 * 50);
    assert_eq!(l.obstacle_flags().iter().map(|&v| v as u64).sum::<u64>(), 3 * 3 * 2);
    let two =
        setup(&ScenarioConfig { size: n, ..ScenarioConfig::new(ScenarioKind::CubeTwoPlates, Rule::Bingham) }).unwrap();
    let l = two.scene.lattice();
    let d = l.dims();
    // Cube from z = 8; plates at z = 16..18 and 6..8, 8 + 2·6 = 20 wide.
    assert_eq!(l.mass()[d.index([8, 8, 8])], 50);
    assert_eq!(l.mass()[d.index([8, 8, 7])], 0);
    assert!(l.is_obstacle(d.index([2, 2, 6])) && l.is_obstacle(d.index([21, 21, 17])));
    assert_eq!(two.moves.len(), 2 * 3);
}

#[test]
fn every_scenario_conserves_mass_and_runs_its_moves() {
    for kind in ScenarioKind::ALL {
        for rule in Rule::ALL {
            let r = run(kind, rule, 16);
            let planned = setup(&r.config).unwrap().moves.len() as u64;
            assert_eq!(r.unit_moves, r.steps_per_move.len() as u64);
            assert!(r.unit_moves == planned || r.refused.is_some(), "{kind:?} {rule}");
            assert_eq!(r.total_steps, r.steps_per_move.iter().sum::<u64>());
            let l = r.final_scene.lattice();
            let m0_total = setup(&r.config).unwrap().scene.lattice().total_mass();
            assert_eq!(l.total_mass(), m0_total, "{kind:?} {rule}");
            assert!((0..l.mass().len()).all(|i| !l.is_obstacle(i) || l.mass()[i] == 0));
        }
    }
}

#[test]
fn arata_leaves_pressed_clay_less_homogeneous_than_bingham_and_prorata() {
    let size = 96;
    let stats = |rule| {
        let r = run(ScenarioKind::Press2d, rule, size);
        assert_eq!(r.capped_runs, 0, "{rule} stabilizes after every move");
        interior_density_stats(r.final_scene.lattice(), 100)
    };
    let (arata, bingham, prorata) = (stats(Rule::Arata), stats(Rule::Bingham), stats(Rule::Prorata));
    assert!(arata.cv > bingham.cv, "arata CV {} vs bingham {}", arata.cv, bingham.cv);
    assert!(arata.cv > prorata.cv, "arata CV {} vs prorata {}", arata.cv, prorata.cv);
    assert!(bingham.at_threshold > 0.5, "bingham fills most of the clay to T: {}", bingham.at_threshold);
    assert!(prorata.at_threshold > 0.5, "prorata fills most of the clay to T: {}", prorata.at_threshold);
    assert!(arata.at_threshold < 0.2, "arata rarely lands on T: {}", arata.at_threshold);
}
