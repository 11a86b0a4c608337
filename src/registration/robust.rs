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
//! candidate cells exactly as `informed` does, shifted by `s · Δ`.
//!
//! From the first touch the probe choice weighs every (scale, cell) pair
//! ([`super::informed::score_weighted`]): scale 1 weighs 1, the others share [`OTHER_ODDS`]
//! by their Gaussian weights (the arm is believed exact with probability 0.35 before the
//! first touch, and the touches then say which scale it is), an
//! outcome's cost-to-go counts its cells by those weights, and a move aims the goal at a
//! cell under that cell's scale. Choosing over every scale from the start is what keeps the
//! scale error cheap: a search that first trusts scale 1 chases the placements that a 20 %
//! error makes look right, and learns the scale only when they run out (six touches on the
//! task board's connector).
//!
//! Where the map has an opening book, `robust` plays `informed`'s move from it while the
//! touches leave scale 1 (no miss) the book's set and a fifth of the belief or more
//! (`choice::BOOK_SHARE`): the book's touches hardly tell scales apart, so on exact data its
//! searches are `informed`'s (within 5 % where they were 12 % over on the audio socket), and
//! a scale the touches come to favour takes over with the choice above. The price is on
//! displacement errors of 15–20 %, which the book's moves learn later (up to 0.7 touches).
//!
//! Touches that no scale explains (a touch 0.3 mm off at an edge, a map 5 % off) are what
//! the second set is for: the same hypotheses, each allowed [`MISMATCHES`] touch it does not
//! fit (the cells a touch rules out pass to a sibling hypothesis with no miss left, weighing
//! [`MISMATCH_WEIGHT`] as much), updated alongside at every touch and taking over the moment
//! the touches rule out every hypothesis of the first.

use super::hypotheses::{Hypotheses, Hypothesis};

/// Touches a hypothesis of the second set may fail to explain before its cells are ruled out.
pub const MISMATCHES: u8 = 1;
/// Weight of a cell that has missed a touch, against one that has not.
pub const MISMATCH_WEIGHT: f64 = 0.1;
/// The prior odds that the arm is off at all: the scales other than 1 weigh this much
/// together (each its share of their Gaussian weights), against 1 for scale 1, so the arm
/// is believed exact with probability 1 / (1 + 1.83) = 0.35 whatever N_d (a finer grid of
/// scales splits the same belief finer). Measured before `robust` played the book, as each
/// other scale's Gaussian weight × κ
/// at N_d = 20 (odds 9.13 κ; 400 trials, seed 7, σ_d = 0.2, α then 0.45; exact, ×1.2, ×0.85 on
/// audio_socket / taskboard_probe / taskboard_connector): κ = 0.2 (these odds) gives 8.79 /
/// 4.84 / 4.96, 10.13 / 5.39 / 5.74, 10.48 / 5.32 / 5.61; κ = 0.1 costs the noisy rows 0.1–0.5
/// touches (10.44 / 5.48 / 5.76, 10.96 / 5.34 / 5.80) for nothing on exact data (8.77 / 4.76 /
/// 4.92); κ = 0.3 gains the noisy rows at most 0.1 (10.03 / 5.36 / 5.68, 10.38 / 5.22 / 5.66)
/// and costs exact data 0.33 on the audio socket (9.12 / 4.81 / 5.06).
pub const OTHER_ODDS: f64 = 1.83;

/// Touches per bit in `robust`'s cost-to-go ([`super::informed`]'s α, 0.45 for `informed`).
/// Over every scale a touch's worth in bits is less than over one, since much of what a touch
/// tells is which scale it is. Measured before `robust` played the book, on audio_socket
/// (400 trials each of seeds 3 and 7;
/// exact, ×1.2, ×0.85, 0.3 mm, map ×1.05): 0.45 gives 9.04 / 10.03 / 10.13 / 9.32 / 9.26 and
/// 8.85 / 10.18 / 10.48 / 9.14 / 9.30, 0.7 gives 8.84 / 9.86 / 9.91 / 9.47 / 9.46 and 8.81 /
/// 10.06 / 10.19 / 9.10 / 9.02 (the displacement rows 0.1–0.3 fewer, exact data 0.04–0.2,
/// the others within ±0.3 either way), 1.0 much as 0.7; on the boards (seed 7) 0.45, 0.7 and 1.0 are
/// within 0.05 of each other on every row.
pub const ALPHA: f64 = 0.7;

/// The scales (`s`, Gaussian weight relative to s = 1): `N_d` rounded up to odd, evenly
/// over `1 ± 2.45 σ_d` (Eq. 10's sampling), kept above 0.1; only 1 when σ_d is 0.
pub fn scales(sigma_d: f64, n_d: u32) -> Vec<(f64, f64)> {
    let n = if sigma_d == 0.0 { 1 } else { (n_d.max(1) | 1) as usize };
    (0..n)
        // Symmetric about the middle one, which is exactly 0 (so one scale is exactly 1).
        .map(|i| if n == 1 { 0.0 } else { 2.45 * (2.0 * i as f64 - (n - 1) as f64) / (n - 1) as f64 })
        .map(|t| (1.0 + sigma_d * t, (-0.5 * t * t).exp()))
        .filter(|&(s, _)| s > 0.1)
        .collect()
}

/// Every hypothesis of `exact` under every scale, each with `mismatches` touches to spare;
/// scale 1 keeps its weight, the others share [`OTHER_ODDS`] times it by their Gaussian
/// weights.
pub fn spread(exact: &Hypotheses, sigma_d: f64, n_d: u32, mismatches: u8) -> Hypotheses {
    let scales = scales(sigma_d, n_d);
    let others: f64 = scales.iter().filter(|s| s.0 != 1.0).map(|s| s.1).sum();
    let each = if others > 0.0 { OTHER_ODDS / others } else { 0.0 };
    let list = exact
        .list
        .iter()
        .flat_map(|h| {
            scales.iter().map(move |&(scale, w)| Hypothesis {
                scale,
                mismatches_left: mismatches,
                weight: if scale == 1.0 { h.weight } else { h.weight * w * each },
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
        assert_eq!(scales(0.0, 20), vec![(1.0, 1.0)], "σ_d = 0: one scale, not 21 copies of it");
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

    /// The first set holds every scale with no miss, the second the same with a miss each;
    /// scale 1 weighs as much as the exact hypothesis and more than any other scale, the
    /// others together [`OTHER_ODDS`] times it, in the Gaussian's proportions, for any N_d.
    #[test]
    fn every_scale_is_weighed_from_the_first_touch() {
        let map = bundled("audio_socket");
        let exact = Hypotheses::after_first_touch(&map, map.regions[map.base].height_m, Some(0.0)).expect("hyps");
        for n_d in [4, 20, 50, 107] {
            let want = scales(0.2, n_d);
            for misses in [0, MISMATCHES] {
                let all = spread(&exact, 0.2, n_d, misses);
                assert_eq!(all.list.len(), exact.list.len() * want.len());
                let one: Vec<_> = all.list.iter().filter(|h| h.scale == 1.0).collect();
                assert_eq!(one.len(), exact.list.len(), "N_d {n_d}: one hypothesis of scale exactly 1 each");
                assert!(one.iter().all(|h| h.weight == 1.0 && h.mismatches_left == misses));
                let others: Vec<_> = all.list.iter().filter(|h| h.scale != 1.0).collect();
                let odds: f64 = others.iter().map(|h| h.weight).sum::<f64>() / exact.list.len() as f64;
                assert!((odds - OTHER_ODDS).abs() < 1e-9, "N_d {n_d}: the other scales weigh {odds}");
                assert!(others.iter().all(|h| h.weight < 1.0 && h.mismatches_left == misses));
                // In the Gaussian's proportions: weight / Gaussian weight is one number.
                let ratio: Vec<f64> = all
                    .list
                    .iter()
                    .zip(want.iter().cycle())
                    .filter(|(h, _)| h.scale != 1.0)
                    .map(|(h, &(s, w))| {
                        assert_eq!(h.scale, s);
                        h.weight / w
                    })
                    .collect();
                assert!(ratio.iter().all(|r| (r - ratio[0]).abs() < 1e-12), "N_d {n_d}: {ratio:?}");
            }
        }
        assert_eq!(spread(&exact, 0.0, 20, 0).list.len(), exact.list.len(), "σ_d = 0: the exact hypotheses");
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
        let mut all = spread(&exact, 0.2, 20, 0);
        // Commanded to the goal as if the scale were 1; the arm moves 1.196 ×.
        let s = all.list.iter().map(|h| h.scale).min_by(|a, b| (a - 1.2).abs().total_cmp(&(b - 1.2).abs()));
        let s = s.expect("scales");
        let delta = (goal.0 - start.0, goal.1 - start.1);
        let landed = (start.0 + (delta.0 as f64 * s).round() as i32, start.1 + (delta.1 as f64 * s).round() as i32);
        assert_ne!(map.region_at(landed), map.goal, "the scaled arm misses the goal");
        let z = z0 + map.regions[map.region_at(landed)].height_m;
        all.observe(&map, delta, z);
        let keeps = |h: &Hypothesis| h.cells.contains(start);
        assert!(all.list.iter().any(|h| h.scale == s && keeps(h)), "the true scale keeps it with no miss");
        let mut one = exact.clone();
        one.observe(&map, delta, z);
        assert!(!one.list.iter().any(keeps), "the exact hypothesis should lose the start");
    }
}
