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

/// The hypotheses' cells within [`PRIOR_TRUST_SIGMAS`] σ of `centre` (cells).
pub(super) fn within_prior(map: &Map, all: &Hypotheses, centre: Cell, sigma: f64) -> Hypotheses {
    let r = PRIOR_TRUST_SIGMAS * sigma;
    let disc = CellSet::from_fn(map.width, map.height, false, |x, y| {
        (x as f64 - centre.0 as f64).hypot(y as f64 - centre.1 as f64) <= r
    });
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
