//! Sets of map cells as row-aligned bitsets.
//!
//! A [`CellSet`] holds one bit per cell of a `width × height` grid, rows padded to whole
//! 64-bit words. The operation the registration lives on is "keep the cells `p` of this set
//! for which `p + shift` lies in region R" (the paper's Eq. 3, and its count for scoring a
//! move). It is computed a word at a time: the 64 bits of R starting at `p + shift` are
//! gathered with a funnel shift of two neighbouring words, so an elimination step on a
//! 400×400 map touches 2 800 words and takes a few microseconds.
//!
//! Cells outside the grid read as the set's *fill* value: a region mask of the base plane is
//! filled with ones (the table goes on beyond the map), every other region with zeros.
//!
//! **Cost as maps grow** (issue 16; `cargo bench --bench scale` measures 400² to 4096²). A
//! face other than the base is small against the map, so the work is bounded by the face,
//! not by the candidate set: a map's regions carry a row index (first and last occupied word
//! per row, [`CellSet::indexed`]), and shifting the set onto such a region computes only the
//! words the region's occupied words reach, clearing or skipping the rest
//! ([`CellSet::retain_shifted`], [`CellSet::count_shifted`]; the base, filled outside, keeps
//! the plain path, and the informed score never shifts onto it: its count is the rest). The
//! whole-set queries that a decision makes once go a word at a time: the centroid by
//! popcounts of index masks (summed in integers, exactly the cell-by-cell sum), the nearest
//! cell by searching each row outwards from the point, a sample of cells by rank skipping
//! words by their popcount ([`CellSet::select`]). Every fast path gives the plain answer:
//! unit tests compare them on random sets, and `tests/fast_path.rs` runs whole searches of
//! every strategy on the bundled maps both ways. No threads: one decision is a few ms at
//! 1600², and the node's event loop already has the other core.

/// A cell index on the map grid: `x` along columns, `y` along rows. Signed, because a cell
/// shifted by a displacement can leave the grid.
pub type Cell = (i32, i32);

/// A set of cells of a fixed grid.
#[derive(Clone)]
pub struct CellSet {
    width: usize,
    height: usize,
    words_per_row: usize,
    words: Vec<u64>,
    /// Value of every cell outside the grid.
    fill: bool,
    /// For a set that does not change (a map's regions, [`CellSet::indexed`]): per row, the
    /// first and last word holding a cell; every change drops it.
    spans: Option<std::sync::Arc<Spans>>,
}

/// [`CellSet::indexed`]'s index.
#[derive(Debug)]
struct Spans {
    /// Per row, the first and last word holding a cell (`(1, 0)`: none).
    words: Vec<(u32, u32)>,
    /// The first and last row holding a cell (`(1, 0)`: none).
    rows: (usize, usize),
}

impl std::ops::Index<usize> for Spans {
    type Output = (u32, u32);
    fn index(&self, y: usize) -> &(u32, u32) {
        &self.words[y]
    }
}

/// Sets are equal by their cells (and grid and fill); an index does not count.
impl PartialEq for CellSet {
    fn eq(&self, other: &Self) -> bool {
        (self.width, self.height, self.fill, &self.words) == (other.width, other.height, other.fill, &other.words)
    }
}

impl Eq for CellSet {}

impl std::fmt::Debug for CellSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CellSet({}x{}, {} cells, fill {})", self.width, self.height, self.count(), self.fill)
    }
}

impl CellSet {
    /// The empty set on a `width × height` grid (outside reads as `fill`).
    pub fn empty(width: usize, height: usize, fill: bool) -> Self {
        let words_per_row = width.div_ceil(64);
        let mut set =
            CellSet { width, height, words_per_row, words: vec![0; words_per_row * height], fill, spans: None };
        set.set_tail_bits();
        set
    }

    /// Bits past `width` in the last word of each row read as the fill value, so that a
    /// funnel shift across the row end sees "outside".
    fn set_tail_bits(&mut self) {
        self.spans = None;
        let used = self.width % 64;
        if used == 0 {
            return;
        }
        let tail = !0u64 << used;
        for row in self.words.chunks_mut(self.words_per_row) {
            let last = row.len() - 1;
            if self.fill {
                row[last] |= tail;
            } else {
                row[last] &= !tail;
            }
        }
    }

    /// The set of cells for which `pred(x, y)` holds.
    pub fn from_fn(width: usize, height: usize, fill: bool, mut pred: impl FnMut(usize, usize) -> bool) -> Self {
        let mut set = Self::empty(width, height, fill);
        for y in 0..height {
            for x in 0..width {
                if pred(x, y) {
                    set.insert(x, y);
                }
            }
        }
        set
    }

    pub fn width(&self) -> usize {
        self.width
    }
    pub fn height(&self) -> usize {
        self.height
    }

    /// Adds cell `(x, y)`, which must lie on the grid.
    pub fn insert(&mut self, x: usize, y: usize) {
        debug_assert!(x < self.width && y < self.height);
        self.spans = None;
        self.words[y * self.words_per_row + x / 64] |= 1 << (x % 64);
    }

    /// Adds the cells `x0..=x1` of row `y`, clipped to the grid.
    pub fn insert_span(&mut self, y: usize, x0: i64, x1: i64) {
        let (a, b) = (x0.max(0), x1.min(self.width as i64 - 1));
        if y >= self.height || a > b {
            return;
        }
        self.spans = None;
        let (a, b) = (a as usize, b as usize);
        let row = &mut self.words[y * self.words_per_row..(y + 1) * self.words_per_row];
        for (w, word) in row.iter_mut().enumerate().take(b / 64 + 1).skip(a / 64) {
            let lo = if w == a / 64 { a % 64 } else { 0 };
            let hi = if w == b / 64 { b % 64 } else { 63 };
            *word |= (!0u64 >> (63 - (hi - lo))) << lo;
        }
    }

    /// Whether the (possibly off-grid) cell is in the set.
    pub fn contains(&self, cell: Cell) -> bool {
        let (x, y) = cell;
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.height {
            return self.fill;
        }
        let (x, y) = (x as usize, y as usize);
        self.words[y * self.words_per_row + x / 64] >> (x % 64) & 1 == 1
    }

    /// Number of on-grid cells in the set.
    pub fn count(&self) -> usize {
        let tail_mask = self.tail_mask();
        self.words
            .chunks(self.words_per_row)
            .map(|row| {
                let (last, body) = row.split_last().unwrap_or((&0, &[]));
                body.iter().map(|w| w.count_ones() as usize).sum::<usize>() + (last & tail_mask).count_ones() as usize
            })
            .sum()
    }

    pub fn is_empty(&self) -> bool {
        self.count() == 0
    }

    /// A stable 64-bit fingerprint of the set's cells, grid and fill (FNV-1a over the words;
    /// the same on every machine and build, so it can key a file: [`super::Book`], [`super::Fnv`]).
    pub fn fingerprint(&self) -> u64 {
        let mut f = super::Fnv::new();
        f.u64(self.width as u64);
        f.u64(self.height as u64);
        f.u64(self.fill as u64);
        let tail = self.tail_mask();
        for row in self.words.chunks(self.words_per_row.max(1)) {
            for (i, &w) in row.iter().enumerate() {
                f.u64(if i + 1 == row.len() { w & tail } else { w });
            }
        }
        f.finish()
    }

    fn tail_mask(&self) -> u64 {
        match self.width % 64 {
            0 => !0,
            used => !(!0u64 << used),
        }
    }

    /// The rows `ymin..=ymax` that hold any cell, or `None` for the empty set.
    pub fn row_span(&self) -> Option<(usize, usize)> {
        let tail_mask = self.tail_mask();
        let occupied = |y: usize| {
            let row = &self.words[y * self.words_per_row..(y + 1) * self.words_per_row];
            let (last, body) = row.split_last().unwrap_or((&0, &[]));
            body.iter().any(|&w| w != 0) || last & tail_mask != 0
        };
        let ymin = (0..self.height).find(|&y| occupied(y))?;
        let ymax = (0..self.height).rev().find(|&y| occupied(y))?;
        Some((ymin, ymax))
    }

    /// The first and last on-grid columns of row `y` that hold a cell, or `None`.
    pub fn col_span_of_row(&self, y: usize) -> Option<(i32, i32)> {
        let tail_mask = self.tail_mask();
        let row = self.words.get(y * self.words_per_row..(y + 1) * self.words_per_row)?;
        let word = |i: usize| if i + 1 == row.len() { row[i] & tail_mask } else { row[i] };
        let first = (0..row.len()).find(|&i| word(i) != 0)?;
        let last = (0..row.len()).rev().find(|&i| word(i) != 0)?;
        let a = first * 64 + word(first).trailing_zeros() as usize;
        let b = last * 64 + 63 - word(last).leading_zeros() as usize;
        Some((a as i32, b as i32))
    }

    /// Every on-grid cell of the set, row by row.
    pub fn iter(&self) -> impl Iterator<Item = Cell> + '_ {
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        self.words.iter().enumerate().flat_map(move |(i, &w)| {
            let (y, wx) = (i / wpr, i % wpr);
            let mut word = if wx == wpr - 1 { w & tail_mask } else { w };
            std::iter::from_fn(move || {
                if word == 0 {
                    return None;
                }
                let b = word.trailing_zeros();
                word &= word - 1;
                Some(((wx * 64 + b as usize) as i32, y as i32))
            })
        })
    }

    /// Mean of the cell indices (cell units), or `None` for the empty set. Summed a word at
    /// a time in integers (the bit indices of a word by the popcounts of six masks), which
    /// is exactly the cell-by-cell sum: every partial sum is an integer below 2⁵³.
    pub fn centroid(&self) -> Option<(f64, f64)> {
        const INDEX_BITS: [u64; 6] = [
            0xAAAA_AAAA_AAAA_AAAA,
            0xCCCC_CCCC_CCCC_CCCC,
            0xF0F0_F0F0_F0F0_F0F0,
            0xFF00_FF00_FF00_FF00,
            0xFFFF_0000_FFFF_0000,
            0xFFFF_FFFF_0000_0000,
        ];
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let (mut sx, mut sy, mut n) = (0u64, 0u64, 0u64);
        for (y, row) in self.words.chunks(wpr).enumerate() {
            for (wx, &w) in row.iter().enumerate() {
                let word = if wx == wpr - 1 { w & tail_mask } else { w };
                if word == 0 {
                    continue;
                }
                let k = u64::from(word.count_ones());
                let bits: u64 =
                    INDEX_BITS.iter().enumerate().map(|(b, m)| u64::from((word & m).count_ones()) << b).sum();
                sx += k * 64 * wx as u64 + bits;
                sy += k * y as u64;
                n += k;
            }
        }
        (n > 0).then(|| (sx as f64 / n as f64, sy as f64 / n as f64))
    }

    /// The cell of the set closest to `point` (cell units); ties go to the first in row order.
    /// Per row only the nearest cells left and right of `point` can be closest, so each row
    /// is searched outwards from the point's word rather than cell by cell.
    pub fn closest_to(&self, point: (f64, f64)) -> Option<Cell> {
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let word = |row: &[u64], i: usize| if i == wpr - 1 { row[i] & tail_mask } else { row[i] };
        let px = point.0.floor().clamp(0.0, (self.width.max(1) - 1) as f64) as usize;
        let mut best: Option<(f64, Cell)> = None;
        for (y, row) in self.words.chunks(wpr).enumerate() {
            // The last cell at or before px, then the first one after it.
            let (pw, pb) = (px / 64, px % 64);
            let at_or_before = |i: usize, w: u64| (w != 0).then(|| i * 64 + 63 - w.leading_zeros() as usize);
            let mut left = at_or_before(pw, word(row, pw) & (!0u64 >> (63 - pb)));
            let mut i = pw;
            while left.is_none() && i > 0 {
                i -= 1;
                left = at_or_before(i, word(row, i));
            }
            let first = |i: usize, w: u64| (w != 0).then(|| i * 64 + w.trailing_zeros() as usize);
            let mut right = if pb == 63 { None } else { first(pw, word(row, pw) & (!0u64 << (pb + 1))) };
            let mut i = pw;
            while right.is_none() && i + 1 < wpr {
                i += 1;
                right = first(i, word(row, i));
            }
            for x in [left, right].into_iter().flatten() {
                let c = (x as i32, y as i32);
                let d = (c.0 as f64 - point.0).powi(2) + (c.1 as f64 - point.1).powi(2);
                if best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, c));
                }
            }
        }
        best.map(|(_, c)| c)
    }

    /// The `k`-th cell in row order (`k < count()`).
    pub fn nth(&self, k: usize) -> Option<Cell> {
        let mut out = Vec::with_capacity(1);
        self.select(&[k], &mut out);
        out.pop()
    }

    /// The cells of ranks `ranks` (ascending, repeats allowed) in row order, appended to
    /// `out`: words are skipped by their popcount, and only a word holding a rank is opened.
    pub fn select(&self, ranks: &[usize], out: &mut Vec<Cell>) {
        let tail_mask = self.tail_mask();
        let wpr = self.words_per_row;
        let mut ranks = ranks.iter().peekable();
        let mut seen = 0usize;
        for (i, &w) in self.words.iter().enumerate() {
            let Some(&&next) = ranks.peek() else { return };
            let word = if i % wpr == wpr - 1 { w & tail_mask } else { w };
            let k = word.count_ones() as usize;
            if next >= seen + k {
                seen += k;
                continue;
            }
            let (y, wx) = (i / wpr, i % wpr);
            let mut bits = word;
            for j in 0..k {
                let b = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                while ranks.peek().is_some_and(|&&r| r == seen + j) {
                    out.push(((wx * 64 + b) as i32, y as i32));
                    ranks.next();
                }
            }
            seen += k;
        }
    }

    /// This set with its row index: the first and last occupied word of every row, kept
    /// until the set changes, so that shifting it onto another set skips the empty words
    /// without looking for them (a map's regions are indexed when the map loads).
    pub fn indexed(mut self) -> CellSet {
        let words: Vec<(u32, u32)> = self
            .words
            .chunks(self.words_per_row)
            .map(|row| match (row.iter().position(|&w| w != 0), row.iter().rposition(|&w| w != 0)) {
                (Some(a), Some(b)) => (a as u32, b as u32),
                _ => (1, 0),
            })
            .collect();
        let first = words.iter().position(|&(a, b)| a <= b);
        let last = words.iter().rposition(|&(a, b)| a <= b);
        let rows = first.zip(last).unwrap_or((1, 0));
        self.spans = Some(std::sync::Arc::new(Spans { words, rows }));
        self
    }

    /// Cells in both sets.
    pub fn intersect(&mut self, other: &CellSet) {
        for (a, b) in self.words.iter_mut().zip(&other.words) {
            *a &= b;
        }
        self.set_tail_bits();
    }

    /// Cells in either set.
    pub fn union_with(&mut self, other: &CellSet) {
        for (a, b) in self.words.iter_mut().zip(&other.words) {
            *a |= b;
        }
        self.set_tail_bits();
    }

    /// The cells of `self` that are not in `other`.
    pub fn subtract(&mut self, other: &CellSet) {
        for (a, b) in self.words.iter_mut().zip(&other.words) {
            *a &= !b;
        }
        self.set_tail_bits();
    }

    /// Whether every cell of `self` is in `other`.
    pub fn is_subset_of(&self, other: &CellSet) -> bool {
        let t = self.tail_mask();
        self.words.chunks(self.words_per_row).zip(other.words.chunks(other.words_per_row)).all(|(a, b)| {
            a.iter().zip(b).enumerate().all(|(i, (&x, &y))| {
                let m = if i == a.len() - 1 { t } else { !0 };
                x & !y & m == 0
            })
        })
    }

    /// The same cells, with a different off-grid value.
    pub fn with_fill(mut self, fill: bool) -> Self {
        self.fill = fill;
        self.set_tail_bits();
        self
    }
}

mod shifted;
pub use shifted::set_sparse_shifts;

#[cfg(test)]
mod tests;
