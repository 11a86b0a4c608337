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
//! one cell between neighbours.
//!
//! **Symmetry.** A map that a turn by 360°/k about its goal point maps onto itself cannot
//! tell yaws 360°/k apart, and need not: turning it about that point moves only the first
//! touch's point, which the placement hypotheses already cover. So the yaws span at most
//! ±180°/k, and a round map (concentric circles: every turn maps it onto itself) searches no
//! yaw at all ([`symmetry`]).

use super::hypotheses::{Hypotheses, Hypothesis};
use crate::map::Map;
use nalgebra::{Rotation3, Vector3};

/// Largest spacing of the yaw hypotheses (rad): one cell at the map's diagonal.
pub fn yaw_step(map: &Map) -> f64 {
    1.0 / (map.width as f64).hypot(map.height as f64).max(1.0)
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

/// The yaw the surviving hypotheses say (each weighed by its cells) and the least and
/// greatest yaw among them; `None` without hypotheses.
pub fn estimate(hyps: &Hypotheses) -> Option<(f64, f64, f64)> {
    let mut mass = 0.0;
    let mut sum = 0.0;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for h in &hyps.list {
        let n = h.cells.count() as f64;
        if n > 0.0 {
            mass += n;
            sum += n * h.yaw;
            lo = lo.min(h.yaw);
            hi = hi.max(h.yaw);
        }
    }
    (mass > 0.0).then(|| (sum / mass, lo, hi))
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
    fn the_yaws_are_even_hold_zero_and_stay_within_a_cell_at_the_diagonal() {
        let map = bundled("taskboard_probe");
        let range = 5f64.to_radians();
        let y = yaws(&map, range);
        assert_eq!(y.len() % 2, 1);
        assert_eq!(y[y.len() / 2], 0.0);
        assert!((y[0] + range).abs() < 1e-12 && (y[y.len() - 1] - range).abs() < 1e-12);
        let diagonal = (map.width as f64).hypot(map.height as f64);
        assert!(y.windows(2).all(|w| (w[1] - w[0]) * diagonal <= 1.0 + 1e-9), "a step moves the diagonal > 1 cell");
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
