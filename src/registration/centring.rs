//! Centring: after a touch has found the goal region, locate the goal point to a tolerance.
//!
//! A search ends when a touch reads the goal face, and that touch may lie anywhere in the
//! goal region: up to its radius from the goal point p_g (1.75 mm on the audio socket),
//! while S_s can still be about as wide as the region. A node that inserts into the hole
//! needs its centre, so with `hole_tolerance` > 0 the deterministic modes keep touching
//! until every hypothesis left puts p_g within the tolerance of their centroid, then
//! report that centroid's p_g.
//!
//! The touches aim at the goal region's rim, where hypotheses disagree most: candidates
//! send a sample of hypothesis cells (and the centroid) to a sample of rim cells, and the
//! move whose outcomes (the faces the hypotheses would read, told apart by height as the
//! sensor does) have the highest entropy wins. Each such touch about halves S_s, so going
//! from the region's radius to a tolerance a third of it costs three or four touches.

use super::hypotheses::Hypotheses;
use super::{Mode, Outcome, Phase, Request, Search};
use crate::map::{Cell, Map};
use crate::rng::Rng;
use nalgebra::{Point3, Vector3};

/// Hypothesis cells sampled as move origins.
const ORIGINS: usize = 16;
/// Rim cells sampled as move targets.
const RIM: usize = 32;

/// The spread of S_s: the centroid of every hypothesis's cells (cell units) and the largest
/// distance of a cell from it (cells). `None` when no cell is left.
pub fn spread(hyps: &Hypotheses) -> Option<((f64, f64), f64)> {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
    for h in &hyps.list {
        let count = h.cells.count();
        if let Some((cx, cy)) = h.cells.centroid() {
            sx += cx * count as f64;
            sy += cy * count as f64;
            n += count;
        }
    }
    if n == 0 {
        return None;
    }
    let c = (sx / n as f64, sy / n as f64);
    let mut far: f64 = 0.0;
    for h in &hyps.list {
        for (x, y) in h.cells.iter() {
            far = far.max((x as f64 - c.0).hypot(y as f64 - c.1));
        }
    }
    Some((c, far))
}

/// Cells of the goal region with a 4-neighbour outside it.
fn rim(map: &Map) -> Vec<Cell> {
    let goal = &map.goal_region().cells;
    goal.iter()
        .filter(|&(x, y)| [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| !goal.contains((x + dx, y + dy))))
        .collect()
}

/// Entropy (bits) of the faces the hypotheses read after moving to `delta`, faces at the same
/// height (within the map's tolerance) counted as one outcome.
fn entropy(map: &Map, hyps: &Hypotheses, delta: Cell) -> f64 {
    let mut outcomes: Vec<(f64, usize)> = Vec::new();
    let mut total = 0usize;
    for h in &hyps.list {
        for r in &map.regions {
            let n = h.cells.count_shifted(&r.cells, h.shift(delta));
            if n == 0 {
                continue;
            }
            let z = h.base_height_m + r.height_m;
            match outcomes.iter_mut().find(|(oz, _)| (oz - z).abs() <= map.height_tolerance_m) {
                Some(o) => o.1 += n,
                None => outcomes.push((z, n)),
            }
            total += n;
        }
    }
    if total == 0 {
        return 0.0;
    }
    outcomes
        .iter()
        .map(|&(_, n)| {
            let p = n as f64 / total as f64;
            -p * p.log2()
        })
        .sum()
}

/// The next centring move, an offset from the first touch; `None` when no move tells the
/// hypotheses apart (or none is left).
pub fn choose(map: &Map, hyps: &Hypotheses, rng: &mut Rng) -> Option<Cell> {
    let ((cx, cy), _) = spread(hyps)?;
    let mut origins: Vec<Cell> = vec![(cx.round() as i32, cy.round() as i32)];
    for h in &hyps.list {
        let n = h.cells.count();
        for _ in 0..ORIGINS.div_ceil(hyps.list.len().max(1)) {
            origins.extend(h.cells.nth(rng.below(n.max(1))));
        }
    }
    let rim = rim(map);
    let step = rim.len().div_ceil(RIM).max(1);
    let mut best: Option<(f64, Cell)> = None;
    for o in &origins {
        for t in rim.iter().step_by(step) {
            let delta = (t.0 - o.0, t.1 - o.1);
            let e = entropy(map, hyps, delta);
            if best.is_none_or(|(b, _)| e > b + 1e-12) {
                best = Some((e, delta));
            }
        }
    }
    best.filter(|(e, _)| *e > 1e-9).map(|(_, d)| d)
}

/// The centring phase of a [`Search`].
impl Search {
    /// Whether this search centres on the goal once found: `hole_tolerance` > 0 and a
    /// deterministic mode that registers by touching (`paper`, `informed`; [`centring`]).
    pub(super) fn centres(&self) -> bool {
        self.params.hole_tolerance_m > 0.0 && matches!(self.mode, Mode::Discrete { .. })
    }

    /// The goal point under the centroid of S_s and how far (m) any hypothesis left puts it
    /// from there; `None` when no hypothesis is left.
    fn centred(&self) -> Option<(Point3<f64>, f64)> {
        let ((cx, cy), far) = spread(self.hyps()?)?;
        let r = self.map.resolution_m;
        let goal = self.map.goal_cell;
        let t = self.setup.initial_guess
            + self.setup.base_from_map * Vector3::new((goal.0 as f64 - cx) * r, (goal.1 as f64 - cy) * r, 0.0);
        let z_goal = self.base_height()? + self.map.goal_region().height_m;
        Some((t + self.normal * (z_goal - self.normal.dot(&t.coords)), far * r))
    }

    /// After a centring touch (or the one that found the goal): done when S_s is within the
    /// tolerance. Should the touches contradict every hypothesis, the goal was still found:
    /// the touch that read it stands as the hole, and the message says centring failed.
    pub(super) fn centring_observed(&mut self, found: Point3<f64>) {
        let tol = self.params.hole_tolerance_m;
        let name = self.map.goal_region().name.clone();
        match self.centred() {
            Some((centre, spread)) if spread <= tol => {
                let msg = format!(
                    "touched the goal region `{name}` and centred on it to {:.2} mm after {} touches",
                    spread * 1e3,
                    self.touches
                );
                self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg);
            }
            Some(_) => {}
            None => {
                let msg = format!(
                    "touched the goal region `{name}` after {} touches; centring failed (the touches around it fit \
                     no placement), so the hole is the touch that found it",
                    self.touches
                );
                self.finish(Outcome::Succeeded, Some(found), msg);
            }
        }
    }

    /// The next centring touch, or the end when the budget is spent or no move helps.
    pub(super) fn centring_move(&mut self, found: Point3<f64>) -> Request {
        let name = self.map.goal_region().name.clone();
        let Some((centre, spread)) = self.centred() else {
            return self.finish(Outcome::Succeeded, Some(found), format!("touched the goal region `{name}`"));
        };
        let stop = |why: &str| {
            format!(
                "touched the goal region `{name}` after {} touches; centred to {:.2} mm, not the {:.2} mm of \
                 hole_tolerance: {why}",
                self.touches,
                spread * 1e3,
                self.params.hole_tolerance_m * 1e3
            )
        };
        if self.touches >= self.params.max_touches {
            let msg = stop(&format!("the touch budget of {} is spent", self.params.max_touches));
            return self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg);
        }
        let map = self.map.clone();
        let delta = match &self.mode {
            Mode::Discrete { hyps: Some(h) } => choose(&map, h, &mut self.rng),
            _ => None,
        };
        match delta {
            Some(d) => self.request_touch(d, Phase::Registration),
            None => {
                let msg = stop("no touch tells the placements left apart");
                self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg)
            }
        }
    }
}
