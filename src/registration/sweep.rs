//! `spiral` (Eq. 11) and `combined` (Sec. 4.3): sliding in contact along a spiral.
//!
//! The spiral's vertices are `p₀ + δr·k·[sin 2πγk, cos 2πγk]`, rounded to whole cells. The
//! probe slides between them pressed onto the surface and is captured when it drops into the
//! goal. `combined` also registers: whenever the probe has moved more than δ_min since the
//! last update (Eq. 12) the face under it eliminates hypotheses, and once the candidate area
//! falls below the goal region's area it lifts and jumps by Eq. 2 to the estimate; should that
//! touch miss, the spiral restarts around the new point.

use super::choice::Mode;
use super::hypotheses::Hypotheses;
use super::params::SpiralParams;
use super::{Observation, Request, Search, SearchError};
use crate::map::{Cell, Map};
use crate::rng::Rng;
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
        }
    }

    /// Whether the probe is on the surface (slides do not count as touches).
    pub fn in_contact(&self) -> bool {
        self.contact
    }

    pub fn registers(&self) -> bool {
        self.combined
    }

    /// `combined`: S_s has become smaller than the goal region.
    pub fn wants_jump(&self, hyps: Option<&Hypotheses>, map: &Map) -> bool {
        self.combined && hyps.is_some_and(|h| h.is_resolved() && h.count() < map.goal_region().area_cells())
    }

    pub fn next(&mut self, jump: bool, hyps: Option<&Hypotheses>, map: &Map, _rng: &mut Rng) -> Step {
        if jump {
            if let Some(p) = hyps.and_then(|h| super::paper_point(&h.list[0].cells)) {
                let delta = (map.goal_cell.0 - p.0, map.goal_cell.1 - p.1);
                self.origin = delta;
                self.k = 0;
                self.contact = false;
                return Step::Touch(delta);
            }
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

/// A slide's contact read by the sweep (`delta` measured): an update every δ_min (Eq. 12),
/// and `combined` gives its registration up when it eliminates every hypothesis (a
/// displacement or map error, which exact elimination cannot carry): the spiral goes on.
/// Returns the base height to keep when it gave up (the best the hypotheses had).
pub(super) fn update(
    sweep: &mut Sweep,
    hyps: &mut Option<Hypotheses>,
    map: &Map,
    delta: Cell,
    z: f64,
    slid: bool,
) -> Option<f64> {
    let mut kept = None;
    if let Some(h) = hyps {
        let best = h.best_base_height();
        if sweep.should_update(delta, slid) || !h.is_resolved() {
            h.observe(map, delta, z);
            sweep.updated_at(delta);
        }
        // Every hypothesis eliminated (`combined`'s registration, or the plain spiral's
        // reading of an unknown base height): the spiral goes on with the best base height.
        if h.is_empty() {
            sweep.give_up_registration();
            *hyps = None;
            kept = best;
        }
    }
    sweep.observed(delta, slid);
    kept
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
            (Mode::Sweep { sweep, .. }, Request::Slide { .. }, Observation::Lifted, _) => sweep.lifted(),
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
            Mode::Sweep { sweep, .. } => sweep.gave_up_after().map_or_else(String::new, |updates| {
                format!(
                    "; the registration gave up after {updates} updates (the contacts did not fit the map: a \
                     displacement or map error) and the spiral went on"
                )
            }),
            _ => String::new(),
        }
    }
}
