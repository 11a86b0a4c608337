//! The tuning of a guarded touch, validated once.

use nalgebra::Point3;

/// An axis-aligned box in the robot base frame (m) that every setpoint is clamped into.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Default for Workspace {
    fn default() -> Self {
        // A conservative box in front of an FR3 (reach 0.855 m), above its mounting plane.
        Workspace { min: Point3::new(0.2, -0.6, 0.02), max: Point3::new(0.85, 0.6, 0.9) }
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
    /// Every setpoint is clamped into this box.
    pub workspace: Workspace,
    /// +1 when the sensor reports the force on the end effector (pressing gives force·n > 0), −1 otherwise.
    pub force_sign: f64,
}

impl Default for TouchParams {
    fn default() -> Self {
        TouchParams {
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
            no_contact_margin_m: 0.01,
            settle_s: 0.05,
            tare_s: 0.02,
            tare_min_samples: 5,
            release_s: 0.1,
            backoff_m: 0.005,
            arrival_timeout_s: 0.5,
            arrival_tolerance_m: 0.001,
            workspace: Workspace::default(),
            force_sign: 1.0,
        }
    }
}

/// A parameter out of range: its name and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter `{name}`: {reason}")]
pub struct ParamError {
    pub name: &'static str,
    pub reason: String,
}

/// `v` must be finite and in `(lo, hi]` (`open_low`) or `[lo, hi]`.
fn range(name: &'static str, v: f64, lo: f64, hi: f64, open_low: bool, unit: &str) -> Result<(), ParamError> {
    let low_ok = if open_low { v > lo } else { v >= lo };
    if v.is_finite() && low_ok && v <= hi {
        return Ok(());
    }
    let open = if open_low { "(" } else { "[" };
    Err(ParamError { name, reason: format!("must be in {open}{lo}, {hi}] {unit}, got {v}") })
}

impl TouchParams {
    /// Checks every range; the first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        range("force_threshold", self.force_threshold_n, 0.0, 50.0, true, "N")?;
        range("max_force", self.max_force_n, 0.0, 100.0, true, "N")?;
        if self.max_force_n <= self.force_threshold_n {
            let reason =
                format!("must exceed force_threshold ({} N), got {}", self.force_threshold_n, self.max_force_n);
            return Err(ParamError { name: "max_force", reason });
        }
        range("approach_speed", self.approach_speed_mps, 0.0, 0.1, true, "m/s")?;
        range("travel_speed", self.travel_speed_mps, 0.0, 0.5, true, "m/s")?;
        range("rotation_speed", self.rotation_speed_radps, 0.0, 2.5, true, "rad/s")?;
        range("normal_stiffness", self.normal_stiffness_n_per_m, 0.0, 5000.0, true, "N/m")?;
        range("lateral_stiffness", self.lateral_stiffness_n_per_m, 0.0, 5000.0, true, "N/m")?;
        range("rotational_stiffness", self.rotational_stiffness_nm_per_rad, 0.0, 300.0, true, "N·m/rad")?;
        range("damping_ratio", self.damping_ratio, 0.0, 2.0, true, "")?;
        range("wrench_timeout", self.wrench_timeout_s, 0.0, 1.0, true, "s")?;
        range("no_contact_margin", self.no_contact_margin_m, 0.0, 0.1, false, "m")?;
        range("settle", self.settle_s, 0.0, 5.0, false, "s")?;
        range("tare", self.tare_s, 0.0, 5.0, true, "s")?;
        if !(1..=10_000).contains(&self.tare_min_samples) {
            let reason = format!("must be 1..=10000, got {}", self.tare_min_samples);
            return Err(ParamError { name: "tare_min_samples", reason });
        }
        range("release", self.release_s, 0.0, 5.0, false, "s")?;
        range("backoff", self.backoff_m, 0.0, 0.05, false, "m")?;
        range("arrival_timeout", self.arrival_timeout_s, 0.0, 10.0, true, "s")?;
        range("arrival_tolerance", self.arrival_tolerance_m, 0.0, 0.05, true, "m")?;
        self.validate_workspace()?;
        if self.force_sign != 1.0 && self.force_sign != -1.0 {
            let reason = format!("must be 1 or -1, got {}", self.force_sign);
            return Err(ParamError { name: "force_sign", reason });
        }
        Ok(())
    }

    fn validate_workspace(&self) -> Result<(), ParamError> {
        let w = &self.workspace;
        let finite = w.min.iter().chain(w.max.iter()).all(|v| v.is_finite());
        if !finite || (0..3).any(|i| w.min[i] >= w.max[i]) {
            let reason = format!("need finite min < max on every axis, got min {:?} max {:?}", w.min, w.max);
            return Err(ParamError { name: "workspace", reason });
        }
        Ok(())
    }
}
