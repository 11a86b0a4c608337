//! Centring in the hole after a sliding search's drop: the probe feels the hole's walls.
//!
//! A sweep finds the goal by dropping into it, and the drop happens where the probe first
//! crosses the goal region's rim: up to the region's radius from the goal point (2 mm on the
//! connector board). With `hole_tolerance` > 0 the sweep does not stop there. From the bottom
//! of the hole it feels for each wall in turn in steps of [`STEP_M`], pressed on the floor:
//! along the map's +x and −x through the drop, then along +y and −y through the midpoint of
//! those two walls (so that the y walls are a diameter apart, not a chord), and along x again
//! when the first x walls were a short chord. The probe trails each step's target, and a
//! step ends with the probe pushed sideways (the session's `Pushed`) only where a wall holds
//! it: that is the wall, measured where the probe rests against it. A step's overshoot, at
//! most [`STEP_M`], keeps the lateral force below the guard's limit; should the guard stop a
//! step anyway (a stiffer wall), that too measured the wall, and the probe, lifted, touches
//! down on the floor it slid over (halfway along it, or at the x walls' midpoint) before it
//! goes on. The hole's centre is the midpoint of the x walls and of the y walls, in the map
//! plane, at the drop's height: exact for a hole symmetric about its axes (a round or
//! rectangular socket).
//!
//! Each wall is measured where the probe rests against it, a little inside the region, and
//! opposite walls the same way, so the midpoint keeps little of it: a cell or so. The
//! midpoint is the located centre whatever `hole_tolerance` asked (the search does not touch
//! on to reach a finer one), and the message says how far apart the walls were.
//!
//! Should the steps find no wall within a diameter, a touch-down miss the goal, the touch
//! budget run out, or the walls be farther apart than the goal region is wide, the search
//! ends as it would have without centring: SUCCEEDED, the hole at the drop, and the message
//! says why.

use super::{Observation, Outcome, Request, Search};
use crate::map::{Cell, Map};
use nalgebra::{Point3, Vector3};

/// Directions of the walls felt, in map cells: +x, −x, +y, −y, and +x, −x again when the
/// first x walls were a short chord (the drop near the rim's top or bottom, where their
/// midpoint is only roughly the centre's x).
const DIRS: [Cell; 6] = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 0), (-1, 0)];

/// One step towards a wall (m).
pub const STEP_M: f64 = 0.001;

/// Margin past the region's diameter that the steps towards a wall may go (m): from the rim,
/// the far wall is a diameter away.
const REACH_MARGIN_M: f64 = 0.001;

/// The goal region's radius (m), of the disc of its area.
pub fn goal_radius_m(map: &Map) -> f64 {
    (map.goal_region().area_cells() as f64 * map.cell_area_m2() / std::f64::consts::PI).sqrt()
}

/// How far the steps towards a wall may go (cells).
pub fn reach_cells(map: &Map) -> i32 {
    ((2.0 * goal_radius_m(map) + REACH_MARGIN_M) / map.resolution_m).ceil() as i32
}

pub(super) type Plane = (f64, f64);

/// Where the centring stands. Points in the map plane are in cells from the initial guess.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Walls {
    /// The contact where the probe dropped into the goal (robot frame).
    drop: Point3<f64>,
    /// Where the last step was sent (the probe trails it on the floor), and where the steps
    /// towards the wall being felt started.
    aim: Plane,
    from: Plane,
    /// Where the probe was last measured on the floor.
    seen: Plane,
    /// The wall being felt (index into [`DIRS`]).
    next: usize,
    /// The walls measured so far, in the map plane.
    found: [Option<Plane>; 6],
    /// On the floor; else lifted (the lateral guard) and to touch down at `floor`.
    in_hole: bool,
    floor: Cell,
    /// Both x walls in: the probe goes to their midpoint first.
    recentre: Option<Plane>,
}

fn round(p: Plane) -> Cell {
    (p.0.round() as i32, p.1.round() as i32)
}

impl Walls {
    /// After the drop at `drop` (robot frame), measured at `at` in the map plane.
    pub fn new(drop: Point3<f64>, at: Plane) -> Self {
        Walls {
            drop,
            aim: at,
            from: at,
            seen: at,
            next: 0,
            found: [None; 6],
            in_hole: true,
            floor: round(at),
            recentre: None,
        }
    }

    /// A wall met at `at`; `lifted` when the lateral guard lifted the probe there.
    fn wall_at(&mut self, at: Plane, lifted: bool) {
        self.found[self.next] = Some(at);
        self.next += 1;
        // Touch down (after a lift) halfway along the floor just slid over.
        self.floor = round(((self.from.0 + at.0) / 2.0, (self.from.1 + at.1) / 2.0));
        self.aim = at;
        self.from = at;
        self.seen = at;
        self.in_hole = !lifted;
        let mid = match (self.next, self.found) {
            // Both x walls in: the y walls are felt through their midpoint.
            (2, [Some(a), Some(b), ..]) => Some(((a.0 + b.0) / 2.0, at.1)),
            // The y walls too, the x walls a short chord: x again through the y walls' midpoint.
            (4, [Some(a), Some(b), Some(c), Some(d), ..]) => Some(((a.0 + b.0) / 2.0, (c.1 + d.1) / 2.0)),
            _ => None,
        };
        if let Some(mid) = mid {
            self.floor = round(mid);
            self.recentre = Some(mid);
        }
    }

    /// Every wall needed is in: four, or six when the first x walls were a short chord
    /// (closer than `short` cells).
    fn done(&self, short: f64) -> bool {
        match self.found {
            [Some(a), Some(b), _, Some(_), ..] if self.next == 4 => a.0 - b.0 >= short,
            _ => self.next >= DIRS.len(),
        }
    }

    /// The x walls and the y walls the centre is between: the last pair of each.
    fn pairs(&self) -> Option<[Plane; 4]> {
        match self.found {
            [_, _, Some(c), Some(d), Some(a), Some(b)] | [Some(a), Some(b), Some(c), Some(d), None, None] => {
                Some([a, b, c, d])
            }
            _ => None,
        }
    }
}

impl Search {
    /// Whether a sweep that dropped into the goal feels its walls (`hole_tolerance` > 0).
    pub(super) fn feels_walls(&self) -> bool {
        self.params.hole_tolerance_m > 0.0 && self.params.strategy.slides()
    }

    /// Whether the search has found the hole and is feeling its walls.
    pub fn centring(&self) -> bool {
        self.walls.is_some()
    }

    /// A robot-frame point in the map plane, in cells from the initial guess (not rounded).
    pub(super) fn plane_cells(&self, p: &Point3<f64>) -> Plane {
        let v = self.setup.base_from_map.inverse() * (p - self.setup.initial_guess);
        (v.x / self.map.resolution_m, v.y / self.map.resolution_m)
    }

    /// The next move of the centring: a step towards the next wall on the floor (or to the
    /// x walls' midpoint), or a touch-down on the floor after a lift; the result once every
    /// wall is in.
    pub(super) fn wall_move(&mut self, mut w: Walls) -> Request {
        if w.done(goal_radius_m(&self.map) / self.map.resolution_m) {
            return self.walls_done(&w);
        }
        if !w.in_hole && self.touches >= self.params.max_touches {
            return self.keep_drop(&w, "the touch budget was spent");
        }
        let (req, to) = if !w.in_hole {
            (Request::Touch { target: self.target_of(w.floor), phase: super::Phase::Moving }, w.floor)
        } else {
            let to = match w.recentre {
                Some(mid) => round(mid),
                None => {
                    let (dx, dy) = DIRS[w.next];
                    let step = STEP_M / self.map.resolution_m;
                    w.aim = (w.aim.0 + dx as f64 * step, w.aim.1 + dy as f64 * step);
                    round(w.aim)
                }
            };
            (Request::Slide { to: self.target_of(to) }, to)
        };
        self.pending = Some((to, req.clone()));
        self.walls = Some(w);
        req
    }

    /// Ends the search as without centring: SUCCEEDED, the hole at the drop, and why.
    fn keep_drop(&mut self, w: &Walls, why: &str) -> Request {
        let msg = format!(
            "touched the goal region `{}` after {} touches; centring between its walls stopped ({why}), so the \
             hole is where the probe dropped in",
            self.map.goal_region().name,
            self.touches
        );
        self.walls = None;
        self.finish(Outcome::Succeeded, Some(w.drop), msg)
    }

    /// What the centring's request in flight found. `touch` tells a touch-down from a slide.
    pub(super) fn wall_observed(&mut self, mut w: Walls, obs: Observation, touch: bool) {
        let stop = |s: &mut Search, w: &Walls, why: &str| {
            s.keep_drop(w, why);
        };
        // Pressed against a wall: pushed sideways at a step's end, or stopped by the lateral
        // guard (and lifted).
        let (p, wall, lifted) = match obs {
            Observation::Contact(p) => (p, false, false),
            Observation::Pushed(p) => (p, !touch, false),
            Observation::Walled(p) if !touch => (p, true, true),
            Observation::Lifted => {
                // A slide lifted for another reason (a sensor pause, the force band): down
                // again on the floor slid over (the midpoint, if it was going there).
                w.in_hole = false;
                w.floor = round(w.recentre.unwrap_or(((w.from.0 + w.seen.0) / 2.0, (w.from.1 + w.seen.1) / 2.0)));
                w.recentre = None;
                self.walls = Some(w);
                return;
            }
            _ => return stop(self, &w, "the probe lost the hole"),
        };
        if !p.coords.iter().all(|v| v.is_finite()) {
            return stop(self, &w, "the probe lost the hole");
        }
        if !lifted && !self.reads_goal(self.normal.dot(&p.coords)) {
            let why = if touch { "a touch-down on the floor missed the hole" } else { "the probe left the hole" };
            return stop(self, &w, why);
        }
        let v = self.plane_cells(&p);
        if let (Some(mid), true) = (w.recentre, lifted) {
            // Stopped on the way to the midpoint: touch down there.
            w.in_hole = false;
            w.floor = round(mid);
            w.recentre = None;
        } else if touch || w.recentre.is_some() {
            // On the floor where the next wall's steps start; the reach still counts from
            // where they started.
            w.in_hole = true;
            w.aim = w.recentre.unwrap_or(v);
            w.seen = v;
            w.recentre = None;
        } else if wall {
            w.wall_at(v, lifted);
        } else {
            w.seen = v;
            let (dx, dy) = DIRS[w.next];
            let gone = (w.aim.0 - w.from.0) * dx as f64 + (w.aim.1 - w.from.1) * dy as f64;
            if gone > reach_cells(&self.map) as f64 {
                return stop(self, &w, "no wall within a diameter of the goal region");
            }
        }
        self.walls = Some(w);
    }

    /// Every wall in: the centre between them, when they fit the goal region.
    fn walls_done(&mut self, w: &Walls) -> Request {
        let Some([px, nx, py, ny]) = w.pairs() else {
            return self.keep_drop(w, "a wall was not measured");
        };
        let r = self.map.resolution_m;
        let (wide_x, wide_y) = ((px.0 - nx.0) * r, (py.1 - ny.1) * r);
        let name = self.map.goal_region().name.clone();
        let diameter = 2.0 * goal_radius_m(&self.map);
        // The probe presses into each wall a little before the guard stops it (a quarter of
        // a millimetre at 5 N on the simulated arm): a margin for it.
        let fits = |d: f64| d >= 0.0 && d <= diameter + REACH_MARGIN_M;
        if !(fits(wide_x) && fits(wide_y)) {
            let why = format!(
                "its walls were {:.2} mm (x) and {:.2} mm (y) apart, more than the region's {:.2} mm and a margin",
                wide_x * 1e3,
                wide_y * 1e3,
                diameter * 1e3
            );
            return self.keep_drop(w, &why);
        }
        let mid = Vector3::new((px.0 + nx.0) / 2.0 * r, (py.1 + ny.1) / 2.0 * r, 0.0);
        let centre = self.setup.initial_guess + self.setup.base_from_map * mid;
        let n = self.normal;
        let centre = centre + n * (n.dot(&w.drop.coords) - n.dot(&centre.coords));
        let off = centre - w.drop;
        let msg = format!(
            "touched the goal region `{name}` after {} touches and centred between its walls ({:.2} mm apart \
             along x, {:.2} mm along y); the centre is {:.2} mm from where the probe dropped in",
            self.touches,
            wide_x * 1e3,
            wide_y * 1e3,
            (off - n * n.dot(&off)).norm() * 1e3
        );
        self.finish_centred(Outcome::Succeeded, Some(w.drop), Some(centre), msg)
    }
}
