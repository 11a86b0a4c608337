//! Registration: which point to touch next, and what each touch tells (sans-IO).
//!
//! A [`Search`] is driven by its caller: [`Search::poll`] says what to do next (touch at a
//! robot-frame point, slide to one, or finish), [`Search::observe`] feeds back the contact
//! point measured. No clock and no I/O inside; the same search runs against the bench's
//! touch model, the simulated arm and a real FR3.
//!
//! Internally positions are whole map cells relative to the first touch (`Δ`): a touch at
//! `Δ` is commanded at `initial_guess + R₀ [Δ·res, 0]`, and a contact's face is read from its
//! height along the map normal `n = R₀ e_z` (Eq. 4). Whole cells keep the elimination exact.

mod belief;
mod belief_grid;
pub mod book;
pub mod centring;
mod prior;
use prior::within_prior;
pub use prior::PRIOR_TRUST_SIGMAS;
mod choice;
mod hypotheses;
pub mod informed;
mod params;
pub mod robust;
mod sweep;
pub mod walls;
pub mod yaw;
pub mod yaw_fine;

pub use belief::Belief;
pub use belief_grid::BeliefGrid;
pub use choice::paper_point;
use choice::{choose, promote_belief, Mode, Next};
pub use hypotheses::{Hypotheses, Hypothesis};
pub use informed::InformedParams;
pub use params::{tunable, HeightProbes, PaperPoint, ParamError, SearchParams, SpiralParams, StrategyKind};
mod interface;
mod observe;
pub use interface::{Finish, Observation, Outcome, Phase, Progress, Request, SearchError, Setup};

use crate::map::{Cell, CellSet, Map, RegionId};
use crate::rng::Rng;
use nalgebra::{Point3, Vector3};
use std::sync::Arc;

/// One search for the goal region.
pub struct Search {
    map: Arc<Map>,
    params: SearchParams,
    setup: Setup,
    normal: Vector3<f64>,
    rng: Rng,
    mode: Mode,
    touches: u32,
    /// Normal height of the first contact.
    z_first: Option<f64>,
    /// Offset of the request in flight.
    pending: Option<(Cell, Request)>,
    /// Offset of the last observed position.
    at: Cell,
    last_contact: Option<Point3<f64>>,
    last_region: Option<RegionId>,
    finished: Option<Finish>,
    /// The touch that read the goal, while centring on it (`hole_tolerance`).
    found: Option<Point3<f64>>,
    /// With a vision prior in the deterministic modes: every hypothesis, observed alongside
    /// the ones within the prior's trust region that the probe choice works on; they take
    /// over should the touches rule out the whole trust region.
    outside_prior: Option<Hypotheses>,
    /// The prior's weights over the trust region, for `informed` (dropped with it).
    prior_rings: Option<Vec<informed::PriorRing>>,
    /// `robust`: the hypotheses of every displacement scale with a miss to spare, observed
    /// alongside; they take over once the touches rule out every scale ([`robust`]).
    fallback: Option<Hypotheses>,
    /// Yaw hypotheses were spread at the first touch (a range given, the map not round).
    yaw_searched: bool,
    /// While refining the yaw (`yaw_tolerance`): the least variance of the yaw so far (rad²),
    /// and the touches since it last shrank.
    yaw_progress: (f64, u32),
    /// `combined` whose registration gave up with the base height unknown: the best one it
    /// had, so that a drop into the goal is still read as one.
    kept_base_height_m: Option<f64>,
    /// A sweep that dropped into the goal, feeling its walls ([`walls`]).
    walls: Option<walls::Walls>,
    /// `informed` and `robust` with the map's opening book: the exact candidate set (the first face's own
    /// cells, each touch read on the faces themselves) that the book is keyed by, kept beside
    /// the hypotheses (the same set, or within them when a touch may fit a face a cell away:
    /// a round map's turn), while it has a cell ([`crate::map::Book`]).
    book_cursor: Option<Hypotheses>,
    /// Every contact read so far: its lateral offset from the initial guess (cells, map
    /// axes, as measured) and its normal height, for [`yaw_fine`].
    contacts: Vec<((f64, f64), f64)>,
    /// While refining the yaw below the grid's play: its particles ([`yaw_fine`]), and
    /// whether they were made once and ruled out (the grid's hypotheses go on alone).
    fine_yaw: Option<yaw_fine::FineYaw>,
    fine_yaw_failed: bool,
}

impl Search {
    /// A new search. Parameters are validated here.
    pub fn new(map: Arc<Map>, params: SearchParams, setup: Setup, seed: u64) -> Result<Self, ParamError> {
        params.validate()?;
        let normal = setup.base_from_map * Vector3::z();
        let mode = match params.strategy {
            StrategyKind::Paper | StrategyKind::Informed | StrategyKind::Robust => Mode::Discrete { hyps: None },
            StrategyKind::Probabilistic => Mode::Probabilistic { hyps: None, belief: None },
            StrategyKind::Random => Mode::Random { order: Vec::new(), next: 0, hyps: None },
            StrategyKind::Spiral | StrategyKind::Combined => Mode::Sweep {
                sweep: sweep::Sweep::new(params.spiral, map.resolution_m, params.strategy == StrategyKind::Combined),
                hyps: None,
                belief: None,
            },
        };
        Ok(Search {
            map,
            params,
            setup,
            normal,
            rng: Rng::new(seed),
            mode,
            touches: 0,
            z_first: None,
            pending: None,
            at: (0, 0),
            last_contact: None,
            last_region: None,
            finished: None,
            found: None,
            outside_prior: None,
            prior_rings: None,
            fallback: None,
            yaw_searched: false,
            yaw_progress: (f64::INFINITY, 0),
            kept_base_height_m: None,
            walls: None,
            book_cursor: None,
            contacts: Vec::new(),
            fine_yaw: None,
            fine_yaw_failed: false,
        })
    }

    pub fn map(&self) -> &Map {
        &self.map
    }
    pub fn params(&self) -> &SearchParams {
        &self.params
    }
    pub fn setup(&self) -> &Setup {
        &self.setup
    }
    pub fn touches(&self) -> u32 {
        self.touches
    }

    /// Retunes σ_d, N_d and the touch budget from the next move on (`ros2 param set`).
    pub fn retune(&mut self, sigma_d: f64, n_d: u32, max_touches: u32) -> Result<(), ParamError> {
        let next = SearchParams { sigma_d, n_d, max_touches, ..self.params.clone() };
        next.validate()?;
        self.params = next;
        Ok(())
    }

    /// Robot-frame point above offset `delta`.
    pub fn target_of(&self, delta: Cell) -> Point3<f64> {
        let r = self.map.resolution_m;
        self.setup.initial_guess + self.setup.base_from_map * Vector3::new(delta.0 as f64 * r, delta.1 as f64 * r, 0.0)
    }

    /// The next request. Repeats the request in flight until it is answered.
    pub fn poll(&mut self) -> Request {
        if let Some(f) = &self.finished {
            return Request::Finished(f.clone());
        }
        if let Some((_, req)) = &self.pending {
            return req.clone();
        }
        if self.touches == 0 {
            let phase = if self.setup.base_height_m.is_some() { Phase::Registration } else { Phase::HeightEstimation };
            return self.request_touch((0, 0), phase);
        }
        if let Some(w) = self.walls.take() {
            return self.wall_move(w);
        }
        if let Some(found) = self.found {
            return self.centring_move(found);
        }
        if self.touches >= self.params.max_touches && !self.sliding() {
            return self.finish(Outcome::NotFound, None, format!("touch budget of {} spent", self.params.max_touches));
        }
        self.next_move()
    }

    fn sliding(&self) -> bool {
        matches!(&self.mode, Mode::Sweep { sweep, .. } if sweep.in_contact())
    }

    fn request_touch(&mut self, delta: Cell, phase: Phase) -> Request {
        let req = Request::Touch { target: self.target_of(delta), phase };
        self.pending = Some((delta, req.clone()));
        req
    }

    fn finish(&mut self, outcome: Outcome, hole: Option<Point3<f64>>, message: String) -> Request {
        self.finish_centred(outcome, hole, hole, message)
    }

    fn finish_centred(
        &mut self,
        outcome: Outcome,
        hole: Option<Point3<f64>>,
        centre: Option<Point3<f64>>,
        message: String,
    ) -> Request {
        self.found = None;
        Request::Finished(self.finished_with(outcome, hole, centre, message))
    }

    /// Ends the search: no request in flight from now on.
    fn finished_with(
        &mut self,
        outcome: Outcome,
        hole: Option<Point3<f64>>,
        centre: Option<Point3<f64>>,
        message: String,
    ) -> Finish {
        let message = message + &self.sweep_note();
        let (yaw_rad, yaw_spread_rad) = self.yaw_result();
        let f = Finish {
            outcome,
            hole_position: hole,
            hole_centre: centre,
            touches: self.touches,
            base_height_m: self.base_height(),
            yaw_rad,
            yaw_spread_rad,
            message,
        };
        self.finished = Some(f.clone());
        self.pending = None;
        f
    }

    /// The lowest and highest base height still possible (equal once known or resolved).
    pub fn base_height_range(&self) -> Option<(f64, f64)> {
        if let Some(z0) = self.setup.base_height_m.or(self.kept_base_height_m) {
            return Some((z0, z0));
        }
        let hyps = self.hyps()?;
        let zs = hyps.list.iter().map(|h| h.base_height_m);
        let lo = zs.clone().fold(f64::INFINITY, f64::min);
        let hi = zs.fold(f64::NEG_INFINITY, f64::max);
        (lo <= hi).then_some((lo, hi))
    }

    /// The base height: known, resolved, or the best so far.
    pub fn base_height(&self) -> Option<f64> {
        if let Some(z0) = self.setup.base_height_m.or(self.kept_base_height_m) {
            return Some(z0);
        }
        self.hyps().and_then(|h| h.best_base_height())
    }

    fn hyps(&self) -> Option<&Hypotheses> {
        match &self.mode {
            Mode::Discrete { hyps }
            | Mode::Probabilistic { hyps, .. }
            | Mode::Random { hyps, .. }
            | Mode::Sweep { hyps, .. } => hyps.as_ref(),
        }
    }

    fn next_move(&mut self) -> Request {
        let map = self.map.clone();
        let book = self.book_cursor.as_ref();
        match choose(&mut self.mode, &mut self.rng, &map, &self.params, self.at, self.prior_rings.as_deref(), book) {
            // A sweep's touches (its jumps, its touch-downs after a lift) count too.
            Next::Touch(..) if self.touches >= self.params.max_touches => {
                self.finish(Outcome::NotFound, None, format!("touch budget of {} spent", self.params.max_touches))
            }
            Next::Touch(delta, phase) => self.request_touch(delta, phase),
            Next::Slide(delta) => {
                let req = Request::Slide { to: self.target_of(delta) };
                self.pending = Some((delta, req.clone()));
                req
            }
            Next::Stop(outcome, why) => Request::Finished(self.finished_with(outcome, None, None, why.into())),
        }
    }

    /// The highest contact the touch in flight can make, as a height along the normal in
    /// the robot frame: the highest face any surviving hypothesis puts under the probe.
    /// `None` when unknown (no touch in flight, or the belief mode). Lets the driver descend
    /// quickly down to just above it.
    pub fn highest_contact_m(&self) -> Option<f64> {
        let (delta, _) = self.pending.as_ref()?;
        if self.touches == 0 {
            return self.setup.base_height_m.map(|z0| z0 + self.map.top_height_m());
        }
        let hyps = match &self.mode {
            Mode::Discrete { hyps } | Mode::Sweep { hyps, .. } => hyps.as_ref()?,
            _ => return self.base_height().map(|z0| z0 + self.map.top_height_m()),
        };
        let mut best: Option<f64> = None;
        for h in &hyps.list {
            // Regions are sorted by height: the first one hit from the top is this hypothesis's highest.
            // A hypothesis that forgives a cell may meet a face a cell away.
            let faces = 0..self.map.regions.len();
            if let Some(r) = faces.rev().find(|&r| h.cells.count_shifted(h.face(&self.map, r), h.shift(*delta)) > 0) {
                let z = h.base_height_m + self.map.regions[r].height_m;
                best = Some(best.map_or(z, |b: f64| b.max(z)));
            }
        }
        best
    }

    /// Feedback snapshot.
    pub fn progress(&self) -> Progress {
        let phase = match (&self.pending, &self.mode) {
            (Some((_, Request::Touch { phase, .. })), _) => *phase,
            (_, Mode::Sweep { .. }) => Phase::Spiral,
            _ if self.base_height().is_none() || self.hyps().is_some_and(|h| !h.is_resolved()) => {
                Phase::HeightEstimation
            }
            _ => Phase::Registration,
        };
        let area = self.candidate_cells() as f64 * self.map.cell_area_m2();
        Progress {
            touches: self.touches,
            phase,
            last_contact: self.last_contact,
            last_region: self.last_region,
            candidate_area_m2: area,
            estimate: self.estimate(),
            yaw_hypotheses: match (self.yaw_searched, self.hyps()) {
                (true, Some(h)) => yaw::count(h) as u32,
                _ => 0,
            },
        }
    }

    /// Cells in S_s now: the hypotheses' cells summed over base heights (one per base
    /// height when it is unknown), a cell that several yaws or `robust`'s scales hold counted
    /// once; the whole map before the first touch.
    pub fn candidate_cells(&self) -> usize {
        match &self.mode {
            Mode::Probabilistic { belief: Some(b), .. } => b.support_cells(),
            Mode::Sweep { sweep, hyps: None, belief: Some(_) } => sweep.credible_cells().unwrap_or(0),
            // Several yaws or scales hold the same cell: it is one placement to the operator.
            _ if self.yaw_searched || self.params.strategy == StrategyKind::Robust => {
                self.hyps().map_or(self.map.width * self.map.height, |h| h.placements(&self.map))
            }
            _ => self.hyps().map_or(self.map.width * self.map.height, |h| h.count()),
        }
    }

    /// The current candidate set (first-touch cells), for deterministic modes.
    pub fn candidates(&self) -> Option<&Hypotheses> {
        self.hyps()
    }

    /// The belief, in probabilistic mode and `combined`'s once it goes on alone (while the
    /// exact hypotheses explain every contact, they are S_s).
    pub fn belief(&self) -> Option<&Belief> {
        match &self.mode {
            Mode::Probabilistic { belief, .. } | Mode::Sweep { belief, hyps: None, .. } => belief.as_ref(),
            _ => None,
        }
    }

    /// The map cell believed under offset (0, 0), the first touch's point: the largest
    /// hypothesis's centre in the deterministic modes (with that hypothesis), the belief's
    /// estimate moved back by the probe's offset in `probabilistic`.
    fn believed_first(&self) -> Option<(Cell, Option<&Hypothesis>)> {
        match &self.mode {
            Mode::Probabilistic { belief: Some(b), .. } => {
                let pe = b.estimate()?;
                Some(((pe.0 - self.at.0, pe.1 - self.at.1), None))
            }
            // The sweep's belief is over the probe's cell at its last update.
            Mode::Sweep { hyps: None, belief: Some(b), sweep } => {
                let (pe, at) = (b.estimate()?, sweep.belief_at()?);
                Some(((pe.0 - at.0, pe.1 - at.1), None))
            }
            _ => {
                let best = self.largest_hypothesis()?;
                Some((paper_point(&best.cells)?, Some(best)))
            }
        }
    }

    /// The hypothesis of most mass ([`Hypotheses::heaviest`]).
    pub(super) fn largest_hypothesis(&self) -> Option<&Hypothesis> {
        self.hyps()?.heaviest()
    }

    /// Believed goal point in the robot frame.
    pub fn estimate(&self) -> Option<Point3<f64>> {
        let goal = self.map.goal_cell;
        let (p, best) = self.believed_first()?;
        // The largest hypothesis's own aim: its yaw and scale (plain for the belief).
        let t = self.target_of(best.map_or((goal.0 - p.0, goal.1 - p.1), |h| h.aim(goal, p)));
        let z_goal = self.base_height()? + self.map.goal_region().height_m;
        Some(t + self.normal * (z_goal - self.normal.dot(&t.coords)))
    }

    /// The believed placement of the map: the robot-frame position of the map frame's origin
    /// (cell (0, 0)'s corner on the base plane); the frame's orientation is R₀
    /// ([`Setup::base_from_map`]). The same belief as [`Search::estimate`]: the goal cell's
    /// centre at the goal face's height lies at the estimate.
    pub fn map_origin(&self) -> Option<Point3<f64>> {
        let (p, best) = self.believed_first()?;
        if best.is_some_and(|h| h.scale != 1.0) {
            // Under a scale the arm's frame is not the object's (no rigid frame maps every
            // cell): the frame that puts the goal where the search would send the probe.
            let c = self.map.cell_center(self.map.goal_cell);
            let goal = Vector3::new(c.x, c.y, self.map.goal_region().height_m);
            return Some(self.estimate()? - self.map_rotation() * goal);
        }
        let r = self.map.resolution_m;
        // The first touch landed at the centre of cell p, at offset (0, 0).
        let corner = Vector3::new(-(p.0 as f64 + 0.5) * r, -(p.1 as f64 + 0.5) * r, 0.0);
        let t = self.setup.initial_guess + self.map_rotation() * corner;
        let z0 = self.base_height()?;
        Some(t + self.normal * (z0 - self.normal.dot(&t.coords)))
    }
}

#[cfg(test)]
mod tests;
