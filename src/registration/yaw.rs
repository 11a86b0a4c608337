//! Yaw hypotheses: the object turned about the map normal by an unknown angle within
//! `±yaw_uncertainty` of the given orientation (paper Sec. 5's future work).
//!
//! To registration a yaw θ is what `robust`'s scale is: a commanded offset δ (the given map
//! frame) lands at `R(−θ)·δ` on the object, while a hypothesis's cells (where the first touch
//! may have landed, in the object's own frame) and the map's faces stay as they are. So a
//! yaw hypothesis is an exact hypothesis with its own `yaw` ([`super::Hypothesis::shift`]):
//! no rotated copy of the map, and every touch eliminates (placement, yaw) pairs with the
//! same shifted AND.
//!
//! The yaws are evenly spaced over the range, 0 among them, at most [`yaw_step`] apart: a
//! step at which the map's farthest point from the first touch (its diagonal) moves by at most
//! two cells between neighbours, so a true yaw between two of them is within a cell of the
//! nearer one everywhere on the map; the hypotheses forgive a touch that lands a cell off
//! ([`Map::near_regions`]). Measured against one cell per step (100 trials, `yaw_5` and
//! `yaw_20` on both task boards): 100 % either way, as many touches (4.73 / 4.84 and 4.87 /
//! 5.26 against 4.85 / 4.82 and 4.99 / 5.34), half the decision time (p99 50 ms at ±5°, 200 ms
//! at ±20°, against 71–99 and 363–493 ms).
//!
//! **Symmetry.** A map that a turn by 360°/k about its goal point maps onto itself cannot
//! tell yaws 360°/k apart, and need not: turning it about that point moves only the first
//! touch's point, which the placement hypotheses already cover. So the yaws span at most
//! ±180°/k, and a round map (concentric circles: every turn maps it onto itself) searches no
//! yaw at all ([`symmetry`]).

use super::hypotheses::{Hypotheses, Hypothesis};
use super::{Mode, Search};
use crate::map::{Cell, Map};
use nalgebra::{Rotation3, Vector3};

/// Largest spacing of the yaw hypotheses (rad): two cells at the map's diagonal.
pub fn yaw_step(map: &Map) -> f64 {
    2.0 / (map.width as f64).hypot(map.height as f64).max(1.0)
}

/// A map that every turn about its goal point maps onto itself ([`symmetry`]).
pub const ROUND: u32 = u32::MAX;

/// The order of the map's rotational symmetry about its goal point: the largest k ≤ 12 such
/// that a turn by 360°/k maps every face onto itself, [`ROUND`] when turns by 1°, 13° and 37°
/// all do, 1 when none does. Only cells well inside a face count: where the turned point is
/// within a cell of another face, the grid's rounding decides, not the shape.
///
/// Worked out once per map ([`find_symmetry`]: 18 ms on the round 400² audio_socket, 2.4 ms
/// on a 400² task board) and kept with it.
pub fn symmetry(map: &Map) -> u32 {
    *map.symmetry.get_or_init(|| find_symmetry(map))
}

/// [`symmetry`] worked out afresh.
pub fn find_symmetry(map: &Map) -> u32 {
    let turns = |deg: f64| maps_onto_itself(map, deg.to_radians());
    if [1.0, 13.0, 37.0].into_iter().all(turns) {
        return ROUND;
    }
    (2..=12).rev().find(|&k| turns(360.0 / k as f64)).unwrap_or(1)
}

/// Whether turning the map by `angle` about its goal point keeps every cell's face, cells
/// near a boundary aside.
fn maps_onto_itself(map: &Map, angle: f64) -> bool {
    let (s, c) = angle.sin_cos();
    let centre = (map.goal_cell.0 as f64, map.goal_cell.1 as f64);
    let label = |x: i32, y: i32| map.region_at((x, y));
    let mut checked = 0usize;
    for y in 0..map.height as i32 {
        for x in 0..map.width as i32 {
            let here = label(x, y);
            let (dx, dy) = (x as f64 - centre.0, y as f64 - centre.1);
            let (tx, ty) = (centre.0 + c * dx - s * dy, centre.1 + s * dx + c * dy);
            let (fx, fy) = (tx.floor() as i32, ty.floor() as i32);
            // The four cells around the turned point, and their own neighbours' faces: only a
            // point well inside one face is compared.
            let there = label(fx, fy);
            let inside = (-1..=2).all(|j| (-1..=2).all(|i| label(fx + i, fy + j) == there));
            if !inside || (here == map.base && there == map.base) {
                continue;
            }
            checked += 1;
            if here != there {
                return false;
            }
        }
    }
    checked > 0
}

/// The yaws of `±range` (rad), cut to `±180°/k` for a map of symmetry order k: `2n + 1` of
/// them, `n = ⌈range / step⌉`, 0 the middle one; only 0 when `range` is 0 (or not a number)
/// or the map is [`ROUND`].
pub fn yaws(map: &Map, range: f64) -> Vec<f64> {
    if !(range > 0.0 && range.is_finite()) {
        return vec![0.0];
    }
    let order = symmetry(map);
    if order == ROUND {
        return vec![0.0];
    }
    let range = range.min(std::f64::consts::PI / order as f64);
    let n = (range / yaw_step(map)).ceil() as i64;
    (-n..=n).map(|k| if k == 0 { 0.0 } else { range * k as f64 / n as f64 }).collect()
}

/// Every hypothesis of `exact` under every one of `yaws` ([`yaws`]).
pub fn spread(exact: &Hypotheses, yaws: &[f64]) -> Hypotheses {
    let list = exact.list.iter().flat_map(|h| yaws.iter().map(move |&yaw| Hypothesis { yaw, ..h.clone() })).collect();
    Hypotheses { list }
}

/// `base_from_map` turned about the map normal (its z) by `yaw`: the orientation of an
/// object turned by that yaw. Itself, bit for bit, at 0.
pub fn turned(base_from_map: &Rotation3<f64>, yaw: f64) -> Rotation3<f64> {
    if yaw == 0.0 {
        return *base_from_map;
    }
    base_from_map * Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
}

/// How many distinct yaws the hypotheses that hold cells have.
pub fn count(hyps: &Hypotheses) -> usize {
    let mut yaws: Vec<u64> = hyps.list.iter().filter(|h| h.cells.count() > 0).map(|h| h.yaw.to_bits()).collect();
    yaws.sort_unstable();
    yaws.dedup();
    yaws.len()
}

/// The yaw over the cells the hypotheses hold (each cell weighs one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YawStats {
    pub mean: f64,
    /// rad².
    pub variance: f64,
    pub lo: f64,
    pub hi: f64,
}

/// [`YawStats`] of the hypotheses; `None` without cells.
pub fn stats(hyps: &Hypotheses) -> Option<YawStats> {
    let (mut n, mut s, mut s2) = (0.0, 0.0, 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for h in hyps.list.iter().filter(|h| h.cells.count() > 0) {
        let w = h.cells.count() as f64;
        n += w;
        s += w * h.yaw;
        s2 += w * h.yaw * h.yaw;
        lo = lo.min(h.yaw);
        hi = hi.max(h.yaw);
    }
    (n > 0.0).then(|| YawStats { mean: s / n, variance: (s2 - s * s / n) / n, lo, hi })
}

/// The yaw the surviving hypotheses say (each weighed by its cells) and the least and
/// greatest yaw among them; `None` without hypotheses.
pub fn estimate(hyps: &Hypotheses) -> Option<(f64, f64, f64)> {
    stats(hyps).map(|y| (y.mean, y.lo, y.hi))
}

/// Edge cells sampled as targets of a yaw-refining touch.
const EDGE_TARGETS: usize = 48;
/// Hypotheses whose cells send the probe there: the largest and a few of other yaws.
const REFINE_ORIGINS: usize = 3;
/// A yaw-refining touch must be expected to cut the yaw's variance by this share, or none is
/// made: the last yaws a cell apart at the far edges stay, and touching on would not part them.
const MIN_GAIN: f64 = 0.05;

/// Cells with a 4-neighbour on another face, the farthest from the goal first: a turn moves
/// an edge under the probe the more the farther it lies from the pivot.
pub(super) fn edges(map: &Map) -> Vec<Cell> {
    let mut out: Vec<(i64, Cell)> = Vec::new();
    let g = map.goal_cell;
    for y in 0..map.height as i32 {
        for x in 0..map.width as i32 {
            let here = map.region_at((x, y));
            if [(1, 0), (0, 1)].iter().any(|(dx, dy)| {
                let (nx, ny) = (x + dx, y + dy);
                nx < map.width as i32 && ny < map.height as i32 && map.region_at((nx, ny)) != here
            }) {
                let d = i64::from(x - g.0).pow(2) + i64::from(y - g.1).pow(2);
                out.push((-d, (x, y)));
            }
        }
    }
    out.sort_unstable();
    out.into_iter().map(|(_, c)| c).collect()
}

/// Expected variance (rad²) of the yaw after a touch at `delta`: over the outcomes
/// ([`super::centring::outcomes`]), each outcome's yaw variance among the cells landing on it,
/// weighted by its share of the cells.
fn expected_variance(map: &Map, hyps: &Hypotheses, delta: Cell) -> f64 {
    let mut total = 0.0;
    let mut within = 0.0;
    for o in super::centring::outcomes(map, hyps, delta) {
        let (mut n, mut s, mut s2) = (0.0, 0.0, 0.0);
        for (i, k) in o {
            let (w, yaw) = (k as f64, hyps.list[i].yaw);
            n += w;
            s += w * yaw;
            s2 += w * yaw * yaw;
        }
        total += n;
        within += s2 - s * s / n;
    }
    if total > 0.0 {
        within / total
    } else {
        0.0
    }
}

/// The touch (an offset from the first touch) that best narrows the yaw once the hole is
/// found: edge cells far from the goal, reached as the largest hypothesis and a few of other
/// yaws would reach them, scored by the yaw's expected variance after it. `None` when no
/// candidate narrows it.
pub fn refine(map: &Map, hyps: &Hypotheses, rng: &mut crate::rng::Rng) -> Option<Cell> {
    let before = stats(hyps)?.variance;
    let live: Vec<&Hypothesis> = hyps.list.iter().filter(|h| h.cells.count() > 0).collect();
    let mut origins: Vec<(Cell, &Hypothesis)> = Vec::new();
    let largest = live.iter().max_by_key(|h| h.cells.count())?;
    origins.extend(largest.cells.centroid().map(|c| ((c.0.round() as i32, c.1.round() as i32), *largest)));
    for _ in 1..REFINE_ORIGINS {
        let h = live[rng.below(live.len())];
        origins.extend(h.cells.nth(rng.below(h.cells.count())).map(|c| (c, h)));
    }
    let edges = edges(map);
    // Half the targets among the farthest edges, half anywhere on an edge.
    let far = edges.len().min(EDGE_TARGETS * 4);
    let mut targets: Vec<Cell> = (0..EDGE_TARGETS / 2).map(|_| edges[rng.below(far.max(1))]).collect();
    targets.extend((0..EDGE_TARGETS / 2).map(|_| edges[rng.below(edges.len().max(1))]));
    let mut best: Option<(f64, Cell)> = None;
    for (from, h) in &origins {
        for t in &targets {
            let delta = h.aim(*t, *from);
            let v = expected_variance(map, hyps, delta);
            if best.is_none_or(|(b, _)| v < b - 1e-15) {
                best = Some((v, delta));
            }
        }
    }
    best.filter(|(v, _)| *v < before * (1.0 - MIN_GAIN)).map(|(_, d)| d)
}

/// The yaw of a [`Search`].
impl Search {
    /// The object's yaw against the given orientation that the surviving hypotheses say
    /// (rad, each weighed by its cells), and the least and greatest yaw among them; all 0
    /// when the yaw is not searched, `None` before the first touch or with no hypothesis left.
    pub fn yaw_estimate(&self) -> Option<(f64, f64, f64)> {
        match &self.fine_yaw {
            Some(f) => f.estimate(),
            None => estimate(self.hyps()?),
        }
    }

    /// The yaw's variance over what is left (rad²): the particles while refining below the
    /// grid's play, else the hypotheses' cells.
    pub(super) fn yaw_variance(&self) -> f64 {
        match &self.fine_yaw {
            Some(f) => f.stats().map_or(0.0, |s| s.variance),
            None => self.hyps().and_then(stats).map_or(0.0, |y| y.variance),
        }
    }

    /// Makes the particles of [`super::yaw_fine`] from the hypotheses left once they are few
    /// enough, replaying every contact; a set the contacts rule out is not made again.
    pub(super) fn try_fine_yaw(&mut self) {
        if self.fine_yaw.is_some() || self.fine_yaw_failed || self.contacts.is_empty() {
            return;
        }
        let Some(hyps) = self.hyps() else { return };
        let first = self.contacts[0].0;
        let touches: Vec<((f64, f64), f64)> =
            self.contacts.iter().map(|&((x, y), z)| ((x - first.0, y - first.1), z)).collect();
        let grid = yaws(&self.map, self.setup.yaw_uncertainty_rad);
        if let Some(f) = super::yaw_fine::FineYaw::build(&self.map, hyps, &grid, &touches) {
            if f.is_empty() {
                self.fine_yaw_failed = true;
            } else {
                self.fine_yaw = Some(f);
                self.yaw_progress = (f64::INFINITY, 0);
            }
        }
    }

    /// The last contact on the particles, if any; ruled out, they are dropped for good.
    pub(super) fn fine_yaw_observed(&mut self) {
        let (Some(f), Some(&((x, y), z)), Some(&(first, _))) =
            (&mut self.fine_yaw, self.contacts.last(), self.contacts.first())
        else {
            return;
        };
        if f.observe(&self.map, (x - first.0, y - first.1), z) == 0 {
            self.fine_yaw = None;
            self.fine_yaw_failed = true;
            self.yaw_progress = (f64::INFINITY, 0);
        }
    }

    /// The yaw-refining touch: from the particles when they are made (the grid's when they
    /// expect no touch to narrow the yaw), else the grid's.
    pub(super) fn yaw_refining_touch(&mut self) -> Option<Cell> {
        let map = self.map.clone();
        if let Some(f) = &self.fine_yaw {
            let origin = self.contacts.first().map_or((0.0, 0.0), |c| c.0);
            if let Some(d) = f.choose(&map, &edges(&map), origin, &mut self.rng) {
                return Some(d);
            }
        }
        // Reached in the discrete mode alone (centring's yaw-first arm); the hypotheses and the
        // generator are borrowed apart, so they are not copied for the choice.
        let Mode::Discrete { hyps: Some(hyps) } = &self.mode else { return None };
        refine(&map, hyps, &mut self.rng)
    }

    /// The result's `map_yaw` and `map_yaw_spread` (rad): the weighted yaw of the surviving
    /// hypotheses, and how far the farthest of them lies from it plus half a step of the yaw
    /// grid (the true yaw may lie between two). `(0, 0)` when no yaw was searched (known,
    /// or a round map), `(0, range)` with no hypothesis left.
    pub fn yaw_result(&self) -> (f64, f64) {
        if !self.yaw_searched {
            return (0.0, 0.0);
        }
        let half = match &self.fine_yaw {
            Some(f) => f.half_sub_step(),
            None => yaw_step(&self.map) / 2.0,
        };
        match self.yaw_estimate() {
            Some((yaw, lo, hi)) => (yaw, (hi - yaw).max(yaw - lo) + half),
            None => (0.0, self.setup.yaw_uncertainty_rad),
        }
    }

    /// The believed orientation of the map frame in the robot frame: R₀
    /// ([`Setup::base_from_map`]) turned about the normal by the largest hypothesis's yaw.
    pub fn map_rotation(&self) -> Rotation3<f64> {
        turned(&self.setup.base_from_map, self.largest_hypothesis().map_or(0.0, |h| h.yaw))
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::bundled;
    use super::*;

    /// The audio socket (concentric circles) is round, the task boards have no symmetry, and
    /// a square plate with a hole in the middle has order 4.
    #[test]
    fn symmetry_is_read_from_the_map() {
        assert_eq!(symmetry(&bundled("audio_socket")), ROUND);
        assert_eq!(yaws(&bundled("audio_socket"), 0.3), vec![0.0]);
        assert_eq!(symmetry(&bundled("taskboard_probe")), 1);
        assert_eq!(symmetry(&bundled("taskboard_connector")), 1);
        let square = "name: square\nresolution: 0.0001\nsize: [0.02, 0.02]\ngoal: hole\nbase_name: table\n\
                      regions:\n  - name: plate\n    height: 0.01\n    shape: {rect: {min: [0.005, 0.005], max: [0.015, 0.015]}}\n\
                      \x20 - name: hole\n    height: 0.005\n    shape: {circle: {center: [0.01, 0.01], radius: 0.002}}\n";
        let map = Map::from_yaml(square, std::path::Path::new("square.yaml")).expect("square map");
        assert_eq!(symmetry(&map), 4);
        let y = yaws(&map, 1.0);
        assert!((y[y.len() - 1] - std::f64::consts::FRAC_PI_4).abs() < 1e-12, "cut to ±45°");
    }

    #[test]
    fn the_yaws_are_even_hold_zero_and_stay_within_two_cells_at_the_diagonal() {
        let map = bundled("taskboard_probe");
        let range = 5f64.to_radians();
        let y = yaws(&map, range);
        assert_eq!(y.len() % 2, 1);
        assert_eq!(y[y.len() / 2], 0.0);
        assert!((y[0] + range).abs() < 1e-12 && (y[y.len() - 1] - range).abs() < 1e-12);
        let diagonal = (map.width as f64).hypot(map.height as f64);
        assert!(y.windows(2).all(|w| (w[1] - w[0]) * diagonal <= 2.0 + 1e-9), "a step moves the diagonal > 2 cells");
        assert!(y.windows(2).all(|w| (w[1] - w[0]) * diagonal > 1.5), "finer than it needs to be");
        assert_eq!(yaws(&map, 0.0), vec![0.0]);
        assert_eq!(yaws(&map, f64::NAN), vec![0.0]);
    }

    /// A commanded offset lands where the turned object puts it, and the aim inverts it.
    #[test]
    fn a_yawed_hypothesis_shifts_by_the_turned_offset_and_aims_back() {
        let map = bundled("audio_socket");
        let exact = Hypotheses::after_first_touch(&map, 0.0, Some(0.0)).expect("hyps");
        let h = Hypothesis { yaw: 0.1, ..exact.list[0].clone() };
        // The x axis turned by −0.1 rad: (100 cos 0.1, −100 sin 0.1).
        assert_eq!(h.shift((100, 0)), (100, -10));
        assert_eq!(h.shift((0, 100)), (10, 100));
        for (target, from) in [((200, 200), (13, 250)), ((5, 7), (300, 20))] {
            let d = h.aim(target, from);
            let landed = h.shift(d);
            let err = ((from.0 + landed.0 - target.0).abs()).max((from.1 + landed.1 - target.1).abs());
            assert!(err <= 1, "aim {d:?} lands {landed:?} from {from:?}, target {target:?}");
        }
    }
}
