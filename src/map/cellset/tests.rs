//! CellSet's word-wise and sparse paths against cell-by-cell definitions.

use super::*;

/// centroid, closest_to, nth and select as the cell-by-cell definitions give them.
#[test]
fn word_wise_queries_equal_the_cell_by_cell_ones() {
    let mut rng = crate::rng::Rng::new(17);
    for case in 0..200 {
        let (w, h) = (1 + rng.below(200), 1 + rng.below(60));
        let density = rng.below(12);
        let set = CellSet::from_fn(w, h, case % 3 == 0, |x, y| (x * 13 + y * 7 + case) % 11 < density);
        let cells: Vec<Cell> = set.iter().collect();
        let n = cells.len();
        let centroid = (n > 0).then(|| {
            let (sx, sy) = cells.iter().fold((0.0, 0.0), |a, c| (a.0 + c.0 as f64, a.1 + c.1 as f64));
            (sx / n as f64, sy / n as f64)
        });
        assert_eq!(set.centroid(), centroid, "centroid {w}x{h}");
        for _ in 0..5 {
            let p = (rng.range(-20.0, w as f64 + 20.0), rng.range(-20.0, h as f64 + 20.0));
            let mut best: Option<(f64, Cell)> = None;
            for &c in &cells {
                let d = (c.0 as f64 - p.0).powi(2) + (c.1 as f64 - p.1).powi(2);
                if best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, c));
                }
            }
            assert_eq!(set.closest_to(p), best.map(|b| b.1), "closest_to {p:?} in {w}x{h}");
        }
        if n > 0 {
            let mut ranks: Vec<usize> = (0..7).map(|_| rng.below(n)).collect();
            ranks.sort_unstable();
            let mut got = Vec::new();
            set.select(&ranks, &mut got);
            assert_eq!(got, ranks.iter().map(|&r| cells[r]).collect::<Vec<_>>());
            assert_eq!(set.nth(n - 1), cells.last().copied());
        }
        assert_eq!(set.nth(n), None);
    }
}

/// The sparse paths give the plain paths' answers: random sets and sparse regions (a few
/// blobs, rows left empty), shifts in, across and beyond the grid, widths with tails.
#[test]
fn sparse_shifted_paths_equal_the_plain_ones() {
    let mut rng = crate::rng::Rng::new(16);
    for case in 0..300 {
        let (w, h) = (1 + rng.below(300), 1 + rng.below(120));
        let density = 1 + rng.below(9);
        let set = CellSet::from_fn(w, h, false, |x, y| (x * 31 + y * 17 + case) % 10 < density);
        let (cx, cy, rad) = (rng.below(w) as i64, rng.below(h) as i64, 1 + rng.below(40) as i64);
        let region = CellSet::from_fn(w, h, false, |x, y| {
            let (dx, dy) = (x as i64 - cx, y as i64 - cy);
            dx * dx + dy * dy <= rad * rad || (x + 3 * y) % 97 == 0
        });
        // Half the cases with the row index, half scanning for the occupied words.
        let region = if case % 2 == 0 { region.indexed() } else { region };
        let mut span = |n: usize| rng.below(4 * n + 2) as i32 - 2 * n as i32 - 1;
        let shift = (span(w), span(h));
        // And the same rows by whole words (the word-aligned path).
        for shift in [shift, (shift.0 / 64 * 64, shift.1)] {
            assert_eq!(
                set.count_shifted(&region, shift),
                set.count_shifted_plain(&region, shift),
                "count {w}x{h} shift {shift:?}"
            );
        }
        // A sparse set with its own row index (as the vision prior's ring pieces are).
        let band = CellSet::from_fn(w, h, false, |x, y| set.contains((x as i32, y as i32)) && y % 7 < 3 && x > w / 3);
        assert_eq!(
            band.clone().indexed().count_shifted(&region, shift),
            band.count_shifted_plain(&region, shift),
            "indexed count {w}x{h} shift {shift:?}"
        );
        // Both indexed and each holding a few rows only: the rows neither can hold are
        // skipped, which must change no count (nor for an empty set).
        let (lo, hi) = (rng.below(h), rng.below(h));
        let strip = CellSet::from_fn(w, h, false, |x, y| set.contains((x as i32, y as i32)) && y >= lo && y <= hi);
        let indexed = region.clone().indexed();
        assert_eq!(
            strip.clone().indexed().count_shifted(&indexed, shift),
            strip.count_shifted_plain(&region, shift),
            "row-bounded count {w}x{h} rows {lo}..={hi} shift {shift:?}"
        );
        let (mut fast, mut plain) = (set.clone(), set.clone());
        assert_eq!(fast.retain_shifted(&region, shift), plain.retain_shifted_plain(&region, shift));
        assert_eq!(fast, plain, "retain {w}x{h} shift {shift:?}");
    }
}

/// A span inserted word by word is the cells inserted one by one, clipped to the grid.
#[test]
fn insert_span_is_cell_by_cell() {
    let mut rng = crate::rng::Rng::new(17);
    for case in 0..300 {
        let (w, h) = (1 + rng.below(300), 1 + rng.below(8));
        let (mut fast, mut plain) = (CellSet::empty(w, h, false), CellSet::empty(w, h, false));
        for _ in 0..3 {
            let y = rng.below(h + 1);
            let x0 = rng.below(w + 40) as i64 - 20;
            let x1 = x0 + rng.below(200) as i64 - 10;
            fast.insert_span(y, x0, x1);
            for x in x0.max(0)..=x1.min(w as i64 - 1) {
                if y < h {
                    plain.insert(x as usize, y);
                }
            }
        }
        assert_eq!(fast, plain, "case {case}: {w}x{h}");
        assert_eq!(fast.count(), plain.count());
    }
}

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
