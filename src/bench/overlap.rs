//! The largest overlap of one cell set with the translates of another, the caps of
//! [`super::bound`]'s recursion.

use crate::map::CellSet;

/// The most cells of `a` that a translate of `b` by a whole-cell shift can hold: the largest
/// `#{p ∈ a : p + s ∈ b}` over integer `s` (both sets' outside empty). A translate by any real
/// shift holds no more: the overlap of two unions of unit cells is bilinear in the shift
/// between whole cells, so its largest value is at a whole one.
///
/// Branch and bound over blocks of shifts: moving `s` a cell along an axis changes the count
/// by at most the cells of `b` whose neighbour that way is not in `b` (its edge along that
/// axis), so a block's count is at most its centre's plus that edge times the block's half
/// width per axis (or `a`'s edge, whichever is less); blocks whose bound is not above the
/// best count found are dropped, the others split in four down to single shifts.
pub(super) fn largest_overlap(a: &CellSet, b: &CellSet) -> usize {
    let (w, h) = (a.width() as i32, a.height() as i32);
    if a.is_empty() || b.is_empty() {
        return 0;
    }
    let edge = |set: &CellSet, e: (i32, i32)| {
        set.iter().filter(|&(x, y)| !set.contains((x + e.0, y + e.1)) || !set.contains((x - e.0, y - e.1))).count()
    };
    // Counted from either set: the same count is `#{q ∈ b : q − s ∈ a}`.
    let (lx, ly) = (edge(a, (1, 0)).min(edge(b, (1, 0))), edge(a, (0, 1)).min(edge(b, (0, 1))));
    let count = |s: (i32, i32)| a.count_shifted(b, s);
    // A block: shifts [x0, x0 + k) × [y0, y0 + k), its bound from its centre.
    let bound_of = |x0: i32, y0: i32, k: i32| {
        let c = (x0 + k / 2, y0 + k / 2);
        let n = count(c);
        let far = |lo: i32, mid: i32| (mid - lo).max(lo + k - 1 - mid) as usize;
        (n, n + far(x0, c.0) * lx + far(y0, c.1) * ly)
    };
    let mut best = 0;
    let mut heap = std::collections::BinaryHeap::new();
    const START: i32 = 32;
    let mut y0 = -(h - 1);
    while y0 < h {
        let mut x0 = -(w - 1);
        while x0 < w {
            let (n, ub) = bound_of(x0, y0, START);
            best = best.max(n);
            heap.push((ub, x0, y0, START));
            x0 += START;
        }
        y0 += START;
    }
    while let Some((ub, x0, y0, k)) = heap.pop() {
        if ub <= best {
            break;
        }
        let half = k / 2;
        for (dx, dy) in [(0, 0), (half, 0), (0, half), (half, half)] {
            let (bx, by) = (x0 + dx, y0 + dy);
            let (n, ub) = bound_of(bx, by, half);
            best = best.max(n);
            if half > 1 && ub > best {
                heap.push((ub, bx, by, half));
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`largest_overlap`]'s pruning loses no shift: on random sets (blobs, speckle whose edges
    /// are most of its cells, and speckle against its own translate) it is the largest count
    /// over every whole shift (checked by hand to fail with a sub-block skipped, or a twentieth
    /// of the edges as the slack), and no shift between whole cells (the exact overlap of the
    /// cells' squares) is above it.
    #[test]
    fn the_largest_overlap_is_the_brute_force_one_and_no_real_shift_beats_it() {
        let mut rng = crate::rng::Rng::new(11);
        for case in 0..24 {
            let (w, h) = (20 + rng.below(30), 16 + rng.below(30));
            let mut set = |speckle: bool| {
                let (cx, cy, r) = (rng.below(w) as f64, rng.below(h) as f64, 2.0 + rng.below(12) as f64);
                let p = 0.2 + 0.6 * rng.uniform();
                let noise: Vec<bool> = (0..w * h).map(|_| rng.uniform() < p).collect();
                CellSet::from_fn(w, h, false, |x, y| {
                    let inside = (x as f64 - cx).hypot(y as f64 - cy) <= r;
                    if speckle {
                        noise[y * w + x]
                    } else {
                        inside
                    }
                })
                .indexed()
            };
            let a = set(case % 3 == 0);
            // Every other case: `b` a translate of speckle `a`, its one sharp peak at a shift
            // the coarse blocks' centres miss.
            let b = if case % 2 == 1 {
                let t = (rng.below(9) as i32 - 4, rng.below(9) as i32 - 4);
                CellSet::from_fn(w, h, false, |x, y| a.contains((x as i32 - t.0, y as i32 - t.1))).indexed()
            } else {
                set(case % 4 == 0)
            };
            let mut brute = 0;
            for sy in -(h as i32)..=h as i32 {
                for sx in -(w as i32)..=w as i32 {
                    brute = brute.max(a.count_shifted(&b, (sx, sy)));
                }
            }
            let got = largest_overlap(&a, &b);
            assert_eq!(got, brute, "case {case} ({w} × {h})");
            if case < 6 {
                // And by membership alone, not through `count_shifted`.
                let (ca, cb): (Vec<_>, Vec<_>) = (a.iter().collect(), b.iter().collect());
                let mut by_cells = 0;
                for p in &ca {
                    for q in &cb {
                        let s = (q.0 - p.0, q.1 - p.1);
                        by_cells = by_cells.max(ca.iter().filter(|c| b.contains((c.0 + s.0, c.1 + s.1))).count());
                    }
                }
                assert_eq!(got, by_cells, "case {case}: membership");
            }
            // The overlap of the cells' squares at a real shift: per pair of cells the product
            // of the two axes' overlaps.
            let (ca, cb): (Vec<_>, Vec<_>) = (a.iter().collect(), b.iter().collect());
            for _ in 0..40 {
                let s = ((rng.uniform() - 0.5) * w as f64, (rng.uniform() - 0.5) * h as f64);
                let along = |d: f64| (1.0 - d.abs()).max(0.0);
                let real: f64 = ca
                    .iter()
                    .flat_map(|p| cb.iter().map(move |q| (p, q)))
                    .map(|(p, q)| along(q.0 as f64 - p.0 as f64 - s.0) * along(q.1 as f64 - p.1 as f64 - s.1))
                    .sum();
                assert!(real <= got as f64 + 1e-9, "case {case}: shift {s:?} holds {real} > {got}");
            }
        }
    }
}
