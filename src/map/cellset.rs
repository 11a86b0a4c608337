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

/// A cell index on the map grid: `x` along columns, `y` along rows. Signed, because a cell
/// shifted by a displacement can leave the grid.
pub type Cell = (i32, i32);

/// A set of cells of a fixed grid.
#[derive(Clone, PartialEq, Eq)]
pub struct CellSet {
    width: usize,
    height: usize,
    words_per_row: usize,
    words: Vec<u64>,
    /// Value of every cell outside the grid.
    fill: bool,
}

impl std::fmt::Debug for CellSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CellSet({}x{}, {} cells, fill {})", self.width, self.height, self.count(), self.fill)
    }
}

impl CellSet {
    /// The empty set on a `width × height` grid (outside reads as `fill`).
    pub fn empty(width: usize, height: usize, fill: bool) -> Self {
        let words_per_row = width.div_ceil(64);
        let mut set = CellSet { width, height, words_per_row, words: vec![0; words_per_row * height], fill };
        set.set_tail_bits();
        set
    }

    /// Bits past `width` in the last word of each row read as the fill value, so that a
    /// funnel shift across the row end sees "outside".
    fn set_tail_bits(&mut self) {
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
        self.words[y * self.words_per_row + x / 64] |= 1 << (x % 64);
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

    fn tail_mask(&self) -> u64 {
        match self.width % 64 {
            0 => !0,
            used => !(!0u64 << used),
        }
    }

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
    pub fn retain_shifted(&mut self, region: &CellSet, shift: Cell) -> usize {
        debug_assert_eq!((self.width, self.height), (region.width, region.height));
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
    /// [`retain_shifted`](Self::retain_shifted) without changing the set).
    pub fn count_shifted(&self, region: &CellSet, shift: Cell) -> usize {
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

    /// Mean of the cell indices (cell units), or `None` for the empty set.
    pub fn centroid(&self) -> Option<(f64, f64)> {
        let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
        for (x, y) in self.iter() {
            sx += x as f64;
            sy += y as f64;
            n += 1;
        }
        (n > 0).then(|| (sx / n as f64, sy / n as f64))
    }

    /// The cell of the set closest to `point` (cell units); ties go to the first in row order.
    pub fn closest_to(&self, point: (f64, f64)) -> Option<Cell> {
        let mut best: Option<(f64, Cell)> = None;
        for c in self.iter() {
            let d = (c.0 as f64 - point.0).powi(2) + (c.1 as f64 - point.1).powi(2);
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, c));
            }
        }
        best.map(|(_, c)| c)
    }

    /// The `k`-th cell in row order (`k < count()`).
    pub fn nth(&self, k: usize) -> Option<Cell> {
        self.iter().nth(k)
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

#[cfg(test)]
mod tests {
    use super::*;

    fn naive_retain(set: &CellSet, region: &CellSet, shift: Cell) -> Vec<Cell> {
        set.iter().filter(|&(x, y)| region.contains((x + shift.0, y + shift.1))).collect()
    }

    #[test]
    fn shifted_retain_matches_cell_by_cell_lookup() {
        // Irregular width so row tails are exercised; shifts in and beyond the grid.
        let (w, h) = (131, 37);
        let set = CellSet::from_fn(w, h, false, |x, y| (x * 7 + y * 3) % 5 != 0);
        for fill in [false, true] {
            let region = CellSet::from_fn(w, h, fill, |x, y| (x / 9 + y / 4) % 3 == 1 || x > 120);
            for shift in [(0, 0), (1, 0), (63, 2), (64, -1), (-65, 5), (-130, 0), (129, 36), (200, 0), (5, -40)] {
                let expected = naive_retain(&set, &region, shift);
                assert_eq!(set.count_shifted(&region, shift), expected.len(), "count fill={fill} shift={shift:?}");
                let mut s = set.clone();
                let n = s.retain_shifted(&region, shift);
                assert_eq!(n, expected.len());
                assert_eq!(s.iter().collect::<Vec<_>>(), expected, "fill={fill} shift={shift:?}");
                assert_eq!(s.count(), n);
            }
        }
    }

    #[test]
    fn off_grid_cells_read_as_fill() {
        let base = CellSet::empty(10, 10, true);
        assert!(base.contains((-1, 3)) && base.contains((10, 0)) && !base.contains((0, 0)));
        let other = CellSet::empty(10, 10, false);
        assert!(!other.contains((-1, 3)));
        assert_eq!(base.count(), 0);
    }

    #[test]
    fn centroid_closest_and_span() {
        let s = CellSet::from_fn(20, 20, false, |x, y| (x == 2 || x == 17) && (5..=7).contains(&y));
        assert_eq!(s.count(), 6);
        assert_eq!(s.centroid(), Some((9.5, 6.0)));
        assert_eq!(s.closest_to((9.5, 6.0)), Some((2, 6)));
        assert_eq!(s.row_span(), Some((5, 7)));
        assert_eq!(CellSet::empty(3, 3, false).row_span(), None);
    }
}
