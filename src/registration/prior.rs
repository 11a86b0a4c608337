//! The vision prior (a goal's `initial_guess_sigma`): the map point under the initial guess
//! is believed to be the goal point p_g give or take a Gaussian of that σ per axis.
//! `informed` works on the hypotheses within [`PRIOR_TRUST_SIGMAS`] σ, weighted by rings
//! ([`super::informed::PriorRing`]), the rest observed alongside; `probabilistic` starts
//! from a Gaussian-weighted belief ([`super::Belief::with_prior`]).

use super::hypotheses::Hypotheses;
use super::Search;
use crate::map::{Cell, CellSet, Map};

/// How many σ of the vision prior the deterministic modes' trust region reaches: a placement
/// further out has a chance of 2·10⁻⁴ (a 2-D Gaussian), and is still found if it is the true one.
pub const PRIOR_TRUST_SIGMAS: f64 = 4.0;

/// Per row `y` of a `width × height` grid, the cells whose distance from `centre`
/// (`hypot(x − cx, y − cy)`, cells) satisfies `inside`, which must hold from the centre out
/// to a distance and not beyond (as `d ≤ r` does): the largest |x − cx| that does, by
/// bisection, `None` when not even the centre's column does. The set is then two spans a
/// row, built word by word, instead of a test per cell.
pub(super) fn reach_by_row(
    width: usize,
    height: usize,
    centre: Cell,
    inside: impl Fn(f64) -> bool,
) -> Vec<Option<i64>> {
    let cx = centre.0 as i64;
    let far = cx.max(width as i64 - 1 - cx).max(0);
    (0..height)
        .map(|y| {
            let dy = y as f64 - centre.1 as f64;
            let d = |a: i64| (a as f64).hypot(dy);
            if !inside(d(0)) {
                return None;
            }
            let (mut lo, mut hi) = (0i64, far + 1); // inside(lo), and hi is past the reach
            if inside(d(far)) {
                return Some(far);
            }
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if inside(d(mid)) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            Some(lo)
        })
        .collect()
}

/// The cells of a `width × height` grid at |x − cx| in `(inner, outer]` per row (`inner`
/// `None`: from the centre's column), both ends from [`reach_by_row`].
pub(super) fn band(width: usize, height: usize, cx: i64, inner: &[Option<i64>], outer: &[Option<i64>]) -> CellSet {
    let mut set = CellSet::empty(width, height, false);
    for (y, (i, o)) in inner.iter().zip(outer).enumerate() {
        if let Some(o) = *o {
            let first = i.map_or(0, |i| i + 1);
            if first <= o {
                set.insert_span(y, cx - o, cx - first);
                set.insert_span(y, cx + first, cx + o);
            }
        }
    }
    set
}

/// The hypotheses' cells within [`PRIOR_TRUST_SIGMAS`] σ of `centre` (cells).
pub(super) fn within_prior(map: &Map, all: &Hypotheses, centre: Cell, sigma: f64) -> Hypotheses {
    let r = PRIOR_TRUST_SIGMAS * sigma;
    let reach = reach_by_row(map.width, map.height, centre, |d| d <= r);
    let disc = band(map.width, map.height, centre.0 as i64, &vec![None; map.height], &reach);
    let mut near = all.clone();
    for h in &mut near.list {
        h.cells.intersect(&disc);
    }
    near.list.retain(|h| h.cells.count() > 0);
    near
}

impl Search {
    /// The vision prior in cells: the goal cell and σ, when the setup has one.
    pub(super) fn prior_cells(&self) -> Option<(Cell, f64)> {
        let sigma = self.setup.prior_sigma_m / self.map.resolution_m;
        (sigma > 0.0 && sigma.is_finite()).then_some((self.map.goal_cell, sigma))
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{bundled, MAPS};
    use super::*;

    /// The disc and the rings built span by span are the cell-by-cell definitions, on every
    /// bundled map, for centres and σ on and off the map's cells.
    #[test]
    fn spans_are_the_cell_by_cell_disc_and_rings() {
        let mut rng = crate::rng::Rng::new(21);
        for name in MAPS {
            let map = bundled(name);
            for case in 0..12 {
                let centre = (rng.below(map.width) as i32, rng.below(map.height) as i32);
                let sigma = [0.5, 1.0, 7.3, 20.0, 55.5, 300.0][case % 6] * rng.range(0.8, 1.2);
                let r = PRIOR_TRUST_SIGMAS * sigma;
                let reach = reach_by_row(map.width, map.height, centre, |d| d <= r);
                let disc = band(map.width, map.height, centre.0 as i64, &vec![None; map.height], &reach);
                let plain = CellSet::from_fn(map.width, map.height, false, |x, y| {
                    (x as f64 - centre.0 as f64).hypot(y as f64 - centre.1 as f64) <= r
                });
                assert_eq!(disc, plain, "{name} case {case}: disc");
                let rings = super::super::informed::prior_rings(&map, centre, sigma, PRIOR_TRUST_SIGMAS);
                let n = rings.len();
                for (k, ring) in rings.iter().enumerate() {
                    let plain = CellSet::from_fn(map.width, map.height, false, |x, y| {
                        let d = (x as f64 - centre.0 as f64).hypot(y as f64 - centre.1 as f64) / sigma;
                        d <= PRIOR_TRUST_SIGMAS && (d as usize).min(n - 1) == k
                    });
                    assert_eq!(ring.cells, plain, "{name} case {case}: ring {k}");
                }
            }
        }
    }
}
