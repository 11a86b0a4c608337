//! `robust`: `informed`'s probe choice, over hypotheses that also explain touches the map
//! does not fit exactly.
//!
//! `informed` rules a placement out at the first touch it does not explain. When the arm
//! moves 1.2× the commanded step (a calibration error), the part is 5 % larger than its
//! map, or a touch lands 0.3 mm off near an edge, that includes the true placement, and the
//! search ends INCONSISTENT or chases a wrong one. `probabilistic` survives such errors by
//! spreading its belief by σ_d at every move (Eqs. 9–10), which costs it half as many
//! touches again on exact data, and it always probes the most probable cell.
//!
//! Here the displacement error is what it is on a real cell: systematic. The N_d lengths of
//! Eq. 10 (spread evenly over ±2.45 σ_d, weighted by the Gaussian, an odd count so that 1 is
//! one of them) become hypotheses of a *scale*: the arm moves `s ×` the commanded offset on
//! the object, for every touch. A hypothesis (first face, base height, scale) keeps its
//! candidate cells exactly as `informed` does, shifted by `s · Δ`, and it may miss
//! [`MISMATCHES`] touch: the cells a touch rules out pass to a sibling hypothesis that has
//! no miss left, weighing [`MISMATCH_WEIGHT`] as much (a touch off by position noise, or an
//! offset between two scales of the grid, costs one miss instead of the truth).
//!
//! The search starts as `informed` (scale 1, no miss): on exact data it makes the same
//! touches while the exact hypotheses explain them best, because the true placement is
//! never ruled out. The other hypotheses are updated alongside at every touch (a shifted
//! AND per face, microseconds), and take over the moment the touches rule out every exact
//! one, or earlier once the other scales' weighted cells outnumber the exact ones a hundred
//! to one ([`SWITCH_ODDS`]: on exact data that happens in a few searches, and costs them a
//! touch or two); the probe choice then weighs every
//! (scale, cell) pair by its hypothesis's weight ([`super::informed::score_weighted`]),
//! moves aim the goal at a cell under that cell's scale, and the search goes on where
//! `informed` would have stopped.

use super::hypotheses::{Hypotheses, Hypothesis};

/// Touches a hypothesis may fail to explain before its cells are ruled out.
pub const MISMATCHES: u8 = 1;
/// Weight of a cell that has missed a touch, against one that has not.
pub const MISMATCH_WEIGHT: f64 = 0.1;
/// The other scales take over early once their weighted cells outnumber the exact ones by
/// `1 / SWITCH_ODDS` (a touch pattern that the exact ones explain only by luck).
pub const SWITCH_ODDS: f64 = 0.01;

/// Whether `spread` should take over from the exact hypotheses `exact` now: they are all
/// ruled out, or the weighted cells of the other scales outweigh them by `1 / SWITCH_ODDS`.
/// Cells that have missed a touch do not count: while an exact hypothesis explains every
/// touch nothing says a touch was off, and they grow with every placement a touch rules out
/// (a whole base height at once, when it is unknown), so counting them would switch
/// searches on exact data (9 of 100 on audio_socket with an unknown base height, 0.57
/// touches on the mean).
pub fn takes_over(exact: &Hypotheses, spread: &Hypotheses) -> bool {
    let other: f64 = spread
        .list
        .iter()
        .filter(|h| h.scale != 1.0 && h.mismatches_left == MISMATCHES)
        .map(|h| h.weight * h.cells.count() as f64)
        .sum();
    exact.is_empty() || other * SWITCH_ODDS > exact.count() as f64
}

/// The scales (`s`, Gaussian weight relative to s = 1): `N_d` rounded up to odd, evenly
/// over `1 ± 2.45 σ_d` (Eq. 10's sampling), kept above 0.1.
pub fn scales(sigma_d: f64, n_d: u32) -> Vec<(f64, f64)> {
    let n = (n_d.max(1) | 1) as usize;
    (0..n)
        .map(|i| if n == 1 { 0.0 } else { -2.45 + 4.9 * i as f64 / (n - 1) as f64 })
        .map(|t| (1.0 + sigma_d * t, (-0.5 * t * t).exp()))
        .filter(|&(s, _)| s > 0.1)
        .collect()
}

/// Every hypothesis of `exact` under every scale, each with its misses to spare.
pub fn spread(exact: &Hypotheses, sigma_d: f64, n_d: u32) -> Hypotheses {
    let scales = scales(sigma_d, n_d);
    let list = exact
        .list
        .iter()
        .flat_map(|h| {
            scales.iter().map(move |&(scale, w)| Hypothesis {
                scale,
                mismatches_left: MISMATCHES,
                weight: h.weight * w,
                ..h.clone()
            })
        })
        .collect();
    Hypotheses { list }
}

#[cfg(test)]
mod tests {
    use super::super::tests::bundled;
    use super::*;

    #[test]
    fn the_scales_hold_one_and_the_noise_models() {
        let s = scales(0.2, 20);
        assert_eq!(s.len(), 21);
        assert!(s.iter().any(|&(v, w)| v == 1.0 && w == 1.0));
        for want in [1.2, 0.85, 1.0 / 1.05] {
            let near = s.iter().map(|&(v, _)| (v - want).abs()).fold(f64::INFINITY, f64::min);
            assert!(near < 0.005, "no scale within 0.005 of {want}");
        }
        assert!(s.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(scales(0.0, 20).iter().filter(|&&(v, _)| v == 1.0).count(), 21);
        assert_eq!(scales(0.2, 1), vec![(1.0, 1.0)]);
    }

    /// A touch a hypothesis cannot explain moves its cells to the sibling with no miss
    /// left; a second miss rules them out.
    #[test]
    fn a_miss_passes_cells_to_the_sibling_and_a_second_rules_them_out() {
        let map = bundled("audio_socket");
        let z0 = 0.0;
        let base = map.base;
        let top = (0..map.regions.len()).filter(|&r| r != base).max_by_key(|&r| map.regions[r].area_cells());
        let top = top.expect("a face");
        let exact = Hypotheses::after_first_touch(&map, z0 + map.regions[top].height_m, Some(z0)).expect("hyps");
        let mut h = Hypotheses { list: vec![Hypothesis { scale: 1.0, mismatches_left: 1, ..exact.list[0].clone() }] };
        let all = h.count();
        // A touch at the first point read the base plane: no cell of `top` explains it.
        h.observe(&map, (0, 0), z0 + map.regions[base].height_m);
        assert_eq!(h.list.len(), 1);
        assert_eq!(h.list[0].mismatches_left, 0);
        assert_eq!(h.count(), all);
        assert!((h.list[0].weight - MISMATCH_WEIGHT).abs() < 1e-12);
        h.observe(&map, (0, 0), z0 + map.regions[base].height_m);
        assert!(h.is_empty());
        // The exact hypothesis loses them at the first.
        let mut e = exact.clone();
        e.observe(&map, (0, 0), z0 + map.regions[base].height_m);
        assert!(e.is_empty());
    }

    /// Missed cells, however many, do not make the other hypotheses take over while an
    /// exact one explains every touch; cells of another scale do.
    #[test]
    fn only_other_scales_outweigh_the_exact_hypotheses() {
        let map = bundled("audio_socket");
        let exact = Hypotheses::after_first_touch(&map, map.regions[map.base].height_m, Some(0.0)).expect("hyps");
        let n = exact.count();
        let mut few = exact.clone();
        let keep: Vec<_> = few.list[0].cells.iter().take(10).collect();
        few.list[0].cells =
            crate::map::CellSet::from_fn(map.width, map.height, false, |x, y| keep.contains(&(x as i32, y as i32)));
        let with = |scale: f64, mismatches_left: u8| Hypotheses {
            list: vec![Hypothesis { scale, mismatches_left, weight: 1.0, ..exact.list[0].clone() }],
        };
        assert!(n as f64 * SWITCH_ODDS > 10.0, "the table holds enough cells");
        assert!(!takes_over(&few, &with(1.0, 0)), "missed cells of scale 1");
        assert!(!takes_over(&few, &with(1.2, 0)), "missed cells of another scale");
        assert!(!takes_over(&few, &with(1.0, MISMATCHES)), "the exact ones' own copy");
        assert!(takes_over(&few, &with(1.2, MISMATCHES)), "another scale, no miss");
        assert!(takes_over(&Hypotheses { list: Vec::new() }, &with(1.0, 0)), "exact ones all ruled out");
    }

    /// Under a scale, a touch lands at the scaled offset: the hypothesis of the true scale
    /// keeps the true cell where the exact one loses it.
    #[test]
    fn a_scaled_hypothesis_keeps_the_truth_of_a_scaled_arm() {
        let map = bundled("audio_socket");
        let z0 = 0.0;
        let goal = map.goal_cell;
        let start = (goal.0 - 150, goal.1 - 40);
        let r0 = map.region_at(start);
        let exact = Hypotheses::after_first_touch(&map, z0 + map.regions[r0].height_m, Some(z0)).expect("hyps");
        let mut all = spread(&exact, 0.2, 20);
        // Commanded to the goal as if the scale were 1; the arm moves 1.196 ×.
        let s = all.list.iter().map(|h| h.scale).min_by(|a, b| (a - 1.2).abs().total_cmp(&(b - 1.2).abs()));
        let s = s.expect("scales");
        let delta = (goal.0 - start.0, goal.1 - start.1);
        let landed = (start.0 + (delta.0 as f64 * s).round() as i32, start.1 + (delta.1 as f64 * s).round() as i32);
        assert_ne!(map.region_at(landed), map.goal, "the scaled arm misses the goal");
        let z = z0 + map.regions[map.region_at(landed)].height_m;
        all.observe(&map, delta, z);
        let keeps = |h: &Hypothesis| h.cells.contains(start);
        assert!(all.list.iter().any(|h| h.scale == s && h.mismatches_left == MISMATCHES && keeps(h)));
        let mut one = exact.clone();
        one.observe(&map, delta, z);
        assert!(!one.list.iter().any(keeps), "the exact hypothesis should lose the start");
    }
}
