//! The tuning of a guarded touch, validated once.

pub use crate::tuning::ParamError;
use nalgebra::Point3;

/// An axis-aligned box in the robot base frame (m) that every setpoint is clamped into.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Workspace {
    /// A conservative box in front of an FR3 (reach 0.855 m), above its mounting plane.
    pub const DEFAULT_MIN_M: [f64; 3] = [0.2, -0.6, 0.0];
    pub const DEFAULT_MAX_M: [f64; 3] = [0.8, 0.6, 0.8];
}

impl Default for Workspace {
    fn default() -> Self {
        Workspace { min: Point3::from(Workspace::DEFAULT_MIN_M), max: Point3::from(Workspace::DEFAULT_MAX_M) }
    }
}

impl Workspace {
    /// The point clamped into the box, and whether any coordinate changed.
    pub fn clamp(&self, p: &Point3<f64>) -> (Point3<f64>, bool) {
        let q = Point3::from(p.coords.zip_zip_map(&self.min.coords, &self.max.coords, |v, lo, hi| v.clamp(lo, hi)));
        (q, q != *p)
    }

    pub fn contains(&self, p: &Point3<f64>) -> bool {
        self.clamp(p).0 == *p
    }
}

/// Everything a touch is tuned by. Units are in the names.
#[derive(Debug, Clone, PartialEq)]
pub struct TouchParams {
    /// Tared force along n that counts as contact.
    pub force_threshold_n: f64,
    /// |tared force| above this in any phase trips the move.
    pub max_force_n: f64,
    /// Speed of the equilibrium along −n while descending.
    pub approach_speed_mps: f64,
    /// Speed of the equilibrium while rising, travelling and retracting.
    pub travel_speed_mps: f64,
    /// Angular speed of the equilibrium orientation while travelling.
    pub rotation_speed_radps: f64,
    /// Translational stiffness along n while descending and releasing (compliant).
    pub normal_stiffness_n_per_m: f64,
    /// Translational stiffness ⟂ n always, and along n while moving in free space.
    pub lateral_stiffness_n_per_m: f64,
    /// Rotational stiffness, all three axes.
    pub rotational_stiffness_nm_per_rad: f64,
    /// Damping ratio sent with every setpoint, all six axes.
    pub damping_ratio: f64,
    /// A wrench or pose sample older than this (by its stamp) while busy trips the move.
    pub wrench_timeout_s: f64,
    /// A pose sample older than this while busy counts as stale: the joint states' own limit
    /// (franka's `/joint_states` merge comes at 30 Hz; 0.1 s rides through one lost sample).
    pub pose_timeout_s: f64,
    /// Descending this far below the lowest face without contact ends with no contact.
    pub no_contact_margin_m: f64,
    /// Hold above the target before taring, so the arm settles after the travel.
    pub settle_s: f64,
    /// Averaging window of the tare.
    pub tare_s: f64,
    /// Fewest wrench samples in the tare average.
    pub tare_min_samples: u32,
    /// Longest hold at the contact point while the force decays (ends early below half the threshold).
    pub release_s: f64,
    /// How far the equilibrium is moved along +n from the measured pose on a force trip.
    pub backoff_m: f64,
    /// After a profile ended, how long to wait for the TCP: for contact or the bottom when
    /// descending (else a `Blocked` trip), for the safe height when retracting (else `RetractShort`).
    pub arrival_timeout_s: f64,
    /// The TCP has arrived at the safe height when it is within this of it.
    pub arrival_tolerance_m: f64,
    /// How long a stale or invalid input (or a retract the arm does not follow) may last
    /// before the touch trips: the arm holds meanwhile, and the touch resumes from a safe
    /// state when fresh samples return. 0: every such fault trips at once.
    pub sensor_grace_s: f64,
    /// Speed of the equilibrium in the plane while sliding in contact.
    pub slide_speed_mps: f64,
    /// A force across the normal above this while sliding is a wall met sideways: the slide
    /// stops and the probe lifts (below `max_force`, which ends the goal).
    pub slide_lateral_limit_n: f64,
    /// How long the force along the normal may stay outside its band while sliding
    /// ([`super::SLIDE_BAND`] × the threshold) before the slide stops and the probe lifts.
    pub slide_band_timeout_s: f64,
    /// Every setpoint is clamped into this box.
    pub workspace: Workspace,
    /// +1 when the sensor reports the force on the end effector (pressing gives force·n > 0);
    /// −1 when it reports the force the robot applies to the environment, as franka's
    /// `external_wrench_in_base_frame` does (libfranka `O_F_ext_hat_K`: "Forces applied by the
    /// robot to the environment are positive"; franka_ros2 copies it unchanged), the default.
    pub force_sign: f64,
    /// How the controller takes stiffness (set by the controller profile, not a parameter).
    pub stiffness_mode: StiffnessMode,
    /// The controller low-passes its target pose with this time constant (s; set by the
    /// controller profile, not a parameter; 0 = it takes the target at once): its
    /// equilibrium trails a descent by up to speed × this, which a contact estimated from
    /// the equilibrium must allow for.
    pub target_filter_s: f64,
}

/// How the Cartesian impedance controller takes its stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StiffnessMode {
    /// In every setpoint (the generic `~/impedance_setpoint`): nothing to wait for.
    InSetpoint,
    /// Through a call the controller answers (a service, a parameter set): before each
    /// descent (the soft normal stiffness) and before the travel after it (the stiff one),
    /// the machine asks ([`super::Output::stiffness`]) and holds until
    /// [`super::TouchMachine::on_stiffness_ack`], then (for the soft one, which must be in
    /// force before the probe presses) `settle_s` more, the controller's own filter, before
    /// it moves on; no answer within `timeout_s` trips.
    Acknowledged { settle_s: f64, timeout_s: f64 },
}

/// The operator-tunable fields: ROS name, unit and range, owned here once.
pub mod tunable {
    use crate::tuning::{Range, Tunable};
    pub const FORCE_THRESHOLD: Tunable = Tunable::new("force_threshold", "N", Range::real(0.0, true, 50.0, false));
    pub const MAX_FORCE: Tunable = Tunable::new("max_force", "N", Range::real(0.0, true, 100.0, false));
    pub const APPROACH_SPEED: Tunable = Tunable::new("approach_speed", "m/s", Range::real(0.0, true, 0.05, false));
    pub const TRAVEL_SPEED: Tunable = Tunable::new("travel_speed", "m/s", Range::real(0.0, true, 0.25, false));
    pub const NORMAL_STIFFNESS: Tunable =
        Tunable::new("normal_stiffness", "N/m", Range::real(10.0, false, 3000.0, false));
    pub const LATERAL_STIFFNESS: Tunable =
        Tunable::new("lateral_stiffness", "N/m", Range::real(10.0, false, 5000.0, false));
    pub const WRENCH_TIMEOUT: Tunable = Tunable::new("wrench_timeout", "s", Range::real(0.001, true, 1.0, false));
    pub const WORKSPACE_MIN: Tunable = Tunable::new("workspace_min", "m", Range::Box3 { limit: 1.5 });
    pub const WORKSPACE_MAX: Tunable = Tunable::new("workspace_max", "m", Range::Box3 { limit: 1.5 });
    pub const FORCE_SIGN: Tunable = Tunable::new("force_sign", "", Range::Sign);
    // Not ROS parameters (yet); ranges checked all the same.
    pub const ROTATION_SPEED: Tunable = Tunable::new("rotation_speed", "rad/s", Range::real(0.0, true, 2.5, false));
    pub const ROTATIONAL_STIFFNESS: Tunable =
        Tunable::new("rotational_stiffness", "N·m/rad", Range::real(0.0, true, 300.0, false));
    pub const DAMPING_RATIO: Tunable = Tunable::new("damping_ratio", "", Range::real(0.0, true, 2.0, false));
    pub const NO_CONTACT_MARGIN: Tunable = Tunable::new("no_contact_margin", "m", Range::real(0.0, false, 0.1, false));
    pub const SETTLE: Tunable = Tunable::new("settle", "s", Range::real(0.0, false, 5.0, false));
    pub const TARE: Tunable = Tunable::new("tare", "s", Range::real(0.0, true, 5.0, false));
    pub const TARE_MIN_SAMPLES: Tunable = Tunable::new("tare_min_samples", "", Range::Count { min: 1, max: 10_000 });
    pub const RELEASE: Tunable = Tunable::new("release", "s", Range::real(0.0, false, 5.0, false));
    pub const BACKOFF: Tunable = Tunable::new("backoff", "m", Range::real(0.0, false, 0.05, false));
    pub const ARRIVAL_TIMEOUT: Tunable = Tunable::new("arrival_timeout", "s", Range::real(0.0, true, 10.0, false));
    pub const POSE_TIMEOUT: Tunable = Tunable::new("pose_timeout", "s", Range::real(0.001, true, 1.0, false));
    pub const SENSOR_GRACE: Tunable = Tunable::new("sensor_grace", "s", Range::real(0.0, false, 5.0, false));
    pub const ARRIVAL_TOLERANCE: Tunable = Tunable::new("arrival_tolerance", "m", Range::real(0.0, true, 0.05, false));
    pub const SLIDE_SPEED: Tunable = Tunable::new("slide_speed", "m/s", Range::real(0.0, true, 0.05, false));
    pub const SLIDE_LATERAL_LIMIT: Tunable =
        Tunable::new("slide_lateral_limit", "N", Range::real(0.0, true, 100.0, false));
    pub const SLIDE_BAND_TIMEOUT: Tunable = Tunable::new("slide_band_timeout", "s", Range::real(0.0, true, 5.0, false));
}

impl TouchParams {
    /// The defaults, as a constant (the node's parameter table reads them from here).
    pub const DEFAULT: TouchParams = TouchParams {
        force_threshold_n: 3.0,
        max_force_n: 15.0,
        approach_speed_mps: 0.025,
        travel_speed_mps: 0.1,
        rotation_speed_radps: 1.5,
        normal_stiffness_n_per_m: 1500.0,
        lateral_stiffness_n_per_m: 2000.0,
        rotational_stiffness_nm_per_rad: 50.0,
        damping_ratio: 1.0,
        wrench_timeout_s: 0.05,
        pose_timeout_s: 0.1,
        no_contact_margin_m: 0.01,
        settle_s: 0.05,
        tare_s: 0.02,
        tare_min_samples: 5,
        release_s: 0.1,
        backoff_m: 0.005,
        arrival_timeout_s: 0.5,
        arrival_tolerance_m: 0.001,
        sensor_grace_s: 0.5,
        slide_speed_mps: 0.01,
        slide_lateral_limit_n: 5.0,
        slide_band_timeout_s: 0.3,
        workspace: Workspace {
            min: Point3::new(Workspace::DEFAULT_MIN_M[0], Workspace::DEFAULT_MIN_M[1], Workspace::DEFAULT_MIN_M[2]),
            max: Point3::new(Workspace::DEFAULT_MAX_M[0], Workspace::DEFAULT_MAX_M[1], Workspace::DEFAULT_MAX_M[2]),
        },
        force_sign: -1.0,
        stiffness_mode: StiffnessMode::InSetpoint,
        target_filter_s: 0.0,
    };
}

impl Default for TouchParams {
    fn default() -> Self {
        TouchParams::DEFAULT
    }
}

impl TouchParams {
    /// Checks every range; the first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        use tunable::*;
        FORCE_THRESHOLD.real(self.force_threshold_n)?;
        MAX_FORCE.real(self.max_force_n)?;
        if self.max_force_n <= self.force_threshold_n {
            let reason = format!(
                "max_force ({} N) must exceed force_threshold ({} N)",
                self.max_force_n, self.force_threshold_n
            );
            return Err(ParamError { name: MAX_FORCE.name, reason });
        }
        APPROACH_SPEED.real(self.approach_speed_mps)?;
        TRAVEL_SPEED.real(self.travel_speed_mps)?;
        ROTATION_SPEED.real(self.rotation_speed_radps)?;
        NORMAL_STIFFNESS.real(self.normal_stiffness_n_per_m)?;
        LATERAL_STIFFNESS.real(self.lateral_stiffness_n_per_m)?;
        ROTATIONAL_STIFFNESS.real(self.rotational_stiffness_nm_per_rad)?;
        DAMPING_RATIO.real(self.damping_ratio)?;
        WRENCH_TIMEOUT.real(self.wrench_timeout_s)?;
        POSE_TIMEOUT.real(self.pose_timeout_s)?;
        NO_CONTACT_MARGIN.real(self.no_contact_margin_m)?;
        SETTLE.real(self.settle_s)?;
        TARE.real(self.tare_s)?;
        TARE_MIN_SAMPLES.count(self.tare_min_samples)?;
        RELEASE.real(self.release_s)?;
        BACKOFF.real(self.backoff_m)?;
        ARRIVAL_TIMEOUT.real(self.arrival_timeout_s)?;
        ARRIVAL_TOLERANCE.real(self.arrival_tolerance_m)?;
        SENSOR_GRACE.real(self.sensor_grace_s)?;
        SLIDE_SPEED.real(self.slide_speed_mps)?;
        SLIDE_LATERAL_LIMIT.real(self.slide_lateral_limit_n)?;
        if self.slide_lateral_limit_n >= self.max_force_n {
            let reason = format!(
                "slide_lateral_limit ({} N) must be below max_force ({} N): a wall met sideways lifts the probe \
                 before the force limit ends the goal",
                self.slide_lateral_limit_n, self.max_force_n
            );
            return Err(ParamError { name: SLIDE_LATERAL_LIMIT.name, reason });
        }
        SLIDE_BAND_TIMEOUT.real(self.slide_band_timeout_s)?;
        self.validate_workspace()?;
        FORCE_SIGN.real(self.force_sign)?;
        if !(self.target_filter_s.is_finite() && self.target_filter_s >= 0.0) {
            let reason = format!("target filter {} s must be finite and ≥ 0", self.target_filter_s);
            return Err(ParamError { name: "controller", reason });
        }
        if let StiffnessMode::Acknowledged { settle_s, timeout_s } = self.stiffness_mode {
            if !(settle_s.is_finite() && settle_s >= 0.0 && timeout_s.is_finite() && timeout_s > 0.0) {
                let reason =
                    format!("stiffness settle {settle_s} s and timeout {timeout_s} s must be finite, ≥ 0 and > 0");
                return Err(ParamError { name: "controller", reason });
            }
        }
        Ok(())
    }

    fn validate_workspace(&self) -> Result<(), ParamError> {
        let w = &self.workspace;
        for (t, corner) in [(tunable::WORKSPACE_MIN, &w.min), (tunable::WORKSPACE_MAX, &w.max)] {
            if !corner.iter().all(|&v| t.range.contains_real(v)) {
                return Err(t.out_of_range(format!("{:?}", [corner.x, corner.y, corner.z])));
            }
        }
        if (0..3).any(|i| w.min[i] >= w.max[i]) {
            let reason = format!(
                "workspace_min {:?} must be below workspace_max {:?} on every axis",
                [w.min.x, w.min.y, w.min.z],
                [w.max.x, w.max.y, w.max.z]
            );
            return Err(ParamError { name: tunable::WORKSPACE_MIN.name, reason });
        }
        Ok(())
    }
}
