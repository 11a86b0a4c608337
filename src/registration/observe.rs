//! What a touch tells the search: [`Search::observe`] checks the observation against the
//! request in flight, the first contact sets up each strategy's hypotheses (the book's cursor,
//! the yaws, `robust`'s scales, the vision prior's trust region), every later one updates
//! them, and the goal's face or an empty set ends the search.

use super::*;

impl Search {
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
    pub(super) fn start(&mut self, z: f64) {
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

    pub(super) fn update(&mut self, prev_at: Cell, delta: Cell, z: f64, slid: bool) {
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
                        // The exact set went with scale 1 (it is that hypothesis's cells), and a
                        // scale-1 hypothesis that missed a touch is not the book's.
                        self.book_cursor = None;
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

    pub(super) fn reads_goal(&self, z: f64) -> bool {
        match (&self.mode, self.setup.base_height_m.or(self.kept_base_height_m)) {
            (_, Some(z0)) => self.map.classify_height(z - z0) == Some(self.map.goal),
            (Mode::Probabilistic { belief: Some(_), hyps }, None) => hyps
                .as_ref()
                .and_then(|h| h.best_base_height())
                .is_some_and(|z0| self.map.classify_height(z - z0) == Some(self.map.goal)),
            _ => self.hyps().is_some_and(|h| h.all_read_goal(&self.map, z)),
        }
    }

    pub(super) fn is_inconsistent(&self) -> bool {
        match &self.mode {
            Mode::Discrete { hyps } => hyps.as_ref().is_none_or(|h| h.is_empty()),
            Mode::Probabilistic { hyps, belief } => belief.is_none() && hyps.as_ref().is_none_or(|h| h.is_empty()),
            Mode::Sweep { sweep, hyps, belief } => {
                sweep.registers() && belief.is_none() && hyps.as_ref().is_none_or(|h| h.is_empty())
            }
            Mode::Random { .. } => false,
        }
    }
}
