//! Margolus steps over whole lattices or over ranges of horizontal layers
//! (SPEC §2), and run-until-stable (SPEC §3).
//!
//! A range of layers is a contiguous range of memory, so a caller that owns
//! disjoint layer ranges (the threaded engine) can step them independently
//! with the same function: [`step_layers`] only ever touches the blocks that
//! lie wholly inside the range it is given.

use std::ops::Range;

pub use crate::activity::Activity;
use crate::block::{MAX_MEMBERS, full_block, redistribute};

use crate::lanes::{LANES, group8, group8_masked};
use crate::lattice::{Dims, FREE, Lattice};
use crate::rule::{Params, Rule, SMALL_THRESHOLD};
use crate::simd::{LaneKind, LaneWork, Lanes, lanes_in_use, run_on};

/// Blocks examined per quiet check: one vectorised max over the segment's
/// cells proves all of them quiet at once.
const SEGMENT_BLOCKS: usize = 16;

/// A line read whole gets donor maps when at most `HOT_MAX` of its
/// segments held a donor (the maps are made from those segments alone) and
/// its rows are not waiting (`Activity::may_map`); a mapped line loses
/// them when lane groups took more than half its cells. Past that, reading
/// it whole costs less than keeping maps. A line of at most 8 segments
/// (rows up to 256 cells) always qualifies, so a dense 256³ lattice would
/// make maps at one visit and drop them at the next but for the rows'
/// waits: instructions (cachegrind, `clay bench --workload dense-3d
/// --threads 1 --repeat 1`) 2.40 G before the maps, 2.84 G without the
/// waits, 2.42 G with them. Bounds on the line itself cost other lattices
/// more (docs/BENCHMARKS.md, "Issue 10, donor maps"): at most half the
/// segments hot, 2.39 G, but cube-big-plate bingham +14 % (its lines are
/// 3 segments, sparse within them); a donor count before making maps
/// costs what the maps do.
const HOT_MAX: usize = 8;

/// The cell ranges of a line's segments that held a donor, the first
/// [`HOT_MAX`] of them, and how many there were.
#[derive(Default)]
struct HotSegments {
    ranges: [(usize, usize); HOT_MAX],
    count: usize,
}

impl HotSegments {
    #[inline(always)]
    fn push(&mut self, xa: usize, xb: usize) {
        if let Some(r) = self.ranges.get_mut(self.count) {
            *r = (xa, xb);
        }
        self.count += 1;
    }
}

/// Of eight blocks from a donor on, how many must hold a donor for one
/// lane group to run them rather than one block at a time.
const GROUP_MIN_DONOR_BLOCKS: usize = 3;

/// `n ≤ 32` bits of the donor map from cell `x`, as `word(w)` gives it.
#[inline(always)]
fn window(word: &impl Fn(usize) -> u64, x: usize, n: usize) -> u32 {
    debug_assert!(n <= 32);
    let (w, off) = (x / 64, x % 64);
    let mut bits = word(w) >> off;
    if off + n > 64 {
        bits |= word(w + 1) << (64 - off);
    }
    (bits & ((1u64 << n) - 1)) as u32
}

/// The largest of `cells` (0 if empty): sixteen running maxima over whole
/// chunks, which compile to two vector maxima per chunk and one reduction
/// at the end, instead of a reduction per call of a generic fold.
#[inline(always)]
fn peak(cells: &[u32]) -> u32 {
    let mut acc = [0u32; 16];
    let mut chunks = cells.chunks_exact(16);
    for chunk in &mut chunks {
        for (a, &c) in acc.iter_mut().zip(chunk) {
            *a = (*a).max(c);
        }
    }
    let tail = chunks.remainder().iter().fold(0, |a, &b| a.max(b));
    acc.iter().fold(tail, |a, &b| a.max(b))
}

/// The largest mass of the cells `xa..xb` of `rows` (local offsets), in
/// the lanes `V`. Explicit lanes, not [`peak`], so that it is vector code
/// whatever the lanes' instruction set: compiled for AVX-512, LLVM left
/// `peak` scalar (sixteen `cmova` a chunk), which made 3D lines, whose
/// segments are checked row by row, 1.3× slower than on AVX2.
#[inline(always)]
fn segment_peak<V: Lanes>(mass: &[u32], rows: &[usize], xa: usize, xb: usize) -> u32 {
    let mut lanes = V::splat(0);
    let mut tail = 0;
    for &r in rows {
        let mut chunks = mass[r + xa..r + xb].chunks_exact(LANES);
        for chunk in &mut chunks {
            lanes = lanes.max(V::from_array(chunk.try_into().expect("8 cells")));
        }
        for &c in chunks.remainder() {
            tail = tail.max(c);
        }
    }
    let mut peak = tail;
    for c in lanes.to_array() {
        peak = peak.max(c);
    }
    peak
}

/// Whether a row holds a cell above `t`, by chunks of 256 cells (one
/// reduction per chunk; a dense row stops at its first). Not inlined: kept
/// out of the walk, whose code measured up to 15 % slower on dense lattices
/// with the scan inlined.
#[inline(never)]
fn has_donor(row: &[u32], t: u32) -> bool {
    row.chunks(256).any(|ch| peak(ch) > t)
}

/// Whether a layer index starts a block of the step with offset `o`
/// (the lattice ends count as boundaries).
#[inline]
pub fn is_block_boundary(dims: &Dims, o: usize, layer: usize) -> bool {
    layer == 0 || layer >= dims.layers() || (layer - o).is_multiple_of(2)
}

/// What one call of [`step_layers`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LayerOutcome {
    /// Some block changed a mass.
    pub moved: bool,
}

/// Runs step `step` on the blocks of layers `first_layer .. first_layer + n`,
/// where `mass` and `owner` hold exactly those layers (`n · layer_len` cells).
/// Both ends of the range must be block boundaries of this step
/// ([`is_block_boundary`]); blocks are then wholly inside.
///
/// # Panics
/// If the slices are not whole layers or the range is not block-aligned: a
/// caller bug, never an input error.
pub fn step_layers(
    dims: &Dims,
    p: &Params,
    step: u64,
    mass: &mut [u32],
    owner: &[u8],
    first_layer: usize,
) -> LayerOutcome {
    step_layers_with(dims, p, step, mass, owner, first_layer, None)
}

/// [`step_layers`] that skips the block lines `activity` knows to be quiet
/// and records which lines it found quiet or moved (see [`Activity`]). The
/// same bits as [`step_layers`] as long as every write to the lattice from
/// outside the automaton since `activity` was made is told to it
/// (`Activity::touch_*`); `activity` must describe `dims`.
pub fn step_layers_tracked(
    dims: &Dims,
    p: &Params,
    step: u64,
    mass: &mut [u32],
    owner: &[u8],
    first_layer: usize,
    activity: &Activity,
) -> LayerOutcome {
    assert_eq!(activity.dims(), *dims, "activity of another lattice shape");
    step_layers_with(dims, p, step, mass, owner, first_layer, Some(activity))
}

fn step_layers_with(
    dims: &Dims,
    p: &Params,
    step: u64,
    mass: &mut [u32],
    owner: &[u8],
    first_layer: usize,
    activity: Option<&Activity>,
) -> LayerOutcome {
    let ll = dims.layer_len();
    assert_eq!(mass.len() % ll, 0, "mass slice is not whole layers");
    assert_eq!(mass.len(), owner.len(), "mass and owner slices differ");
    let o = (step & 1) as usize;
    let end = first_layer + mass.len() / ll;
    assert!(end <= dims.layers(), "layer range past the lattice");
    assert!(
        is_block_boundary(dims, o, first_layer) && is_block_boundary(dims, o, end),
        "layers {first_layer}..{end} are not block-aligned for step {step}"
    );
    walk_with(dims, p, step, mass, owner, first_layer..end, activity, lanes_in_use())
}

/// The walk of [`step_layers_with`] on the lanes of `lanes`.
#[allow(clippy::too_many_arguments)]
fn walk_with(
    dims: &Dims,
    p: &Params,
    step: u64,
    mass: &mut [u32],
    owner: &[u8],
    layers: Range<usize>,
    activity: Option<&Activity>,
    lanes: LaneKind,
) -> LayerOutcome {
    // One monomorphised walk per rule keeps the rule's match out of the loop.
    match p.rule {
        Rule::Arata => walk::<{ Rule::Arata as u8 }>(dims, p, step, mass, owner, layers, activity, lanes),
        Rule::Bingham => walk::<{ Rule::Bingham as u8 }>(dims, p, step, mass, owner, layers, activity, lanes),
        Rule::Sorted => walk::<{ Rule::Sorted as u8 }>(dims, p, step, mass, owner, layers, activity, lanes),
        Rule::Prorata => walk::<{ Rule::Prorata as u8 }>(dims, p, step, mass, owner, layers, activity, lanes),
    }
}

/// The layers' block lines, in order; each line runs on `lanes`
/// ([`tracked`]). The walk itself holds no lane code, so it is compiled
/// once whatever the lanes.
#[allow(clippy::too_many_arguments)]
fn walk<const RULE: u8>(
    dims: &Dims,
    p: &Params,
    step: u64,
    mass: &mut [u32],
    owner: &[u8],
    layers: Range<usize>,
    activity: Option<&Activity>,
    lanes: LaneKind,
) -> LayerOutcome {
    let (first_layer, end) = (layers.start, layers.end);
    let ll = dims.layer_len();
    let o = (step & 1) as usize;
    let nx = dims.nx();
    let base_index = first_layer * ll;
    let full_rows = if dims.rank() == 2 { 2 } else { 4 };
    let mut ctx = Ctx::<RULE> { p, step, mass, owner, nx, o, base_index, full_rows, moved: false, activity };
    let mut v = first_layer;
    while v < end {
        if dims.rank() == 2
            && let Some(a) = activity
        {
            // Runs of quiet lines are skipped a word of flags at a time.
            // Line j starts at layer 2j − o (the clipped line 0 at 0).
            let first = (v + o) / 2;
            let lines = (end - 1 + o) / 2 + 1;
            match a.next_active(o, first, lines) {
                Some(j) => v = (2 * j).saturating_sub(o),
                None => break,
            }
        }
        let v_next = if v == 0 && o == 1 { 1 } else { (v + 2).min(end) };
        let local = (v - first_layer) * ll;
        if dims.rank() == 2 {
            let (nr, rows, map_rows) = if v_next - v == 2 {
                (2, [local, local + nx, 0, 0], [v, v + 1, 0, 0])
            } else {
                (1, [local, 0, 0, 0], [v, 0, 0, 0])
            };
            tracked(&mut ctx, activity, v..v_next, 0..1, Rows { nr, rows, map_rows }, lanes);
        } else {
            let ny = dims.ny();
            let lines_y = (ny + o).div_ceil(2);
            let base = activity.map_or(0, |a| a.first_line(o, v));
            let mut jy = 0;
            loop {
                // A line known quiet costs a bit of a flag word, before
                // its rows are even listed.
                if let Some(a) = activity {
                    match a.next_active(o, base + jy, base + lines_y) {
                        Some(line) => jy = line - base,
                        None => break,
                    }
                } else if jy >= lines_y {
                    break;
                }
                let ya = (2 * jy).saturating_sub(o);
                let yb = (2 * jy + 2 - o).min(ny);
                let mut rows = [0usize; 4];
                let mut map_rows = [0usize; 4];
                let mut nr = 0;
                for z in v..v_next {
                    for y in ya..yb {
                        rows[nr] = local + (z - v) * ll + y * nx;
                        map_rows[nr] = z * ny + y;
                        nr += 1;
                    }
                }
                tracked(&mut ctx, activity, v..v_next, ya..yb, Rows { nr, rows, map_rows }, lanes);
                jy += 1;
            }
        }
        v = v_next;
    }
    LayerOutcome { moved: ctx.moved }
}

/// One block line's rows: `rows[..nr]` (local offsets) and `map_rows[..nr]`
/// (rows of the lattice), as [`Ctx::line`] takes them.
#[derive(Clone, Copy)]
struct Rows {
    nr: usize,
    rows: [usize; 4],
    map_rows: [usize; 4],
}

/// Steps one block line (layers `zs`, rows `ys` in 3D) on `lanes` and
/// tells `activity` what it found. The walk calls it only for lines the
/// activity does not know quiet (`Activity::next_active`).
#[inline(always)]
fn tracked<const RULE: u8>(
    ctx: &mut Ctx<'_, RULE>,
    activity: Option<&Activity>,
    zs: Range<usize>,
    ys: Range<usize>,
    rows: Rows,
    lanes: LaneKind,
) {
    let o = ctx.o;
    if let Some(a) = activity {
        debug_assert!(!a.is_quiet(o, zs.start, ys.start), "a quiet line reached the walk");
    }
    let moved_before = std::mem::replace(&mut ctx.moved, false);
    match rows.nr {
        1 => run_on(lanes, Line::<RULE, 1> { ctx: &mut *ctx, rows }),
        2 => run_on(lanes, Line::<RULE, 2> { ctx: &mut *ctx, rows }),
        _ => run_on(lanes, Line::<RULE, 4> { ctx: &mut *ctx, rows }),
    }
    if let Some(a) = activity {
        if ctx.moved {
            a.moved(o, zs, ys);
        } else {
            a.set_quiet(o, zs.start, ys.start);
        }
    }
    ctx.moved |= moved_before;
}

/// One block line, to run on the chosen lanes: `simd::run_on` compiles it
/// once per kind of lanes, in a function of its own (one call per line),
/// with everything below it that does lane operations `#[inline(always)]`
/// and no closure holding any (a closure is a function of its own,
/// compiled without the lanes' instructions unless LLVM inlines it).
struct Line<'c, 'a, const RULE: u8, const NR: usize> {
    ctx: &'c mut Ctx<'a, RULE>,
    rows: Rows,
}

impl<const RULE: u8, const NR: usize> LaneWork for Line<'_, '_, RULE, NR> {
    type Output = ();
    #[inline(always)]
    fn run<V: Lanes>(self) {
        debug_assert_eq!(self.rows.nr, NR);
        self.ctx.line::<V, NR>(self.rows.rows, self.rows.map_rows);
    }
}

struct Ctx<'a, const RULE: u8> {
    p: &'a Params,
    step: u64,
    mass: &'a mut [u32],
    owner: &'a [u8],
    nx: usize,
    o: usize,
    /// Linear index of the first cell of `mass`: keys are global indices.
    base_index: usize,
    /// Rows of a block that lies wholly inside the lattice.
    full_rows: usize,
    moved: bool,
    /// Where the donor maps are kept, if the caller keeps any.
    activity: Option<&'a Activity>,
}

impl<const RULE: u8> Ctx<'_, RULE> {
    /// One line of blocks along x whose cells lie in the `NR` rows starting at
    /// `rows[..NR]` (local offsets, increasing: that is increasing local index),
    /// rows `map_rows[..NR]` of the lattice (linear index / `nx`).
    ///
    /// With an activity, a line whose rows all have donor maps goes from
    /// donor to donor ([`Ctx::sparse_line`]); any other is read whole
    /// ([`Ctx::dense_line`]), after which its rows get maps if it proved
    /// sparse, or lose them if it moved and did not.
    #[inline(always)]
    fn line<V: Lanes, const NR: usize>(&mut self, rows: [usize; 4], map_rows: [usize; 4]) {
        let Some(a) = self.activity else {
            self.dense_line::<V, NR>(&rows, &mut HotSegments::default());
            return;
        };
        let t = self.p.threshold;
        let nx = self.nx;
        let map_rows = &map_rows[..NR];
        if map_rows.iter().all(|&row| a.donors_known(row, t)) {
            let grouped = self.sparse_line::<V, NR>(a, &rows, map_rows);
            // A line that took mostly lane groups is cheaper read whole
            // than kept mapped.
            if 2 * grouped * 2 * LANES > nx {
                for &row in map_rows {
                    a.drop_map_dense(row);
                }
            }
            return;
        }
        // `tracked` cleared `moved` for this line.
        debug_assert!(!self.moved);
        let mut hot = HotSegments::default();
        self.dense_line::<V, NR>(&rows, &mut hot);
        if hot.count <= HOT_MAX && a.may_map(map_rows) {
            // Not every row had a map (else the sparse walk ran). Cells
            // outside the hot segments were at most T and did not change:
            // their bits are 0.
            for (&r, &row) in rows[..NR].iter().zip(map_rows) {
                a.clear_map(row, t);
                for &(xa, xb) in &hot.ranges[..hot.count] {
                    a.remap(row, xa, &self.mass[r + xa..r + xb], t);
                }
            }
        } else if self.moved {
            for &row in map_rows {
                a.drop_map(row);
            }
        }
    }

    /// The line's blocks that hold a donor, found through the rows' donor
    /// maps, which it keeps exact: a run of eight blocks with at least
    /// [`GROUP_MIN_DONOR_BLOCKS`] of them goes through a lane group, any
    /// other such block alone. Returns how many lane groups it ran.
    #[inline(always)]
    fn sparse_line<V: Lanes, const NR: usize>(&mut self, a: &Activity, rows: &[usize; 4], map_rows: &[usize]) -> usize {
        let t = self.p.threshold;
        let (nx, o) = (self.nx, self.o);
        let words = a.map_words();
        // The donor bits of the line's rows together, word `w`.
        let word = |w: usize| map_rows.iter().fold(0u64, |d, &row| d | a.donor_word(row, w));
        let lanes = t < SMALL_THRESHOLD && NR == self.full_rows;
        let mut grouped = 0;
        // Cells below `x` are done; every loop turn moves it past a donor.
        let mut x = 0usize;
        let mut w = 0usize;
        let mut bits = if words > 0 { word(0) } else { 0 };
        loop {
            // The next donor cell at or after x.
            bits &= u64::MAX << (x % 64);
            while bits == 0 {
                w += 1;
                if w >= words {
                    return grouped;
                }
                bits = word(w);
            }
            let xd = 64 * w + bits.trailing_zeros() as usize;
            // Its block k covers [2k − o, 2k − o + 2) ∩ [0, nx).
            let k = (xd + o) / 2;
            let start = (2 * k).wrapping_sub(o);
            let mut done = false;
            if lanes && 2 * k >= o && start + 2 * LANES <= nx {
                // Mostly within the word at hand (already read; its cells
                // below `start` are no donors or done).
                let cells = if start / 64 == w && start % 64 + 2 * LANES <= 64 {
                    (bits >> (start % 64)) as u32 & 0xFFFF
                } else {
                    window(&word, start, 2 * LANES)
                };
                let donor_blocks = ((cells | cells >> 1) & 0x5555).count_ones() as usize;
                if donor_blocks >= GROUP_MIN_DONOR_BLOCKS
                    && rows[..NR]
                        .iter()
                        .all(|&r| self.owner[r + start..r + start + 2 * LANES].iter().fold(0, |a, &w| a | w) == FREE)
                {
                    let moved = if NR == 2 { self.group::<V>(rows, start) } else { self.group_3d::<V>(rows, start) };
                    if moved {
                        for (&r, &row) in rows[..NR].iter().zip(map_rows) {
                            a.remap(row, start, &self.mass[r + start..r + start + 2 * LANES], t);
                        }
                    }
                    grouped += 1;
                    x = start + 2 * LANES;
                    done = true;
                }
            }
            if !done {
                let xa = (2 * k).saturating_sub(o);
                let xb = (2 * k + 2 - o).min(nx);
                let interior = 2 * k >= o && start + 2 <= nx;
                let moved = if NR == self.full_rows && interior && self.free(&rows[..NR], start) {
                    if NR == 2 { self.full::<4>(rows, start) } else { self.full::<8>(rows, start) }
                } else {
                    self.block::<NR>(rows, k)
                };
                if moved {
                    for (&r, &row) in rows[..NR].iter().zip(map_rows) {
                        a.remap(row, xa, &self.mass[r + xa..r + xb], t);
                    }
                }
                x = xb;
            }
            if x >= nx {
                return grouped;
            }
            if x / 64 != w {
                w = x / 64;
                bits = word(w);
            }
        }
    }

    /// The whole line, segment by segment; the cells of its segments that
    /// held a donor go to `hot`.
    #[inline(always)]
    fn dense_line<V: Lanes, const NR: usize>(&mut self, rows: &[usize; 4], hot: &mut HotSegments) {
        let t = self.p.threshold;
        let nx = self.nx;
        // Block k covers x in [2k - o, 2k - o + 2) ∩ [0, nx).
        let nblocks = (nx + self.o).div_ceil(2);
        // A line with no donor (most of a settling lattice) costs one scan
        // of its rows, in chunks long enough to run at the vector units'
        // speed; a dense line stops at its first chunk with a donor.
        if !rows.iter().take(NR).any(|&r| has_donor(&self.mass[r..r + nx], t)) {
            return;
        }
        let mut k0 = 0;
        while k0 < nblocks {
            // On odd steps block 0 is a clipped one-cell-wide block: alone in
            // its segment, it leaves the others starting at a full block,
            // so that two lane groups fit each of them and only the line's
            // last group holds a clipped block.
            let k1 = if k0 == 0 && self.o == 1 { 1 } else { (k0 + SEGMENT_BLOCKS).min(nblocks) };
            let xa = (2 * k0).saturating_sub(self.o);
            let xb = (2 * k1 - self.o).min(nx);
            if segment_peak::<V>(self.mass, &rows[..NR], xa, xb) > t {
                hot.push(xa, xb);
                // One vectorised check of the segment's owners lets every
                // interior block of a wall-free segment skip its own.
                let mut walls = 0u8;
                for r in rows.iter().take(NR) {
                    walls |= self.owner[r + xa..r + xb].iter().fold(0, |a, &b| a | b);
                }
                let fast = NR == self.full_rows;
                if t < SMALL_THRESHOLD {
                    // Every block goes through a lane group: eight full free
                    // blocks through the plain one, anything else (line ends,
                    // clipped rows, walls, a short run) through the masked one.
                    let mut k = k0;
                    while k < k1 {
                        if k + 1 == k1 {
                            // One block left: not worth a group of eight.
                            self.block::<NR>(rows, k);
                            break;
                        }
                        let x = (2 * k).wrapping_sub(self.o);
                        if fast && walls == 0 && 2 * k >= self.o && k + LANES <= k1 && x + 2 * LANES <= nx {
                            if NR == 2 {
                                self.group::<V>(rows, x);
                            } else {
                                self.group_3d::<V>(rows, x);
                            }
                        } else if self.full_rows == 2 {
                            self.group_masked::<V, NR, 2, 4>(rows, k, k1);
                        } else {
                            self.group_masked::<V, NR, 4, 8>(rows, k, k1);
                        }
                        k += LANES;
                    }
                    k0 = k1;
                    continue;
                }
                let mut k = k0;
                while k < k1 {
                    let x = (2 * k).wrapping_sub(self.o);
                    let interior = 2 * k >= self.o && x + 2 <= nx;
                    if fast && interior && (walls == 0 || self.free(&rows[..NR], x)) {
                        if NR == 2 {
                            self.full::<4>(rows, x);
                        } else {
                            self.full::<8>(rows, x);
                        }
                    } else {
                        self.block::<NR>(rows, k);
                    }
                    k += 1;
                }
            }
            k0 = k1;
        }
    }

    /// Eight full, free 2D blocks from `x`, one per SIMD lane.
    #[inline(always)]
    fn group<V: Lanes>(&mut self, rows: &[usize; 4], x: usize) -> bool {
        let key0 = (self.base_index + rows[0] + x) as u64;
        let moved = group8::<V, 2, 4, RULE>(self.p, self.step, key0, self.mass, &[rows[0] + x, rows[1] + x]);
        self.moved |= moved;
        moved
    }

    /// Eight full, free 3D blocks from `x`, one per SIMD lane.
    #[inline(always)]
    fn group_3d<V: Lanes>(&mut self, rows: &[usize; 4], x: usize) -> bool {
        let key0 = (self.base_index + rows[0] + x) as u64;
        let moved = group8::<V, 4, 8, RULE>(self.p, self.step, key0, self.mass, &rows.map(|r| r + x));
        self.moved |= moved;
        moved
    }

    /// Blocks `k .. min(k + 8, k1)` through the masked lane group: the `NR`
    /// present rows go to slots `0..NR` of `S`, cells outside the lattice,
    /// past block `k1` or not free are non-members (see `lanes`).
    #[inline(always)]
    fn group_masked<V: Lanes, const NR: usize, const S: usize, const C: usize>(
        &mut self,
        rows: &[usize; 4],
        k: usize,
        k1: usize,
    ) {
        // Block 0 of an odd step (clipped on the left) has a segment of its
        // own, so the group starts inside the lattice: cells `x0 .. x0 + w`.
        debug_assert!(2 * k >= self.o);
        let x0 = 2 * k - self.o;
        let w = ((2 * k1 - self.o).min(self.nx) - x0).min(2 * LANES);
        let mut cells = [[0u32; 2 * LANES]; S];
        let mut member = [[0u32; 2 * LANES]; S];
        for s in 0..NR {
            let r = rows[s] + x0..rows[s] + x0 + w;
            cells[s][..w].copy_from_slice(&self.mass[r.clone()]);
            for (m, &o) in member[s][..w].iter_mut().zip(&self.owner[r]) {
                *m = if o == FREE { u32::MAX } else { 0 };
            }
        }
        let key0 = (self.base_index + rows[0] + x0) as u64;
        if group8_masked::<V, S, C, RULE>(self.p, self.step, key0, &mut cells, &member) {
            self.moved = true;
            for s in 0..NR {
                self.mass[rows[s] + x0..rows[s] + x0 + w].copy_from_slice(&cells[s][..w]);
            }
        }
    }

    /// Whether the two cells at `x, x+1` of every row are free.
    #[inline(always)]
    fn free(&self, rows: &[usize], x: usize) -> bool {
        rows.iter().all(|&r| self.owner[r + x] | self.owner[r + x + 1] == 0)
    }

    /// A full block of `N = 2·rows` free cells, by the branch-free kernel.
    #[inline(always)]
    fn full<const N: usize>(&mut self, rows: &[usize; 4], x: usize) -> bool {
        let mut m = [0u32; N];
        for (j, mj) in m.iter_mut().enumerate() {
            *mj = self.mass[rows[j / 2] + x + (j & 1)];
        }
        let key = (self.base_index + rows[0] + x) as u64;
        let moved = full_block::<N, RULE>(self.p, self.step, key, &mut m);
        if moved {
            self.moved = true;
            for (j, &mj) in m.iter().enumerate() {
                self.mass[rows[j / 2] + x + (j & 1)] = mj;
            }
        }
        moved
    }

    /// [`full_block`] on the first `N` of `m`, members in local-index order.
    #[inline(always)]
    fn members<const N: usize>(&self, m: &mut [u32; MAX_MEMBERS], key: u64) -> bool {
        let mut mm: [u32; N] = m[..N].try_into().expect("N members");
        let moved = full_block::<N, RULE>(self.p, self.step, key, &mut mm);
        m[..N].copy_from_slice(&mm);
        moved
    }

    #[inline(always)]
    fn block<const NR: usize>(&mut self, rows: &[usize; 4], k: usize) -> bool {
        let t = self.p.threshold;
        let xa = (2 * k).saturating_sub(self.o);
        let xb = (2 * k + 2 - self.o).min(self.nx);
        let mut any_donor = false;
        for r in rows.iter().take(NR) {
            for x in xa..xb {
                any_donor |= self.mass[r + x] > t;
            }
        }
        if !any_donor {
            return false;
        }
        let mut m = [0u32; MAX_MEMBERS];
        let mut idx = [0usize; MAX_MEMBERS];
        let mut count = 0;
        for r in rows.iter().take(NR) {
            for x in xa..xb {
                let i = r + x;
                if self.owner[i] == FREE {
                    m[count] = self.mass[i];
                    idx[count] = i;
                    count += 1;
                }
            }
        }
        let key = (self.base_index + rows[0] + xa) as u64;
        // The branch-free kernel takes any members in local-index order; the
        // usual shapes of clipped blocks (2 and 4 cells) and walled 3D
        // blocks with all 8 free go through it.
        let moved = match count {
            2 => self.members::<2>(&mut m, key),
            4 => self.members::<4>(&mut m, key),
            8 => self.members::<8>(&mut m, key),
            _ => redistribute(self.p, self.step, key, &mut m, count),
        };
        if moved {
            self.moved = true;
            for c in 0..count {
                self.mass[idx[c]] = m[c];
            }
        }
        moved
    }
}

/// Runs step `step` on the whole lattice; returns whether any block moved.
pub fn step(lattice: &mut Lattice, p: &Params, step: u64) -> bool {
    let dims = lattice.dims();
    let (mass, owner) = lattice.parts_mut();
    step_layers(&dims, p, step, mass, owner, 0).moved
}

/// Runs step `step` on the whole lattice, skipping what `activity` knows
/// quiet (see [`step_layers_tracked`]); returns whether any block moved.
pub fn step_tracked(lattice: &mut Lattice, p: &Params, step: u64, activity: &Activity) -> bool {
    let dims = lattice.dims();
    let (mass, owner) = lattice.parts_mut();
    step_layers_tracked(&dims, p, step, mass, owner, 0, activity).moved
}

/// Runs steps `start .. start + count`.
pub fn run(lattice: &mut Lattice, p: &Params, start: u64, count: u64) {
    // The lattice is this call's alone, so what the steps learn about quiet
    // lines holds until it returns.
    let activity = Activity::new(&lattice.dims());
    for s in start..start + count {
        step_tracked(lattice, p, s, &activity);
    }
}

/// The result of a run until stable (SPEC §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stabilization {
    /// Steps run, the final two quiet steps included when stable.
    pub steps: u64,
    /// Whether two consecutive quiet steps were seen within the cap.
    pub stable: bool,
}

/// Tracks SPEC §3's stability: two consecutive steps without a move.
#[derive(Clone, Copy, Debug, Default)]
pub struct StabilityTracker {
    quiet_streak: u32,
}

impl StabilityTracker {
    /// Records one step; returns true once the lattice is stable.
    pub fn record(&mut self, moved: bool) -> bool {
        self.quiet_streak = if moved { 0 } else { self.quiet_streak + 1 };
        self.quiet_streak >= 2
    }
}

/// Runs from step `start` until stable or `max_steps` steps have run.
pub fn stabilize(lattice: &mut Lattice, p: &Params, start: u64, max_steps: u64) -> Stabilization {
    stabilize_with(lattice, p, start, max_steps, &Activity::new(&lattice.dims()))
}

/// [`stabilize`] with what `activity` knows (see [`step_tracked`]).
fn stabilize_with(lattice: &mut Lattice, p: &Params, start: u64, max_steps: u64, activity: &Activity) -> Stabilization {
    let mut tracker = StabilityTracker::default();
    for n in 0..max_steps {
        if tracker.record(step_tracked(lattice, p, start + n, activity)) {
            return Stabilization { steps: n + 1, stable: true };
        }
    }
    Stabilization { steps: max_steps, stable: false }
}

/// Something that runs the automaton on a lattice: the sequential core here,
/// the threaded engine elsewhere. Both must give the same bits.
pub trait Automaton {
    /// Runs from step `start` until stable or `max_steps` steps (SPEC §3).
    /// An error means the automaton failed (a threaded one lost a worker);
    /// the lattice is then not to be trusted.
    fn stabilize(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
    ) -> crate::Result<Stabilization>;

    /// [`Automaton::stabilize`] that skips what `activity` knows quiet and
    /// keeps it up to date (see [`step_layers_tracked`]): every write to
    /// the lattice since `activity` was made must have been told to it.
    /// An automaton that keeps no activity runs as `stabilize` does and
    /// leaves `activity` knowing nothing.
    fn stabilize_tracked(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
        activity: &Activity,
    ) -> crate::Result<Stabilization> {
        let run = self.stabilize(lattice, p, start, max_steps);
        activity.touch_all();
        run
    }
}

/// The single-threaded automaton of this crate.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sequential;

impl Automaton for Sequential {
    fn stabilize(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
    ) -> crate::Result<Stabilization> {
        Ok(stabilize(lattice, p, start, max_steps))
    }

    fn stabilize_tracked(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
        activity: &Activity,
    ) -> crate::Result<Stabilization> {
        if activity.dims() != lattice.dims() {
            return Err(crate::ClayError::param("activity", "describes a lattice of another shape"));
        }
        Ok(stabilize_with(lattice, p, start, max_steps, activity))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rule::{AlphaQ16, splitmix64};

    /// `count` steps of `lattice` on the lanes of `kind`, through the walk
    /// [`step_layers_with`] runs (tracked by an activity or not): the
    /// masses after each step.
    fn steps(kind: LaneKind, mut lattice: Lattice, p: &Params, count: u64, tracked: bool) -> Vec<Vec<u32>> {
        let dims = lattice.dims();
        let activity = Activity::new(&dims);
        let mut after = Vec::new();
        for step in 0..count {
            let (mass, owner) = lattice.parts_mut();
            let activity = if tracked { Some(&activity) } else { None };
            walk_with(&dims, p, step, mass, owner, 0..dims.layers(), activity, kind);
            after.push(lattice.mass().to_vec());
        }
        after
    }

    /// A lattice of `dims`: dense (masses around `t`), or sparse (a few
    /// spots far above it), with walls in one cell of `wall_every` or none.
    fn lattice(dims: Dims, t: u32, dense: bool, wall_every: u64, z: &mut u64) -> Lattice {
        let mut mass = Vec::with_capacity(dims.len());
        let mut wall = Vec::with_capacity(dims.len());
        for _ in 0..dims.len() {
            *z = splitmix64(*z);
            let is_wall = wall_every != 0 && (*z >> 7).is_multiple_of(wall_every);
            let m = if dense {
                (*z >> 20) % (2 * t as u64 + 3)
            } else if (*z).is_multiple_of(61) {
                40 * t as u64 + 7
            } else {
                0
            };
            wall.push(is_wall as u8);
            mass.push(if is_wall { 0 } else { m as u32 });
        }
        Lattice::from_parts(dims, mass, Some(wall)).expect("a valid lattice")
    }

    /// Every lane type (AVX2, and AVX-512 where the CPU has it) walks every
    /// rule to the bits of the plain arrays, step by step: 2D and 3D, sides
    /// that clip blocks and groups, walls, dense lattices (lane groups) and
    /// sparse ones (donor maps, lone blocks), with and without an activity.
    #[test]
    fn every_lane_type_walks_the_same_bits() {
        let kinds = crate::simd::kinds_to_test();
        let mut z = 3u64;
        let shapes = [Dims::new2(70, 37), Dims::new2(16, 16), Dims::new3(35, 20, 13), Dims::new3(18, 16, 16)];
        for (case, dims) in shapes.into_iter().cycle().take(32).enumerate() {
            let dims = dims.expect("valid sides");
            let rule = Rule::ALL[case % 4];
            let t = [3, 100, 1000, 250][case / 4 % 4];
            let (dense, wall_every) = [(true, 0), (true, 13), (false, 0), (false, 29)][case / 8 % 4];
            z = splitmix64(z);
            // From 1/4 up, so that Arata's donors of small masses give.
            let alpha = AlphaQ16::new(16384 + (z >> 48) as u32 % 49152).expect("alpha in range");
            let p = Params::new(rule, t).with_seed(z).with_alpha(alpha);
            let start = lattice(dims, t, dense, wall_every, &mut z);
            let total: u64 = start.mass().iter().map(|&m| m as u64).sum();
            let want = steps(LaneKind::Portable, start.clone(), &p, 6, false);
            let what = format!("case {case}: {dims} {rule} T {t} dense {dense} walls {wall_every}");
            assert!(want[0] != start.mass(), "{what}: the first step moves clay");
            for after in &want {
                assert_eq!(after.iter().map(|&m| m as u64).sum::<u64>(), total, "{what}: mass conserved");
            }
            for &kind in &kinds {
                for tracked in [false, true] {
                    for (k, (got, want)) in steps(kind, start.clone(), &p, 6, tracked).iter().zip(&want).enumerate() {
                        let cell = got.iter().zip(want).position(|(g, w)| g != w);
                        assert_eq!(
                            cell, None,
                            "{what}: {kind:?}, tracked {tracked}: the first cell that differs after step {k}"
                        );
                    }
                }
            }
        }
    }
}
