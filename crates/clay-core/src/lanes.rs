//! Eight blocks at once, one per SIMD lane: the dense-lattice kernels.
//!
//! A group is 8 consecutive full, free blocks of one block line: 16 cells of
//! each of its rows (2 rows in 2D, 4 in 3D). The cells are dealt into `C`
//! arrays by local index (`c[l][j]` = cell `l` of block `j`, `C = 4` in 2D,
//! 8 in 3D), and every step of the rule is a loop over the 8 lanes with no
//! branch, which the compiler turns into 256-bit vector code. Only the hash
//! that places a remainder is scalar. [`group8_3d`] deals the rows and calls
//! [`kernel`], generic in `C`; [`group8`] (2D) has its own copy of the
//! arithmetic for every rule but sorted (measured faster, see there).
//! [`group8_masked`] takes any 8 blocks (clipped, holding walls, or fewer):
//! a 0/1 member mask per cell takes non-members out of the acceptor and
//! donor counts, so that only a segment's last lone block and thresholds of
//! `2^20` and more leave the lanes.
//!
//! Exactness. With `T < 2^20` (the caller checks) and a total mass below
//! `2^32`: `E`, `A` fit `u32` (`A ≤ 8T < 2^23`); pro-rata numerators
//! `E·(T−m) < 2^52` are exact in `f64`, and the floor of a correctly rounded
//! quotient is exact whenever `num + A < 2^53` (a non-integer quotient sits
//! at least `1/A` below the next integer, more than the rounding error
//! `(q+1)·2^-53`). The same holds for `x / n`. Quotients leave f64 through
//! `floor_to_u32`, a bit trick with no conversion instruction: AVX2 has none
//! from f64 to u32, and the plain cast runs lane by lane (this alone took
//! pro-rata from 248 to 302 M cell-updates/s). Measured: an estimate
//! through `1/A` with an integer correction is slower here, since AVX2 has
//! no 64-bit lane multiply; so is an f32 variant for small masses (8 lanes
//! per division), and so is Arata's `⌊m·a / 2^16⌋` in 32-bit halves.
//!
//! The sorted rule without a sort: with `ab = T − m` for acceptors (0 for
//! donors), the greedy fill gives acceptor `l` exactly
//! `min(ab_l, max(0, E − P_l))`, where `P_l` is the absorbance of the
//! acceptors visited before it (smaller mass, or equal mass and smaller local
//! index): after visiting a set of acceptors with total absorbance `P`, what
//! is left of the excess is `max(0, E − P)`. `P_l` is a sum over the other
//! cells of `ab_k` masked by one comparison, the same in every lane. When
//! `E > A` that formula fills every acceptor to `T`, and `⌊(E−A)/n⌋` plus the
//! remainder go on top, as SPEC §2 says; when `E ≤ A`, `E − A` saturates to
//! 0 and adds nothing. The property tests compare these kernels with the
//! plain reference.

// Lane loops index several parallel arrays by lane on purpose: that is the
// shape the vectoriser turns into one instruction per line.
#![allow(clippy::needless_range_loop)]

use crate::full_block::{NTH, mod_small};
use crate::rule::{Params, Rule, block_hash};

pub(crate) const LANES: usize = 8;

/// `⌊x⌋` as an integer, for `0 ≤ x < 2^32`, with no conversion
/// instruction: adding 2^52 to an integer-valued double puts the integer in
/// the low mantissa bits (exactly, since it is below 2^52), and subtracting
/// the bits of 2^52 leaves it. AVX2 has no f64 → u32 conversion, so the plain
/// `as u32` is done lane by lane; this is one add and one integer subtract.
#[inline(always)]
fn floor_to_u32(x: f64) -> u32 {
    const TWO_52: f64 = 4_503_599_627_370_496.0;
    ((x.floor() + TWO_52).to_bits() - TWO_52.to_bits()) as u32
}

/// Runs the rule on 8 2D blocks: `row0`, `row1` are 16 cells of the block
/// line's lower and upper row; block `j`'s key is `key0 + 2j`. Returns
/// whether any mass changed. Arata, Bingham and pro-rata are written out
/// here rather than through [`kernel`]: the generic version measured 4–30 %
/// slower on 2D (docs/BENCHMARKS.md); sorted goes through [`kernel`].
#[inline(always)]
pub(crate) fn group8<const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    row0: &mut [u32; 2 * LANES],
    row1: &mut [u32; 2 * LANES],
) -> bool {
    let t = p.threshold;
    let mut c = [[0u32; LANES]; 4];
    for j in 0..LANES {
        c[0][j] = row0[2 * j];
        c[1][j] = row0[2 * j + 1];
        c[2][j] = row1[2 * j];
        c[3][j] = row1[2 * j + 1];
    }
    if RULE == Rule::Sorted as u8 {
        if !kernel::<4, RULE, false>(p, step, key0, &mut c, &[[0; LANES]; 4]) {
            return false;
        }
        for j in 0..LANES {
            row0[2 * j] = c[0][j];
            row0[2 * j + 1] = c[1][j];
            row1[2 * j] = c[2][j];
            row1[2 * j + 1] = c[3][j];
        }
        return true;
    }
    let mut n = [0u32; LANES];
    let mut mask = [0u32; LANES];
    for (l, cl) in c.iter().enumerate() {
        for j in 0..LANES {
            let acc = (cl[j] <= t) as u32;
            n[j] += acc;
            mask[j] |= acc << l;
        }
    }
    let mut active = [0u32; LANES];
    for j in 0..LANES {
        active[j] = (n[j] != 0 && n[j] != 4) as u32;
    }
    if active.iter().all(|&a| a == 0) {
        return false;
    }
    // Per lane: what each cell keeps (`keep`), what it gains (`gain`), and the
    // remainder for the chosen acceptor.
    let mut keep = c;
    let mut gain = [[0u32; LANES]; 4];
    let mut rem = [0u32; LANES];
    let mut moved = [0u32; LANES];
    if RULE == Rule::Prorata as u8 {
        let mut excess = [0u32; LANES];
        let mut absorbance = [0u32; LANES];
        for l in 0..4 {
            for j in 0..LANES {
                let ex = c[l][j].max(t) - t;
                excess[j] += ex;
                absorbance[j] += t - c[l][j].min(t);
                keep[l][j] = c[l][j] - ex;
            }
        }
        let mut equal = [0u32; LANES];
        for j in 0..LANES {
            equal[j] = floor_to_u32(excess[j] as f64 / n[j].max(1) as f64);
        }
        let mut placed = [0u32; LANES];
        for l in 0..4 {
            for j in 0..LANES {
                let ab = t - c[l][j].min(t);
                // Exact: E·ab < 2^52, so num + A < 2^53 (see the module notes).
                let x = (excess[j] as f64 * ab as f64) / absorbance[j].max(1) as f64;
                let q = floor_to_u32(x);
                let g = if absorbance[j] > 0 { q } else { equal[j] * (c[l][j] <= t) as u32 };
                gain[l][j] = g;
                placed[j] += g;
            }
        }
        for j in 0..LANES {
            rem[j] = excess[j] - placed[j];
            moved[j] = active[j];
        }
    } else {
        let mut given = [0u32; LANES];
        for l in 0..4 {
            for j in 0..LANES {
                let d = if RULE == Rule::Arata as u8 {
                    (((c[l][j] as u64 * p.alpha.q16() as u64) >> 16) as u32) * (c[l][j] > t) as u32
                } else {
                    c[l][j].max(t) - t
                };
                given[j] += d;
                keep[l][j] = c[l][j] - d;
            }
        }
        let mut share = [0u32; LANES];
        for j in 0..LANES {
            share[j] = floor_to_u32(given[j] as f64 / n[j].max(1) as f64);
            rem[j] = given[j] - share[j] * n[j];
            moved[j] = active[j] & (given[j] > 0) as u32;
        }
        for l in 0..4 {
            for j in 0..LANES {
                gain[l][j] = share[j] * (c[l][j] <= t) as u32;
            }
        }
    }
    let mut any = 0u32;
    for j in 0..LANES {
        any |= moved[j];
    }
    if any == 0 {
        return false;
    }
    let mut out = c;
    for l in 0..4 {
        for j in 0..LANES {
            let new = keep[l][j] + gain[l][j];
            out[l][j] = if moved[j] != 0 { new } else { c[l][j] };
        }
    }
    // Only lanes with a remainder need the hash: walk their bits, so the
    // one unpredictable branch is the loop's exit, once per group.
    let mut need = 0u32;
    for j in 0..LANES {
        need |= ((moved[j] != 0 && rem[j] != 0) as u32) << j;
    }
    while need != 0 {
        let j = need.trailing_zeros() as usize;
        need &= need - 1;
        let rank = mod_small(block_hash(p.seed, step, key0 + 2 * j as u64), n[j]) as usize;
        out[NTH[mask[j] as usize][rank] as usize][j] += rem[j];
    }
    for j in 0..LANES {
        row0[2 * j] = out[0][j];
        row0[2 * j + 1] = out[1][j];
        row1[2 * j] = out[2][j];
        row1[2 * j + 1] = out[3][j];
    }
    true
}

/// Runs the rule on 8 3D blocks: `rows[r]` holds 16 cells of the block
/// line's row `r` (`r = dy + 2·dz`); block `j`'s key is `key0 + 2j`.
/// Returns whether any mass changed.
#[inline(always)]
pub(crate) fn group8_3d<const RULE: u8>(p: &Params, step: u64, key0: u64, rows: &mut [[u32; 2 * LANES]; 4]) -> bool {
    // Deal through u64 pairs: the low and high halves of each pair are a
    // truncation and a shift, which vectorise, where the stride-2 copy was
    // assembled element by element (4–8 % on dense 128³; the same in the 2D
    // group measured no gain).
    let mut c = [[0u32; LANES]; 8];
    for (r, row) in rows.iter().enumerate() {
        let mut pair = [0u64; LANES];
        for j in 0..LANES {
            pair[j] = row[2 * j] as u64 | (row[2 * j + 1] as u64) << 32;
        }
        for j in 0..LANES {
            c[2 * r][j] = pair[j] as u32;
            c[2 * r + 1][j] = (pair[j] >> 32) as u32;
        }
    }
    if !kernel::<8, RULE, false>(p, step, key0, &mut c, &[[0; LANES]; 8]) {
        return false;
    }
    for (r, row) in rows.iter_mut().enumerate() {
        for j in 0..LANES {
            row[2 * j] = c[2 * r][j];
            row[2 * j + 1] = c[2 * r + 1][j];
        }
    }
    true
}

/// Runs the rule on up to 8 blocks of any shape: clipped by the lattice's
/// ends, holding obstacles, or fewer than 8. `rows[s]` holds 16 cells of
/// the block line's row slot `s` (`S` = 2 slots in 2D, 4 in 3D, `C = 2S`),
/// `member[s][i]` is 1 where that cell is a member (in the lattice and
/// free) and 0 elsewhere; a non-member holds mass 0, and the kernel leaves
/// it 0. A clipped block keeps its present rows in their order (slots
/// `0..`), so its members keep their order of local index, which is all the
/// rules use of it. Block `j`'s key is `key0 + 2j` (the caller starts a
/// group at a block's first column, never outside the lattice). Returns
/// whether any mass changed.
#[inline(always)]
pub(crate) fn group8_masked<const S: usize, const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    rows: &mut [[u32; 2 * LANES]; S],
    member: &[[u32; 2 * LANES]; S],
) -> bool {
    debug_assert_eq!(C, 2 * S);
    let mut c = [[0u32; LANES]; C];
    let mut mc = [[0u32; LANES]; C];
    for s in 0..S {
        for j in 0..LANES {
            c[2 * s][j] = rows[s][2 * j];
            c[2 * s + 1][j] = rows[s][2 * j + 1];
            mc[2 * s][j] = member[s][2 * j];
            mc[2 * s + 1][j] = member[s][2 * j + 1];
        }
    }
    if !kernel::<C, RULE, true>(p, step, key0, &mut c, &mc) {
        return false;
    }
    for s in 0..S {
        for j in 0..LANES {
            rows[s][2 * j] = c[2 * s][j];
            rows[s][2 * j + 1] = c[2 * s + 1][j];
        }
    }
    true
}

/// The rule on 8 blocks of `C` cells, dealt by local index: `c[l][j]` is
/// cell `l` of block `j`, whose key is `key0 + 2j`. With `MASKED`, `member[l][j]` (0 or 1) says which cells are
/// members (non-members hold 0); without, every cell is, and `member` is not
/// read. Rewrites `c` and returns true if any mass changed (`c` is untouched
/// otherwise).
#[inline(always)]
fn kernel<const C: usize, const RULE: u8, const MASKED: bool>(
    p: &Params,
    step: u64,
    key0: u64,
    c: &mut [[u32; LANES]; C],
    member: &[[u32; LANES]; C],
) -> bool {
    let t = p.threshold;
    let mut n = [0u32; LANES];
    let mut donors = [0u32; LANES];
    let mut mask = [0u32; LANES];
    // `accf[l][j]`: 1 for an acceptor (a member with m ≤ T).
    let mut accf = [[0u32; LANES]; C];
    for (l, cl) in c.iter().enumerate() {
        for j in 0..LANES {
            let acc = if MASKED { (cl[j] <= t) as u32 & member[l][j] } else { (cl[j] <= t) as u32 };
            accf[l][j] = acc;
            n[j] += acc;
            donors[j] += (cl[j] > t) as u32;
            mask[j] |= acc << l;
        }
    }
    let mut active = [0u32; LANES];
    for j in 0..LANES {
        active[j] = if MASKED { (n[j] != 0 && donors[j] != 0) as u32 } else { (n[j] != 0 && n[j] != C as u32) as u32 };
    }
    if active.iter().all(|&a| a == 0) {
        return false;
    }
    // Per lane: what each cell keeps (`keep`), what it gains (`gain`), and the
    // remainder for the chosen acceptor.
    let mut keep = *c;
    let mut gain = [[0u32; LANES]; C];
    let mut rem = [0u32; LANES];
    let mut moved = [0u32; LANES];
    if RULE == Rule::Prorata as u8 || RULE == Rule::Sorted as u8 {
        let mut excess = [0u32; LANES];
        let mut absorbance = [0u32; LANES];
        let mut ab = [[0u32; LANES]; C];
        for l in 0..C {
            for j in 0..LANES {
                let ex = c[l][j].max(t) - t;
                ab[l][j] = (t - c[l][j].min(t)) * if MASKED { member[l][j] } else { 1 };
                excess[j] += ex;
                absorbance[j] += ab[l][j];
                keep[l][j] = c[l][j] - ex;
            }
        }
        if RULE == Rule::Prorata as u8 {
            let mut equal = [0u32; LANES];
            for j in 0..LANES {
                equal[j] = floor_to_u32(excess[j] as f64 / n[j].max(1) as f64);
            }
            let mut placed = [0u32; LANES];
            for l in 0..C {
                for j in 0..LANES {
                    // Exact: E·ab < 2^52, so num + A < 2^53 (see the module notes).
                    let x = (excess[j] as f64 * ab[l][j] as f64) / absorbance[j].max(1) as f64;
                    let q = floor_to_u32(x);
                    let g = if absorbance[j] > 0 { q } else { equal[j] * accf[l][j] };
                    gain[l][j] = g;
                    placed[j] += g;
                }
            }
            for j in 0..LANES {
                rem[j] = excess[j] - placed[j];
            }
        } else {
            // Greedy fill without a sort (module notes). `ab < 2^20`, so it
            // compares as i32; masses of equal `ab` are equal masses, except
            // donors, whose `ab = 0` adds nothing and gains nothing.
            for l in 0..C {
                let mut before = [0u32; LANES];
                for k in 0..C {
                    if k == l {
                        continue;
                    }
                    for j in 0..LANES {
                        let (abk, abl) = (ab[k][j] as i32, ab[l][j] as i32);
                        let first = if k < l { abk >= abl } else { abk > abl };
                        before[j] += if first { ab[k][j] } else { 0 };
                    }
                }
                for j in 0..LANES {
                    gain[l][j] = ab[l][j].min(excess[j].max(before[j]) - before[j]);
                }
            }
            let mut share = [0u32; LANES];
            for j in 0..LANES {
                let over = excess[j].max(absorbance[j]) - absorbance[j];
                share[j] = floor_to_u32(over as f64 / n[j].max(1) as f64);
                rem[j] = over - share[j] * n[j];
            }
            for l in 0..C {
                for j in 0..LANES {
                    gain[l][j] += share[j] * accf[l][j];
                }
            }
        }
        moved = active;
    } else {
        let a = p.alpha.q16();
        let mut given = [0u32; LANES];
        for l in 0..C {
            for j in 0..LANES {
                let d = if RULE == Rule::Arata as u8 {
                    (((c[l][j] as u64 * a as u64) >> 16) as u32) * (c[l][j] > t) as u32
                } else {
                    c[l][j].max(t) - t
                };
                given[j] += d;
                keep[l][j] = c[l][j] - d;
            }
        }
        let mut share = [0u32; LANES];
        for j in 0..LANES {
            share[j] = floor_to_u32(given[j] as f64 / n[j].max(1) as f64);
            rem[j] = given[j] - share[j] * n[j];
            moved[j] = active[j] & (given[j] > 0) as u32;
        }
        for l in 0..C {
            for j in 0..LANES {
                gain[l][j] = share[j] * accf[l][j];
            }
        }
    }
    let mut any = 0u32;
    for j in 0..LANES {
        any |= moved[j];
    }
    if any == 0 {
        return false;
    }
    for l in 0..C {
        for j in 0..LANES {
            let new = keep[l][j] + gain[l][j];
            c[l][j] = if moved[j] != 0 { new } else { c[l][j] };
        }
    }
    // Only lanes with a remainder need the hash: walk their bits, so the
    // one unpredictable branch is the loop's exit, once per group.
    let mut need = 0u32;
    for j in 0..LANES {
        need |= ((moved[j] != 0 && rem[j] != 0) as u32) << j;
    }
    while need != 0 {
        let j = need.trailing_zeros() as usize;
        need &= need - 1;
        let rank = mod_small(block_hash(p.seed, step, key0 + 2 * j as u64), n[j]) as usize;
        c[NTH[mask[j] as usize][rank] as usize][j] += rem[j];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::floor_to_u32;

    #[test]
    fn floor_to_u32_is_exact_over_the_whole_range() {
        for (x, want) in [
            (0.0, 0),
            (0.999_999, 0),
            (1.0, 1),
            (7.5, 7),
            (65_535.999, 65_535),
            (2_147_483_648.0, 2_147_483_648),
            (4_294_967_294.75, 4_294_967_294),
            (4_294_967_295.0, u32::MAX),
        ] {
            assert_eq!(floor_to_u32(x), want, "{x}");
        }
        let mut z = 3u64;
        for _ in 0..100_000 {
            z = crate::rule::splitmix64(z);
            let (num, den) = (z >> 32, (z & 0xFFFF).max(1));
            assert_eq!(floor_to_u32(num as f64 / den as f64) as u64, num / den);
        }
    }
}
