//! A lower bound on the mean touches of *any* strategy, under the bench's touch model with a
//! known base height and exact touches.
//!
//! The model places the object so that the first touch lands uniformly on the map: it hits
//! region `r` with probability `n_r / N` (cells), and given that, the true first-touch point
//! is uniform over `r`'s cells. Every later touch observes one of the map's regions (off the
//! grid reads as the base). A strategy, even a randomised one (a mixture of deterministic
//! ones), is then a decision tree: a node holds the first-touch points that its outcomes so
//! far leave, of mass `m` (in cells of uniform density), and its touch is a fixed
//! displacement `x` from the first. The points that send that touch into region `g` are
//! `S ∩ (g − x)`, a part of a translate of `g`: at most `n_g` cells' worth of mass (a
//! translate of a union of grid cells covers exactly its own area of any cell-periodic
//! density), and the base's has no such cap (the table goes on past the grid). A touch into
//! the goal (`h` cells at most) ends the search.
//!
//! So a node costs every point in it one touch, and its children at most `n_g` each. Let
//! `F(m)` be the least total touches (summed over the points' mass) of any tree under a node
//! of mass `m` that only knows these caps. Then
//!
//! `F(m) = m + min { Σ_g F(m_g) : Σ_g m_g = max(0, m − h), 0 ≤ m_g ≤ n_g }`,
//!
//! over the regions other than the goal, and `E[touches | first in r] ≥ 1 + F(n_r) / n_r`
//! (a first touch in the goal costs exactly 1). Every real tree's split obeys the caps, so by
//! induction on the depth no tree does better. `F` is computed from below:
//! value iteration from `F_0 = 0` (the horizon-`k` values increase to `F`, each a bound),
//! over whole cells (`F` rises with `m`, so `F(x) ≥ F(⌊x⌋)`), with the inner minimum taken
//! over the convex minorant of that staircase, where it is a water level
//! (`m_g = min(n_g, t)`: equal children, the small regions full).
//!
//! Sharper caps per first region: every node under a first touch in `r` holds points of `r`
//! alone, so its child into `g` is at most `c_rg`, the most of `r` that a translate of `g`
//! covers ([`largest_overlap`]), and the recursion is worked out per first region with those
//! caps (`F_r`). On the audio socket the table (a square less the housing) holds no whole
//! translate of the housing: at most 25 484 of its 30 476 cells, which moved its figure from
//! 6.98 to 7.15 (the boards' faces overlap each other less than their areas alike: 3.98 /
//! 4.10 to 4.00 / 4.15). A map over [`COARSE_SIDE`] cells a side has the overlaps found on
//! blocks of cells, each face's blocks a superset of it, which only raises the caps.
//!
//! Node types: a node reached by a touch that read face `t` holds points of `S ∩ (t − x)`,
//! part of a translate of `t`, and so does every node under it; its child into `g` is part
//! of `(t − x) ∩ (g − x')`, at most `c_tg` (the largest overlap of `t` with a translate of `g`),
//! the goal's the same. So `F` is worked out per type, `F_t(m) = m + min Σ_g F_g(m_g)` with
//! the caps `min(c_rg, c_tg)` (a base node's translate is unbounded: the table goes on, so
//! only `c_rg`), the root of type `r` ([`typed_touches`]). On the boards, whose small faces
//! hold little of one another or of the hole, that moved 4.00 / 4.15 to 4.06 / 4.17; the audio
//! socket's 7.15 is its wide sets', where the base's unbounded child is the type.
//!
//! Groups of faces: the children of one touch that read faces other than the base all lie in
//! one translate of those faces' union, `S ∩ (U − x)`, so together they hold at most the
//! largest overlap of `r` (and of `t`) with a translate of `U`; the same for each face with
//! the faces it encloses (a boss with its chamfer and hole). The groups are laminar (two are
//! disjoint or one holds the other), so the caps make a polymatroid, and the least split under
//! them is still the cheapest pieces first, each as far as its groups have room (convex
//! separable costs over a polymatroid: Fujishige's greedy; [`super::convex::Slopes`]). A
//! first touch on a board's base leaves a frame of placements that no translate of the board
//! holds much of, while its faces one by one each fit: 4.06 / 4.17 to 4.17 / 4.23 (on the
//! audio socket the housing with its hole is the footprint, and the two caps add up to it).
//!
//! The earlier bound ([`branching_bound`]: 6.76 / 3.89 / 4.07 on the bundled maps against
//! this one's 7.15 / 4.17 / 4.23) gave every node at depth k its full `h` of success,
//! `b^(k−1)` nodes at most for `b` non-goal regions; it ignored that one outcome (the base)
//! holds almost all the mass of a wide candidate set, which must then be searched a face's
//! area at a time. It is still the figure where it is higher: a goal of a few cells, whose
//! recursion is cut at [`MAX_ITERATIONS`] touches.

#[cfg(test)]
use super::convex::water;
use super::convex::{Minorant, Slopes};
use super::overlap::{laminar_groups, largest_overlap};
use crate::map::{CellSet, Map};

/// Lower bound on the mean touches (the first included) of any strategy on `map`, known base
/// height, exact touches, the first touch uniform over the map: the recursion's, or the
/// earlier [`branching_bound`] where that is higher (a goal of a few cells, whose recursion
/// is cut at [`MAX_ITERATIONS`] touches).
///
/// It depends on the map's cells alone and takes up to about a second (the caps' overlaps), so
/// it is worked out once per map in a process (a bench asks for it on every row).
pub fn touch_lower_bound(map: &Map) -> f64 {
    use std::hash::{Hash, Hasher};
    static KNOWN: std::sync::Mutex<Vec<(u64, f64)>> = std::sync::Mutex::new(Vec::new());
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    (map.width, map.height, map.goal, map.base, map.regions.len(), &map.labels).hash(&mut hasher);
    let key = hasher.finish();
    let known = |k: u64| KNOWN.lock().ok().and_then(|v| v.iter().find(|e| e.0 == k).map(|e| e.1));
    if let Some(b) = known(key) {
        return b;
    }
    let b = recursion_bound(map).max(branching_bound(map));
    if let Ok(mut v) = KNOWN.lock() {
        v.push((key, b));
    }
    b
}

/// The module's recursion, averaged over the first touch's region, each region's caps those
/// of its own points: a node under a first touch in `r` holds points of `r` only, so a child
/// into `g` is at most the largest overlap of `r` with a translate of `g`
/// ([`largest_overlap`]), which can be well under `g`'s area (the audio socket's table, a
/// square less the housing, holds no whole translate of the housing).
fn recursion_bound(map: &Map) -> f64 {
    let cells: Vec<usize> = map.regions.iter().map(|r| r.area_cells()).collect();
    if cells[map.goal] == 0 {
        return f64::INFINITY;
    }
    // On a large map the overlaps are those of blocks of k × k cells, a block in a face's set
    // when any of its cells is: each set only grows, so the caps only rise (the bound stays
    // one), and the cost stays that of a map of COARSE_SIDE cells a side.
    let (w, h) = (map.width, map.height);
    let k = w.max(h).div_ceil(COARSE_SIDE).max(1);
    let (cw, ch) = (w.div_ceil(k), h.div_ceil(k));
    let mut blocks: Vec<Vec<bool>> = vec![vec![false; cw * ch]; map.regions.len()];
    for y in 0..h {
        for x in 0..w {
            blocks[map.labels[y * w + x]][(y / k) * cw + x / k] = true;
        }
    }
    let sets: Vec<CellSet> =
        blocks.iter().map(|b| CellSet::from_fn(cw, ch, false, |x, y| b[y * cw + x]).indexed()).collect();
    // The overlap is symmetric (a shift of one is the other's opposite); a face with itself
    // is its whole area (no shift), left to the area's cap below.
    let mut overlaps = vec![vec![usize::MAX; sets.len()]; sets.len()];
    for r in 0..sets.len() {
        for g in r + 1..sets.len() {
            let o = largest_overlap(&sets[r], &sets[g]).saturating_mul(k * k);
            overlaps[r][g] = o;
            overlaps[g][r] = o;
        }
    }
    // Groups of faces one translate holds together (every face but the base, and each face
    // with what it encloses), and the most of each face that a translate of a group's union
    // holds: the children that read a group's faces are all in one translate of it.
    let groups = laminar_groups(&blocks, map.base, cw, ch);
    let group_overlaps: Vec<Vec<usize>> = groups
        .iter()
        .map(|group| {
            let union = CellSet::from_fn(cw, ch, false, |x, y| group.iter().any(|&g| blocks[g][y * cw + x])).indexed();
            // A face within the union is held whole by the union itself (no search).
            sets.iter()
                .map(|set| {
                    let within = set.iter().all(|c| union.contains(c));
                    if within { set.count() } else { largest_overlap(set, &union) }.saturating_mul(k * k)
                })
                .collect()
        })
        .collect();
    let top = cells.iter().copied().max().unwrap_or(0);
    let step = top.div_ceil(MAX_POINTS).max(1);
    // The node types: the faces other than the goal (a node's type is the face its last
    // touch read, the first touch's face at the root).
    // The base always (a touch off the grid reads it, whatever cells it has on the grid).
    let faces: Vec<usize> = (0..cells.len()).filter(|&g| g != map.goal && (cells[g] > 0 || g == map.base)).collect();
    over_first_touch(map, |r, n| {
        // A child into `g` of a node of type `t` under first face `r`: within a translate of
        // `g` and of `t` (a base node's translate is unbounded: the table goes on), and of `r`.
        let cap = |t: usize, g: usize| -> f64 {
            if g == map.base {
                return f64::INFINITY;
            }
            let of_t = if t == map.base { cells[g] } else { overlaps[t][g].min(cells[g]) };
            overlaps[r][g].min(cells[g]).min(of_t) as f64
        };
        if cap(r, map.goal) == 0.0 {
            return f64::INFINITY;
        }
        // A group's children together: within a translate of its union, and of `t`'s.
        let group_cap = |t: usize, i: usize| -> f64 {
            let of_t = if t == map.base { usize::MAX } else { group_overlaps[i][t] };
            group_overlaps[i][r].min(of_t) as f64
        };
        let types: Vec<NodeType> = faces
            .iter()
            .map(|&t| NodeType {
                goal: cap(t, map.goal),
                children: faces.iter().map(|&g| cap(t, g)).collect(),
                groups: groups
                    .iter()
                    .enumerate()
                    .map(|(i, group)| Group {
                        cap: group_cap(t, i),
                        goal: group.contains(&map.goal),
                        members: faces.iter().map(|g| group.contains(g)).collect(),
                    })
                    .collect(),
            })
            .collect();
        let root = faces.iter().position(|&t| t == r).unwrap_or(0);
        let f = typed_touches(&types, root, n, step);
        // F rises with the mass: F(n) ≥ F(⌊n / step⌋ · step).
        f[n / step] / n as f64
    })
}

/// The mean touches over the first touch's region (hit with probability `n_r / N`), a first
/// touch in the goal costing 1 and one in region `r` of `n` cells `1 + more(r, n)`.
fn over_first_touch(map: &Map, more: impl Fn(usize, usize) -> f64) -> f64 {
    let total = map.width * map.height;
    if total == 0 {
        return f64::NAN;
    }
    let mut mean = 0.0;
    for (r, region) in map.regions.iter().enumerate() {
        let n = region.area_cells();
        if n == 0 {
            continue;
        }
        let expected = if r == map.goal { 1.0 } else { 1.0 + more(r, n) };
        mean += n as f64 / total as f64 * expected;
    }
    mean
}

/// Iterations of [`typed_touches`] at most: the horizon-k value bounds the touches a search
/// makes within k, so each is a bound. The bundled maps settle in 5 to 10; a one-cell goal
/// would take as many as its candidate cells, and stops here after about a second.
const MAX_ITERATIONS: usize = 100;

/// Masses at which [`typed_touches`] works out `F` at most: a map of more cells (1600², 4096²)
/// takes them a few cells apart, which loses a few cells a level against goals of thousands,
/// and keeps the bound to a fraction of a second and a few MB.
const MAX_POINTS: usize = 200_000;

/// The most cells a side of the grid on which [`recursion_bound`] finds the caps' overlaps
/// (a map of more is taken in blocks).
const COARSE_SIDE: usize = 512;

/// A node type of [`typed_touches`]: the most mass its goal child holds, and its child into
/// the face of each type (a child into type `k`'s face is a node of type `k`); and the most
/// that some of them hold together ([`Group`]s, laminar: two are disjoint or one holds the
/// other).
struct NodeType {
    goal: f64,
    children: Vec<f64>,
    groups: Vec<Group>,
}

/// Children that one translate of their faces' union holds: together at most `cap`, the goal
/// child among them if `goal`, and the child into type `k` if `members[k]`.
struct Group {
    cap: f64,
    goal: bool,
    members: Vec<bool>,
}

/// `F_t(i · step)` from below for i = 0..=`top / step`, of type `root` (the module's typed
/// recursion): `F_t(m) = m + min Σ_k F_k(m_k)` over `Σ_k m_k = max(0, m − goal_t)`,
/// `0 ≤ m_k ≤ children_t[k]`, value iteration from 0 as in the module's one-type recursion
/// (the tests' `mass_touches`, which is this with one type). Each `F_k` is taken by its convex minorant, and the least sum of convex
/// pieces under caps is their cheapest slopes merged ([`Slopes`]).
fn typed_touches(types: &[NodeType], root: usize, top: usize, step: usize) -> Vec<f64> {
    let len = top / step + 1;
    let mut f: Vec<Vec<f64>> = vec![vec![0.0; len]; types.len()];
    for _ in 0..MAX_ITERATIONS {
        let hulls: Vec<Minorant> = f.iter().map(|v| Minorant::of(v, step as f64)).collect();
        let next: Vec<Vec<f64>> = types
            .iter()
            .map(|t| {
                // The goal child takes all it can (it costs nothing), and what is left of each
                // group's cap bounds its other children together.
                let mut left: Vec<f64> = t.groups.iter().map(|g| g.cap).collect();
                let goal = t.groups.iter().filter(|g| g.goal).fold(t.goal, |a, g| a.min(g.cap)).max(0.0);
                for (l, g) in left.iter_mut().zip(&t.groups) {
                    if g.goal {
                        *l -= goal;
                    }
                }
                let rooms = left.into_iter().zip(&t.groups).map(|(l, g)| (l, g.members.as_slice())).collect();
                let slopes = Slopes::of(hulls.iter().zip(&t.children), rooms);
                let mut least = slopes.sweep();
                (0..len).map(|i| (i * step) as f64 + least((((i * step) as f64) - goal).max(0.0))).collect()
            })
            .collect();
        let settled = next.iter().zip(&f).all(|(a, b)| a.iter().zip(b).all(|(x, y)| x - y <= 1e-9 * x.max(1.0)));
        f = next;
        if settled {
            break;
        }
    }
    f.swap_remove(root.min(types.len().saturating_sub(1)))
}

/// `F(i · step)` from below for i = 0..=`top / step` (the module's recursion with one node
/// type; `step` ≥ 1): goal `h` cells, the other regions' caps `caps` (ascending, the base's
/// infinite). The tests' reference for [`typed_touches`].
#[cfg(test)]
fn mass_touches(h: usize, caps: &[f64], top: usize, step: usize) -> Vec<f64> {
    let mut f = vec![0.0; top / step + 1];
    for _ in 0..MAX_ITERATIONS {
        let hull = Minorant::of(&f, step as f64);
        let next: Vec<f64> =
            (0..f.len()).map(|i| (i * step) as f64 + water(&hull, caps, (i * step).saturating_sub(h) as f64)).collect();
        let settled = next.iter().zip(&f).all(|(a, b)| a - b <= 1e-9 * a.max(1.0));
        f = next;
        if settled {
            break;
        }
    }
    f
}

/// The earlier, looser bound: every node at depth k after the first touch may find the hole
/// for `h` cells of mass, `b^(k−1)` nodes at most for `b` non-goal regions.
pub fn branching_bound(map: &Map) -> f64 {
    let h = map.regions[map.goal].area_cells() as f64;
    let b = (map.regions.len() - 1).max(1) as f64;
    over_first_touch(map, |_, n| more_touches_bound(h, n as f64, b))
}

/// `Σ_{k≥0} max(0, 1 − h·N(k)/n)` with `N(k) = 1 + b + … + b^(k−1)` (`N(0) = 0`).
fn more_touches_bound(h: f64, n: f64, b: f64) -> f64 {
    if h <= 0.0 {
        return f64::INFINITY;
    }
    let mut sum = 0.0;
    let mut nodes = 0.0;
    let mut level = 1.0;
    loop {
        let term = 1.0 - h * nodes / n;
        if term <= 0.0 {
            break;
        }
        sum += term;
        nodes += level;
        level *= b;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn more_regions_only_lower_the_branching_bound_and_it_never_drops_below_one() {
        for (h, n) in [(4.0, 96.0), (1257.0, 88_000.0), (100.0, 100.0), (1.0, 1e6)] {
            let mut last = f64::INFINITY;
            for b in 1..8 {
                let v = more_touches_bound(h, n, b as f64);
                assert!(v <= last + 1e-12 && v >= 1.0, "h {h} n {n} b {b}: {v}");
                last = v;
            }
        }
    }

    fn map(yaml: &str) -> Map {
        Map::from_yaml(yaml, Path::new("bound_test.yaml")).unwrap()
    }

    /// Worked by hand: a 100 × 100 grid, a 20 × 20 goal (400 cells) in a single other region
    /// of 9 600 cells, so every touch after the first can only take 400 cells of the rest into
    /// the goal: E = 0.04 · 1 + 0.96 · (1 + Σ_{k=0}^{23} (9600 − 400k) / 9600) = 13. The
    /// whole-cell staircase costs the bound at most a cell a level (24 of 9 600 here).
    #[test]
    fn a_two_region_map_has_the_hand_computed_bound() {
        let m = map(
            "name: t\nresolution: 0.0001\nsize: [0.01, 0.01]\ngoal: hole\nbase_name: table\nheight_tolerance: 0.0005\n\
             regions:\n  - name: hole\n    height: -0.002\n    shape: {rect: {min: [0.004, 0.004], max: [0.006, 0.006]}}\n",
        );
        assert_eq!(m.regions.len(), 2);
        assert_eq!(m.regions[m.goal].area_cells(), 400);
        let got = recursion_bound(&m);
        assert!(got <= 13.0 + 1e-9 && got > 12.97, "bound {got}, by hand 13");
        // With one non-goal region the earlier bound is the same sum.
        assert!((branching_bound(&m) - 13.0).abs() < 1e-9, "{}", branching_bound(&m));
    }

    /// A map whose faces cover the whole grid, the base with no cell of it: a touch off the
    /// grid still reads the base, whose child has no cap, so the bound stays finite and under
    /// what `informed` is worked out exactly to take.
    #[test]
    fn a_base_with_no_cell_is_still_every_touch_off_the_grid() {
        let m = map(
            "name: t\nresolution: 0.001\nsize: [0.02, 0.02]\ngoal: hole\nbase_name: table\nheight_tolerance: 0.0005\n\
             regions:\n  - name: plate\n    height: 0.002\n    shape: {rect: {min: [0.0, 0.0], max: [0.02, 0.02]}}\n\
             \x20 - name: hole\n    height: -0.002\n    shape: {circle: {center: [0.01, 0.01], radius: 0.003}}\n",
        );
        assert_eq!(m.regions[m.base].area_cells(), 0);
        let bound = recursion_bound(&m);
        let informed = crate::registration::book::exact_touches(&m, &Default::default(), None);
        assert!(bound.is_finite() && bound > 1.0 && bound <= informed + 1e-9, "bound {bound}, informed {informed}");
    }

    /// A goal of one cell: the recursion would need a touch per candidate cell to settle, and
    /// is cut at [`MAX_ITERATIONS`] (the bench does not wait minutes on such a map); the
    /// branching bound, far higher there, is what the figure says.
    #[test]
    fn a_one_cell_goal_is_bounded_quickly_by_the_higher_of_the_two() {
        let m = map(
            "name: t\nresolution: 0.0001\nsize: [0.02, 0.02]\ngoal: hole\nbase_name: table\nheight_tolerance: 0.0005\n\
             regions:\n  - name: hole\n    height: -0.002\n    shape: {rect: {min: [0.01, 0.01], max: [0.0101, 0.0101]}}\n",
        );
        assert_eq!(m.regions[m.goal].area_cells(), 1);
        let (all, rec, old) = (touch_lower_bound(&m), recursion_bound(&m), branching_bound(&m));
        assert!(rec <= MAX_ITERATIONS as f64 + 1.0, "{rec}");
        assert!(old > rec && all == old, "{all} {rec} {old}");
        assert!((old - 20_001.0).abs() < 1.0, "about half the 40 000 cells: {old}");
    }

    /// Never above the recursion over whole splits, worked out by brute force on small masses
    /// (whole splits are a subset of the real ones, so they cost at least as much), and close
    /// to it; and at or above the earlier bound on every bundled map.
    #[test]
    fn the_recursion_is_bounded_by_brute_force_and_beats_the_branching_bound() {
        let (h, caps) = (30usize, [20usize, 40]);
        let top = 300;
        let mut brute = vec![0.0f64; top + 1];
        for m in 0..=top {
            let rest = m.saturating_sub(h);
            let mut best = f64::INFINITY;
            for a in 0..=caps[0].min(rest) {
                for b in 0..=caps[1].min(rest - a) {
                    best = best.min(brute[a] + brute[b] + brute[rest - a - b]);
                }
            }
            brute[m] = m as f64 + best;
        }
        let f = mass_touches(h, &[20.0, 40.0, f64::INFINITY], top, 1);
        for m in 0..=top {
            assert!(f[m] <= brute[m] + 1e-9, "m {m}: {} above whole splits' {}", f[m], brute[m]);
            // The staircase loses at most a cell or so a level: little against 30-cell steps.
            assert!(f[m] >= 0.9 * brute[m], "m {m}: {} far below {}", f[m], brute[m]);
        }
        // Coarser masses (as on a large map) stay below, and near.
        let coarse = mass_touches(h, &[20.0, 40.0, f64::INFINITY], top, 3);
        for (i, &c) in coarse.iter().enumerate() {
            assert!(c <= f[3 * i] + 1e-9 && c >= 0.8 * f[3 * i], "i {i}: {c} against {}", f[3 * i]);
        }
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
            let m = Map::load(dir.join(format!("{name}.yaml"))).unwrap();
            let (new, old) = (recursion_bound(&m), branching_bound(&m));
            assert!(new > old + 0.02, "{name}: {new} not above the branching bound {old}");
            assert_eq!(touch_lower_bound(&m), new);
        }
    }

    /// A node type whose children have no group's cap.
    fn free(goal: f64, children: Vec<f64>) -> NodeType {
        NodeType { goal, children, groups: Vec::new() }
    }

    /// The typed recursion with every type alike is the one-type recursion (three types of
    /// the same caps are one function), and with types of their own caps it is never above
    /// the recursion over whole splits worked out by brute force, and close to it.
    #[test]
    fn the_typed_recursion_is_the_one_type_one_and_bounded_by_brute_force() {
        let top = 300;
        let types = [0, 1, 2].map(|_| free(30.0, vec![20.0, 40.0, f64::INFINITY]));
        let typed = typed_touches(&types, 1, top, 1);
        let one = mass_touches(30, &[20.0, 40.0, f64::INFINITY], top, 1);
        for m in 0..=top {
            assert!((typed[m] - one[m]).abs() <= 1e-9 * one[m].max(1.0), "m {m}: {} against {}", typed[m], one[m]);
        }
        // A small face (type 0: its goal child at most 10, its own at most 15) and the base
        // (type 1: goal 30, a small-face child at most 20, its own unbounded); a child's mass
        // is below its parent's (the goal takes some), so the masses fill in rising order.
        let (goal, small) = ([10usize, 30], [15usize, 20]);
        let mut brute = [vec![0.0f64; top + 1], vec![0.0f64; top + 1]];
        for m in 0..=top {
            for t in 0..2 {
                let rest = m.saturating_sub(goal[t]);
                let best =
                    (0..=small[t].min(rest)).map(|a| brute[0][a] + brute[1][rest - a]).fold(f64::INFINITY, f64::min);
                brute[t][m] = m as f64 + best;
            }
        }
        let types = [free(10.0, vec![15.0, f64::INFINITY]), free(30.0, vec![20.0, f64::INFINITY])];
        for (t, want) in brute.iter().enumerate() {
            let got = typed_touches(&types, t, top, 1);
            for m in 0..=top {
                assert!(got[m] <= want[m] + 1e-9, "type {t} m {m}: {} above whole splits' {}", got[m], want[m]);
                // The staircase loses a cell or so per child at the smallest masses.
                assert!(got[m] >= 0.9 * want[m] - 3.0, "type {t} m {m}: {} far below {}", got[m], want[m]);
            }
        }
        // The small face's tighter caps cost more than the base's.
        assert!(typed_touches(&types, 0, top, 1)[top] > typed_touches(&types, 1, top, 1)[top] + 1.0);
    }

    /// A group's cap (the goal child and a small face's together, as one translate of their
    /// union holds them) against the recursion over the whole splits, the goal's share any
    /// from one cell up (so taking the goal's fill first is checked, not assumed): never above it,
    /// close to it, and above the recursion without the group.
    #[test]
    fn a_groups_cap_is_bounded_by_brute_force_and_raises_the_recursion() {
        let top = 300;
        // Type 0 a small face, type 1 the base; per type: goal, small child, the group's cap.
        let (goal, small, joint) = ([10usize, 30], [15usize, 20], [18usize, 36]);
        let mut brute = [vec![0.0f64; top + 1], vec![0.0f64; top + 1]];
        for m in 0..=top {
            for t in 0..2 {
                let mut best = f64::INFINITY;
                // The goal takes one cell at least (a split that leaves a child all of its
                // parent's mass only looks cheaper here, against a child not yet worked out).
                for g in 1.min(m)..=goal[t].min(joint[t]).min(m) {
                    for a in 0..=small[t].min(joint[t] - g).min(m - g) {
                        best = best.min(brute[0][a] + brute[1][m - g - a]);
                    }
                }
                brute[t][m] = m as f64 + best;
            }
        }
        let typed = |grouped: bool| -> Vec<NodeType> {
            (0..2)
                .map(|t| NodeType {
                    goal: goal[t] as f64,
                    children: vec![small[t] as f64, f64::INFINITY],
                    groups: if grouped {
                        vec![Group { cap: joint[t] as f64, goal: true, members: vec![true, false] }]
                    } else {
                        Vec::new()
                    },
                })
                .collect()
        };
        for (t, want) in brute.iter().enumerate() {
            let got = typed_touches(&typed(true), t, top, 1);
            let free = typed_touches(&typed(false), t, top, 1);
            for m in 0..=top {
                assert!(got[m] <= want[m] + 1e-9, "type {t} m {m}: {} above whole splits' {}", got[m], want[m]);
                assert!(got[m] >= 0.9 * want[m] - 3.0, "type {t} m {m}: {} far below {}", got[m], want[m]);
            }
            assert!(
                got[top] > free[top] + 1.0,
                "type {t}: the group's cap moved nothing ({} against {})",
                got[top],
                free[top]
            );
        }
    }

    /// The caps per first region are what the figures rest on: the audio socket's table holds
    /// at most 25 484 of the housing's 30 476 cells, and the bound is above the one with the
    /// regions' own areas as caps (6.98 / 3.98 / 4.10).
    #[test]
    fn the_caps_per_first_region_raise_the_bound() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        let m = Map::load(dir.join("audio_socket.yaml")).unwrap();
        let id = |name: &str| m.regions.iter().position(|r| r.name == name).unwrap();
        let only = |r: usize| CellSet::from_fn(m.width, m.height, false, |x, y| m.labels[y * m.width + x] == r);
        let (table, housing) = (only(id("table")), only(id("housing")));
        assert_eq!(housing.count(), 30_476);
        assert_eq!(largest_overlap(&table, &housing), 25_484);
        for (name, before) in [("audio_socket", 6.98), ("taskboard_probe", 3.98), ("taskboard_connector", 4.10)] {
            let m = Map::load(dir.join(format!("{name}.yaml"))).unwrap();
            let b = touch_lower_bound(&m);
            assert!(b > before + 0.015, "{name}: {b} not above {before}");
        }
        // The node types (under a face's node the caps are its own overlaps, which the boards'
        // small faces make tighter: 4.00 / 4.15 per first region alone, 4.06 / 4.17 typed) and
        // the groups (a touch's children off the base in one translate of the footprint, a
        // boss's with its chamfer and hole in one of the boss's disc).
        for (name, before, now) in [("taskboard_probe", 4.0578, 4.1657), ("taskboard_connector", 4.1686, 4.2295)] {
            let m = Map::load(dir.join(format!("{name}.yaml"))).unwrap();
            let b = touch_lower_bound(&m);
            assert!(b > before + 0.05, "{name}: {b} not above {before}");
            // Under what `informed` with the map's book is worked out exactly to take.
            let informed = crate::registration::book::exact_touches(&m, &Default::default(), m.book.as_deref());
            assert!(b < informed, "{name}: the bound {b} above informed's exact {informed}");
            // Pinned both ways: a bound risen past it is as much a defect as one fallen back.
            assert!((b - now).abs() < 1e-3, "{name}: {b}, was {now}");
        }
    }

    /// A map drawn finer than [`COARSE_SIDE`] cells a side has its caps' overlaps found on
    /// blocks of cells (each face's blocks a superset of it, so the caps can only rise): the
    /// audio socket at 1 200² (blocks of 3 × 3) is bounded within 0.1 of the bundled 400²'s
    /// figure (the bench: 7.13 at 1 600² and 4 096², 7.15 at 400²), quickly.
    #[test]
    fn a_finer_map_is_bounded_on_blocks_near_the_bundled_figure() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        let text = std::fs::read_to_string(dir.join("audio_socket.yaml")).unwrap();
        let fine = map(&text.replace("resolution: 0.0001 ", &format!("resolution: {} ", 0.04 / 1200.0)));
        assert_eq!((fine.width, fine.height), (1200, 1200));
        let coarse = Map::load(dir.join("audio_socket.yaml")).unwrap();
        let (a, b) = (touch_lower_bound(&fine), touch_lower_bound(&coarse));
        assert!(a <= b + 0.02 && a > b - 0.1, "1200²: {a}, 400²: {b}");
    }

    /// The bound holds against the strategies we have: on every bundled map, the mean
    /// touches of `paper` and `informed` over 60 seeded trials are at or above it, and on the
    /// boards `informed`'s with the object turned within ±5° (the bench's `yaw_5` row carries
    /// it; the round audio socket's does not, its turned first touches being redrawn). (A
    /// bound computed too high — a wrong b, h or n_r — fails here.)
    #[test]
    fn no_strategy_beats_the_bound_on_the_bundled_maps() {
        use crate::bench::{plan_rows, run_row, BenchPlan};
        use crate::registration::{SearchParams, StrategyKind};
        use std::sync::Arc;
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
        for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
            let map = Arc::new(Map::load(dir.join(format!("{name}.yaml"))).unwrap());
            let bound = touch_lower_bound(&map);
            assert!(bound > 1.0 && bound.is_finite(), "{name}: {bound}");
            let plan = BenchPlan {
                trials: 60,
                seed: 3,
                maps: Some(vec![name.into()]),
                strategies: Some(vec![StrategyKind::Paper, StrategyKind::Informed]),
                scenarios: Some(vec!["known".into()]),
                params: SearchParams::default(),
            };
            let rows = plan_rows(&plan);
            assert_eq!(rows.len(), 2);
            for (sc, _, st) in rows {
                let row = run_row(&map, &sc, st, &plan, || {});
                assert_eq!(row.touch_lower_bound, Some(bound));
                assert!(row.touches.mean >= bound, "{name} {st:?}: mean {} below the bound {bound}", row.touches.mean);
            }
            let turned = BenchPlan {
                trials: 20,
                strategies: Some(vec![StrategyKind::Informed]),
                scenarios: Some(vec!["yaw_5".into()]),
                ..plan
            };
            let rows = plan_rows(&turned);
            assert_eq!(rows.len(), 1);
            let row = run_row(&map, &rows[0].0, rows[0].2, &turned, || {});
            if name == "audio_socket" {
                assert_eq!(row.touch_lower_bound, None, "a round map's turned first touches are redrawn");
            } else {
                assert_eq!(row.touch_lower_bound, Some(bound));
                assert!(row.touches.mean >= bound, "{name} yaw_5: mean {} below the bound {bound}", row.touches.mean);
            }
        }
    }
}
