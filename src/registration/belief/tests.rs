//! The belief's fast paths against their definitions: the row-wise update and estimate,
//! coarse moves, merging and splitting.

use super::super::tests::{bundled, MAPS};
use super::*;

/// The estimate as the definition reads: every tied cell, one by one.
fn estimate_cell_by_cell(b: &Belief) -> Option<Cell> {
    let max = b.p.iter().cloned().fold(0.0f32, f32::max);
    if max <= 0.0 {
        return None;
    }
    let tie = max * (1.0 - TIE_RELATIVE);
    let tied: Vec<Cell> =
        (0..b.p.len()).filter(|&i| b.p[i] >= tie).map(|i| (b.x0 + (i % b.w) as i32, b.y0 + (i / b.w) as i32)).collect();
    let n = tied.len() as f64;
    let c = (tied.iter().map(|t| t.0 as f64).sum::<f64>() / n, tied.iter().map(|t| t.1 as f64).sum::<f64>() / n);
    let rc = (c.0.round() as i32, c.1.round() as i32);
    if b.prob(rc) >= tie {
        return Some(rc);
    }
    tied.into_iter().min_by(|a, d| {
        let da = (a.0 as f64 - c.0).powi(2) + (a.1 as f64 - c.1).powi(2);
        let db = (d.0 as f64 - c.0).powi(2) + (d.1 as f64 - c.1).powi(2);
        da.total_cmp(&db)
    })
}

/// The row-wise (and threaded) update against the sample-by-sample definition: the same
/// bits, on the bundled maps, from first-touch beliefs on every face and after a second
/// move, with moves of every direction and length.
#[test]
fn the_row_wise_update_is_the_plain_one_bit_for_bit() {
    let mut rng = crate::rng::Rng::new(5);
    for name in MAPS {
        let map = bundled(name);
        for start in 0..map.regions.len() {
            let Some(b0) = Belief::uniform(&map.regions[start].cells, (0, 0), BeliefGrid::EXACT) else { continue };
            for case in 0..6 {
                let mut fast = b0.clone();
                let mut plain = b0.clone();
                for _ in 0..2 {
                    let d = (rng.range(-150.0, 150.0), rng.range(-150.0, 150.0));
                    let (sigma, n) = (rng.range(0.0, 0.4), 1 + rng.below(30) as u32);
                    let face = rng.below(map.regions.len());
                    let a = fast.move_and_observe(&map, d, sigma, n, face);
                    let b = plain.move_and_observe_plain(&map, d, sigma, n, face);
                    assert_eq!(a.to_bits(), b.to_bits(), "{name} start {start} case {case}: mass");
                    assert_eq!(fast, plain, "{name} start {start} case {case}: belief");
                    if a <= 0.0 {
                        break;
                    }
                }
            }
        }
    }
}

/// On a coarse grid every displacement sample lands within half a belief cell of where
/// it would on the map's cells, the carry holding the rest, over a chain of moves (no
/// drift: the nominal step is exact).
#[test]
fn coarse_moves_keep_each_sample_within_half_a_cell() {
    let map = bundled("audio_socket");
    let mut rng = crate::rng::Rng::new(3);
    for s in [2, 4, 8, 16] {
        let grid = BeliefGrid { min_scale: s, max_cells: usize::MAX };
        let mut b = Belief::uniform(&map.regions[map.goal].cells, (0, 0), grid).unwrap();
        assert_eq!(b.scale, s);
        assert_eq!((b.x0 % s, b.y0 % s), (0, 0), "the grid is aligned with the map");
        let (mut commanded, mut applied) = ((0i64, 0i64), (0i64, 0i64));
        for k in 0..30 {
            let d = (rng.range(-90.0, 90.0), rng.range(-90.0, 90.0));
            let (sigma, n) = (rng.range(0.0, 0.3), 1 + rng.below(25) as u32);
            let (fine, c0) = (Belief::displacement_samples(d, sigma, n), b.carry);
            let (coarse, c1) = b.grid_samples(d, sigma, n);
            let total: f32 = coarse.iter().map(|(_, w)| w).sum();
            assert!((total - 1.0).abs() < 1e-5, "scale {s} move {k}: weights sum to {total}");
            for ((dx, dy), _) in &fine {
                let best = coarse
                    .iter()
                    .map(|((kx, ky), _)| (s * kx + c1.0 - dx - c0.0).abs().max((s * ky + c1.1 - dy - c0.1).abs()))
                    .min()
                    .unwrap();
                assert!(best <= s / 2, "scale {s} move {k}: sample ({dx}, {dy}) is {best} cells off");
            }
            assert!(c1.0.abs() <= s / 2 && c1.1.abs() <= s / 2, "scale {s} move {k}: carry {c1:?}");
            b.carry = c1;
            commanded = (commanded.0 + d.0.round() as i64, commanded.1 + d.1.round() as i64);
            let nominal = (d.0.round() as i32 + c0.0 - c1.0, d.1.round() as i32 + c0.1 - c1.1);
            applied = (applied.0 + nominal.0 as i64, applied.1 + nominal.1 as i64);
            assert_eq!((nominal.0 % s, nominal.1 % s), (0, 0), "scale {s} move {k}: whole cells");
        }
        let c = b.carry;
        assert_eq!((applied.0 + c.0 as i64, applied.1 + c.1 as i64), commanded, "scale {s}: no drift");
    }
}

/// Merging and splitting cells keep the mass and the grid aligned, and a single peak's
/// estimate stays in the peak's cell.
#[test]
fn coarsening_and_refining_keep_mass_and_the_peak() {
    let map = bundled("audio_socket");
    let b0 = Belief::uniform(&map.regions[map.goal].cells, (-37, 11), BeliefGrid::EXACT).unwrap();
    let mut rng = crate::rng::Rng::new(4);
    for case in 0..20 {
        let mut b = b0.clone();
        let peak = (b.x0 + rng.below(b.w) as i32, b.y0 + rng.below(b.h) as i32);
        b.p.iter_mut().for_each(|v| *v *= 0.5);
        let i = (peak.1 - b.y0) as usize * b.w + (peak.0 - b.x0) as usize;
        b.p[i] = 1.0;
        b.normalise();
        let mass = |b: &Belief| b.p.iter().map(|&v| v as f64).sum::<f64>();
        for step in 0..4 {
            b.coarsen();
            let s = b.scale;
            assert_eq!((b.x0.rem_euclid(s), b.y0.rem_euclid(s)), (0, 0), "case {case} step {step}");
            assert!((mass(&b) - 1.0).abs() < 1e-5, "case {case} step {step}: mass {}", mass(&b));
            let e = b.estimate().unwrap();
            assert!((e.0 - peak.0).abs() < s && (e.1 - peak.1).abs() < s, "case {case}: {e:?} vs {peak:?} at {s}");
            assert!(b.prob(peak) > 0.0);
        }
        while b.scale > 1 {
            b.refine();
            assert!((mass(&b) - 1.0).abs() < 1e-5, "case {case}: mass after refining");
        }
        assert!(b.support_cells() >= b0.support_cells());
    }
}

/// Random windows (off-map origins, rings whose centroid is not tied, single peaks,
/// all-zero): the row-wise estimate is the cell-by-cell one.
#[test]
fn the_row_wise_estimate_is_the_cell_by_cell_one() {
    let mut rng = crate::rng::Rng::new(12);
    for case in 0..400 {
        let (w, h) = (1 + rng.below(90), 1 + rng.below(70));
        let (x0, y0) = (rng.below(200) as i32 - 100, rng.below(200) as i32 - 100);
        let (cx, cy, r) = (rng.range(0.0, w as f64), rng.range(0.0, h as f64), rng.range(0.0, 30.0));
        let levels = 1 + rng.below(3);
        let p: Vec<f32> = (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f64, (i / w) as f64);
                let ring = ((x - cx).hypot(y - cy) - r).abs() < 2.0;
                match case % 4 {
                    0 => f32::from(ring),
                    1 => (rng.below(levels + 1)) as f32,
                    2 => f32::from(i == 0) * 0.5,
                    _ => 0.0,
                }
            })
            .collect();
        let b = Belief {
            x0,
            y0,
            carry: (0, 0),
            scale: 1,
            budget: usize::MAX,
            min_scale: 1,
            w,
            h,
            p,
            cover: Vec::new(),
            spare: Spare::default(),
        };
        assert_eq!(b.estimate(), estimate_cell_by_cell(&b), "case {case}: {w}x{h} at ({x0}, {y0})");
    }
}
