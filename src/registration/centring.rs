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

/// Yaw-refining touches in a row that may leave the yaw's variance as it was (within 1 %)
/// before the search gives up on `yaw_tolerance` (the hole stays found).
const YAW_STALL: u32 = 4;

/// The same for the particles below the grid's play ([`super::yaw_fine`]): their expected cut
/// is scored on a sample, and a turned edge needs a few touches to bracket.
const FINE_YAW_STALL: u32 = 8;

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

/// What the hypotheses would read after moving to `delta`, by outcome: faces at the same
/// height (within the map's tolerance) are one outcome, as the height sensor tells them.
/// Each outcome lists `(hypothesis index, cells)` of the hypotheses landing on it.
pub(super) fn outcomes(map: &Map, hyps: &Hypotheses, delta: Cell) -> Vec<Vec<(usize, usize)>> {
    let mut outcomes: Vec<(f64, Vec<(usize, usize)>)> = Vec::new();
    for (i, h) in hyps.list.iter().enumerate() {
        if h.cells.count() == 0 {
            continue;
        }
        for r in &map.regions {
            let n = h.cells.count_shifted(&r.cells, h.shift(delta));
            if n == 0 {
                continue;
            }
            let z = h.base_height_m + r.height_m;
            match outcomes.iter_mut().find(|(oz, _)| (oz - z).abs() <= map.height_tolerance_m) {
                Some(o) => o.1.push((i, n)),
                None => outcomes.push((z, vec![(i, n)])),
            }
        }
    }
    outcomes.into_iter().map(|(_, o)| o).collect()
}

/// Entropy (bits) of the faces the hypotheses read after moving to `delta` ([`outcomes`]).
fn entropy(map: &Map, hyps: &Hypotheses, delta: Cell) -> f64 {
    let sizes: Vec<usize> = outcomes(map, hyps, delta).iter().map(|o| o.iter().map(|&(_, n)| n).sum()).collect();
    let total: usize = sizes.iter().sum();
    if total == 0 {
        return 0.0;
    }
    sizes
        .iter()
        .map(|&n| {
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
    /// Whether this search goes on once the goal is found: `hole_tolerance` > 0, or
    /// `yaw_tolerance` > 0 with the yaw searched, in a deterministic mode that registers by
    /// touching (`paper`, `informed`, `robust`; [`centring`]).
    pub(super) fn centres(&self) -> bool {
        (self.params.hole_tolerance_m > 0.0 || self.refines_yaw()) && matches!(self.mode, Mode::Discrete { .. })
    }

    fn refines_yaw(&self) -> bool {
        self.params.yaw_tolerance_rad > 0.0 && self.yaw_searched
    }

    /// The goal point under the centroid of S_s and how far (m) any hypothesis left puts it
    /// from there; `None` when no hypothesis is left. Under yaw hypotheses each cell sends
    /// the probe to the goal along its own hypothesis's turn.
    fn centred(&self) -> Option<(Point3<f64>, f64)> {
        let hyps = self.hyps()?;
        let r = self.map.resolution_m;
        let goal = self.map.goal_cell;
        let (offset, far) = if self.yaw_searched {
            turned_spread(hyps, goal)?
        } else {
            let ((cx, cy), far) = spread(hyps)?;
            ((goal.0 as f64 - cx, goal.1 as f64 - cy), far)
        };
        let t = self.setup.initial_guess + self.setup.base_from_map * Vector3::new(offset.0 * r, offset.1 * r, 0.0);
        let z_goal = self.base_height()? + self.map.goal_region().height_m;
        Some((t + self.normal * (z_goal - self.normal.dot(&t.coords)), far * r))
    }

    /// Whether the yaw is known well enough to stop (always, when it is not refined).
    fn yaw_settled(&self) -> bool {
        !self.refines_yaw() || self.yaw_result().1 <= self.params.yaw_tolerance_rad
    }

    /// After a centring touch (or the one that found the goal): done when S_s is within the
    /// tolerance. Should the touches contradict every hypothesis, the goal was still found:
    /// the touch that read it stands as the hole, and the message says centring failed.
    pub(super) fn centring_observed(&mut self, found: Point3<f64>) {
        let tol = self.params.hole_tolerance_m;
        let name = self.map.goal_region().name.clone();
        match self.centred() {
            Some((centre, spread)) if spread <= tol || tol == 0.0 => {
                if !self.yaw_settled() {
                    return;
                }
                let msg = self.located(&name, spread);
                let centre = if tol > 0.0 { centre } else { found };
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

    /// The success message: what was found and to what.
    fn located(&self, name: &str, spread_m: f64) -> String {
        let mut what = Vec::new();
        if self.params.hole_tolerance_m > 0.0 {
            what.push(format!("centred on it to {:.2} mm", spread_m * 1e3));
        }
        if self.refines_yaw() {
            what.push(format!("found its yaw to ±{:.2}°", self.yaw_result().1.to_degrees()));
        }
        format!("touched the goal region `{name}` and {} after {} touches", what.join(" and "), self.touches)
    }

    /// The message of a search that found the goal but stopped short of a tolerance.
    fn short_of(&self, name: &str, spread_m: f64, why: &str) -> String {
        let mut short = Vec::new();
        if self.params.hole_tolerance_m > 0.0 && spread_m > self.params.hole_tolerance_m {
            short.push(format!(
                "centred to {:.2} mm, not the {:.2} mm of hole_tolerance",
                spread_m * 1e3,
                self.params.hole_tolerance_m * 1e3
            ));
        }
        if !self.yaw_settled() {
            short.push(format!(
                "the yaw to ±{:.2}°, not the ±{:.2}° of yaw_tolerance",
                self.yaw_result().1.to_degrees(),
                self.params.yaw_tolerance_rad.to_degrees()
            ));
        }
        format!("touched the goal region `{name}` after {} touches; {}: {why}", self.touches, short.join(", "))
    }

    /// The next centring touch, or the end when the budget is spent or no move helps.
    pub(super) fn centring_move(&mut self, found: Point3<f64>) -> Request {
        let name = self.map.goal_region().name.clone();
        let Some((centre, spread)) = self.centred() else {
            return self.finish(Outcome::Succeeded, Some(found), format!("touched the goal region `{name}`"));
        };
        let centre = if self.params.hole_tolerance_m > 0.0 { centre } else { found };
        if self.touches >= self.params.max_touches {
            let msg =
                self.short_of(&name, spread, &format!("the touch budget of {} is spent", self.params.max_touches));
            return self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg);
        }
        let map = self.map.clone();
        let yaw_first = !self.yaw_settled();
        if yaw_first {
            self.try_fine_yaw();
            // Progress is the yaw's variance over the cells (or particles) left: the extremes
            // of the spread may stay while the touches part the placements first.
            let now = self.yaw_variance();
            let (least, since) = self.yaw_progress;
            self.yaw_progress = if now < least * 0.99 { (now, 0) } else { (least, since + 1) };
            let stall = if self.fine_yaw.is_some() { FINE_YAW_STALL } else { YAW_STALL };
            if self.yaw_progress.1 >= stall {
                let why = format!("the last {stall} touches did not narrow the yaw");
                let msg = self.short_of(&name, spread, &why);
                return self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg);
            }
        }
        let delta = match &self.mode {
            Mode::Discrete { hyps: Some(_) } if yaw_first => self.yaw_refining_touch(),
            Mode::Discrete { hyps: Some(h) } => choose(&map, h, &mut self.rng),
            _ => None,
        };
        match delta {
            Some(d) => self.request_touch(d, Phase::Registration),
            None => {
                let why = if yaw_first {
                    "no touch is expected to narrow the yaw"
                } else {
                    "no touch tells the placements left apart"
                };
                let msg = self.short_of(&name, spread, why);
                self.finish_centred(Outcome::Succeeded, Some(found), Some(centre), msg)
            }
        }
    }
}

/// Under yaw hypotheses: the commanded offset (cells, from the first touch) that puts the
/// probe on the goal point, averaged over every cell left (each along its hypothesis's turn
/// and scale), and the farthest any cell's offset lies from that average.
fn turned_spread(hyps: &Hypotheses, goal: Cell) -> Option<((f64, f64), f64)> {
    let offsets = || {
        hyps.list.iter().flat_map(move |h| {
            let (s, c) = h.yaw.sin_cos();
            h.cells.iter().map(move |(x, y)| {
                let (dx, dy) = ((goal.0 - x) as f64, (goal.1 - y) as f64);
                ((c * dx - s * dy) / h.scale, (s * dx + c * dy) / h.scale)
            })
        })
    };
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
    for (x, y) in offsets() {
        sx += x;
        sy += y;
        n += 1;
    }
    if n == 0 {
        return None;
    }
    let m = (sx / n as f64, sy / n as f64);
    let far = offsets().map(|(x, y)| (x - m.0).hypot(y - m.1)).fold(0.0, f64::max);
    Some((m, far))
}
