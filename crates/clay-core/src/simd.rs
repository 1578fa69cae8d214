//! Eight `u32` lanes: the vector types the rules' kernel (`crate::kernel`)
//! runs on in the lane groups (`lanes`), and the one module of clay-core
//! that holds `unsafe` code.
//!
//! [`Lanes`] is [`Arith`] (integer arithmetic and comparisons lane by
//! lane, a multiply by a Q16 fraction, exact quotients through `f64`, the
//! remainder's rank) with one block per lane, and the two shuffles that
//! deal a 16-cell row into its blocks' even and odd cells and put them
//! back. Three implementations:
//!
//! - [`Avx2`]: `std::arch::x86_64` intrinsics, one instruction (or a few)
//!   per operation, whenever the build enables AVX2 (the workspace builds
//!   with `target-cpu=x86-64-v3`, `.cargo/config.toml`). Writing the kernels
//!   on it is what makes them vector code whatever LLVM's vectoriser decides
//!   (it once vectorised a kernel across a block's cells instead of across
//!   the eight blocks, `docs/BENCHMARKS.md`).
//! - `Avx512` (AVX2 builds, chosen at run time on a CPU with AVX-512 F, DQ,
//!   VL and BW): [`Avx2`]'s `u32` lanes and integer operations (but for the
//!   Q16 multiply, on eight `u64`), with the
//!   eight `f64` of the quotients in one 512-bit register (one conversion,
//!   multiply or floor for all eight, where AVX2 needs two halves and
//!   shuffles) and the hash's eight `u64` in another (a 64-bit multiply is
//!   one instruction). The walk's block lines are compiled a second time
//!   for it: [`run_on`] calls each inside a function that enables those
//!   features, and everything from there that does lane operations is
//!   `#[inline(always)]`, with no closure holding any (a closure is a
//!   function of its own, compiled without the features unless LLVM inlines
//!   it: the intrinsics then become calls, 5× slower).
//! - [`Portable`]: plain arrays, the fallback on any other target, and the
//!   model the tests hold the others to, operation by operation, kernel by
//!   kernel and walk by walk (`step`'s tests). All give the same bits: the
//!   integer operations are exact and wrap alike, and every `f64` operation
//!   used (convert from an integer below 2^53, multiply, divide, floor) is
//!   correctly rounded in IEEE 754, with no fused multiply-add.
//!
//! [`Native`] is the one known at compile time ([`Avx2`] or [`Portable`]);
//! [`lanes_in_use`] says which one the walk runs on.
//!
//! **Unsafe invariants.** All `unsafe` code is in [`Avx2`]'s and
//! `Avx512`'s methods and in [`run_on`].
//!
//! 1. The AVX2 intrinsics need a CPU with AVX2 (Rust calls them unsafe
//!    because it does not know that the build enables it everywhere, even
//!    under `cfg(target_feature = "avx2")`). `Avx2` exists only in builds
//!    where that feature is enabled for the whole crate, so the compiler
//!    already emits AVX2 instructions anywhere it likes: running such a
//!    binary on a CPU without AVX2 is wrong before any of this code runs,
//!    and the intrinsics add no requirement of their own. Only AVX, AVX2 and
//!    SSE intrinsics are used there (no FMA).
//!    `tests::the_cpu_has_what_the_build_assumes` checks it on the test
//!    machine.
//! 2. The unaligned 256-bit loads and stores each go through a reference to
//!    an array of exactly 8 `u32` (32 bytes) at the address they touch
//!    (`load(&[u32; 8])`, `store(&mut [u32; 8])`; rows of 16 are split into
//!    two such references first). The reference makes the 32 bytes valid
//!    and (for stores) exclusively borrowed, and `loadu`/`storeu` need no
//!    alignment. `tests::avx2_matches_portable_on_every_operation` runs
//!    each operation, loads and stores included, on random data against
//!    [`Portable`] (a load or store of the wrong bytes gives wrong lanes).
//!    `Avx512` loads and stores through `Avx2`'s.
//! 3. `Avx512`'s intrinsics need AVX-512 F and DQ (and AVX2); `avx512::run`
//!    also enables VL and BW, which lets LLVM use them in the code inlined
//!    there, so the check asks for all four. The type is visible only
//!    inside `simd` (a private module), so code elsewhere gets `Avx512` only as the `V` of a
//!    [`LaneWork`], which only `avx512::run` gives it, and only [`run_on`]
//!    calls that, right after checking the features with
//!    `is_x86_feature_detected!` (it panics without them; [`lanes_in_use`]
//!    never asks for `Avx512` there). `the_cpu_has_what_the_build_assumes`
//!    checks the choice against the CPU; the equality tests run it only
//!    where the CPU has it, and say they skipped it elsewhere.

use std::ops::{Add, BitAnd, BitOr, Sub};

use crate::kernel::Arith;
use crate::rule::block_hash;

/// Lanes per vector: one block per lane.
pub(crate) const LANES: usize = 8;

/// After [`Lanes::deal`], lane `j` holds block `DEAL_ORDER[j]` of the row
/// (block `b` = cells `2b`, `2b + 1`): the order AVX2's in-lane shuffles
/// produce, which saves a cross-lane permute each way. Only the remainder
/// placement (the block's key and cells) needs to know it.
pub(crate) const DEAL_ORDER: [usize; LANES] = [0, 1, 4, 5, 2, 3, 6, 7];

/// Eight `u32` lanes: [`Arith`] with one block per lane (arithmetic wraps
/// modulo 2^32; a comparison's true is `u32::MAX`), and the loads and
/// stores that deal a group's rows into them and back.
pub(crate) trait Lanes: Arith {
    /// Eight cells as they are (the kernels load and store through
    /// `deal` and `interleave`; the walk's segment check and the tests
    /// through these two).
    fn from_array(a: &[u32; LANES]) -> Self;
    fn to_array(self) -> [u32; LANES];
    /// The even and odd cells of a 16-cell row: lane `j` of the first is
    /// cell `2·DEAL_ORDER[j]`, of the second cell `2·DEAL_ORDER[j] + 1`.
    fn deal(row: &[u32; 2 * LANES]) -> (Self, Self);
    /// The inverse of [`Lanes::deal`].
    fn interleave(even: Self, odd: Self, row: &mut [u32; 2 * LANES]);
    /// Eight `f64` as they are (for the tests: the kernels make theirs
    /// from integers with [`Arith::wide`]).
    #[cfg(test)]
    fn wide_from_array(a: &[f64; LANES]) -> Self::Wide;
}

/// The implementation the kernels use: [`Avx2`] where the build enables
/// AVX2, [`Portable`] elsewhere.
#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
pub(crate) type Native = Avx2;
#[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
pub(crate) type Native = Portable;

/// The plain-Rust lanes: arrays and loops. Built everywhere, so that the
/// tests can hold [`Avx2`] to it where AVX2 is what runs.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Portable([u32; LANES]);

#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
impl Portable {
    #[inline(always)]
    fn map(self, o: Self, f: impl Fn(u32, u32) -> u32) -> Self {
        Portable(std::array::from_fn(|j| f(self.0[j], o.0[j])))
    }
}

impl Add for Portable {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map(o, u32::wrapping_add)
    }
}

impl Sub for Portable {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map(o, u32::wrapping_sub)
    }
}

impl BitAnd for Portable {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        self.map(o, |a, b| a & b)
    }
}

impl BitOr for Portable {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        self.map(o, |a, b| a | b)
    }
}

/// A comparison's lane: all-ones for true.
#[cfg_attr(all(target_arch = "x86_64", target_feature = "avx2"), allow(dead_code))]
#[inline(always)]
fn truth(b: bool) -> u32 {
    0u32.wrapping_sub(b as u32)
}

impl Arith for Portable {
    type Wide = [f64; LANES];

    #[inline(always)]
    fn splat(x: u32) -> Self {
        Portable([x; LANES])
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.map(o, u32::min)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.map(o, u32::max)
    }
    #[inline(always)]
    fn and_not(self, o: Self) -> Self {
        self.map(o, |a, b| !a & b)
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        self.map(o, |a, b| truth(a <= b))
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        self.map(o, |a, b| truth(a == b))
    }
    #[inline(always)]
    fn gt_small(self, o: Self) -> Self {
        self.map(o, |a, b| truth(a as i32 > b as i32))
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        Portable(std::array::from_fn(|j| if mask.0[j] >> 31 != 0 { a.0[j] } else { b.0[j] }))
    }
    #[inline(always)]
    fn mul_lo(self, o: Self) -> Self {
        self.map(o, u32::wrapping_mul)
    }
    #[inline(always)]
    fn mul_q16(self, a: u32) -> Self {
        Portable(self.0.map(|x| ((x as u64 * a as u64) >> 16) as u32))
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        (0..LANES).fold(0, |b, j| b | (self.0[j] >> 31) << j)
    }
    #[inline(always)]
    fn wide(self) -> [f64; LANES] {
        self.0.map(f64::from)
    }
    #[inline(always)]
    fn wide_mul(a: [f64; LANES], b: [f64; LANES]) -> [f64; LANES] {
        std::array::from_fn(|j| a[j] * b[j])
    }
    #[inline(always)]
    fn wide_div(a: [f64; LANES], b: [f64; LANES]) -> [f64; LANES] {
        std::array::from_fn(|j| a[j] / b[j])
    }
    #[inline(always)]
    fn floor(x: [f64; LANES]) -> Self {
        debug_assert!(x.iter().all(|v| (0.0..4_294_967_296.0).contains(v)));
        Portable(x.map(|v| v.floor() as u32))
    }
    #[inline(always)]
    fn recip(d: [f64; LANES]) -> [f64; LANES] {
        d.map(|v| 1.0 / v)
    }
    #[inline(always)]
    fn floor_quotient(num: [f64; LANES], den: [f64; LANES], _recip: [f64; LANES]) -> Self {
        Portable(std::array::from_fn(|j| (num[j] as u64 / den[j] as u64) as u32))
    }
    #[inline(always)]
    fn block_rank(seed: u64, step: u64, key0: u64, n: Self, _n_wide: [f64; LANES]) -> Self {
        Portable(std::array::from_fn(|j| {
            (block_hash(seed, step, key0 + 2 * DEAL_ORDER[j] as u64) % n.0[j] as u64) as u32
        }))
    }
}

impl Lanes for Portable {
    #[inline(always)]
    fn from_array(a: &[u32; LANES]) -> Self {
        Portable(*a)
    }
    #[inline(always)]
    fn to_array(self) -> [u32; LANES] {
        self.0
    }
    #[inline(always)]
    fn deal(row: &[u32; 2 * LANES]) -> (Self, Self) {
        (
            Portable(std::array::from_fn(|j| row[2 * DEAL_ORDER[j]])),
            Portable(std::array::from_fn(|j| row[2 * DEAL_ORDER[j] + 1])),
        )
    }
    #[inline(always)]
    fn interleave(even: Self, odd: Self, row: &mut [u32; 2 * LANES]) {
        for j in 0..LANES {
            row[2 * DEAL_ORDER[j]] = even.0[j];
            row[2 * DEAL_ORDER[j] + 1] = odd.0[j];
        }
    }
    #[cfg(test)]
    fn wide_from_array(a: &[f64; LANES]) -> [f64; LANES] {
        *a
    }
}

#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
pub(crate) use avx2::Avx2;

#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
mod avx2 {
    use super::{Arith, LANES, Lanes};
    use crate::rule::{SPLITMIX_GAMMA, SPLITMIX_MUL};
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, Sub};

    /// 2^52: adding it to a non-negative integer-valued double below 2^52
    /// puts the integer in the low mantissa bits, exactly.
    const TWO_52: f64 = 4_503_599_627_370_496.0;

    /// `⌊x⌋` rounding mode (round down, no exceptions), for `round_pd`
    /// here and `roundscale_pd` in `avx512`.
    pub(super) const FLOOR: i32 = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;

    /// `recip`'s raise, 1 + 2^-50, for `floor_quotient` (here and in
    /// `avx512`).
    pub(super) const RAISE: f64 = 1.0 + 4.0 * f64::EPSILON;

    /// `2^32 mod n` of each lane's `n` (1 ≤ n ≤ 8), for the remainder's
    /// rank: `h = hi·2^32 + lo ≡ hi·(2^32 mod n) + lo (mod n)`.
    #[inline(always)]
    pub(super) fn pow32_mod(n: __m256i) -> __m256i {
        // SAFETY: AVX2 only (invariant 1).
        unsafe {
            _mm256_permutevar8x32_epi32(
                _mm256_setr_epi32(0, 0, 1, 0, 1, 4, 4, 0),
                _mm256_sub_epi32(n, _mm256_set1_epi32(1)),
            )
        }
    }

    /// Eight `u32` lanes in one 256-bit register.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Avx2(pub(super) __m256i);

    /// Eight `f64`: the even lanes (0, 2, 4, 6) and the odd lanes, each in
    /// the 64-bit slot of its pair. Converting that way stays within the
    /// 128-bit halves (no cross-lane shuffle either way).
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Wide(__m256d, __m256d);

    impl Avx2 {
        /// Loads 8 lanes from `src`.
        #[inline(always)]
        fn load(src: &[u32; LANES]) -> Avx2 {
            // SAFETY: invariant 2: `src` is a reference to 32 readable
            // bytes, and `loadu` needs no alignment.
            Avx2(unsafe { _mm256_loadu_si256(src.as_ptr().cast()) })
        }

        /// Stores the 8 lanes into `dst`.
        #[inline(always)]
        fn store(self, dst: &mut [u32; LANES]) {
            // SAFETY: invariant 2: `dst` is an exclusive reference to 32
            // writable bytes, and `storeu` needs no alignment.
            unsafe { _mm256_storeu_si256(dst.as_mut_ptr().cast(), self.0) }
        }

        #[inline(always)]
        fn ps(self) -> __m256 {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { _mm256_castsi256_ps(self.0) }
        }
    }

    /// The two halves of a 16-cell row as 8-cell arrays.
    #[inline(always)]
    fn halves(row: &[u32; 2 * LANES]) -> (&[u32; LANES], &[u32; LANES]) {
        let (lo, hi) = row.split_at(LANES);
        (lo.try_into().expect("8 cells"), hi.try_into().expect("8 cells"))
    }

    impl Add for Avx2 {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_add_epi32(self.0, o.0)) }
        }
    }

    impl Sub for Avx2 {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_sub_epi32(self.0, o.0)) }
        }
    }

    impl BitAnd for Avx2 {
        type Output = Self;
        #[inline(always)]
        fn bitand(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_and_si256(self.0, o.0)) }
        }
    }

    impl BitOr for Avx2 {
        type Output = Self;
        #[inline(always)]
        fn bitor(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_or_si256(self.0, o.0)) }
        }
    }

    /// `a · b mod 2^64` per 64-bit slot (AVX2 multiplies 32 × 32 bits):
    /// `lo·lo + (hi_a·lo_b + lo_a·hi_b) · 2^32`.
    #[inline(always)]
    fn mul64(a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: AVX2 only (invariant 1).
        unsafe {
            let cross = _mm256_add_epi64(
                _mm256_mul_epu32(_mm256_srli_epi64::<32>(a), b),
                _mm256_mul_epu32(a, _mm256_srli_epi64::<32>(b)),
            );
            _mm256_add_epi64(_mm256_mul_epu32(a, b), _mm256_slli_epi64::<32>(cross))
        }
    }

    /// SPEC §2's `splitmix64` on four 64-bit slots.
    #[inline(always)]
    fn splitmix64x4(z: __m256i) -> __m256i {
        // SAFETY: AVX2 only (invariant 1).
        unsafe {
            let z = _mm256_add_epi64(z, _mm256_set1_epi64x(SPLITMIX_GAMMA as i64));
            let z = mul64(_mm256_xor_si256(z, _mm256_srli_epi64::<30>(z)), _mm256_set1_epi64x(SPLITMIX_MUL[0] as i64));
            let z = mul64(_mm256_xor_si256(z, _mm256_srli_epi64::<27>(z)), _mm256_set1_epi64x(SPLITMIX_MUL[1] as i64));
            _mm256_xor_si256(z, _mm256_srli_epi64::<31>(z))
        }
    }

    /// The double of each 64-bit slot's value `v < 2^52`: its bits with
    /// 2^52's exponent are the double `2^52 + v`, exactly.
    #[inline(always)]
    fn u64_to_f64(v: __m256i) -> __m256d {
        // SAFETY: AVX2 only (invariant 1).
        let biased = unsafe { _mm256_or_si256(v, _mm256_set1_epi64x(TWO_52.to_bits() as i64)) };
        // SAFETY: AVX2 only (invariant 1).
        unsafe { _mm256_sub_pd(_mm256_castsi256_pd(biased), _mm256_set1_pd(TWO_52)) }
    }

    /// `⌊x⌋` of each slot (`0 ≤ x < 2^32`) in the slot's low 32 bits
    /// (`2^52 + ⌊x⌋` is exact, and its low mantissa bits are `⌊x⌋`).
    #[inline(always)]
    fn floor_bits(x: __m256d) -> __m256i {
        // SAFETY: AVX2 only (invariant 1).
        let f = unsafe { _mm256_round_pd::<FLOOR>(x) };
        // SAFETY: AVX2 only (invariant 1).
        unsafe { _mm256_castpd_si256(_mm256_add_pd(f, _mm256_set1_pd(TWO_52))) }
    }

    impl Arith for Avx2 {
        type Wide = Wide;

        #[inline(always)]
        fn splat(x: u32) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_set1_epi32(x as i32)) }
        }
        #[inline(always)]
        fn min(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_min_epu32(self.0, o.0)) }
        }
        #[inline(always)]
        fn max(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_max_epu32(self.0, o.0)) }
        }
        #[inline(always)]
        fn and_not(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_andnot_si256(self.0, o.0)) }
        }
        #[inline(always)]
        fn le(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_cmpeq_epi32(_mm256_min_epu32(self.0, o.0), self.0)) }
        }
        #[inline(always)]
        fn eq(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_cmpeq_epi32(self.0, o.0)) }
        }
        #[inline(always)]
        fn gt_small(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_cmpgt_epi32(self.0, o.0)) }
        }
        #[inline(always)]
        fn select(mask: Self, a: Self, b: Self) -> Self {
            // By each lane's top bit, as `Portable::select` and `bits` read it.
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_castps_si256(_mm256_blendv_ps(b.ps(), a.ps(), mask.ps()))) }
        }
        #[inline(always)]
        fn mul_lo(self, o: Self) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_mullo_epi32(self.0, o.0)) }
        }
        #[inline(always)]
        fn mul_q16(self, a: u32) -> Self {
            // 64-bit products of the even lanes, and of the odd ones
            // shifted down; `>> 16` of the even ones is in their low half,
            // `<< 16` of the odd ones puts their `>> 16` in the high half.
            // SAFETY: AVX2 only (invariant 1).
            let a = unsafe { _mm256_set1_epi64x(a as i64) };
            // SAFETY: AVX2 only (invariant 1).
            let even = unsafe { _mm256_srli_epi64::<16>(_mm256_mul_epu32(self.0, a)) };
            // SAFETY: AVX2 only (invariant 1).
            let odd = unsafe { _mm256_slli_epi64::<16>(_mm256_mul_epu32(_mm256_srli_epi64::<32>(self.0), a)) };
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_blend_epi32::<0b1010_1010>(even, odd)) }
        }
        #[inline(always)]
        fn bits(self) -> u32 {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { _mm256_movemask_ps(self.ps()) as u32 }
        }
        #[inline(always)]
        fn wide(self) -> Wide {
            // SAFETY: AVX2 only (invariant 1).
            let even = unsafe { _mm256_and_si256(self.0, _mm256_set1_epi64x(u32::MAX as i64)) };
            // SAFETY: AVX2 only (invariant 1).
            let odd = unsafe { _mm256_srli_epi64::<32>(self.0) };
            Wide(u64_to_f64(even), u64_to_f64(odd))
        }
        #[inline(always)]
        fn wide_mul(a: Wide, b: Wide) -> Wide {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Wide(_mm256_mul_pd(a.0, b.0), _mm256_mul_pd(a.1, b.1)) }
        }
        #[inline(always)]
        fn wide_div(a: Wide, b: Wide) -> Wide {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Wide(_mm256_div_pd(a.0, b.0), _mm256_div_pd(a.1, b.1)) }
        }
        #[inline(always)]
        fn recip(d: Wide) -> Wide {
            // Raised by 1 + 2^-50 for `floor_quotient`.
            // SAFETY: AVX2 only (invariant 1).
            unsafe {
                let up = _mm256_set1_pd(RAISE);
                Wide(_mm256_div_pd(up, d.0), _mm256_div_pd(up, d.1))
            }
        }
        #[inline(always)]
        fn floor_quotient(num: Wide, den: Wide, recip: Wide) -> Self {
            let q = |num, den, recip| {
                // `recip` is raised by a factor 1 + 2^-50, so `num · recip`
                // lies above the quotient (that covers three roundings of
                // 2^-53 each) and less than 2^-17 above it (the quotient is
                // below 2^32), so its floor is the quotient's or one more.
                // `q·den` is an integer below `num + den < 2^53`, so
                // `num − q·den` is exact, and negative exactly when `q` is
                // one too many.
                // SAFETY: AVX2 only (invariant 1).
                unsafe {
                    let q = _mm256_round_pd::<FLOOR>(_mm256_mul_pd(num, recip));
                    let r = _mm256_sub_pd(num, _mm256_mul_pd(q, den));
                    let over = _mm256_and_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(r, _mm256_setzero_pd()), _mm256_set1_pd(1.0));
                    // An integer-valued double: its bits with 2^52 added
                    // hold it (as in `floor_bits`, no rounding needed).
                    _mm256_castpd_si256(_mm256_add_pd(_mm256_sub_pd(q, over), _mm256_set1_pd(TWO_52)))
                }
            };
            let (even, odd) = (q(num.0, den.0, recip.0), q(num.1, den.1, recip.1));
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_blend_epi32::<0b1010_1010>(even, _mm256_slli_epi64::<32>(odd))) }
        }
        /// `⌊num · recip⌋`: exact for `num < 2^49` (`crate::kernel`'s notes),
        /// and below 2^32 there, as `floor_bits` needs.
        #[inline(always)]
        fn floor_quotient_small(num: Wide, _den: Wide, recip: Wide) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            let (even, odd) = unsafe { (_mm256_mul_pd(num.0, recip.0), _mm256_mul_pd(num.1, recip.1)) };
            // SAFETY: AVX2 only (invariant 1).
            unsafe {
                Avx2(_mm256_blend_epi32::<0b1010_1010>(floor_bits(even), _mm256_slli_epi64::<32>(floor_bits(odd))))
            }
        }
        #[inline(always)]
        fn block_rank(seed: u64, step: u64, key0: u64, n: Self, n_wide: Wide) -> Self {
            // SAFETY: AVX2 only (invariant 1).
            unsafe {
                // Keys per 64-bit slot: even lanes 0, 2, 4, 6 hold blocks
                // 0, 4, 2, 6 (DEAL_ORDER), odd lanes blocks 1, 5, 3, 7.
                let base = _mm256_set1_epi64x(key0 as i64);
                let even = _mm256_add_epi64(base, _mm256_set_epi64x(12, 4, 8, 0));
                let odd = _mm256_add_epi64(base, _mm256_set_epi64x(14, 6, 10, 2));
                let hash = |key| {
                    let h = splitmix64x4(key);
                    let h = splitmix64x4(_mm256_xor_si256(_mm256_set1_epi64x(step as i64), h));
                    splitmix64x4(_mm256_xor_si256(_mm256_set1_epi64x(seed as i64), h))
                };
                // h = hi·2^32 + lo ≡ hi·(2^32 mod n) + lo (mod n), a number
                // below 2^36: exact in f64, and so is its quotient by n ≤ 8
                // after the floor (a non-integer one is 1/8 or more from
                // the next integer, far above the rounding error).
                let pow_mod = pow32_mod(n.0);
                let low = _mm256_set1_epi64x(u32::MAX as i64);
                let rank = |h: __m256i, k: __m256i, n: __m256d| {
                    let x = _mm256_add_epi64(_mm256_mul_epu32(_mm256_srli_epi64::<32>(h), k), _mm256_and_si256(h, low));
                    let x = u64_to_f64(x);
                    let q = _mm256_round_pd::<FLOOR>(_mm256_div_pd(x, n));
                    floor_bits(_mm256_sub_pd(x, _mm256_mul_pd(q, n)))
                };
                let even = rank(hash(even), pow_mod, n_wide.0);
                let odd = rank(hash(odd), _mm256_srli_epi64::<32>(pow_mod), n_wide.1);
                Avx2(_mm256_blend_epi32::<0b1010_1010>(even, _mm256_slli_epi64::<32>(odd)))
            }
        }
        #[inline(always)]
        fn floor(x: Wide) -> Self {
            let even = floor_bits(x.0);
            // SAFETY: AVX2 only (invariant 1).
            let odd = unsafe { _mm256_slli_epi64::<32>(floor_bits(x.1)) };
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Avx2(_mm256_blend_epi32::<0b1010_1010>(even, odd)) }
        }
    }

    impl Lanes for Avx2 {
        #[inline(always)]
        fn from_array(a: &[u32; LANES]) -> Self {
            Avx2::load(a)
        }
        #[inline(always)]
        fn to_array(self) -> [u32; LANES] {
            let mut a = [0; LANES];
            self.store(&mut a);
            a
        }
        #[inline(always)]
        fn deal(row: &[u32; 2 * LANES]) -> (Self, Self) {
            let (lo, hi) = halves(row);
            let (lo, hi) = (Avx2::load(lo).ps(), Avx2::load(hi).ps());
            // Per 128-bit half: cells 0, 2 of `lo` then 0, 2 of `hi` (0x88),
            // or 1, 3 of each (0xDD): blocks 0, 1, 4, 5 | 2, 3, 6, 7.
            // SAFETY: AVX2 only (invariant 1).
            unsafe {
                (
                    Avx2(_mm256_castps_si256(_mm256_shuffle_ps::<0x88>(lo, hi))),
                    Avx2(_mm256_castps_si256(_mm256_shuffle_ps::<0xDD>(lo, hi))),
                )
            }
        }
        #[inline(always)]
        fn interleave(even: Self, odd: Self, row: &mut [u32; 2 * LANES]) {
            // SAFETY: AVX2 only (invariant 1).
            let lo = unsafe { _mm256_castps_si256(_mm256_unpacklo_ps(even.ps(), odd.ps())) };
            // SAFETY: AVX2 only (invariant 1).
            let hi = unsafe { _mm256_castps_si256(_mm256_unpackhi_ps(even.ps(), odd.ps())) };
            let (l, h) = row.split_at_mut(LANES);
            Avx2(lo).store(l.try_into().expect("8 cells"));
            Avx2(hi).store(h.try_into().expect("8 cells"));
        }
        #[cfg(test)]
        fn wide_from_array(a: &[f64; LANES]) -> Wide {
            // SAFETY: AVX2 only (invariant 1).
            unsafe { Wide(_mm256_setr_pd(a[0], a[2], a[4], a[6]), _mm256_setr_pd(a[1], a[3], a[5], a[7])) }
        }
    }
}

/// Code written once for any [`Lanes`], which [`run_on`] runs on the lanes
/// of a [`LaneKind`]: a block line of the walk (`crate::step`), with
/// everything it calls on the lanes `#[inline(always)]`, so that all of it
/// is compiled for that kind's instruction set.
pub(crate) trait LaneWork {
    type Output;
    fn run<V: Lanes>(self) -> Self::Output;
}

/// Which lanes the kernels run on in this process (`lanes_in_use`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LaneKind {
    /// Plain arrays: builds without AVX2.
    Portable,
    /// `Avx2`: eight `u32` and two times four `f64` in 256-bit registers.
    Avx2,
    /// `Avx512`: the same eight `u32`, with the eight `f64` of the
    /// quotients and the eight `u64` of the hashes in one 512-bit register
    /// each, on a CPU with AVX-512 F, DQ, VL and BW.
    Avx512,
}

impl LaneKind {
    pub fn name(self) -> &'static str {
        match self {
            LaneKind::Portable => "portable",
            LaneKind::Avx2 => "avx2",
            LaneKind::Avx512 => "avx512",
        }
    }
}

/// The environment variable that caps the lanes (`avx2` or `portable`
/// keep a CPU with AVX-512 on AVX2, for measuring one against the other;
/// `portable` runs AVX2 in an AVX2 build, which has no portable walk).
/// Unset or anything else: the best the CPU has.
pub const LANES_ENV: &str = "CLAY_LANES";

/// The lanes this process's kernels run on: the best the build and the CPU
/// allow, capped by [`LANES_ENV`], chosen at the first call and kept. Every
/// kind gives the same bits (the tests hold each to the portable lanes, `Portable`).
pub fn lanes_in_use() -> LaneKind {
    static CHOSEN: std::sync::OnceLock<LaneKind> = std::sync::OnceLock::new();
    *CHOSEN.get_or_init(|| {
        let cap = std::env::var(LANES_ENV).ok();
        choose(cap.as_deref(), avx512_available())
    })
}

/// The choice for a cap (the variable's value, if set) on a CPU that has
/// AVX-512 or not.
fn choose(cap: Option<&str>, avx512: bool) -> LaneKind {
    if cfg!(not(all(target_arch = "x86_64", target_feature = "avx2"))) {
        return LaneKind::Portable;
    }
    match cap {
        Some("avx2" | "portable") => LaneKind::Avx2,
        _ if avx512 => LaneKind::Avx512,
        _ => LaneKind::Avx2,
    }
}

/// Whether this CPU has every AVX-512 subset `Avx512` uses.
fn avx512_available() -> bool {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512dq")
            && std::is_x86_feature_detected!("avx512vl")
            && std::is_x86_feature_detected!("avx512bw")
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
    false
}

/// Runs `work` on the lanes of `kind` (the walk asks for
/// [`lanes_in_use`]'s; the tests for each kind): [`Native`] for any kind
/// but `Avx512` (and, in the tests, [`Portable`]), each in a function of
/// its own.
///
/// # Panics
/// For `Avx512` on a CPU without it: a caller bug (`lanes_in_use` never
/// chooses it there).
#[inline]
pub(crate) fn run_on<W: LaneWork>(kind: LaneKind, work: W) -> W::Output {
    match kind {
        #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
        LaneKind::Avx512 => {
            assert!(avx512_available(), "AVX-512 lanes on a CPU without AVX-512");
            // SAFETY: invariant 3: the CPU has every feature `run` enables,
            // checked just above (`is_x86_feature_detected!` caches its
            // answer: a few loads).
            unsafe { avx512::run(work) }
        }
        #[cfg(test)]
        LaneKind::Portable => run_portable(work),
        _ => run_native(work),
    }
}

/// `work` on [`Native`], in a function of its own (as `avx512::run` is):
/// one function per kind and work keeps each within what LLVM optimises
/// in reasonable time (one holding every kind's walk took 4× as long to
/// build as the walks apart).
#[inline(never)]
fn run_native<W: LaneWork>(work: W) -> W::Output {
    work.run::<Native>()
}

#[cfg(test)]
#[inline(never)]
fn run_portable<W: LaneWork>(work: W) -> W::Output {
    work.run::<Portable>()
}

/// The lanes the tests compare with [`Portable`]: the native ones, and
/// `Avx512` where this CPU has it.
#[cfg(test)]
pub(crate) fn kinds_to_test() -> Vec<LaneKind> {
    let native =
        if cfg!(all(target_arch = "x86_64", target_feature = "avx2")) { LaneKind::Avx2 } else { LaneKind::Portable };
    let mut kinds = vec![native];
    if avx512_available() {
        kinds.push(LaneKind::Avx512);
    } else {
        eprintln!("AVX-512 lanes not tested: this CPU has no AVX-512 (F, DQ, VL, BW)");
    }
    kinds
}

#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
mod avx512 {
    use super::avx2::{FLOOR, RAISE, pow32_mod};
    use super::{Arith, Avx2, DEAL_ORDER, LANES, LaneWork, Lanes};
    use crate::rule::{SPLITMIX_GAMMA, SPLITMIX_MUL};
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, Sub};

    /// `work` on [`Avx512`], compiled with the AVX-512 subsets it uses:
    /// `work.run` and everything it calls `#[inline(always)]` is inlined
    /// here, and the intrinsics with it.
    ///
    /// # Safety
    /// The CPU must have AVX-512 F, DQ, VL and BW (invariant 3).
    #[inline(never)]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw")]
    pub(super) unsafe fn run<W: LaneWork>(work: W) -> W::Output {
        work.run::<Avx512>()
    }

    /// [`Avx2`]'s eight `u32` lanes and integer operations (but for
    /// `mul_q16`), with the wide lanes in one 512-bit register and the
    /// hashes on eight `u64` at once.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Avx512(Avx2);

    /// Eight `f64` in lane order.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Wide(__m512d);

    impl Avx512 {
        #[inline(always)]
        fn m(self) -> __m256i {
            self.0.0
        }
        #[inline(always)]
        fn of(x: __m256i) -> Self {
            Avx512(Avx2(x))
        }
    }

    impl Add for Avx512 {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            Avx512(self.0 + o.0)
        }
    }

    impl Sub for Avx512 {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            Avx512(self.0 - o.0)
        }
    }

    impl BitAnd for Avx512 {
        type Output = Self;
        #[inline(always)]
        fn bitand(self, o: Self) -> Self {
            Avx512(self.0 & o.0)
        }
    }

    impl BitOr for Avx512 {
        type Output = Self;
        #[inline(always)]
        fn bitor(self, o: Self) -> Self {
            Avx512(self.0 | o.0)
        }
    }

    /// `⌊x⌋` of eight `f64` in `0 ≤ x < 2^32`, as `u32` (truncation is
    /// the floor of a non-negative number).
    #[inline(always)]
    fn floor_u32(x: __m512d) -> Avx512 {
        // SAFETY: AVX-512 F (invariant 3).
        Avx512::of(unsafe { _mm512_cvttpd_epu32(x) })
    }

    /// SPEC §2's `splitmix64` on eight 64-bit slots.
    #[inline(always)]
    fn splitmix64x8(z: __m512i) -> __m512i {
        // SAFETY: AVX-512 F and DQ (invariant 3).
        unsafe {
            let z = _mm512_add_epi64(z, _mm512_set1_epi64(SPLITMIX_GAMMA as i64));
            let z = _mm512_mullo_epi64(
                _mm512_xor_si512(z, _mm512_srli_epi64::<30>(z)),
                _mm512_set1_epi64(SPLITMIX_MUL[0] as i64),
            );
            let z = _mm512_mullo_epi64(
                _mm512_xor_si512(z, _mm512_srli_epi64::<27>(z)),
                _mm512_set1_epi64(SPLITMIX_MUL[1] as i64),
            );
            _mm512_xor_si512(z, _mm512_srli_epi64::<31>(z))
        }
    }

    impl Arith for Avx512 {
        type Wide = Wide;

        #[inline(always)]
        fn splat(x: u32) -> Self {
            Avx512(Avx2::splat(x))
        }
        #[inline(always)]
        fn min(self, o: Self) -> Self {
            Avx512(self.0.min(o.0))
        }
        #[inline(always)]
        fn max(self, o: Self) -> Self {
            Avx512(self.0.max(o.0))
        }
        #[inline(always)]
        fn and_not(self, o: Self) -> Self {
            Avx512(self.0.and_not(o.0))
        }
        #[inline(always)]
        fn le(self, o: Self) -> Self {
            Avx512(self.0.le(o.0))
        }
        #[inline(always)]
        fn eq(self, o: Self) -> Self {
            Avx512(self.0.eq(o.0))
        }
        #[inline(always)]
        fn gt_small(self, o: Self) -> Self {
            Avx512(self.0.gt_small(o.0))
        }
        #[inline(always)]
        fn select(mask: Self, a: Self, b: Self) -> Self {
            Avx512(Avx2::select(mask.0, a.0, b.0))
        }
        #[inline(always)]
        fn mul_lo(self, o: Self) -> Self {
            Avx512(self.0.mul_lo(o.0))
        }
        #[inline(always)]
        fn mul_q16(self, a: u32) -> Self {
            // Eight 64-bit products at once, then their bits 16..48.
            // SAFETY: AVX-512 F (invariant 3).
            unsafe {
                let wide = _mm512_cvtepu32_epi64(self.m());
                let p = _mm512_mul_epu32(wide, _mm512_set1_epi64(a as i64));
                Avx512::of(_mm512_cvtepi64_epi32(_mm512_srli_epi64::<16>(p)))
            }
        }
        #[inline(always)]
        fn bits(self) -> u32 {
            self.0.bits()
        }
        #[inline(always)]
        fn wide(self) -> Wide {
            // SAFETY: AVX-512 F (invariant 3).
            Wide(unsafe { _mm512_cvtepu32_pd(self.m()) })
        }
        #[inline(always)]
        fn wide_mul(a: Wide, b: Wide) -> Wide {
            // SAFETY: AVX-512 F (invariant 3).
            Wide(unsafe { _mm512_mul_pd(a.0, b.0) })
        }
        #[inline(always)]
        fn wide_div(a: Wide, b: Wide) -> Wide {
            // SAFETY: AVX-512 F (invariant 3).
            Wide(unsafe { _mm512_div_pd(a.0, b.0) })
        }
        #[inline(always)]
        fn floor(x: Wide) -> Self {
            floor_u32(x.0)
        }
        #[inline(always)]
        fn recip(d: Wide) -> Wide {
            // SAFETY: AVX-512 F (invariant 3).
            Wide(unsafe { _mm512_div_pd(_mm512_set1_pd(RAISE), d.0) })
        }
        #[inline(always)]
        fn floor_quotient(num: Wide, den: Wide, recip: Wide) -> Self {
            // [`Avx2`]'s estimate and correction: `⌊num · recip⌋` is the
            // quotient or one more, and `num − q·den` (exact) is negative
            // exactly when it is one more.
            // SAFETY: AVX-512 F (invariant 3).
            unsafe {
                let q = _mm512_roundscale_pd::<FLOOR>(_mm512_mul_pd(num.0, recip.0));
                let r = _mm512_sub_pd(num.0, _mm512_mul_pd(q, den.0));
                let over = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(r, _mm512_setzero_pd());
                floor_u32(_mm512_mask_sub_pd(q, over, q, _mm512_set1_pd(1.0)))
            }
        }
        /// `⌊num · recip⌋`: exact for `num < 2^49` (`crate::kernel`'s notes).
        #[inline(always)]
        fn floor_quotient_small(num: Wide, _den: Wide, recip: Wide) -> Self {
            // SAFETY: AVX-512 F (invariant 3).
            floor_u32(unsafe { _mm512_mul_pd(num.0, recip.0) })
        }
        #[inline(always)]
        fn block_rank(seed: u64, step: u64, key0: u64, n: Self, n_wide: Wide) -> Self {
            // SAFETY: AVX-512 F and DQ, AVX2 (invariant 3).
            unsafe {
                // Lane `j` is block `DEAL_ORDER[j]`, key `key0 + 2·DEAL_ORDER[j]`.
                let offset = |j: usize| 2 * DEAL_ORDER[j] as i64;
                let keys = _mm512_add_epi64(
                    _mm512_set1_epi64(key0 as i64),
                    _mm512_setr_epi64(
                        offset(0),
                        offset(1),
                        offset(2),
                        offset(3),
                        offset(4),
                        offset(5),
                        offset(6),
                        offset(7),
                    ),
                );
                let h = splitmix64x8(keys);
                let h = splitmix64x8(_mm512_xor_si512(_mm512_set1_epi64(step as i64), h));
                let h = splitmix64x8(_mm512_xor_si512(_mm512_set1_epi64(seed as i64), h));
                // As in [`Avx2`]: h ≡ hi·(2^32 mod n) + lo (mod n), below
                // 2^36, exact in f64, as is its quotient by n after the floor.
                let pow_mod = pow32_mod(n.m());
                let x = _mm512_add_epi64(
                    _mm512_mul_epu32(_mm512_srli_epi64::<32>(h), _mm512_cvtepu32_epi64(pow_mod)),
                    _mm512_and_si512(h, _mm512_set1_epi64(u32::MAX as i64)),
                );
                let x = _mm512_cvtepu64_pd(x);
                let q = _mm512_roundscale_pd::<FLOOR>(_mm512_div_pd(x, n_wide.0));
                floor_u32(_mm512_sub_pd(x, _mm512_mul_pd(q, n_wide.0)))
            }
        }
    }

    impl Lanes for Avx512 {
        #[inline(always)]
        fn from_array(a: &[u32; LANES]) -> Self {
            Avx512(Avx2::from_array(a))
        }
        #[inline(always)]
        fn to_array(self) -> [u32; LANES] {
            self.0.to_array()
        }
        #[inline(always)]
        fn deal(row: &[u32; 2 * LANES]) -> (Self, Self) {
            let (even, odd) = Avx2::deal(row);
            (Avx512(even), Avx512(odd))
        }
        #[inline(always)]
        fn interleave(even: Self, odd: Self, row: &mut [u32; 2 * LANES]) {
            Avx2::interleave(even.0, odd.0, row)
        }
        #[cfg(test)]
        fn wide_from_array(a: &[f64; LANES]) -> Wide {
            // SAFETY: AVX-512 F (invariant 3).
            Wide(unsafe { _mm512_setr_pd(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]) })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rule::splitmix64;

    /// Random lanes: mostly small values, some near 2^31 and 2^32 (where
    /// signed and unsigned compares part), some equal across lanes.
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    fn lanes(z: &mut u64) -> [u32; LANES] {
        std::array::from_fn(|_| {
            *z = splitmix64(*z);
            match *z % 5 {
                0 => (*z >> 40) as u32 % 300,
                1 => (*z >> 32) as u32,
                2 => u32::MAX - (*z >> 40) as u32 % 4,
                3 => (1 << 31) - 2 + (*z >> 40) as u32 % 4,
                _ => (*z >> 44) as u32,
            }
        })
    }

    /// Results per round of [`run_all`].
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    const OPERATIONS: usize = 23;

    /// Every operation of `V` on random data, as arrays: the results of
    /// one implementation, to compare with another's.
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    fn run_all<V: Lanes>(seed: u64) -> Vec<[u32; LANES]> {
        let mut z = seed;
        let mut out = Vec::new();
        for _ in 0..2000 {
            let (a, b, m) = (lanes(&mut z), lanes(&mut z), lanes(&mut z));
            let mut row = [0u32; 2 * LANES];
            row[..LANES].copy_from_slice(&a);
            row[LANES..].copy_from_slice(&b);
            let (va, vb, vm) = (V::from_array(&a), V::from_array(&b), V::from_array(&m));
            let (even, odd) = V::deal(&row);
            let mut back = [0u32; 2 * LANES];
            V::interleave(even, odd, &mut back);
            assert_eq!(back, row, "interleave undoes deal");
            let q16 = (z >> 48) as u32;
            let small = |x: V| x.min(V::splat((1 << 31) - 1));
            // Quotients of numbers below 2^32 by divisors 1..2^23, and of
            // products below 2^52: the kernels' preconditions.
            let den = V::from_array(&b.map(|x| (x & 0x7F_FFFF).max(1)));
            // `a · short / max(den, short)` ≤ a < 2^32, as E·(T−m)/A ≤ E.
            let short = V::from_array(&a.map(|x| x >> 12));
            let wider = den.max(short);
            let exact = V::from_array(&m.map(|x| x >> 3 & 0x1FFF_FFFF));
            let n = V::from_array(&m.map(|x| 1 + x % 8));
            let quotient = V::floor(V::wide_div(V::wide_mul(va.wide(), short.wide()), wider.wide())).to_array();
            out.extend([
                even.to_array(),
                odd.to_array(),
                (va + vb).to_array(),
                (va - vb).to_array(),
                (va & vb).to_array(),
                (va | vb).to_array(),
                va.min(vb).to_array(),
                va.max(vb).to_array(),
                va.and_not(vb).to_array(),
                va.le(vb).to_array(),
                va.eq(vb).to_array(),
                va.eq(va).to_array(),
                small(va).gt_small(small(vb)).to_array(),
                V::select(vm, va, vb).to_array(),
                va.mul_lo(vb).to_array(),
                va.mul_q16(q16).to_array(),
                [vm.bits(), va.le(vb).bits(), 0, 0, 0, 0, 0, 0],
                V::floor(V::wide_div(va.wide(), den.wide())).to_array(),
                quotient,
                V::floor_quotient(V::wide_mul(va.wide(), short.wide()), wider.wide(), V::recip(wider.wide()))
                    .to_array(),
                // Exact multiples and one below them, where an estimate
                // through 1/den is most likely off by one.
                V::floor_quotient(V::wide_mul(exact.wide(), den.wide()), den.wide(), V::recip(den.wide())).to_array(),
                V::floor_quotient(
                    V::wide_mul(exact.wide(), den.wide()),
                    (den + V::splat(1)).wide(),
                    V::recip((den + V::splat(1)).wide()),
                )
                .to_array(),
                V::block_rank(z, z >> 7, z >> 3, n, n.wide()).to_array(),
            ]);
        }
        out
    }

    #[test]
    fn portable_operations_mean_what_they_say() {
        let a = Portable([0, 1, 2, 3, u32::MAX, 1 << 31, 7, 100]);
        let b = Portable([1, 1, 1, 1, 1, 1, 1, 1]);
        assert_eq!(a.le(b).0, [u32::MAX, u32::MAX, 0, 0, 0, 0, 0, 0]);
        assert_eq!(a.le(b).bits(), 0b11);
        assert_eq!((a + b).0[4], 0, "wraps");
        assert_eq!(a.mul_q16(32768).0, [0, 0, 1, 1, u32::MAX / 2, 1 << 30, 3, 50]);
        let row: [u32; 16] = std::array::from_fn(|i| i as u32);
        let (even, odd) = Portable::deal(&row);
        assert_eq!(even.0, [0, 2, 8, 10, 4, 6, 12, 14]);
        assert_eq!(odd.0, [1, 3, 9, 11, 5, 7, 13, 15]);
        let x = Portable([0, 1, 7, 8, 4_294_967_295, 1 << 31, 99, 1000]);
        assert_eq!(Portable::floor(Portable::wide_div(x.wide(), Portable::splat(3).wide())).0, x.0.map(|v| v / 3));
    }

    /// `quotient` against integer division where an estimate through
    /// `1/den` is most likely off: exact multiples, one below them, one
    /// below the next, large numerators and divisors; numerators below
    /// `2^num_bits`, quotients below 2^32 (from `seed`'s top `64 − shift`
    /// bits, or with `largest` every fifth round the largest there is).
    fn quotients_are_exact<V: Lanes>(
        seed: u64,
        num_bits: u32,
        shift: u32,
        largest: bool,
        quotient: impl Fn(V::Wide, V::Wide, V::Wide) -> V,
    ) {
        let mut z = seed;
        for round in 0..20_000 {
            let mut num = [0f64; LANES];
            let mut den = [0f64; LANES];
            let mut want = [0u32; LANES];
            for j in 0..LANES {
                z = splitmix64(z);
                let d = match round % 3 {
                    0 => 1 + (z >> 42),             // up to 2^22
                    1 => 1 + (z >> 61),             // 1..8
                    _ => (1 << 23) - 1 - (z >> 60), // the top of the range
                };
                let top = (((1u64 << num_bits) - 1) / d).min(1 << 32) - 1;
                let q = if largest && round % 5 == 0 { top } else { (splitmix64(z) >> shift).min(top) };
                let n = match z % 3 {
                    0 => q * d,
                    1 => (q * d).saturating_sub(1),
                    _ => q * d + d - 1,
                };
                assert!(n < 1 << num_bits);
                (num[j], den[j], want[j]) = (n as f64, d as f64, (n / d) as u32);
            }
            let (num, den) = (V::wide_from_array(&num), V::wide_from_array(&den));
            assert_eq!(quotient(num, den, V::recip(den)).to_array(), want, "round {round}");
        }
    }

    /// `floor_quotient` over numerators below 2^52, and
    /// `floor_quotient_small` over its whole range, below 2^49, where the
    /// uncorrected estimate is most likely off.
    fn floor_quotient_is_exact<V: Lanes>() {
        quotients_are_exact::<V>(9, 52, 32, false, V::floor_quotient);
        quotients_are_exact::<V>(11, 49, 34, true, V::floor_quotient_small);
    }

    #[test]
    fn portable_floor_quotient_is_exact() {
        floor_quotient_is_exact::<Portable>();
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    #[test]
    fn avx2_floor_quotient_is_exact() {
        floor_quotient_is_exact::<Avx2>();
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    #[test]
    fn the_cpu_has_what_the_build_assumes() {
        assert!(std::is_x86_feature_detected!("avx2"), "built for AVX2, running without it");
        // Invariant 3: the AVX-512 lanes only where the CPU has them.
        // And the other way: a CPU with AVX-512 gets its lanes unless capped.
        if avx512_available() && std::env::var_os(LANES_ENV).is_none() {
            assert_eq!(lanes_in_use(), LaneKind::Avx512, "a CPU with AVX-512 left on {:?}", lanes_in_use());
        }
        if lanes_in_use() == LaneKind::Avx512 {
            assert!(std::is_x86_feature_detected!("avx512f"), "AVX-512 lanes chosen without F");
            assert!(std::is_x86_feature_detected!("avx512dq"), "AVX-512 lanes chosen without DQ");
            assert!(std::is_x86_feature_detected!("avx512vl"), "AVX-512 lanes chosen without VL");
            assert!(std::is_x86_feature_detected!("avx512bw"), "AVX-512 lanes chosen without BW");
        }
    }

    #[test]
    fn the_lanes_are_the_best_the_cpu_has_unless_capped() {
        let best = if cfg!(all(target_arch = "x86_64", target_feature = "avx2")) {
            LaneKind::Avx512
        } else {
            LaneKind::Portable
        };
        assert_eq!(choose(None, true), best);
        assert_eq!(choose(Some("anything"), true), best);
        assert_eq!(choose(Some("avx512"), true), best);
        assert_ne!(choose(Some("avx2"), true), LaneKind::Avx512, "capped at AVX2");
        assert_ne!(choose(Some("portable"), true), LaneKind::Avx512, "capped");
        assert_ne!(choose(Some("avx512"), false), LaneKind::Avx512, "not without the CPU's AVX-512");
        assert_ne!(choose(None, false), LaneKind::Avx512, "not without the CPU's AVX-512");
    }

    /// Everything the tests check of one lane type: the quotients, and
    /// [`run_all`]'s results of each seed.
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    struct Checks;

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    impl LaneWork for Checks {
        type Output = Vec<Vec<[u32; LANES]>>;
        fn run<V: Lanes>(self) -> Self::Output {
            floor_quotient_is_exact::<V>();
            SEEDS.iter().map(|&seed| run_all::<V>(seed)).collect()
        }
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    const SEEDS: [u64; 3] = [1, 2, 0xDEAD_BEEF];

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    #[test]
    fn avx512_matches_portable_on_every_operation() {
        if !avx512_available() {
            eprintln!("skipped: this CPU has no AVX-512 (F, DQ, VL, BW)");
            return;
        }
        for (seed, avx512) in SEEDS.iter().zip(run_on(LaneKind::Avx512, Checks)) {
            for (k, (a, p)) in avx512.iter().zip(&run_all::<Portable>(*seed)).enumerate() {
                assert_eq!(a, p, "seed {seed}, result {k} (operation {} of the list)", k % OPERATIONS);
            }
        }
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    #[test]
    fn avx2_matches_portable_on_every_operation() {
        for seed in SEEDS {
            let (avx2, portable) = (run_all::<Avx2>(seed), run_all::<Portable>(seed));
            for (k, (a, p)) in avx2.iter().zip(&portable).enumerate() {
                assert_eq!(a, p, "seed {seed}, result {k} (operation {} of the list)", k % OPERATIONS);
            }
        }
    }
}
