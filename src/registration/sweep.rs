//! `spiral` (Eq. 11) and `combined` (Sec. 4.3): sliding in contact along a spiral.
//!
//! The spiral's vertices are `p₀ + δr·k·[sin 2πγk, cos 2πγk]`, rounded to whole cells. The
//! probe slides between them pressed onto the surface and is captured when it drops into the
//! goal. `combined` also registers: whenever the probe has moved more than δ_min since the
//! last update (Eq. 12) the face under it eliminates hypotheses, and once the candidate area
//! falls below the goal region's area it lifts and jumps by Eq. 2 to the estimate; should that
//! touch miss, the spiral restarts around the new point.

use super::hypotheses::Hypotheses;
use super::params::SpiralParams;
use crate::map::{Cell, Map};
use crate::rng::Rng;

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
