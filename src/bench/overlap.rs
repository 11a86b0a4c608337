//! The largest overlap of one cell set with the translates of another, the caps of
//! [`super::bound`]'s recursion, and the groups of faces whose union a cap is taken of.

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

/// Groups of faces whose children one translate holds together, for [`super::bound`]'s
/// caps: every face but the base (the map's footprint), and each face with the faces it
/// encloses (the cells no path off the grid reaches without crossing it: a boss with its
/// chamfer and hole), each of two faces or more, laminar (two groups are disjoint or one holds
/// the other; a group that would break that is left out). `blocks[g]` are face `g`'s cells on
/// a `w` × `h` grid, the faces' sets possibly overlapping.
pub(super) fn laminar_groups(blocks: &[Vec<bool>], base: usize, w: usize, h: usize) -> Vec<Vec<usize>> {
    let faces: Vec<usize> = (0..blocks.len()).filter(|&g| g != base && blocks[g].iter().any(|&b| b)).collect();
    let mut candidates: Vec<Vec<usize>> = faces
        .iter()
        .map(|&g| {
            let fill = enclosed(&blocks[g], w, h);
            faces.iter().copied().filter(|&f| blocks[f].iter().zip(&fill).all(|(&b, &inside)| !b || inside)).collect()
        })
        .collect();
    candidates.push(faces.clone());
    candidates.sort_by_key(|c| c.len());
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for c in candidates {
        let nested = |a: &[usize], b: &[usize]| a.iter().all(|x| b.contains(x));
        let laminar = groups.iter().all(|g| nested(g, &c) || nested(&c, g) || g.iter().all(|x| !c.contains(x)));
        if c.len() >= 2 && laminar && !groups.contains(&c) {
            groups.push(c);
        }
    }
    groups
}

/// `set` and the cells it encloses: those no 4-connected path from the grid's border reaches
/// without crossing `set` (the outside of the grid open).
fn enclosed(set: &[bool], w: usize, h: usize) -> Vec<bool> {
    let mut reached = vec![false; w * h];
    let mut stack: Vec<usize> = (0..w * h)
        .filter(|&i| {
            let (x, y) = (i % w, i / w);
            (x == 0 || y == 0 || x + 1 == w || y + 1 == h) && !set[i]
        })
        .collect();
    for &i in &stack {
        reached[i] = true;
    }
    while let Some(i) = stack.pop() {
        let (x, y) = (i % w, i / w);
        let mut visit = |j: usize| {
            if !set[j] && !reached[j] {
                reached[j] = true;
                stack.push(j);
            }
        };
        if x > 0 {
            visit(i - 1);
        }
        if x + 1 < w {
            visit(i + 1);
        }
        if y > 0 {
            visit(i - w);
        }
        if y + 1 < h {
            visit(i + w);
        }
    }
    reached.iter().map(|&r| !r).collect()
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

    /// The groups: on the probe's board, the footprint (every face but the base), the body
    /// with the label and the boss it encloses, the boss with its chamfer and hole, the
    /// chamfer with the hole; the audio socket's footprint is its housing with the hole, its
    /// one group. On random maps of overlapping blobs and rings, any two groups are disjoint
    /// or one holds the other, each has two faces or more, and each is the footprint or has a
    /// face whose enclosed cells hold all its faces.
    #[test]
    fn the_groups_are_the_faces_with_what_they_enclose_and_laminar() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        let blocks_of = |m: &crate::map::Map| -> Vec<Vec<bool>> {
            (0..m.regions.len()).map(|g| m.labels.iter().map(|&l| l == g).collect()).collect()
        };
        let names = |m: &crate::map::Map, gs: Vec<Vec<usize>>| -> Vec<Vec<String>> {
            gs.into_iter()
                .map(|g| {
                    let mut v: Vec<String> = g.iter().map(|&i| m.regions[i].name.clone()).collect();
                    v.sort();
                    v
                })
                .collect()
        };
        let probe = crate::map::Map::load(dir.join("taskboard_probe.yaml")).unwrap();
        let got = names(&probe, laminar_groups(&blocks_of(&probe), probe.base, probe.width, probe.height));
        let want: Vec<Vec<&str>> = vec![
            vec!["chamfer", "hole"],
            vec!["boss", "chamfer", "hole"],
            vec!["body", "boss", "chamfer", "hole", "label"],
            vec!["body", "boss", "chamfer", "hole", "label", "rib"],
        ];
        assert_eq!(got, want);
        let audio = crate::map::Map::load(dir.join("audio_socket.yaml")).unwrap();
        let got = names(&audio, laminar_groups(&blocks_of(&audio), audio.base, audio.width, audio.height));
        assert_eq!(got, vec![vec!["hole", "housing"]]);
        let mut rng = crate::rng::Rng::new(5);
        for case in 0..40 {
            let (w, h) = (12 + rng.below(20), 12 + rng.below(20));
            let faces = 2 + rng.below(5);
            let shapes: Vec<(f64, f64, f64, f64)> = (0..faces)
                .map(|_| {
                    let (cx, cy) = (rng.below(w) as f64, rng.below(h) as f64);
                    let r = 2.0 + rng.below(8) as f64;
                    (cx, cy, r, if rng.uniform() < 0.5 { 0.0 } else { r * 0.5 })
                })
                .collect();
            // Face 0 the base; the others blobs or rings, overlapping as a coarse map's do.
            let mut blocks = vec![vec![false; w * h]; faces + 1];
            for y in 0..h {
                for x in 0..w {
                    let mut any = false;
                    for (g, &(cx, cy, r, inner)) in shapes.iter().enumerate() {
                        let d = (x as f64 - cx).hypot(y as f64 - cy);
                        if d <= r && d >= inner {
                            blocks[g + 1][y * w + x] = true;
                            any = true;
                        }
                    }
                    blocks[0][y * w + x] = !any;
                }
            }
            let groups = laminar_groups(&blocks, 0, w, h);
            let footprint: Vec<usize> = (1..=faces).filter(|&g| blocks[g].iter().any(|&b| b)).collect();
            for (i, a) in groups.iter().enumerate() {
                assert!(a.len() >= 2 && !a.contains(&0), "case {case}: {a:?}");
                // The footprint, or a face with faces that lie in what it encloses.
                let enclosing = a.iter().any(|&g| {
                    let fill = enclosed(&blocks[g], w, h);
                    a.iter().all(|&f| blocks[f].iter().zip(&fill).all(|(&b, &inside)| !b || inside))
                });
                assert!(*a == footprint || enclosing, "case {case}: {a:?} neither the footprint nor enclosed");
                for b in &groups[i + 1..] {
                    let within = |x: &Vec<usize>, y: &Vec<usize>| x.iter().all(|f| y.contains(f));
                    let apart = a.iter().all(|f| !b.contains(f));
                    assert!(within(a, b) || within(b, a) || apart, "case {case}: {a:?} and {b:?} cross");
                    assert_ne!(a, b, "case {case}: a group twice");
                }
            }
        }
    }
}
