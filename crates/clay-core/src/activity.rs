//! Which block lines are known to be quiet, kept between steps so that a
//! settling lattice costs what still moves, not what it holds.
//!
//! A *block line* of a step of parity `o` is the line of blocks along `x`
//! that `step::step_layers` walks as one unit: in 2D the blocks of rows
//! `[v, v + 2)` (the clipped `[0, 1)` on odd steps, `[L − 1, L)` at an odd
//! top), in 3D those of one pair of `z` layers and one pair of `y` rows.
//! Its index among the lines of parity `o` is `(v + o) / 2` (in 3D
//! `((z + o) / 2, (y + o) / 2)`), so a row belongs to exactly one line of
//! each parity.
//!
//! # Why skipping a quiet line is exact
//!
//! Whether a block changes at a step depends on its members' masses alone,
//! never on the step index: a block with no donor or no acceptor does not
//! change, and one with both changes a donor (under `bingham`, `sorted` and
//! `prorata` a donor ends at `T`; under `arata` the blocks whose donors all
//! give 0 keep every mass, whatever the remainder's hash). So a line that
//! moved nothing at one step of its parity moves nothing at any later step
//! of that parity as long as none of its cells (masses or owners) changed,
//! and it can be skipped without being read.
//!
//! A line's flag is set only by the step that found it quiet. It is
//! cleared by whatever may change one of its cells: a step of the other
//! parity whose line overlaps it and moved (`Activity::moved`, called by
//! the walk), or a write from outside the automaton ([`Activity::touch_rows`]
//! and friends: tool operations, replays, restored states). A new
//! `Activity` knows nothing: every line is active until stepped once.
//!
//! # Donor maps
//!
//! A line that is not quiet may still hold only a few donors: a settling
//! lattice's overload sits in a handful of blocks. Blocks without a donor
//! never change (above), so a step only needs the blocks holding a cell
//! above `T`. Per row the activity may keep a *donor map*, one bit per
//! cell, set iff its mass is above `T`, for the `T` it was made with
//! (`Activity::donors_known`): the step then goes from donor to donor
//! instead of reading the line. The walk keeps a map exact as it moves
//! clay (`step`'s sparse line); a map it cannot keep cheaply (a dense
//! line) is dropped, and so is every map of a row written from outside
//! (the `touch_*` calls). A dropped map is rebuilt by the next step that
//! reads the row and finds its line sparse, unless the row is waiting.
//!
//! A row *waits* some visits of its lines before it may get a map: a map
//! made and dropped at the next visit costs more than reading the row
//! whole both times. The visits counted are those that read the row whole
//! and find its line sparse enough for maps. A row waits `FIRST_WAIT` of
//! them when the activity knows nothing (a fresh or restored lattice is
//! dense where it holds clay), and after each map dropped because its
//! line proved dense it waits twice as long as after the previous one, up
//! to `MAX_WAIT`. Waiting costs time only: a waiting row is read whole, as
//! a row without a map always is.
//!
//! # Threads
//!
//! Flags and maps are atomics, so workers of the threaded engine share one
//! `Activity` through `&`. The relaxed orderings suffice: a flag of line
//! `X` is only touched by `X`'s own steps and by the steps of the other
//! parity that touch `X`'s rows, and those are already ordered by whatever
//! orders the accesses to the rows themselves (the engine's token handoff:
//! every block sees the state before its step). The same holds for a row's
//! map and its wait. Flags of neighbouring lines share a word, which two workers may
//! change at once: those changes are atomic read-modify-writes.

use std::ops::Range;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};

use crate::lattice::Dims;

/// What stepping a line that is not known quiet costs beyond its blocks,
/// in blocks ([`Activity::work_per_layer`]).
pub const LINE_WORK: u32 = 2;

/// Per parity and block line: known quiet (see the module docs).
#[derive(Debug)]
pub struct Activity {
    dims: Dims,
    /// `quiet[o][line]`, lines in `(z-pair, y-pair)` order (`y-pair` only
    /// in 2D).
    quiet: [LineFlags; 2],
    /// Lines of parity `o` per pair of layers (the `y` pairs; 1 in 2D).
    per_pair: [usize; 2],
    /// Per row, `T + 1` when `donors` holds the row's map for threshold
    /// `T`; 0 when the row has none.
    map_threshold: Box<[AtomicU64]>,
    /// Per row, `words` words: bit `x % 64` of word `x / 64` is cell `x`.
    donors: Box<[AtomicU64]>,
    /// Words per row: `⌈nx / 64⌉`.
    words: usize,
    /// Per row, the map back-off (module docs, "Donor maps"): the visits
    /// it still waits before it may get a map (low 16 bits) and how many of
    /// its maps were dropped because their line proved dense (high 16).
    backoff: Box<[AtomicU32]>,
}

/// Visits a row waits before its first map, and after its first map
/// dropped for density; each later such drop doubles it.
const FIRST_WAIT: u32 = 2;
/// The longest wait, in visits.
const MAX_WAIT: u32 = 64;

/// Lines of parity `o` along an axis of `n` cells: the pairs `[2k − o, 2k − o + 2)`
/// that meet `[0, n)`.
fn pairs(n: usize, o: usize) -> usize {
    (n + o).div_ceil(2)
}

impl Activity {
    /// Nothing known yet: every line is stepped until it is found quiet.
    pub fn new(dims: &Dims) -> Activity {
        let per_pair = |o| if dims.rank() == 2 { 1 } else { pairs(dims.ny(), o) };
        let lines = |o| pairs(dims.layers(), o) * per_pair(o);
        let words = dims.nx().div_ceil(64);
        let rows = dims.len() / dims.nx();
        let zeros = |n| (0..n).map(|_| AtomicU64::new(0)).collect::<Box<[AtomicU64]>>();
        Activity {
            dims: *dims,
            quiet: [LineFlags::new(lines(0)), LineFlags::new(lines(1))],
            per_pair: [per_pair(0), per_pair(1)],
            map_threshold: zeros(rows),
            donors: zeros(rows * words),
            words,
            backoff: (0..rows).map(|_| AtomicU32::new(FIRST_WAIT)).collect(),
        }
    }

    /// The lattice shape this activity describes.
    pub fn dims(&self) -> Dims {
        self.dims
    }

    /// The line of parity `o` holding layer `z` and (3D) row `y`.
    #[inline]
    fn line_of(&self, o: usize, z: usize, y: usize) -> usize {
        let jy = if self.dims.rank() == 2 { 0 } else { (y + o) / 2 };
        (z + o) / 2 * self.per_pair[o] + jy
    }

    /// Whether the line of parity `o` starting at layer `z` (and, in 3D,
    /// row `y`) is known quiet.
    #[inline]
    pub(crate) fn is_quiet(&self, o: usize, z: usize, y: usize) -> bool {
        self.quiet[o].get(self.line_of(o, z, y))
    }

    /// That line was stepped and moved nothing.
    #[inline]
    pub(crate) fn set_quiet(&self, o: usize, z: usize, y: usize) {
        self.quiet[o].set(self.line_of(o, z, y));
    }

    /// A line of parity `o` over layers `zs` and (3D) rows `ys` moved: the
    /// lines of the other parity that share its cells must be stepped again.
    #[inline]
    pub(crate) fn moved(&self, o: usize, zs: Range<usize>, ys: Range<usize>) {
        let q = 1 - o;
        let ys = if self.dims.rank() == 2 { 0..1 } else { ys };
        for jz in (zs.start + q) / 2..=(zs.end - 1 + q) / 2 {
            for jy in (ys.start + q) / 2..=(ys.end - 1 + q) / 2 {
                self.quiet[q].clear(jz * self.per_pair[q] + jy);
            }
        }
    }

    /// Whether row `row` (linear index / `nx`) has a donor map for
    /// threshold `t`.
    #[inline]
    pub(crate) fn donors_known(&self, row: usize, t: u32) -> bool {
        self.map_threshold[row].load(Ordering::Relaxed) == t as u64 + 1
    }

    /// Word `w` of row `row`'s donor map (meaningful only while
    /// [`Activity::donors_known`]).
    #[inline]
    pub(crate) fn donor_word(&self, row: usize, w: usize) -> u64 {
        self.donors[row * self.words + w].load(Ordering::Relaxed)
    }

    /// Words per row of a donor map.
    #[inline]
    pub(crate) fn map_words(&self) -> usize {
        self.words
    }

    /// Row `row` gets a donor map for threshold `t` with no donor (the
    /// caller then sets the bits of any cell above `t`: [`Activity::remap`]).
    pub(crate) fn clear_map(&self, row: usize, t: u32) {
        for w in &self.donors[row * self.words..(row + 1) * self.words] {
            w.store(0, Ordering::Relaxed);
        }
        self.map_threshold[row].store(t as u64 + 1, Ordering::Relaxed);
    }

    /// Row `row`'s donor map, if any, is no longer to be trusted.
    #[inline]
    pub(crate) fn drop_map(&self, row: usize) {
        self.map_threshold[row].store(0, Ordering::Relaxed);
    }

    /// Row `row`'s map is dropped because its line proved dense: the row
    /// waits twice as long as after its previous such drop before it may
    /// get another.
    #[inline]
    pub(crate) fn drop_map_dense(&self, row: usize) {
        self.drop_map(row);
        let backoff = &self.backoff[row];
        let drops = (backoff.load(Ordering::Relaxed) >> 16).saturating_add(1).min(16);
        let wait = (FIRST_WAIT << (drops - 1)).min(MAX_WAIT);
        backoff.store(drops << 16 | wait, Ordering::Relaxed);
    }

    /// Whether rows `rows`, just read whole and found sparse, may get maps;
    /// a visit at which they may not counts towards each row's wait.
    #[inline]
    pub(crate) fn may_map(&self, rows: &[usize]) -> bool {
        let mut may = true;
        for &row in rows {
            let backoff = &self.backoff[row];
            let packed = backoff.load(Ordering::Relaxed);
            if packed & 0xFFFF > 0 {
                backoff.store(packed - 1, Ordering::Relaxed);
                may = false;
            }
        }
        may
    }

    /// Cells `x0 .. x0 + cells.len()` of row `row` (at most 64) now hold
    /// `cells`: their bits of the row's donor map follow.
    #[inline]
    pub(crate) fn remap(&self, row: usize, x0: usize, cells: &[u32], t: u32) {
        debug_assert!(cells.len() <= 64 && x0 + cells.len() <= self.dims.nx());
        let len = cells.len() as u32;
        let off = (x0 % 64) as u32;
        let bits = (donor_bits(cells, t) as u128) << off;
        let span = (u128::MAX >> (128 - len)) << off;
        let first = row * self.words + x0 / 64;
        let word = &self.donors[first];
        word.store(word.load(Ordering::Relaxed) & !(span as u64) | bits as u64, Ordering::Relaxed);
        if off + len > 64 {
            let word = &self.donors[first + 1];
            word.store(word.load(Ordering::Relaxed) & !((span >> 64) as u64) | (bits >> 64) as u64, Ordering::Relaxed);
        }
    }

    /// Cells of rows `rows` changed from outside the automaton (a row is a
    /// line of cells along `x`: linear index / `nx`, that is `y` in 2D and
    /// `y + ny·z` in 3D); rows past the lattice are ignored.
    pub fn touch_rows(&self, rows: Range<usize>) {
        let ny = if self.dims.rank() == 2 { 1 } else { self.dims.ny() };
        let end = rows.end.min(self.dims.len() / self.dims.nx());
        for r in rows.start..end {
            let (y, z) = if self.dims.rank() == 2 { (0, r) } else { (r % ny, r / ny) };
            for o in 0..2 {
                self.quiet[o].clear(self.line_of(o, z, y));
            }
            self.drop_map(r);
        }
    }

    /// Cells with linear indices `lo ..= hi` changed from outside (the span
    /// `Scene::take_touched` gives).
    pub fn touch_span(&self, lo: usize, hi: usize) {
        let nx = self.dims.nx();
        self.touch_rows(lo / nx..hi / nx + 1);
    }

    /// Layers `layers` changed from outside.
    pub fn touch_layers(&self, layers: Range<usize>) {
        let rows_per_layer = self.dims.layer_len() / self.dims.nx();
        self.touch_rows(layers.start * rows_per_layer..layers.end * rows_per_layer);
    }

    /// Anything may have changed: back to knowing nothing.
    pub fn touch_all(&self) {
        for flags in &self.quiet {
            flags.clear_all();
        }
        for t in self.map_threshold.iter() {
            t.store(0, Ordering::Relaxed);
        }
        for backoff in self.backoff.iter() {
            backoff.store(FIRST_WAIT, Ordering::Relaxed);
        }
    }

    /// Per layer, how many lines that hold it are not known quiet (both
    /// parities counted): where the next steps' work lies. Written into
    /// `out` (resized to the layer count).
    pub fn active_per_layer(&self, out: &mut Vec<u32>) {
        let layers = self.dims.layers();
        out.clear();
        out.resize(layers, 0);
        for (o, flags) in self.quiet.iter().enumerate() {
            let per = self.per_pair[o];
            for j in 0..flags.len / per {
                let active = flags.count_clear(j * per..(j + 1) * per) as u32;
                if active == 0 {
                    continue;
                }
                // Pair j of parity o holds layers [2j − o, 2j − o + 2) ∩ [0, L).
                let lo = (2 * j).saturating_sub(o);
                let hi = (2 * j + 2 - o).min(layers);
                for c in &mut out[lo..hi] {
                    *c += active;
                }
            }
        }
    }

    /// Per layer, an estimate of the next steps' work there in blocks
    /// stepped, under threshold `t`: per line not known quiet that holds
    /// it (both parities), [`LINE_WORK`] for the line itself plus, per row,
    /// its donors where the row has a map, or a quarter of its cells (a
    /// row read whole) where it has none. Written into `out` (resized to
    /// the layer count). What a split that follows the work weighs.
    pub fn work_per_layer(&self, t: u32, out: &mut Vec<u32>) {
        let layers = self.dims.layers();
        let nx = self.dims.nx();
        let ny = if self.dims.rank() == 2 { 1 } else { self.dims.ny() };
        out.clear();
        out.resize(layers, 0);
        let row_work = |row: usize| -> u32 {
            if self.donors_known(row, t) {
                let words = &self.donors[row * self.words..(row + 1) * self.words];
                words.iter().map(|w| w.load(Ordering::Relaxed).count_ones()).sum()
            } else {
                (nx / 4) as u32
            }
        };
        for (o, flags) in self.quiet.iter().enumerate() {
            let per = self.per_pair[o];
            let mut line = 0;
            while let Some(j) = flags.next_clear(line, flags.len) {
                line = j + 1;
                let (jz, jy) = (j / per, j % per);
                // Line (jz, jy) of parity o: layers [2jz − o, 2jz − o + 2) and
                // (3D) rows y in [2jy − o, 2jy − o + 2), clipped.
                let zs = (2 * jz).saturating_sub(o)..(2 * jz + 2 - o).min(layers);
                let ys = if ny == 1 { 0..1 } else { (2 * jy).saturating_sub(o)..(2 * jy + 2 - o).min(ny) };
                for z in zs {
                    let work: u32 = ys.clone().map(|y| row_work(z * ny + y)).sum();
                    out[z] += LINE_WORK + work;
                }
            }
        }
    }

    /// Lines of both parities.
    pub fn lines(&self) -> usize {
        self.quiet[0].len + self.quiet[1].len
    }

    /// Lines of both parities not known quiet.
    pub fn active_lines(&self) -> usize {
        self.quiet.iter().map(|f| f.count_clear(0..f.len)).sum()
    }

    /// The first line of parity `o` among `from .. end` (indices as the
    /// walk numbers them: `(z-pair) · per-pair + (y-pair)`) not known
    /// quiet: a run of quiet lines costs a word read per 64 of them.
    #[inline]
    pub(crate) fn next_active(&self, o: usize, from: usize, end: usize) -> Option<usize> {
        self.quiet[o].next_clear(from, end)
    }

    /// Index of the first line of parity `o` over layer `z` (its `y`-pair 0).
    #[inline]
    pub(crate) fn first_line(&self, o: usize, z: usize) -> usize {
        (z + o) / 2 * self.per_pair[o]
    }
}

/// One flag per line, 64 to a word. Workers set and clear flags of
/// neighbouring lines in one word at once, so changes are atomic
/// read-modify-writes; they happen only when a flag changes (a line that
/// moves every step clears a flag that is already clear, and a write would
/// take the word's cache line from the neighbour that reads it).
#[derive(Debug)]
struct LineFlags {
    words: Box<[FlagWord]>,
    len: usize,
}

/// A word of flags on a cache line of its own: the lines of one word are
/// neighbours, so mostly one worker's, and a word changed by one worker
/// does not take its neighbours' words from the other.
#[derive(Debug, Default)]
#[repr(align(64))]
struct FlagWord(AtomicU64);

impl LineFlags {
    fn new(len: usize) -> LineFlags {
        LineFlags { words: (0..len.div_ceil(64)).map(|_| FlagWord::default()).collect(), len }
    }

    #[inline(always)]
    fn get(&self, i: usize) -> bool {
        debug_assert!(i < self.len);
        self.words[i / 64].0.load(Ordering::Relaxed) >> (i % 64) & 1 == 1
    }

    #[inline(always)]
    fn set(&self, i: usize) {
        debug_assert!(i < self.len);
        self.words[i / 64].0.fetch_or(1 << (i % 64), Ordering::Relaxed);
    }

    #[inline(always)]
    fn clear(&self, i: usize) {
        if self.get(i) {
            self.words[i / 64].0.fetch_and(!(1 << (i % 64)), Ordering::Relaxed);
        }
    }

    fn clear_all(&self) {
        for w in self.words.iter() {
            w.0.store(0, Ordering::Relaxed);
        }
    }

    /// The first clear flag among `from .. end`.
    #[inline(always)]
    fn next_clear(&self, from: usize, end: usize) -> Option<usize> {
        debug_assert!(end <= self.len);
        let mut i = from;
        while i < end {
            let free = !self.words[i / 64].0.load(Ordering::Relaxed) >> (i % 64);
            if free != 0 {
                let j = i + free.trailing_zeros() as usize;
                return (j < end).then_some(j);
            }
            i = (i / 64 + 1) * 64;
        }
        None
    }

    /// Clear flags among `range`.
    fn count_clear(&self, range: Range<usize>) -> usize {
        range.filter(|&i| !self.get(i)).count()
    }
}

/// Bit `i` set iff `cells[i] > t` (at most 64 cells).
#[inline(always)]
fn donor_bits(cells: &[u32], t: u32) -> u64 {
    debug_assert!(cells.len() <= 64);
    cells.iter().enumerate().fold(0, |bits, (i, &c)| bits | ((c > t) as u64) << i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_belong_to_one_line_of_each_parity() {
        let dims = Dims::new2(5, 7).unwrap();
        let a = Activity::new(&dims);
        assert_eq!(a.quiet[0].len, 4);
        assert_eq!(a.quiet[1].len, 4);
        assert_eq!(a.line_of(1, 0, 0), 0);
        assert_eq!(a.line_of(1, 1, 0), 1);
        assert_eq!(a.line_of(1, 2, 0), 1);
        assert_eq!(a.line_of(0, 6, 0), 3);
        let d3 = Dims::new3(4, 5, 3).unwrap();
        let b = Activity::new(&d3);
        assert_eq!(b.per_pair, [3, 3]);
        assert_eq!(b.quiet[0].len, 2 * 3);
        assert_eq!(b.quiet[1].len, 2 * 3);
    }

    #[test]
    fn touching_a_row_wakes_both_lines_that_hold_it() {
        let dims = Dims::new2(4, 8).unwrap();
        let a = Activity::new(&dims);
        for o in 0..2 {
            for v in 0..8 {
                a.set_quiet(o, v, 0);
            }
        }
        assert_eq!(a.active_lines(), 0);
        a.touch_rows(3..4);
        assert!(!a.is_quiet(0, 2, 0) && !a.is_quiet(1, 3, 0));
        assert_eq!(a.active_lines(), 2);
        let mut per = Vec::new();
        a.active_per_layer(&mut per);
        assert_eq!(per, vec![0, 0, 1, 2, 1, 0, 0, 0]);
        // An even line over rows 4..6 moved: the odd lines over 3..5 and 5..7.
        a.moved(0, 4..6, 0..1);
        assert!(!a.is_quiet(1, 5, 0));
        assert!(a.is_quiet(1, 7, 0));
        a.touch_all();
        assert_eq!(a.active_lines(), 4 + 5);
    }

    #[test]
    fn a_row_whose_maps_prove_dense_waits_longer_each_time() {
        let dims = Dims::new2(8, 4).unwrap();
        let a = Activity::new(&dims);
        // Visits that may not map, until the map is made.
        let waited = |rows: &[usize]| (0..1000).take_while(|_| !a.may_map(rows)).count();
        assert_eq!(waited(&[1]), FIRST_WAIT as usize, "a fresh row waits");
        assert!(a.may_map(&[1]), "then it may map at every visit");
        let mut waits = Vec::new();
        for _ in 0..8 {
            a.drop_map_dense(1);
            waits.push(waited(&[1]));
        }
        assert_eq!(waits, [2, 4, 8, 16, 32, 64, 64, 64]);
        // A line of two rows maps only once neither waits, and each of its
        // visits counts towards both.
        a.drop_map_dense(2);
        a.drop_map_dense(3);
        a.drop_map_dense(3);
        assert_eq!(waited(&[2, 3]), 4);
        assert!(a.may_map(&[2]) && a.may_map(&[3]));
        a.drop_map_dense(1);
        a.touch_all();
        assert_eq!(waited(&[1]), FIRST_WAIT as usize, "knowing nothing again");
    }

    #[test]
    fn spans_and_layers_map_to_rows_in_3d() {
        let dims = Dims::new3(3, 4, 4).unwrap();
        let a = Activity::new(&dims);
        for o in 0..2 {
            for z in 0..4 {
                for y in 0..4 {
                    a.set_quiet(o, z, y);
                }
            }
        }
        // Cell (x=2, y=3, z=1): row 3 + 4·1 = 7.
        let i = dims.index([2, 3, 1]);
        a.touch_span(i, i);
        assert!(!a.is_quiet(0, 0, 2) && !a.is_quiet(1, 1, 3));
        assert_eq!(a.active_lines(), 2);
        a.touch_layers(3..4);
        assert!(!a.is_quiet(0, 2, 0) && !a.is_quiet(1, 3, 1));
    }
}
