//! The shifted operations of [`CellSet`]: keep or count the cells `p` for which `p + shift`
//! lies in a region, a word at a time (the funnel shift of [`CellSet::bits_from`]), and the
//! sparse path for a region whose outside is empty (only the words its occupied words reach;
//! the module's parent says why). Every fast path gives the plain path's answer.

use super::{Cell, CellSet};

impl CellSet {
    /// 64 bits of this set starting at cell `(x0, y)`, `x0` possibly off-grid, off-grid bits
    /// reading as the fill value.
    #[inline]
    fn bits_at(&self, x0: i64, y: i64) -> u64 {
        let fill_word = if self.fill { !0 } else { 0 };
        if y < 0 || y >= self.height as i64 {
            return fill_word;
        }
        let row = &self.words[y as usize * self.words_per_row..(y as usize + 1) * self.words_per_row];
        let word = |i: i64| -> u64 {
            if i < 0 || i >= row.len() as i64 {
                fill_word
            } else {
                row[i as usize]
            }
        };
        let q = x0.div_euclid(64);
        let r = x0.rem_euclid(64) as u32;
        if r == 0 {
            word(q)
        } else {
            (word(q) >> r) | (word(q + 1) << (64 - r))
        }
    }

    /// Keeps the cells `p` for which `p + shift` lies in `region`; returns how many remain.
    ///
    /// A region whose outside is empty (every face but the base) takes the sparse path: per
    /// row, only the words its occupied words shift onto are computed, the rest of the row
    /// is cleared, and a row whose region row is empty is cleared whole. The answer is the
    /// plain path's ([`Self::retain_shifted_plain`]; a test compares them).
    pub fn retain_shifted(&mut self, region: &CellSet, shift: Cell) -> usize {
        if !sparse_for(self, region) {
            return self.retain_shifted_plain(region, shift);
        }
        self.spans = None;
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let mut remaining = 0;
        for (y, row) in self.words.chunks_mut(wpr).enumerate() {
            if row.iter().all(|&w| w == 0) {
                continue;
            }
            let Some(lane) = ShiftLane::new(region, y as i64 + shift.1 as i64, shift.0) else {
                row.fill(0);
                continue;
            };
            let (lo, hi) = lane.span;
            row[..lo].fill(0);
            row[hi + 1..].fill(0);
            for (w, word) in row.iter_mut().enumerate().take(hi + 1).skip(lo) {
                *word &= lane.bits(w);
            }
            row[wpr - 1] &= tail_mask;
            remaining += row[lo..=hi].iter().map(|w| w.count_ones() as usize).sum::<usize>();
        }
        remaining
    }

    /// [`Self::retain_shifted`] word by word over every row, for any region.
    pub fn retain_shifted_plain(&mut self, region: &CellSet, shift: Cell) -> usize {
        debug_assert_eq!((self.width, self.height), (region.width, region.height));
        self.spans = None;
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let mut window = ShiftWindow::new(region, shift.0);
        let mut remaining = 0;
        for (y, row) in self.words.chunks_mut(wpr).enumerate() {
            if row.iter().all(|&w| w == 0) {
                continue;
            }
            let shifted = window.row(y as i64 + shift.1 as i64);
            for (word, bits) in row.iter_mut().zip(shifted) {
                *word &= bits;
            }
            row[wpr - 1] &= tail_mask;
            remaining += row.iter().map(|w| w.count_ones() as usize).sum::<usize>();
        }
        remaining
    }

    /// How many cells `p` of this set have `p + shift` in `region` (the count of
    /// [`retain_shifted`](Self::retain_shifted) without changing the set). Sparse for a
    /// region whose outside is empty, as `retain_shifted` is.
    ///
    /// The informed strategies' hottest loop: where the CPU has the `popcnt` instruction
    /// (not part of baseline x86-64) it is compiled with it, one instruction a word instead
    /// of a dozen; the count is the same integer either way.
    pub fn count_shifted(&self, region: &CellSet, shift: Cell) -> usize {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("popcnt") {
                // SAFETY: the CPU has POPCNT (checked just above); the function is plain safe
                // Rust compiled for it.
                return unsafe { self.count_shifted_popcnt(region, shift) };
            }
        }
        self.count_shifted_in(region, shift)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "popcnt")]
    fn count_shifted_popcnt(&self, region: &CellSet, shift: Cell) -> usize {
        self.count_shifted_in(region, shift)
    }

    #[inline(always)]
    fn count_shifted_in(&self, region: &CellSet, shift: Cell) -> usize {
        if !sparse_for(self, region) {
            return self.count_shifted_plain_in(region, shift);
        }
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let mut n = 0;
        // Only the rows both sets can hold (indexed sets know theirs): the others count 0.
        let rows = |set: &CellSet| {
            set.spans.as_ref().map_or((0, set.height as i64 - 1), |s| (s.rows.0 as i64, s.rows.1 as i64))
        };
        let (mine, theirs) = (rows(self), rows(region));
        let y0 = mine.0.max(theirs.0 - shift.1 as i64).max(0);
        let y1 = mine.1.min(theirs.1 - shift.1 as i64).min(self.height as i64 - 1);
        if y0 > y1 {
            return 0;
        }
        let (y0, y1) = (y0 as usize, y1 as usize);
        for (y, row) in self.words.chunks(wpr).enumerate().take(y1 + 1).skip(y0) {
            // An indexed set's own span bounds the words too (a small set on a big grid).
            let (a, b) = self.spans.as_ref().map_or((0, wpr - 1), |s| (s[y].0 as usize, s[y].1 as usize));
            if a > b {
                continue;
            }
            let Some(lane) = ShiftLane::new(region, y as i64 + shift.1 as i64, shift.0) else { continue };
            let (lo, hi) = (lane.span.0.max(a), lane.span.1.min(b));
            if lo > hi {
                continue;
            }
            // The words whose two region words are both on the region's row, the last word
            // (its tail masked) left to the edge loop.
            let (q, len) = (lane.q, lane.src.len() as i64);
            let inner_lo = (lo as i64).max(-q);
            let inner_hi = (hi as i64).min(len - 2 - q).min(wpr as i64 - 2);
            let inner = if inner_lo <= inner_hi { Some((inner_lo as usize, inner_hi as usize)) } else { None };
            let (left, right) = match inner {
                Some((a, b)) => (lo..a, b + 1..hi + 1),
                None => (lo..hi + 1, 0..0),
            };
            for w in left.chain(right) {
                let word = row.get(w).copied().unwrap_or(0);
                let mine = if w == wpr - 1 { word & tail_mask } else { word };
                n += (mine & lane.bits(w)).count_ones() as usize;
            }
            if let Some((a, b)) = inner {
                let mine = &row[a..=b];
                let src = &lane.src[(a as i64 + q) as usize..=(b as i64 + q + 1) as usize];
                n += if lane.r == 0 {
                    mine.iter().zip(src).map(|(&m, &s)| (m & s).count_ones() as usize).sum::<usize>()
                } else {
                    let r = lane.r;
                    mine.iter()
                        .zip(src.windows(2))
                        .map(|(&m, s)| (m & ((s[0] >> r) | (s[1] << (64 - r)))).count_ones() as usize)
                        .sum::<usize>()
                };
            }
        }
        n
    }

    /// [`Self::count_shifted`] word by word over every row, for any region.
    pub fn count_shifted_plain(&self, region: &CellSet, shift: Cell) -> usize {
        self.count_shifted_plain_in(region, shift)
    }

    #[inline(always)]
    fn count_shifted_plain_in(&self, region: &CellSet, shift: Cell) -> usize {
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let mut window = ShiftWindow::new(region, shift.0);
        let mut n = 0;
        for (y, row) in self.words.chunks(wpr).enumerate() {
            if row.iter().all(|&w| w == 0) {
                continue;
            }
            let shifted = window.row(y as i64 + shift.1 as i64);
            let (last, body) = row.split_last().unwrap_or((&0, &[]));
            n += body.iter().zip(shifted).map(|(a, b)| (a & b).count_ones() as usize).sum::<usize>();
            n += (last & tail_mask & shifted[wpr - 1]).count_ones() as usize;
        }
        n
    }

    /// 64 cells starting at `(x0, y)` as bits (bit i = cell `x0 + i`), off-grid cells as the fill.
    pub fn bits_from(&self, x0: i32, y: i32) -> u64 {
        self.bits_at(x0 as i64, y as i64)
    }
}

/// Rows of a region shifted by `dx` cells, word-aligned with the rows of another set.
///
/// Each region row is copied once into a buffer padded with fill words on both sides, so
/// the funnel shift of every word indexes the buffer without bounds checks per word.
struct ShiftWindow<'a> {
    region: &'a CellSet,
    q: i64,
    r: u32,
    padded: Vec<u64>,
    out: Vec<u64>,
}

impl<'a> ShiftWindow<'a> {
    fn new(region: &'a CellSet, dx: i32) -> Self {
        let wpr = region.words_per_row;
        ShiftWindow {
            region,
            q: (dx as i64).div_euclid(64),
            r: (dx as i64).rem_euclid(64) as u32,
            padded: vec![0; 3 * wpr + 2],
            out: vec![0; wpr],
        }
    }

    /// The shifted bits aligned with row words `0..wpr`, for region row `ry`.
    fn row(&mut self, ry: i64) -> &[u64] {
        let reg = self.region;
        let wpr = reg.words_per_row;
        let fill = if reg.fill { !0u64 } else { 0 };
        let pad = wpr as i64 + 1;
        if ry < 0 || ry >= reg.height as i64 || self.q + 1 < -pad || self.q > pad + wpr as i64 {
            self.out.fill(fill);
            return &self.out;
        }
        self.padded.fill(fill);
        let src = &reg.words[ry as usize * wpr..(ry as usize + 1) * wpr];
        self.padded[pad as usize..pad as usize + wpr].copy_from_slice(src);
        let (q, r) = (self.q, self.r);
        for (w, o) in self.out.iter_mut().enumerate() {
            let i = w as i64 + q + pad;
            let at = |k: i64| if (0..self.padded.len() as i64).contains(&k) { self.padded[k as usize] } else { fill };
            *o = if r == 0 { at(i) } else { (at(i) >> r) | (at(i + 1) << (64 - r)) };
        }
        &self.out
    }
}

/// Whether [`CellSet::retain_shifted`] and [`CellSet::count_shifted`] take their sparse
/// path for regions whose outside is empty (the default). Off, they run the plain word by
/// word path everywhere: the answers are the same, which `tests/fast_path.rs` checks on
/// whole searches.
static SPARSE_SHIFTS: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Turns the sparse shift paths on or off (process-wide; for comparing them, see above).
pub fn set_sparse_shifts(on: bool) {
    SPARSE_SHIFTS.store(on, std::sync::atomic::Ordering::Relaxed);
}

fn sparse_for(set: &CellSet, region: &CellSet) -> bool {
    !region.fill
        && (set.width, set.height) == (region.width, region.height)
        && SPARSE_SHIFTS.load(std::sync::atomic::Ordering::Relaxed)
}

/// One row of a region whose outside is empty, shifted by `dx` cells: the row words
/// `span.0..=span.1` are the only ones its occupied words reach.
struct ShiftLane<'a> {
    src: &'a [u64],
    q: i64,
    r: u32,
    span: (usize, usize),
}

impl<'a> ShiftLane<'a> {
    /// Region row `ry` shifted by `dx`; `None` when nothing of it lands on the row.
    fn new(region: &'a CellSet, ry: i64, dx: i32) -> Option<Self> {
        if ry < 0 || ry >= region.height as i64 {
            return None;
        }
        let wpr = region.words_per_row;
        let src = &region.words[ry as usize * wpr..(ry as usize + 1) * wpr];
        let (a, b) = match &region.spans {
            Some(spans) => match spans[ry as usize] {
                (a, b) if a <= b => (a as i64, b as i64),
                _ => return None,
            },
            None => (src.iter().position(|&w| w != 0)? as i64, src.iter().rposition(|&w| w != 0)? as i64),
        };
        let (q, r) = ((dx as i64).div_euclid(64), (dx as i64).rem_euclid(64) as u32);
        // Row word w reads region words w + q and w + q + 1.
        let (lo, hi) = ((a - 1 - q).max(0), (b - q).min(wpr as i64 - 1));
        (lo <= hi).then_some(ShiftLane { src, q, r, span: (lo as usize, hi as usize) })
    }

    /// The shifted bits aligned with row word `w`.
    #[inline]
    fn bits(&self, w: usize) -> u64 {
        let at = |k: i64| if (0..self.src.len() as i64).contains(&k) { self.src[k as usize] } else { 0 };
        let i = w as i64 + self.q;
        if self.r == 0 {
            at(i)
        } else {
            (at(i) >> self.r) | (at(i + 1) << (64 - self.r))
        }
    }
}
