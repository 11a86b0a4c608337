//! Equilibrium poses, straight-line motion profiles and the setpoint limiter.

use super::params::TouchParams;
use nalgebra::{Point3, Unit, UnitQuaternion, Vector3};

/// A pose in the robot base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub position: Point3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// One equilibrium for the Cartesian impedance controller, base frame.
///
/// Stiffness is the diagonal of the stiffness matrix in the base frame axes (x, y, z, rx, ry, rz),
/// as Franka's Cartesian impedance controllers take it. The translational part wanted is
/// `K = k_lat (I − n nᵀ) + k_n n nᵀ`; its diagonal `k_lat + (k_n − k_lat) n_i²` is sent and its
/// off-diagonal terms are dropped. That is exact when n is along a base axis (the usual case)
/// and otherwise keeps the stiffness along n between `k_n` and `k_lat`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setpoint {
    pub position: Point3<f64>,
    pub orientation: UnitQuaternion<f64>,
    /// N/m for x, y, z; N·m/rad for rx, ry, rz.
    pub stiffness: [f64; 6],
    pub damping_ratio: [f64; 6],
    /// The limiter moved the position into the workspace.
    pub clamped: bool,
}

/// How stiff the equilibrium is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Compliance {
    /// Lateral stiffness on all translational axes (free-space motion).
    Stiff,
    /// Normal stiffness along n (descending, releasing, holding after a trip).
    Compliant,
}

impl Compliance {
    /// The other one.
    pub fn other(self) -> Compliance {
        match self {
            Compliance::Stiff => Compliance::Compliant,
            Compliance::Compliant => Compliance::Stiff,
        }
    }
}

/// Builds the setpoint for `pose`, passing it through the workspace limiter.
pub(super) fn setpoint(params: &TouchParams, pose: &Pose, normal: &Unit<Vector3<f64>>, c: Compliance) -> Setpoint {
    let (position, clamped) = params.workspace.clamp(&pose.position);
    let k_lat = params.lateral_stiffness_n_per_m;
    let k_n = match c {
        Compliance::Stiff => k_lat,
        Compliance::Compliant => params.normal_stiffness_n_per_m,
    };
    let k_rot = params.rotational_stiffness_nm_per_rad;
    let k = |i: usize| k_lat + (k_n - k_lat) * normal[i] * normal[i];
    Setpoint {
        position,
        orientation: pose.orientation,
        stiffness: [k(0), k(1), k(2), k_rot, k_rot, k_rot],
        damping_ratio: [params.damping_ratio; 6],
        clamped,
    }
}

/// A straight line at constant speed from `from` to `to`, starting at `t0_s`; the orientation is
/// slerped along with it. Constant velocity, no ramps: the impedance controller smooths the steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Segment {
    pub from: Pose,
    pub to: Pose,
    pub t0_s: f64,
    pub duration_s: f64,
}

impl Segment {
    /// Whichever of the translation and the rotation takes longer sets the duration.
    pub fn new(from: Pose, to: Pose, t0_s: f64, speed_mps: f64, rotation_speed_radps: f64) -> Self {
        let linear_s = (to.position - from.position).norm() / speed_mps;
        let angular_s = from.orientation.angle_to(&to.orientation) / rotation_speed_radps;
        Segment { from, to, t0_s, duration_s: linear_s.max(angular_s) }
    }

    pub fn end_s(&self) -> f64 {
        self.t0_s + self.duration_s
    }

    pub fn finished(&self, now_s: f64) -> bool {
        now_s >= self.end_s()
    }

    /// The equilibrium for `now_s` (held at the ends outside the segment's time).
    pub fn at(&self, now_s: f64) -> Pose {
        if self.duration_s <= 0.0 || self.finished(now_s) {
            return self.to;
        }
        let s = ((now_s - self.t0_s) / self.duration_s).clamp(0.0, 1.0);
        let position = self.from.position + (self.to.position - self.from.position) * s;
        // `try_slerp` gives None for (nearly) equal orientations: then either end will do.
        let orientation = self.from.orientation.try_slerp(&self.to.orientation, s, 1e-9).unwrap_or(self.to.orientation);
        Pose { position, orientation }
    }
}

/// Height of `p` along `n`.
pub(super) fn height(p: &Point3<f64>, n: &Unit<Vector3<f64>>) -> f64 {
    p.coords.dot(n)
}

/// `p` moved along `n` to height `h`.
pub(super) fn at_height(p: &Point3<f64>, n: &Unit<Vector3<f64>>, h: f64) -> Point3<f64> {
    p + n.into_inner() * (h - height(p, n))
}
