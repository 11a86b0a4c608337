//! A lower bound on the mean touches of *any* strategy, under the bench's touch model with a
//! known base height and exact touches.
//!
//! The model places the object so that the first touch lands uniformly on the map: it hits
//! region `r` with probability `n_r / N` (cells), and given that, the true first-touch point
//! is uniform over `r`'s cells. Every later touch observes one of the map's regions (off the
//! grid reads as the base). A strategy, even a randomised one (a mixture of deterministic
//! ones), is then a decision tree: the k-th touch after the first depends only on the
//! k − 1 outcomes before it, so at most `b^(k−1)` different k-th touches exist, where `b` is
//! the number of regions other than the goal (a goal outcome ends the search). One touch is a
//! fixed displacement from the first; the first-touch points it sends into the goal are a
//! translate of the goal region, `h` cells' worth of probability mass at most (a translate
//! of a union of grid cells covers exactly its own area of any cell-periodic density). So
//! after the first touch landed in `r`,
//!
//! `P(success within k more touches) ≤ h · (1 + b + … + b^(k−1)) / n_r`,
//!
//! and `E[touches | r] = 1 + Σ_{k≥0} P(more than k more) ≥ 1 + Σ_k max(0, 1 − h·N(k)/n_r)`.
//! Averaged over `r` (a first touch in the goal costs exactly 1) this is the figure. It is
//! loose where several regions are hard to reach from one place, never wrong: the bench
//! checks every strategy's mean against it.

use crate::map::Map;

/// Lower bound on the mean touches (the first included) of any strategy on `map`, known base
/// height, exact touches, the first touch uniform over the map.
pub fn touch_lower_bound(map: &Map) -> f64 {
    let total = map.width * map.height;
    if total == 0 {
        return f64::NAN;
    }
    let cells: Vec<usize> = map.regions.iter().map(|r| r.area_cells()).collect();
    let h = cells[map.goal] as f64;
    let b = (map.regions.len() - 1).max(1) as f64;
    let mut mean = 0.0;
    for (r, &n) in cells.iter().enumerate() {
        if n == 0 {
            continue;
        }
        let p = n as f64 / total as f64;
        let expected = if r == map.goal { 1.0 } else { 1.0 + more_touches_bound(h, n as f64, b) };
        mean += p * expected;
    }
    mean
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

    fn map(yaml: &str) -> Map {
        Map::from_yaml(yaml, Path::new("bound_test.yaml")).unwrap()
    }

    /// Worked by hand: a 10 × 10 grid, a 2 × 2 goal (4 cells) in a single other region of 96
    /// cells, so b = 1: one new touch per step, each at most 4/96 of success.
    /// E = 0.04 · 1 + 0.96 · (1 + Σ_{k=0}^{24} (1 − 4k/96)) = 0.04 + 0.96 · (1 + 25 − 4·300/96).
    #[test]
    fn a_two_region_map_has_the_hand_computed_bound() {
        let m = map(
            "name: t\nresolution: 0.001\nsize: [0.01, 0.01]\ngoal: hole\nbase_name: table\nheight_tolerance: 0.0005\n\
             regions:\n  - name: hole\n    height: -0.002\n    shape: {rect: {min: [0.004, 0.004], max: [0.006, 0.006]}}\n",
        );
        assert_eq!(m.regions.len(), 2);
        let want = 0.04 + 0.96 * (1.0 + 25.0 - 4.0 * 300.0 / 96.0);
        let got = touch_lower_bound(&m);
        assert!((got - want).abs() < 1e-9, "bound {got}, by hand {want}");
        assert!((got - 13.0).abs() < 1e-9, "{got}");
    }

    #[test]
    fn more_regions_only_lower_the_bound_and_it_never_drops_below_one() {
        for (h, n) in [(4.0, 96.0), (1257.0, 88_000.0), (100.0, 100.0), (1.0, 1e6)] {
            let mut last = f64::INFINITY;
            for b in 1..8 {
                let v = more_touches_bound(h, n, b as f64);
                assert!(v <= last + 1e-12 && v >= 1.0, "h {h} n {n} b {b}: {v}");
                last = v;
            }
        }
    }

    /// The bound holds against the strategies we have: on every bundled map, the mean
    /// touches of `paper` and `informed` over 60 seeded trials are at or above it. (A bound
    /// computed too high — a wrong b, h or n_r — fails here.)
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
        }
    }
}
