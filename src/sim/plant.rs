//! A point probe on a Cartesian impedance controller, touching a height field (pure, no clock).
//!
//! The TCP is a point mass `m` pulled towards the commanded equilibrium by the controller's
//! spring and damper, per base axis: `m·a = K(x_eq − x) − D·v + F_contact`, with
//! `D = 2ζ√(K·m)`. It is integrated with semi-implicit Euler, sub-stepped so that every step
//! stays well inside the method's stability bound (see [`Plant::step`]).
//!
//! Simplifications, on purpose:
//! - Only translation is simulated. The orientation follows the commanded equilibrium
//!   orientation at once; the rotational stiffness is accepted and ignored.
//! - The probe is a point over the map's height field ([`surface`]): the face under the probe
//!   pushes it out along the normal `n`, a column met sideways (at least 0.5 mm above the
//!   probe) pushes it back as a wall, and friction opposes sliding along the surface.
//! - The commanded-displacement error of the paper: the arm reaches
//!   `o + s·lateral(x_eq − o) + normal(x_eq − o)` for a commanded `x_eq`, where `o` is the
//!   displacement origin (the initial guess) and `s` is `displacement_scale`. Like a
//!   calibration error, it is invisible to the arm: [`Plant::tcp`] (and so the joint states)
//!   reports the commanded lateral position, [`Plant::true_tcp`] where the arm really is.

use crate::map::{Map, RegionId};
use crate::rng::Rng;
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector2, Vector3};
use std::sync::Arc;

/// Stiffness in force until the first [`Plant::set_equilibrium`]: translational N/m, then
/// rotational N·m/rad (the defaults of Franka's example impedance controller, about).
pub const DEFAULT_STIFFNESS: [f64; 6] = [200.0, 200.0, 200.0, 10.0, 10.0, 10.0];

/// Where the object really is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// The map frame's nominal orientation in the robot frame (R₀, known to the node).
    pub base_from_map: Rotation3<f64>,
    /// Robot-frame position of the map origin; its component along `n` is the base-plane
    /// height z₀.
    pub map_origin: Point3<f64>,
    /// Extra rotation of the object about `n` through the map origin, unknown to the node.
    pub yaw_error_rad: f64,
}

impl Placement {
    /// Places the object so that the map point under `initial_guess` is uniform within the
    /// map's extent (kept 5 % of a cell from cell edges, as the bench model does), with the
    /// base plane at `base_height_m` along `n`.
    pub fn draw(
        map: &Map,
        base_from_map: Rotation3<f64>,
        initial_guess: Point3<f64>,
        base_height_m: f64,
        yaw_error_rad: f64,
        rng: &mut Rng,
    ) -> Self {
        let cell = |n: usize, rng: &mut Rng| (rng.below(n) as f64 + rng.range(0.05, 0.95)) * map.resolution_m;
        let p0 = Vector2::new(cell(map.width, rng), cell(map.height, rng));
        let mut placement = Placement { base_from_map, map_origin: Point3::origin(), yaw_error_rad };
        let above = placement.normal().dot(&initial_guess.coords) - base_height_m;
        placement.map_origin = initial_guess - placement.true_base_from_map() * Vector3::new(p0.x, p0.y, above);
        placement
    }

    /// The map normal in the robot frame.
    pub fn normal(&self) -> Vector3<f64> {
        self.base_from_map * Vector3::z()
    }

    /// The object's true orientation: the nominal one turned by the yaw error about `n`.
    pub fn true_base_from_map(&self) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Unit::new_normalize(self.normal()), self.yaw_error_rad) * self.base_from_map
    }

    /// Robot-frame height of the base plane along `n` (z₀).
    pub fn base_height_m(&self) -> f64 {
        self.normal().dot(&self.map_origin.coords)
    }

    /// True map-frame point of a robot-frame point (`z` = height above the base plane).
    pub fn map_point(&self, p: &Point3<f64>) -> Vector3<f64> {
        self.true_base_from_map().inverse() * (p - self.map_origin)
    }

    /// Robot-frame point of a true map-frame point.
    pub fn robot_point(&self, m: &Vector3<f64>) -> Point3<f64> {
        self.map_origin + self.true_base_from_map() * m
    }
}

/// Physical and sensor parameters of the simulated arm.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantConfig {
    /// Apparent mass of the TCP, every axis (kg).
    pub mass_kg: f64,
    /// Controller damping as a fraction of critical for the commanded stiffness, per axis.
    pub damping_ratio: f64,
    /// Stiffness of the object's surface (N/m).
    pub contact_stiffness_n_per_m: f64,
    /// Damping of the surface, only while the probe moves into it (N·s/m).
    pub contact_damping_n_s_per_m: f64,
    /// Gaussian noise of every force component, 1σ (N).
    pub wrench_noise_n: f64,
    /// Gaussian noise of every torque component, 1σ (N·m).
    pub torque_noise_nm: f64,
    /// Constant offset of the measured force (N); the node tares it away.
    pub wrench_bias_n: Vector3<f64>,
    /// The arm moves `displacement_scale ×` every commanded lateral displacement from the
    /// displacement origin (the paper's error model; 1 = exact).
    pub displacement_scale: f64,
    /// Moves the object along `n` after placement: the true z₀ is the placement's plus this,
    /// so a node told the placement's z₀ is wrong by this much (m).
    pub base_height_offset_m: f64,
    /// Coulomb friction between probe and surface (μ).
    pub friction_coefficient: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
}

impl Default for PlantConfig {
    fn default() -> Self {
        PlantConfig {
            mass_kg: 1.0,
            damping_ratio: 0.9,
            contact_stiffness_n_per_m: 2e4,
            contact_damping_n_s_per_m: 20.0,
            wrench_noise_n: 0.05,
            torque_noise_nm: 0.005,
            wrench_bias_n: Vector3::new(0.3, -0.2, 0.5),
            displacement_scale: 1.0,
            base_height_offset_m: 0.0,
            friction_coefficient: 0.15,
            seed: 0,
        }
    }
}

impl PlantConfig {
    /// The default physics with a perfect sensor: no noise, no bias.
    pub fn exact() -> Self {
        PlantConfig { wrench_noise_n: 0.0, torque_noise_nm: 0.0, wrench_bias_n: Vector3::zeros(), ..Self::default() }
    }

    fn validate(&self) -> Result<(), PlantError> {
        let checks: [(&'static str, bool, &str); 10] = [
            ("friction_coefficient", non_negative(self.friction_coefficient), "must be ≥ 0"),
            ("mass_kg", self.mass_kg > 0.0 && self.mass_kg.is_finite(), "must be positive"),
            ("damping_ratio", non_negative(self.damping_ratio), "must be ≥ 0"),
            ("contact_stiffness_n_per_m", non_negative(self.contact_stiffness_n_per_m), "must be ≥ 0"),
            ("contact_damping_n_s_per_m", non_negative(self.contact_damping_n_s_per_m), "must be ≥ 0"),
            ("wrench_noise_n", non_negative(self.wrench_noise_n), "must be ≥ 0"),
            ("torque_noise_nm", non_negative(self.torque_noise_nm), "must be ≥ 0"),
            ("wrench_bias_n", self.wrench_bias_n.iter().all(|b| b.is_finite()), "must be finite"),
            (
                "displacement_scale",
                self.displacement_scale > 0.0 && self.displacement_scale.is_finite(),
                "must be positive",
            ),
            ("base_height_offset_m", self.base_height_offset_m.is_finite(), "must be finite"),
        ];
        match checks.iter().find(|(_, ok, _)| !ok) {
            Some((field, _, reason)) => Err(PlantError::Config { field, reason: reason.to_string() }),
            None => Ok(()),
        }
    }
}

fn non_negative(x: f64) -> bool {
    x >= 0.0 && x.is_finite()
}

/// A refused configuration or command.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlantError {
    #[error("plant config `{field}`: {reason}")]
    Config { field: &'static str, reason: String },
    #[error("equilibrium: {reason}")]
    Equilibrium { reason: String },
}

/// One wrench sample in franka's convention: the force and torque the robot applies to the
/// environment, base frame (see [`Plant::wrench`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrench {
    pub force_n: Vector3<f64>,
    pub torque_nm: Vector3<f64>,
}

/// The ground truth, for judging a result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truth {
    /// Robot frame: the centre of the goal cell p_g, on the goal face.
    pub hole_center: Point3<f64>,
    /// Where the object is (base-height offset included).
    pub placement: Placement,
    /// True base-plane height z₀ along `n`.
    pub base_height_m: f64,
}

/// A measurement spike still running.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Spike {
    magnitude_n: f64,
    remaining_s: f64,
}

/// The simulated arm and object.
#[derive(Debug, Clone)]
pub struct Plant {
    map: Arc<Map>,
    placement: Placement,
    cfg: PlantConfig,
    rng: Rng,
    position: Point3<f64>,
    velocity: Vector3<f64>,
    orientation: UnitQuaternion<f64>,
    /// The equilibrium position in force (before the displacement error).
    equilibrium: Point3<f64>,
    stiffness: [f64; 6],
    /// The commanded equilibrium and stiffness: in force at once, or through the
    /// controller's low-pass filter of time constant `target_filter_s` (franka's example).
    commanded: Point3<f64>,
    commanded_stiffness: [f64; 6],
    target_filter_s: f64,
    displacement_origin: Point3<f64>,
    time_s: f64,
    dropout: bool,
    spike: Option<Spike>,
}

impl Plant {
    /// An arm at rest at `initial_tcp`, holding it as its equilibrium with
    /// [`DEFAULT_STIFFNESS`]; the displacement origin is the initial TCP position.
    pub fn new(
        map: Arc<Map>,
        placement: Placement,
        cfg: PlantConfig,
        initial_tcp: Isometry3<f64>,
    ) -> Result<Self, PlantError> {
        cfg.validate()?;
        let position = Point3::from(initial_tcp.translation.vector);
        if !position.coords.iter().all(|c| c.is_finite()) {
            return Err(PlantError::Equilibrium { reason: "initial TCP is not finite".into() });
        }
        let mut placement = placement;
        placement.map_origin += placement.normal() * cfg.base_height_offset_m;
        Ok(Plant {
            map,
            placement,
            rng: Rng::new(cfg.seed),
            cfg,
            position,
            velocity: Vector3::zeros(),
            orientation: initial_tcp.rotation,
            equilibrium: position,
            stiffness: DEFAULT_STIFFNESS,
            commanded: position,
            commanded_stiffness: DEFAULT_STIFFNESS,
            target_filter_s: 0.0,
            displacement_origin: position,
            time_s: 0.0,
            dropout: false,
            spike: None,
        })
    }

    /// Commands the controller: equilibrium pose and stiffness (translational N/m along base
    /// x, y, z, then rotational, which is ignored). The orientation is taken over at once.
    pub fn set_equilibrium(&mut self, pose: Isometry3<f64>, stiffness: [f64; 6]) -> Result<(), PlantError> {
        let p = pose.translation.vector;
        if !p.iter().all(|c| c.is_finite()) || !pose.rotation.coords.iter().all(|c| c.is_finite()) {
            return Err(PlantError::Equilibrium { reason: "pose is not finite".into() });
        }
        if !stiffness.iter().all(|&k| non_negative(k)) {
            return Err(PlantError::Equilibrium {
                reason: format!("stiffness {stiffness:?} must be finite and ≥ 0")
            });
        }
        self.commanded = Point3::from(p);
        self.orientation = pose.rotation;
        self.commanded_stiffness = stiffness;
        if self.target_filter_s <= 0.0 {
            self.equilibrium = self.commanded;
            self.stiffness = stiffness;
        }
        Ok(())
    }

    /// The controller low-passes the commanded equilibrium and stiffness with this time
    /// constant from now on, as franka's example controller does (0.005 per 1 kHz cycle:
    /// τ ≈ 0.2 s); 0 (the default) takes them at once. What was commanded so far is in force
    /// (the filter starts settled). Ignored unless finite and ≥ 0.
    pub fn set_target_filter_s(&mut self, tau_s: f64) {
        if tau_s.is_finite() && tau_s >= 0.0 {
            self.target_filter_s = tau_s;
            self.equilibrium = self.commanded;
            self.stiffness = self.commanded_stiffness;
        }
    }

    /// The stiffness in force (translational N/m, then rotational).
    pub fn stiffness(&self) -> [f64; 6] {
        self.stiffness
    }

    /// Sets the point the commanded lateral displacements are scaled from (the goal's
    /// initial guess; the initial TCP until set).
    pub fn set_displacement_origin(&mut self, origin: Point3<f64>) {
        self.displacement_origin = origin;
    }

    /// Advances the simulation by `dt_s` (ignored unless positive and finite).
    ///
    /// Semi-implicit Euler on `m·ẍ = −k·x − c·ẋ` with step `h` is stable iff `h·c/m < 2` and
    /// `h²·k/m < 4 − 2h·c/m`. Each sub-step keeps `h²·k/m + 2h·c/m ≤ 1` with `k` and `c` the
    /// largest controller values plus the contact's, a quarter of the bound: with K = 5000
    /// N/m and k_c = 5·10⁴ N/m that allows h ≈ 2.3 ms, so 1 kHz runs one sub-step.
    pub fn step(&mut self, dt_s: f64) {
        if !(dt_s > 0.0 && dt_s.is_finite()) {
            return;
        }
        if self.target_filter_s > 0.0 {
            let alpha = 1.0 - (-dt_s / self.target_filter_s).exp();
            self.equilibrium += (self.commanded - self.equilibrium) * alpha;
            for (k, target) in self.stiffness.iter_mut().zip(self.commanded_stiffness) {
                *k += (target - *k) * alpha;
            }
        }
        let substeps = (dt_s / self.max_substep_s()).ceil().max(1.0) as usize;
        let h = dt_s / substeps as f64;
        let target = self.reached(&self.equilibrium);
        let m = self.cfg.mass_kg;
        let k = Vector3::new(self.stiffness[0], self.stiffness[1], self.stiffness[2]);
        let d = k.map(|k| 2.0 * self.cfg.damping_ratio * (k * m).sqrt());
        for _ in 0..substeps {
            let spring = k.component_mul(&(target - self.position)) - d.component_mul(&self.velocity);
            self.velocity += (spring + self.contact_force_n()) * (h / m);
            self.position += self.velocity * h;
        }
        self.time_s += dt_s;
        if let Some(spike) = &mut self.spike {
            spike.remaining_s -= dt_s;
            if spike.remaining_s <= 0.0 {
                self.spike = None;
            }
        }
    }

    /// The longest sub-step that keeps the integrator a factor four inside its bound.
    fn max_substep_s(&self) -> f64 {
        let m = self.cfg.mass_kg;
        let k_max = self.stiffness[..3].iter().fold(0.0, |a: f64, &b| a.max(b));
        let a = (k_max + self.cfg.contact_stiffness_n_per_m) / m;
        // Friction acts as a damper of up to μ·F / slip speed below the slip speed (F ≤ 20 N).
        let friction = self.cfg.friction_coefficient * 20.0 / surface::FRICTION_SLIP_MPS;
        let c = 2.0 * self.cfg.damping_ratio * (k_max * m).sqrt() + self.cfg.contact_damping_n_s_per_m + friction;
        let b = 2.0 * c / m;
        // The positive root of a·h² + b·h − 1 = 0, in a form that holds for a = 0.
        2.0 / (b + (b * b + 4.0 * a).sqrt())
    }

    /// Where the arm goes for a commanded position: lateral displacement scaled.
    fn reached(&self, commanded: &Point3<f64>) -> Point3<f64> {
        let n = self.placement.normal();
        let d = commanded - self.displacement_origin;
        let normal = n * n.dot(&d);
        self.displacement_origin + normal + (d - normal) * self.cfg.displacement_scale
    }

    /// The surface's force on the probe (noise-free, base frame): along +n while the probe is
    /// below the face under it, sideways against a wall, and friction ([`surface`]).
    pub fn contact_force_n(&self) -> Vector3<f64> {
        let m = self.placement.map_point(&self.position);
        let to_map = self.placement.true_base_from_map().inverse();
        let (k, c) = (self.cfg.contact_stiffness_n_per_m, self.cfg.contact_damping_n_s_per_m);
        let f = surface::force(&self.map, &m, &(to_map * self.velocity), k, c, self.cfg.friction_coefficient);
        self.placement.true_base_from_map() * f
    }

    /// The TCP pose the arm reports (its joint encoders and kinematics): with a displacement
    /// error the arm believes it is where it was commanded to go, so the lateral offset from
    /// the displacement origin is divided by the scale. Contact is made at [`Self::true_tcp`].
    pub fn tcp(&self) -> Isometry3<f64> {
        let n = self.placement.normal();
        let d = self.position - self.displacement_origin;
        let normal = n * n.dot(&d);
        let believed = self.displacement_origin + normal + (d - normal) / self.cfg.displacement_scale;
        Isometry3::from_parts(Translation3::from(believed.coords), self.orientation)
    }

    /// The TCP pose where the arm really is.
    pub fn true_tcp(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::from(self.position.coords), self.orientation)
    }

    /// TCP velocity, base frame (m/s).
    pub fn velocity_mps(&self) -> Vector3<f64> {
        self.velocity
    }

    /// Simulated time since [`Plant::new`] (s).
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// A wrench sample as franka's `external_wrench_in_base_frame` reports it: the force the
    /// robot applies to the environment (pressing down gives `force·n < 0`; libfranka's
    /// `O_F_ext_hat_K`), plus bias, noise and any spike (pressing harder); torque is noise.
    /// `None` during a dropout.
    pub fn wrench(&mut self) -> Option<Wrench> {
        if self.dropout {
            return None;
        }
        let spike_n = self.spike.map_or(0.0, |s| s.magnitude_n);
        let (sf, st) = (self.cfg.wrench_noise_n, self.cfg.torque_noise_nm);
        let rng = &mut self.rng;
        let force_noise = Vector3::from_fn(|_, _| rng.normal() * sf);
        let torque_nm = Vector3::from_fn(|_, _| rng.normal() * st);
        let pressing_n = self.contact_force_n() + self.placement.normal() * spike_n;
        let force_n = -pressing_n + self.cfg.wrench_bias_n + force_noise;
        Some(Wrench { force_n, torque_nm })
    }

    /// Whether [`Plant::wrench`] returns samples.
    pub fn wrench_available(&self) -> bool {
        !self.dropout
    }

    /// Fault injection: while on, the wrench sensor delivers nothing.
    pub fn set_wrench_dropout(&mut self, dropout: bool) {
        self.dropout = dropout;
    }

    /// Fault injection: adds `magnitude_n` along +n to the measured force for `duration_s`
    /// of simulated time. A sensor-side spike: it does not push the arm.
    pub fn inject_force_spike(&mut self, magnitude_n: f64, duration_s: f64) {
        self.spike = (duration_s > 0.0).then_some(Spike { magnitude_n, remaining_s: duration_s });
    }

    /// The ground truth.
    pub fn truth(&self) -> Truth {
        let c = self.map.cell_center(self.map.goal_cell);
        let hole_center = self.placement.robot_point(&Vector3::new(c.x, c.y, self.map.goal_region().height_m));
        Truth { hole_center, placement: self.placement, base_height_m: self.placement.base_height_m() }
    }

    /// The true region of the face under (or over) a robot-frame point; off-map is the base.
    pub fn surface_region_under(&self, p: &Point3<f64>) -> RegionId {
        let m = self.placement.map_point(p);
        self.map.region_at(self.map.cell_of(m.xy()))
    }

    /// Whether a robot-frame point lies above or inside the true goal region.
    pub fn in_goal(&self, p: &Point3<f64>) -> bool {
        self.surface_region_under(p) == self.map.goal
    }

    pub fn map(&self) -> &Map {
        &self.map
    }
}

mod surface;
#[cfg(test)]
mod tests;
