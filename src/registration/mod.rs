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

    /// Feeds back the result of the request in flight.
    pub fn observe(&mut self, obs: Observation) -> Result<(), SearchError> {
        let (delta, req) = self.pending.take().ok_or(SearchError::NotWaiting)?;
        if let Some(w) = self.walls.take() {
            let touch = matches!(req, Request::Touch { .. });
            let refused = match obs {
                Observation::Contact(p) | Observation::Pushed(p) | Observation::Walled(p)
                    if !p.coords.iter().all(|v| v.is_finite()) =>
                {
                    Some(SearchError::NonFinite([p.x, p.y, p.z]))
                }
                Observation::Lifted | Observation::Pushed(_) | Observation::Walled(_) if touch => {
                    Some(SearchError::LiftedTouch)
                }
                _ => None,
            };
            if let Some(e) = refused {
                self.pending = Some((delta, req));
                self.walls = Some(w);
                return Err(e);
            }
            if let Observation::Contact(p) = obs {
                self.last_contact = Some(p);
            }
            self.touches += u32::from(touch);
            self.wall_observed(w, obs, touch);
            return Ok(());
        }
        if matches!(obs, Observation::Lifted | Observation::Pushed(_) | Observation::Walled(_)) {
            return self.observe_unread(obs, delta, req);
        }
        let contact = match obs {
            Observation::Contact(p) => {
                if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                    self.pending = Some((delta, req));
                    return Err(SearchError::NonFinite([p.x, p.y, p.z]));
                }
                Some(p)
            }
            Observation::NoContact | Observation::Lifted | Observation::Pushed(_) | Observation::Walled(_) => None,
        };
        // A slide's contact is where the probe was measured, not the point it was sent to:
        // it trails the equilibrium, and a drop ends the slide between points.
        let delta = match (&req, contact) {
            (Request::Slide { .. }, Some(p)) => self.offset_of(&p),
            _ => delta,
        };
        if matches!(req, Request::Touch { .. }) {
            self.touches += 1;
        }
        let prev_at = self.at;
        self.at = delta;
        self.last_contact = contact;
        let Some(contact) = contact else {
            self.last_region = None;
            self.finish(
                Outcome::Inconsistent,
                None,
                "descended past the lowest face without contact: the object is not where the map says".into(),
            );
            return Ok(());
        };
        let z = self.normal.dot(&contact.coords);
        let lateral = self.setup.base_from_map.inverse() * (contact - self.setup.initial_guess);
        let r = self.map.resolution_m;
        self.contacts.push(((lateral.x / r, lateral.y / r), z));
        if self.z_first.is_none() {
            self.z_first = Some(z);
            self.start(z);
        } else {
            self.update(prev_at, delta, z, matches!(req, Request::Slide { .. }));
            self.fine_yaw_observed();
        }
        if self.finished.is_some() {
            return Ok(());
        }
        self.last_region = self.base_height().and_then(|z0| self.map.classify_height(z - z0));
        if let Some(found) = self.found {
            self.centring_observed(found);
        } else if self.reads_goal(z) {
            if self.feels_walls() {
                self.walls = Some(walls::Walls::new(contact, self.plane_cells(&contact)));
                return Ok(());
            }
            if self.centres() {
                self.found = Some(contact);
                self.centring_observed(contact);
                return Ok(());
            }
            let msg =
                format!("touched the goal region `{}` after {} touches", self.map.goal_region().name, self.touches);
            self.finish(Outcome::Succeeded, Some(contact), msg);
        } else if self.is_inconsistent() {
            self.finish(
                Outcome::Inconsistent,
                None,
                "every hypothesis was eliminated: the touches do not fit the map".into(),
            );
        }
        Ok(())
    }

    /// After the first contact at normal height `z`.
    fn start(&mut self, z: f64) {
        let map = self.map.clone();
        let hyps = Hypotheses::after_first_touch(&map, z, self.setup.base_height_m);
        if hyps.is_none() {
            let z0 = self.setup.base_height_m.unwrap_or(f64::NAN);
            self.finish(
                Outcome::Inconsistent,
                None,
                format!(
                    "first contact {:.4} m above the given base height {z0:.4} m matches no face of the map",
                    z - z0
                ),
            );
            return;
        }
        let prior = self.prior_cells();
        if matches!(self.params.strategy, StrategyKind::Informed | StrategyKind::Robust)
            && self.params.informed.use_book
            && self.map.book.is_some()
        {
            self.book_cursor = hyps.clone().filter(|h| h.list.len() == 1);
        }
        // `paper` stays the published algorithm: the prior is ours.
        let informed = matches!(self.params.strategy, StrategyKind::Informed | StrategyKind::Robust);
        // The yaws to search (only 0 when the yaw is known or the map round, [`yaw`]).
        let yaws = if informed { yaw::yaws(&map, self.setup.yaw_uncertainty_rad) } else { vec![0.0] };
        self.yaw_searched = yaws.len() > 1;
        // A turned object's touches fall between the cells (the yaws are a grid, and a round
        // map's turn is searched not at all): a touch fits a face a cell away, the first too.
        let hyps = match hyps {
            // A slide's contacts are measured on the move, up to a cell from where the face
            // under them changes (the probe trails, a wall pushes it back): the sweeps forgive
            // a cell too.
            Some(mut all) if (informed && self.setup.yaw_uncertainty_rad > 0.0) || self.params.strategy.slides() => {
                for h in &mut all.list {
                    h.near = true;
                    h.cells = map.near_regions()[h.region0].clone().with_fill(false).indexed();
                }
                Some(all)
            }
            other => other,
        };
        let hyps = match hyps {
            Some(all) if yaws.len() > 1 => Some(yaw::spread(&all, &yaws)),
            other => other,
        };
        // `robust`: every scale from the first touch, and the same with a miss each to take
        // over should the touches rule them all out. Under yaw hypotheses no scales (the
        // product would be thousands): the exact ones, and a miss each.
        let hyps = match (self.params.strategy, hyps) {
            (StrategyKind::Robust, Some(all)) => {
                let (sigma_d, n_d) = if yaws.len() > 1 { (0.0, 1) } else { (self.params.sigma_d, self.params.n_d) };
                self.fallback = Some(robust::spread(&all, sigma_d, n_d, robust::MISMATCHES));
                Some(robust::spread(&all, sigma_d, n_d, 0))
            }
            (_, other) => other,
        };
        match &mut self.mode {
            Mode::Discrete { hyps: h } => {
                *h = hyps;
                if let (Some((centre, sigma)), Some(all), true) = (prior, h.as_ref(), informed) {
                    let near = within_prior(&map, all, centre, sigma);
                    if near.count() > 0 {
                        self.prior_rings = Some(informed::prior_rings(&map, centre, sigma, PRIOR_TRUST_SIGMAS));
                        if near.count() < all.count() {
                            self.outside_prior = h.replace(near);
                        }
                    }
                }
            }
            Mode::Random { hyps: h, .. } => *h = hyps,
            Mode::Sweep { hyps: h, sweep, belief } => {
                *h = hyps;
                sweep.observed((0, 0), false);
                sweep.started_at((0, 0));
                if sweep.registers() {
                    sweep::promote(sweep, h, belief, (0, 0), &self.params.sweep_spread(&map, self.setup.base_height_m));
                }
            }
            Mode::Probabilistic { hyps: h, belief } => {
                *h = hyps;
                promote_belief(h, belief, (0, 0), prior, self.params.belief_grid(map.resolution_m));
            }
        }
    }

    fn update(&mut self, prev_at: Cell, delta: Cell, z: f64, slid: bool) {
        let map = self.map.clone();
        let prior = self.prior_cells();
        let params = &self.params;
        match &mut self.mode {
            Mode::Discrete { hyps: Some(h) } => {
                h.observe(&map, delta, z);
                if let Some(c) = &mut self.book_cursor {
                    if c.observe(&map, delta, z) == 0 {
                        self.book_cursor = None;
                    }
                }
                if let Some(all) = &mut self.outside_prior {
                    all.observe(&map, delta, z);
                    // The touches rule out the prior's trust region: the rest takes over.
                    if h.is_empty() {
                        *h = std::mem::replace(all, Hypotheses { list: Vec::new() });
                        self.outside_prior = None;
                        self.prior_rings = None;
                    }
                }
                if let Some(spread) = &mut self.fallback {
                    spread.observe(&map, delta, z);
                    // No scale explains the touches: the hypotheses with a miss go on.
                    if self.outside_prior.is_none() && h.is_empty() {
                        *h = std::mem::replace(spread, Hypotheses { list: Vec::new() });
                        self.fallback = None;
                        self.prior_rings = None;
                    }
                }
            }
            Mode::Probabilistic { hyps, belief } => match belief {
                Some(b) => {
                    let Some(z0) =
                        self.setup.base_height_m.or_else(|| hyps.as_ref().and_then(|h| h.best_base_height()))
                    else {
                        return;
                    };
                    let Some(region) = map.classify_height(z - z0) else { return };
                    let step = ((delta.0 - prev_at.0) as f64, (delta.1 - prev_at.1) as f64);
                    if b.move_and_observe(&map, step, params.sigma_d, params.n_d, region) <= 0.0 {
                        *belief = None;
                        *hyps = None;
                    }
                }
                None => {
                    if let Some(h) = hyps {
                        h.observe(&map, delta, z);
                    }
                    promote_belief(hyps, belief, delta, prior, params.belief_grid(map.resolution_m));
                }
            },
            Mode::Random { hyps: Some(h), .. } if !h.is_resolved() => {
                h.observe(&map, delta, z);
            }
            Mode::Sweep { sweep, hyps, belief } => {
                // Once the exact hypotheses are gone, the base height they had is kept.
                let spread = params.sweep_spread(&map, self.setup.base_height_m.or(self.kept_base_height_m));
                if let Some(z0) = sweep::update(sweep, hyps, belief, &map, (delta, z, slid), &spread) {
                    self.kept_base_height_m = Some(z0);
                }
            }
            _ => {}
        }
    }

    fn reads_goal(&self, z: f64) -> bool {
        match (&self.mode, self.setup.base_height_m.or(self.kept_base_height_m)) {
            (_, Some(z0)) => self.map.classify_height(z - z0) == Some(self.map.goal),
            (Mode::Probabilistic { belief: Some(_), hyps }, None) => hyps
                .as_ref()
                .and_then(|h| h.best_base_height())
                .is_some_and(|z0| self.map.classify_height(z - z0) == Some(self.map.goal)),
            _ => self.hyps().is_some_and(|h| h.all_read_goal(&self.map, z)),
        }
    }

    fn is_inconsistent(&self) -> bool {
        match &self.mode {
            Mode::Discrete { hyps } => hyps.as_ref().is_none_or(|h| h.is_empty()),
            Mode::Probabilistic { hyps, belief } => belief.is_none() && hyps.as_ref().is_none_or(|h| h.is_empty()),
            Mode::Sweep { sweep, hyps, belief } => {
                sweep.registers() && belief.is_none() && hyps.as_ref().is_none_or(|h| h.is_empty())
            }
            Mode::Random { .. } => false,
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
