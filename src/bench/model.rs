//! A seeded touch model of the object, for benchmarks and tests (pure, no clock).
//!
//! The true placement is drawn so that the first touch, at the initial guess, lands
//! uniformly anywhere in the map's extent. Touches are exact by default; the noise options
//! are lateral position noise σ, the paper's commanded-displacement error (the robot moves
//! `scale ×` the commanded displacement while registration assumes ×1), height noise, and
//! an object larger or smaller than its map (a map drawn at the wrong scale).

use crate::map::{Map, RegionId};
use crate::registration::Observation;
use crate::rng::Rng;
use nalgebra::{Point3, Rotation2, Rotation3, Vector2, Vector3};
use std::sync::Arc;

/// Disturbances of the touch model.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Noise {
    /// Lateral position noise of every touch, 1σ (m).
    pub position_sigma_m: f64,
    /// The robot moves `displacement_scale ×` the commanded displacement.
    pub displacement_scale: f64,
    /// Noise of the measured contact height, 1σ (m).
    pub height_sigma_m: f64,
    /// The object is the map scaled by this in the map plane (about the map's origin; the
    /// heights as drawn).
    pub map_scale: f64,
    /// The object is turned about the map normal by a yaw drawn uniformly within ± this
    /// (rad) against the orientation the search is given, a new one every trial.
    pub yaw_range_rad: f64,
}

impl Noise {
    pub const NONE: Noise = Noise {
        position_sigma_m: 0.0,
        displacement_scale: 1.0,
        height_sigma_m: 0.0,
        map_scale: 1.0,
        yaw_range_rad: 0.0,
    };
}

/// The object where it really is.
pub struct TouchModel {
    map: Arc<Map>,
    base_from_map: Rotation3<f64>,
    /// Robot-frame position of the map origin (its normal component is z₀).
    map_origin: Point3<f64>,
    initial_guess: Point3<f64>,
    noise: Noise,
    rng: Rng,
    /// Actual position of the probe (robot frame), after the last request.
    at: Point3<f64>,
    last_region: Option<RegionId>,
    /// Every contact as measured, with its true region.
    contacts: Vec<(Point3<f64>, RegionId)>,
    /// Lateral distance moved, touches and slides (m).
    pub travel_m: f64,
    pub slide_m: f64,
    /// The object's true yaw against the given orientation (rad, [`Noise::yaw_range_rad`]).
    pub yaw_rad: f64,
}

/// A uniform point of the map, kept 5 % of a cell away from cell edges so that whole-cell
/// offsets never cross an edge through rounding.
fn uniform_point(map: &Map, rng: &mut Rng) -> Vector2<f64> {
    let cell = |n: usize, rng: &mut Rng| (rng.below(n) as f64 + rng.range(0.05, 0.95)) * map.resolution_m;
    let x = cell(map.width, rng);
    Vector2::new(x, cell(map.height, rng))
}

/// Whether a first touch at map point `p0` of an object turned by `yaw` lies on the map as
/// the search lays it. A round map searches no yaw (a turn about the goal maps it onto
/// itself), so it places the touch at `p0` turned about the goal point: a point near a corner
/// of the map's square may turn off it, where no hypothesis is (as a first touch off the map
/// is for any search). Every other map keeps its hypotheses in the object's own frame.
fn first_touch_on_map(map: &Map, p0: Vector2<f64>, yaw: f64) -> bool {
    if yaw == 0.0 || crate::registration::yaw::symmetry(map) != crate::registration::yaw::ROUND {
        return true;
    }
    let g = map.cell_center(map.goal_cell);
    let turned = g + Rotation2::new(yaw) * (p0 - g);
    let r = map.resolution_m;
    turned.x >= 0.0 && turned.y >= 0.0 && turned.x < map.width as f64 * r && turned.y < map.height as f64 * r
}

impl TouchModel {
    /// Places the object so that the first touch at `initial_guess` lands at a uniform point
    /// of the map, with its base plane at `base_height_m`.
    pub fn draw(
        map: Arc<Map>,
        base_from_map: Rotation3<f64>,
        initial_guess: Point3<f64>,
        base_height_m: f64,
        noise: Noise,
        mut rng: Rng,
    ) -> Self {
        let p0 = uniform_point(&map, &mut rng);
        Self::at_map_point(map, base_from_map, initial_guess, base_height_m, noise, rng, p0)
    }

    /// As [`TouchModel::draw`], but the map point under `initial_guess` drawn from a Gaussian
    /// of `sigma_m` per axis around the goal cell's centre (a camera's estimate of the goal),
    /// redrawn until it lies on the map, 5 % of a cell from cell edges.
    pub fn draw_near_goal(
        map: Arc<Map>,
        base_from_map: Rotation3<f64>,
        initial_guess: Point3<f64>,
        base_height_m: f64,
        noise: Noise,
        sigma_m: f64,
        mut rng: Rng,
    ) -> Self {
        let centre = map.cell_center(map.goal_cell);
        let r = map.resolution_m;
        let p0 = loop {
            let p = centre + Vector2::new(rng.normal(), rng.normal()) * sigma_m;
            let (fx, fy) = (p.x / r - (p.x / r).floor(), p.y / r - (p.y / r).floor());
            let on_map = p.x >= 0.0 && p.y >= 0.0 && p.x < map.width as f64 * r && p.y < map.height as f64 * r;
            if on_map && (0.05..0.95).contains(&fx) && (0.05..0.95).contains(&fy) {
                break p;
            }
        };
        Self::at_map_point(map, base_from_map, initial_guess, base_height_m, noise, rng, p0)
    }

    /// The object placed so that the first touch at `initial_guess` lands on map point `p0`
    /// (m, map frame), with its base plane at `base_height_m`; a round map's turned first
    /// touch that would leave the map's square is redrawn ([`first_touch_on_map`]). The
    /// simulated arm's placement, too, to compare the two on one placement.
    pub fn at_map_point(
        map: Arc<Map>,
        base_from_map: Rotation3<f64>,
        initial_guess: Point3<f64>,
        base_height_m: f64,
        noise: Noise,
        rng: Rng,
        p0: Vector2<f64>,
    ) -> Self {
        // Drawn after the placement, so that a trial's first touch is the same with and
        // without a yaw error.
        let mut rng = rng;
        let mut p0 = p0;
        let yaw_rad = loop {
            let yaw =
                if noise.yaw_range_rad > 0.0 { rng.range(-noise.yaw_range_rad, noise.yaw_range_rad) } else { 0.0 };
            if first_touch_on_map(&map, p0, yaw) {
                break yaw;
            }
            p0 = uniform_point(&map, &mut rng);
        };
        let base_from_map = crate::registration::yaw::turned(&base_from_map, yaw_rad);
        let n = base_from_map * Vector3::z();
        let above = n.dot(&initial_guess.coords) - base_height_m;
        let k = noise.map_scale;
        let map_origin = initial_guess - base_from_map * Vector3::new(p0.x * k, p0.y * k, above);
        TouchModel {
            map,
            base_from_map,
            map_origin,
            initial_guess,
            noise,
            rng,
            at: initial_guess,
            last_region: None,
            contacts: Vec::new(),
            travel_m: 0.0,
            slide_m: 0.0,
            yaw_rad,
        }
    }

    fn normal(&self) -> Vector3<f64> {
        self.base_from_map * Vector3::z()
    }

    /// True map point under a robot-frame point (the object's point divided by the map's
    /// scale error in the plane).
    pub fn map_point(&self, p: &Point3<f64>) -> Vector3<f64> {
        let m = self.base_from_map.inverse() * (p - self.map_origin);
        let k = self.noise.map_scale;
        Vector3::new(m.x / k, m.y / k, m.z)
    }

    /// Where the robot really goes when commanded to `target`.
    fn actual(&mut self, target: &Point3<f64>) -> Point3<f64> {
        let mut p = self.initial_guess + (target - self.initial_guess) * self.noise.displacement_scale;
        if self.noise.position_sigma_m > 0.0 {
            let e = Vector3::new(self.rng.normal(), self.rng.normal(), 0.0) * self.noise.position_sigma_m;
            p += self.base_from_map * e;
        }
        p
    }

    /// Where the arm believes it is at `p`: the displacement error undone in the plane.
    fn believed(&self, p: Point3<f64>) -> Point3<f64> {
        let n = self.normal();
        let d = p - self.initial_guess;
        let along = n * n.dot(&d);
        self.initial_guess + along + (d - along) / self.noise.displacement_scale
    }

    /// The surface point under `p`, and its region.
    fn surface_below(&self, p: &Point3<f64>) -> (Point3<f64>, RegionId) {
        let m = self.map_point(p);
        let region = self.map.region_at(self.map.cell_of(m.xy()));
        let h = self.map.regions[region].height_m;
        (p + self.normal() * (h - m.z), region)
    }

    fn measured(&mut self, contact: Point3<f64>) -> Point3<f64> {
        if self.noise.height_sigma_m > 0.0 {
            contact + self.normal() * (self.rng.normal() * self.noise.height_sigma_m)
        } else {
            contact
        }
    }

    /// A guarded touch descending along −n through `target`.
    pub fn touch(&mut self, target: &Point3<f64>) -> Observation {
        let p = self.actual(target);
        self.travel_m += lateral(&self.normal(), &(p - self.at));
        let (contact, region) = self.surface_below(&p);
        self.at = contact;
        self.last_region = Some(region);
        let measured = self.measured(contact);
        self.contacts.push((measured, region));
        Observation::Contact(measured)
    }

    /// A slide in contact to above `target`; stops where the probe drops into the goal, or
    /// (from the goal's floor) against its wall.
    pub fn slide(&mut self, target: &Point3<f64>) -> Observation {
        let end = self.actual(target);
        let n = self.normal();
        let step = end - self.at;
        let len = lateral(&n, &step);
        let steps = ((len / (self.map.resolution_m * 0.5)).ceil() as usize).max(1);
        let start = self.at;
        // From the goal's floor (centring in the hole), the first face that is not the goal's
        // is its wall: the probe stops pressed against it, on the floor's last point.
        let in_hole = self.last_region == Some(self.map.goal);
        let mut floor = start;
        for i in 1..=steps {
            let p = start + step * (i as f64 / steps as f64);
            let (contact, region) = self.surface_below(&p);
            if in_hole && region != self.map.goal {
                self.slide_m += len * (i - 1) as f64 / steps as f64;
                self.at = floor;
                let measured = self.measured(floor);
                let measured = self.believed(measured);
                self.contacts.push((measured, self.map.goal));
                return Observation::Pushed(measured);
            }
            floor = contact;
            if (region == self.map.goal && !in_hole) || i == steps {
                self.slide_m += len * i as f64 / steps as f64;
                self.at = contact;
                self.last_region = Some(region);
                // The arm reads where it believes it is: a displacement error is invisible
                // to it, as on the simulated arm (the search reads a slide where measured).
                let measured = self.measured(contact);
                let measured = self.believed(measured);
                self.contacts.push((measured, region));
                return Observation::Contact(measured);
            }
        }
        unreachable!("the loop returns at its last step")
    }

    /// The true region of the contact measured at `p` (the last such), if one was.
    pub fn region_of_contact(&self, p: &Point3<f64>) -> Option<RegionId> {
        self.contacts.iter().rev().find(|(c, _)| c == p).map(|&(_, r)| r)
    }

    /// The true region of the last contact.
    pub fn last_region(&self) -> Option<RegionId> {
        self.last_region
    }

    /// The true goal point (robot frame, on the goal face).
    pub fn true_goal(&self) -> Point3<f64> {
        let c = self.map.cell_center(self.map.goal_cell);
        let k = self.noise.map_scale;
        self.map_origin + self.base_from_map * Vector3::new(c.x * k, c.y * k, self.map.goal_region().height_m)
    }
}

fn lateral(n: &Vector3<f64>, v: &Vector3<f64>) -> f64 {
    (v - n * n.dot(v)).norm()
}
