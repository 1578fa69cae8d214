//! Hand-worked blocks: every rule and branch of SPEC §2, in 2D and 3D.

use clay_core::rule::{AlphaQ16, Params, Rule, block_hash, splitmix64};
use clay_core::step::{stabilize, step};

use crate::lattice;

fn params(rule: Rule, t: u32) -> Params {
    Params::new(rule, t)
}

/// The acceptor (by rank among acceptors) that gets the remainder of the
/// block keyed `key` at step `s`.
fn chosen_rank(p: &Params, s: u64, key: u64, n: u64) -> usize {
    (block_hash(p.seed, s, key) % n) as usize
}

#[test]
fn splitmix64_matches_the_published_sequence() {
    // The first outputs of SplitMix64 seeded with 0 are splitmix64(0),
    // splitmix64(γ), … with γ the golden-ratio increment.
    assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    assert_eq!(splitmix64(0x9E37_79B9_7F4A_7C15), 0x6E78_9E6A_A1B9_65F4);
}

#[test]
fn alpha_maps_to_q16_with_rounding() {
    assert_eq!(AlphaQ16::from_real(0.5).unwrap().q16(), 32768);
    assert_eq!(AlphaQ16::from_real(0.25).unwrap().q16(), 16384);
    assert_eq!(AlphaQ16::from_real(1.0 / 65536.0).unwrap().q16(), 1);
    assert_eq!(AlphaQ16::from_real(0.3).unwrap().q16(), 19661); // 19660.8 + 0.5
    assert!(AlphaQ16::from_real(0.0).is_err());
    assert!(AlphaQ16::from_real(1.0).is_err());
    assert!(AlphaQ16::from_real(f64::NAN).is_err());
    assert!(AlphaQ16::new(65536).is_err());
}

#[test]
fn arata_without_remainder() {
    let mut l = lattice(&[2, 2], &[300, 0, 10, 50], None);
    assert!(step(&mut l, &params(Rule::Arata, 100), 0));
    assert_eq!(l.mass(), &[150, 50, 60, 100]);
}

#[test]
fn arata_remainder_goes_to_the_hashed_acceptor() {
    let p = params(Rule::Arata, 100);
    let mut l = lattice(&[2, 2], &[200, 0, 0, 0], None);
    step(&mut l, &p, 0);
    let mut want = [100, 33, 33, 33];
    want[1 + chosen_rank(&p, 0, 0, 3)] += 1;
    assert_eq!(l.mass(), &want);
}

#[test]
fn arata_alpha_q16_floor() {
    // 3·19661/65536 = 0.9 → nothing given: the block does not move.
    let p = Params::new(Rule::Arata, 2).with_alpha(AlphaQ16::from_real(0.3).unwrap());
    let mut l = lattice(&[2, 1], &[3, 0], None);
    assert!(!step(&mut l, &p, 0));
    assert_eq!(l.mass(), &[3, 0]);
    let run = stabilize(&mut l, &p, 0, 10);
    assert_eq!((run.steps, run.stable), (2, true));
}

#[test]
fn bingham_donors_end_at_threshold() {
    let mut l = lattice(&[2, 2], &[250, 100, 40, 10], None);
    step(&mut l, &params(Rule::Bingham, 100), 0);
    assert_eq!(l.mass(), &[100, 150, 90, 60]);
}

#[test]
fn bingham_remainder() {
    let p = params(Rule::Bingham, 10).with_seed(7);
    let mut l = lattice(&[2, 2], &[0, 0, 0, 15], None);
    step(&mut l, &p, 0);
    let mut want = [1, 1, 1, 10];
    want[chosen_rank(&p, 0, 0, 3)] += 2;
    assert_eq!(l.mass(), &want);
}

#[test]
fn sorted_fills_emptiest_acceptors_first() {
    // E = 50 ≤ A = 70; acceptors by mass then local index: l1 (70), l3 (70), l2 (90).
    let mut l = lattice(&[2, 2], &[150, 70, 90, 70], None);
    step(&mut l, &params(Rule::Sorted, 100), 0);
    assert_eq!(l.mass(), &[100, 100, 90, 90]);
}

#[test]
fn sorted_overflow_spreads_above_threshold() {
    // E = 80 > A = 70: acceptors become 100 + 10/3, the chosen one +1.
    let p = params(Rule::Sorted, 100);
    let mut l = lattice(&[2, 2], &[180, 70, 90, 70], None);
    step(&mut l, &p, 0);
    let mut want = [100, 103, 103, 103];
    want[1 + chosen_rank(&p, 0, 0, 3)] += 1;
    assert_eq!(l.mass(), &want);
}

#[test]
fn sorted_exact_fill() {
    // E = A: every acceptor ends at T.
    let mut l = lattice(&[2, 2], &[130, 80, 90, 100], None);
    step(&mut l, &params(Rule::Sorted, 100), 0);
    assert_eq!(l.mass(), &[100, 100, 100, 100]);
}

#[test]
fn prorata_in_proportion_to_absorbance() {
    // E = 60, A = 40: gains 60·30/40 = 45, 60·10/40 = 15, 0.
    let mut l = lattice(&[2, 2], &[160, 70, 90, 100], None);
    step(&mut l, &params(Rule::Prorata, 100), 0);
    assert_eq!(l.mass(), &[100, 115, 105, 100]);
}

#[test]
fn prorata_remainder() {
    // E = 61: ⌊45.75⌋ + ⌊15.25⌋ + 0 = 60, one left for the chosen acceptor.
    let p = params(Rule::Prorata, 100).with_seed(3);
    let mut l = lattice(&[2, 2], &[161, 70, 90, 100], None);
    step(&mut l, &p, 0);
    let mut want = [100, 115, 105, 100];
    want[1 + chosen_rank(&p, 0, 0, 3)] += 1;
    assert_eq!(l.mass(), &want);
}

#[test]
fn prorata_with_no_absorbance_shares_equally() {
    let p = params(Rule::Prorata, 100);
    let mut l = lattice(&[2, 2], &[150, 100, 100, 100], None);
    step(&mut l, &p, 0);
    let mut want = [100, 116, 116, 116];
    want[1 + chosen_rank(&p, 0, 0, 3)] += 2;
    assert_eq!(l.mass(), &want);
}

#[test]
fn a_3d_block_of_eight() {
    let mut m = [0u32; 8];
    m[7] = 80;
    let mut l = lattice(&[2, 2, 2], &m, None);
    step(&mut l, &params(Rule::Bingham, 10), 0);
    assert_eq!(l.mass(), &[10; 8]);
}

#[test]
fn a_3d_sorted_block_orders_by_mass_then_local_index() {
    // Donor at l=0 with E = 25; acceptors l1..l7 all at 5 except l4 at 0:
    // l4 first (mass 0) takes 10, then l1 takes 5, l2 takes 5, l3 takes 5.
    let mut m = [5u32; 8];
    m[0] = 35;
    m[4] = 0;
    let mut l = lattice(&[2, 2, 2], &m, None);
    step(&mut l, &params(Rule::Sorted, 10), 0);
    assert_eq!(l.mass(), &[10, 10, 10, 10, 10, 5, 5, 5]);
}

#[test]
fn obstacles_are_not_members() {
    let mut l = lattice(&[2, 2], &[300, 0, 0, 0], Some(&[0, 1, 0, 0]));
    step(&mut l, &params(Rule::Bingham, 100), 0);
    assert_eq!(l.mass(), &[100, 0, 100, 100]);
}

#[test]
fn odd_steps_shift_blocks_and_clip_at_the_edges() {
    let p = params(Rule::Bingham, 100);
    // Step 0: blocks {0,1} {2}.
    let mut l = lattice(&[3, 1], &[0, 300, 0], None);
    step(&mut l, &p, 0);
    assert_eq!(l.mass(), &[200, 100, 0]);
    // Step 1: blocks {0} {1,2}.
    let mut l = lattice(&[3, 1], &[0, 300, 0], None);
    step(&mut l, &p, 1);
    assert_eq!(l.mass(), &[0, 100, 200]);
}

#[test]
fn the_key_is_the_first_in_lattice_cell_of_a_clipped_block() {
    // 3×3 at an odd step: the block with origin (1, 1) keys on cell index 4;
    // the corner block with origin (-1, -1) keys on 0.
    let p = params(Rule::Bingham, 1).with_seed(11);
    let mut mass = vec![0u32; 9];
    mass[4] = 4; // (1,1): block {(1,1),(2,1),(1,2),(2,2)}
    let mut l = lattice(&[3, 3], &mass, None);
    step(&mut l, &p, 1);
    // E = 3 over 3 acceptors: one each, no remainder.
    assert_eq!(l.mass()[4], 1);
    assert_eq!(l.mass()[5] + l.mass()[7] + l.mass()[8], 3);
    let mut mass = vec![0u32; 9];
    mass[4] = 5;
    let mut l = lattice(&[3, 3], &mass, None);
    step(&mut l, &p, 1);
    let acceptors = [5usize, 7, 8];
    let mut want = [0u32; 9];
    want[4] = 1;
    for &a in &acceptors {
        want[a] = 1;
    }
    want[acceptors[chosen_rank(&p, 1, 4, 3)]] += 1;
    assert_eq!(l.mass(), &want);
}

#[test]
fn stability_needs_two_quiet_steps_and_respects_the_cap() {
    let p = params(Rule::Bingham, 100);
    let mut l = lattice(&[4, 1], &[0, 0, 0, 0], None);
    assert_eq!(stabilize(&mut l, &p, 0, 100), clay_core::Stabilization { steps: 2, stable: true });
    let mut l = lattice(&[4, 1], &[0, 0, 0, 0], None);
    assert_eq!(stabilize(&mut l, &p, 0, 1), clay_core::Stabilization { steps: 1, stable: false });
    // One move at step 0, quiet at 1 and 2.
    let mut l = lattice(&[2, 1], &[150, 0], None);
    assert_eq!(stabilize(&mut l, &p, 0, 100), clay_core::Stabilization { steps: 3, stable: true });
    assert_eq!(l.mass(), &[100, 50]);
}

#[test]
fn everything_above_threshold_is_stable() {
    let p = params(Rule::Prorata, 10);
    let mut l = lattice(&[3, 3], &[50; 9], None);
    let run = stabilize(&mut l, &p, 0, 100);
    assert!(run.stable);
    assert_eq!(l.mass(), &[50; 9]);
}
