//! `spiral` (Eq. 11) and `combined` (Sec. 4.3): sliding in contact along a spiral.
//!
//! The spiral's vertices are `p₀ + δr·k·[sin 2πγk, cos 2πγk]`, rounded to whole cells. The
//! probe slides between them pressed onto the surface and is captured when it drops into the
//! goal. `combined` also registers whenever the probe has moved more than δ_min since the
//! last update (Eq. 12), two ways at once:
//! - **exact elimination**, forgiving a cell (a slide's contacts are measured on the move, up
//!   to a cell from where the face under them changes): the hypotheses decide while they
//!   explain every contact. Once their cells are fewer than the goal region's, the probe lifts
//!   and jumps by Eq. 2 from their paper point.
//! - **the probabilistic update**, as the paper does (Eqs. 9–10, [`Belief::move_and_observe`]):
//!   the belief over the probe's cell moves by the measured step spread over its N_d lengths
//!   (σ_d) and is conditioned on the face under the probe. When a displacement or map error
//!   has eliminated every exact hypothesis, it goes on alone: S_s is then the fewest cells
//!   holding [`CREDIBLE_MASS`] of it, and the jump aims from its estimate p_e.
//!
//! Should a jump's touch miss, the spiral restarts around the new point. Should the belief
//! lose all its mass too, the registration gives up and the plain spiral goes on.
//!
//! Why both: on the simulated arm with exact data the exact hypotheses shrink faster (their
//! sets are not spread at each step), so they slide a third less (31 mm against 46 mm over
//! 20 placements); under a 0.85× or 1.2× displacement error the belief carries on where the
//! exact registration alone gave up to the plain spiral (43.7 and 35.4 mm against 85.0 and
//! 56.4 mm, 20 placements).
//! A step's spread is relative to its length, so the many short steps of a slide carry a
//! systematic error as a random walk: the truth keeps weight, and the faces the probe
//! crosses pull the belief back onto it.
//!
//! Until the base height is told (unknown, several faces fit the first touch) only the exact
//! hypotheses run; the belief starts as soon as one base height is left.

use super::choice::{promote_belief, Mode};
use super::hypotheses::Hypotheses;
use super::params::SpiralParams;
use super::{Belief, BeliefGrid, Observation, Request, Search, SearchError};
use crate::map::{Cell, Map};
use nalgebra::Point3;

pub(super) enum Step {
    Slide(Cell),
    Touch(Cell),
    GiveUp(&'static str),
}

pub(super) struct Sweep {
    p: SpiralParams,
    res_m: f64,
    combined: bool,
    origin: Cell,
    k: u64,
    last: Cell,
    last_update: Option<Cell>,
    contact: bool,
    updates: u32,
    /// `combined` stopped registering after this many updates (every hypothesis eliminated).
    gave_up_after: Option<u32>,
    /// The area of S_s after the last update of the belief (cells, [`CREDIBLE_MASS`]).
    credible_cells: Option<usize>,
    /// The measured cell of the belief's last update (its next step counts from there).
    belief_at: Option<Cell>,
    /// A jump was made and no slide has updated the registration since.
    jumped: bool,
    /// `combined`'s exact hypotheses were all eliminated after this many updates, and the
    /// belief went on alone.
    belief_alone_after: Option<u32>,
}

/// The belief's mass that S_s holds, for `combined`'s jump (Sec. 4.3).
pub const CREDIBLE_MASS: f64 = 0.95;

/// What the probabilistic update needs besides the belief: Eq. 10's spread and the grid.
pub(super) struct Spread {
    pub sigma_d: f64,
    pub n_d: u32,
    pub grid: BeliefGrid,
    /// The base height, when given (else the hypotheses' once they agree).
    pub base_height_m: Option<f64>,
}

impl Sweep {
    pub fn new(p: SpiralParams, res_m: f64, combined: bool) -> Self {
        Sweep {
            p,
            res_m,
            combined,
            origin: (0, 0),
            k: 0,
            last: (0, 0),
            last_update: None,
            contact: false,
            updates: 0,
            gave_up_after: None,
            credible_cells: None,
            belief_at: None,
            jumped: false,
            belief_alone_after: None,
        }
    }

    /// Whether the probe is on the surface (slides do not count as touches).
    pub fn in_contact(&self) -> bool {
        self.contact
    }

    pub fn registers(&self) -> bool {
        self.combined
    }

    /// The measured cell of the belief's last update.
    pub fn belief_at(&self) -> Option<Cell> {
        self.belief_at
    }

    /// The area of S_s after the last update of the belief (map cells).
    pub fn credible_cells(&self) -> Option<usize> {
        self.credible_cells
    }

    /// `combined`: where to jump by Eq. 2 once S_s has become smaller than the goal region
    /// (`at`: the probe's offset now). While the exact hypotheses explain every contact,
    /// their one base height's cells are S_s and the jump aims from their paper point; after
    /// that the belief's [`CREDIBLE_MASS`] region is S_s, and its estimate p_e the probe's
    /// cell at the belief's last update.
    pub fn jump_target(&self, hyps: Option<&Hypotheses>, belief: Option<&Belief>, at: Cell, map: &Map) -> Option<Cell> {
        let (goal, area) = (map.goal_cell, map.goal_region().area_cells());
        // A jump whose touch missed: the spiral restarts around it and slides to the next
        // update before the next jump (the belief is then moved by a slide's evidence too).
        if !self.combined || self.jumped {
            return None;
        }
        let to = match (hyps, belief) {
            (Some(h), _) if h.is_resolved() && h.count() < area => {
                let p = super::paper_point(&h.list[0].cells)?;
                (goal.0 - p.0, goal.1 - p.1)
            }
            (None, Some(b)) if self.credible_cells? < area => {
                // p_e is the probe's cell at the belief's last update, not necessarily now.
                let (pe, from) = (b.estimate()?, self.belief_at?);
                (from.0 + goal.0 - pe.0, from.1 + goal.1 - pe.1)
            }
            _ => return None,
        };
        (to != at).then_some(to)
    }

    pub fn next(&mut self, jump: Option<Cell>) -> Step {
        if let Some(delta) = jump {
            self.origin = delta;
            self.k = 0;
            self.contact = false;
            self.jumped = true;
            return Step::Touch(delta);
        }
        loop {
            self.k += 1;
            let r = self.p.delta_r_m * self.k as f64;
            if r > self.p.max_radius_m {
                return Step::GiveUp("the spiral reached its maximum radius without finding the goal");
            }
            let th = std::f64::consts::TAU * self.p.gamma * self.k as f64;
            let v = (
                self.origin.0 + (r * th.sin() / self.res_m).round() as i32,
                self.origin.1 + (r * th.cos() / self.res_m).round() as i32,
            );
            if v != self.last {
                // Lifted off the surface (a wall, a fault): down again at the next point.
                return if self.contact { Step::Slide(v) } else { Step::Touch(v) };
            }
        }
    }

    /// Eq. 12: update once the probe has moved more than δ_min since the last update
    /// (always after a touch).
    pub fn should_update(&self, at: Cell, slid: bool) -> bool {
        if !self.combined {
            return false;
        }
        match self.last_update {
            None => true,
            Some(u) if slid => {
                let d = (((at.0 - u.0) as f64).powi(2) + ((at.1 - u.1) as f64).powi(2)).sqrt() * self.res_m;
                d > self.p.delta_min_m
            }
            Some(_) => true,
        }
    }

    pub fn updated_at(&mut self, at: Cell) {
        self.last_update = Some(at);
        self.updates += 1;
    }

    /// Registration updates so far.
    pub fn updates(&self) -> u32 {
        self.updates
    }

    /// `combined` goes on as the plain spiral, from where it is.
    pub fn give_up_registration(&mut self) {
        if self.combined {
            self.combined = false;
            self.gave_up_after = Some(self.updates);
        }
    }

    /// The first touch's cell: the spacing of updates counts from there (not an update).
    pub fn started_at(&mut self, at: Cell) {
        self.last_update = Some(at);
    }

    /// Updates made before the registration gave up, if it did.
    pub fn gave_up_after(&self) -> Option<u32> {
        self.gave_up_after
    }

    /// A slide stopped and the probe was lifted off the surface.
    pub fn lifted(&mut self) {
        self.contact = false;
    }

    pub fn observed(&mut self, at: Cell, _slid: bool) {
        self.last = at;
        self.contact = true;
    }
}

/// A slide's contact read by the sweep (`delta` measured): an update every δ_min (Eq. 12).
/// `combined` updates both its registrations: the exact hypotheses, which decide while they
/// explain every contact, and the belief (Eqs. 9–10), which goes on alone once they are all
/// eliminated (a displacement or map error). When the belief loses all its mass too, the
/// registration gives up and the spiral goes on. Returns the base height to keep when the
/// hypotheses are gone (the given one, or the best they had).
pub(super) fn update(
    sweep: &mut Sweep,
    hyps: &mut Option<Hypotheses>,
    belief: &mut Option<Belief>,
    map: &Map,
    (delta, z, slid): (Cell, f64, bool),
    spread: &Spread,
) -> Option<f64> {
    let mut kept = None;
    let best = spread.base_height_m.or_else(|| hyps.as_ref().and_then(|h| h.best_base_height()));
    let due = sweep.should_update(delta, slid);
    let mut updated = false;
    if let Some(h) = hyps {
        if due || !h.is_resolved() {
            h.observe(map, delta, z);
            updated = true;
        }
    }
    if let (Some(b), Some(z0)) = (belief.as_mut(), best) {
        // Eqs. 9–10 along the path, from the belief's last measured cell. A height that
        // fits no face (the probe caught on an edge) tells nothing: the step waits.
        if let (true, Some(face)) = (due, map.classify_height(z - z0)) {
            let from = sweep.belief_at.unwrap_or(delta);
            let step = ((delta.0 - from.0) as f64, (delta.1 - from.1) as f64);
            if b.move_and_observe(map, step, spread.sigma_d, spread.n_d, face) > 0.0 {
                sweep.credible_cells = Some(b.credible_cells(CREDIBLE_MASS));
                sweep.belief_at = Some(delta);
                updated = true;
            } else {
                *belief = None;
                sweep.credible_cells = None;
            }
        }
    }
    if updated {
        sweep.updated_at(delta);
        sweep.jumped &= !slid;
    }
    if hyps.as_ref().is_some_and(|h| h.is_empty()) {
        // Every exact hypothesis eliminated: the belief goes on, or (none, or the plain
        // spiral reading an unknown base height) the spiral with the best base height.
        *hyps = None;
        kept = best;
        if belief.is_none() {
            sweep.give_up_registration();
        } else if sweep.registers() {
            sweep.belief_alone_after = Some(sweep.updates);
        }
    } else if belief.is_none() && hyps.is_none() && sweep.registers() {
        sweep.give_up_registration();
        kept = best;
    } else if belief.is_none() && sweep.registers() && sweep.belief_at.is_none() {
        promote(sweep, hyps, belief, delta, spread);
    }
    sweep.observed(delta, slid);
    kept
}

/// `combined`: the belief starts once one base height is left (uniform over that
/// hypothesis's cells, where the probe is now).
pub(super) fn promote(
    sweep: &mut Sweep,
    hyps: &mut Option<Hypotheses>,
    belief: &mut Option<Belief>,
    at: Cell,
    spread: &Spread,
) {
    promote_belief(hyps, belief, at, None, spread.grid);
    if let Some(b) = belief {
        sweep.credible_cells = Some(b.credible_cells(CREDIBLE_MASS));
        sweep.belief_at = Some(at);
    }
}

impl Search {
    /// The whole-cell offset of a robot-frame point in the map plane (the inverse of
    /// [`Search::target_of`], rounded).
    pub fn offset_of(&self, p: &Point3<f64>) -> Cell {
        let v = self.setup.base_from_map.inverse() * (p - self.setup.initial_guess);
        let r = self.map.resolution_m;
        ((v.x / r).round() as i32, (v.y / r).round() as i32)
    }

    /// Whether the search has ended.
    pub fn poll_finished(&self) -> bool {
        self.finished.is_some()
    }

    /// Registration updates made from slides so far (`combined`, Eq. 12).
    pub fn slide_updates(&self) -> u32 {
        match &self.mode {
            Mode::Sweep { sweep, .. } => sweep.updates(),
            _ => 0,
        }
    }

    /// A slide that read nothing: lifted off the surface, or pushed against a wall (where the
    /// probe was measured, the sweep goes on from there). Anything but a slide's is misuse.
    pub(super) fn observe_unread(&mut self, obs: Observation, delta: Cell, req: Request) -> Result<(), SearchError> {
        let at = match obs {
            Observation::Pushed(p) if p.coords.iter().all(|v| v.is_finite()) => Some((self.offset_of(&p), p)),
            _ => None,
        };
        match (&mut self.mode, &req, obs, at) {
            (Mode::Sweep { sweep, .. }, Request::Slide { .. }, Observation::Lifted | Observation::Walled(_), _) => {
                sweep.lifted()
            }
            (Mode::Sweep { sweep, .. }, Request::Slide { .. }, Observation::Pushed(_), Some((cell, p))) => {
                sweep.observed(cell, true);
                self.at = cell;
                self.last_contact = Some(p);
            }
            _ => {
                self.pending = Some((delta, req));
                return Err(SearchError::LiftedTouch);
            }
        }
        Ok(())
    }

    /// What the result's message says of a sweep whose registration gave up.
    pub(super) fn sweep_note(&self) -> String {
        match &self.mode {
            Mode::Sweep { sweep, .. } => {
                let alone = sweep.belief_alone_after.map_or_else(String::new, |updates| {
                    format!(
                        "; the exact registration was ruled out after {updates} updates (a displacement or map \
                         error) and the probabilistic one (Eqs. 9-10) went on"
                    )
                });
                let gave_up = sweep.gave_up_after().map_or_else(String::new, |updates| {
                    format!(
                        "; the registration gave up after {updates} updates (the contacts did not fit the map: a \
                         displacement or map error) and the spiral went on"
                    )
                });
                alone + &gave_up
            }
            _ => String::new(),
        }
    }
}
