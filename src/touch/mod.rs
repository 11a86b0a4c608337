//! The guarded touch move, as a pure state machine (sans-IO).
//!
//! A [`TouchMachine`] never reads a clock and does no I/O. Its driver feeds it wrench samples
//! ([`TouchMachine::on_wrench`]), TCP pose samples ([`TouchMachine::on_pose`]) and the time
//! ([`TouchMachine::tick`], at about 1 kHz), each with `now`, and sends on the [`Setpoint`]s it
//! returns. One touch: rise along +n to the safe height, travel to above the target, settle and
//! tare the wrench, descend along −n with a compliant normal until the tared force along n
//! reaches the threshold, release (equilibrium back to the measured contact point), retract to
//! the safe height, done. The contact stop is returned by the very `on_wrench` call that saw
//! the crossing sample, so its latency is the driver's alone.
//!
//! Guards in every busy phase: force limit (back off along +n), stale or invalid samples
//! (hold at the measured pose), a descent that never ends (back off). Every setpoint is
//! clamped into the workspace box. Times (`now`, sample stamps) are seconds on one clock:
//! ROS time on the robot, the recorded clock on replay.

mod machine;
mod motion;
mod params;

pub use machine::{TouchMachine, SIGN_INVERTED_FOR_S, SLIDE_BAND};
pub use motion::{Pose, Setpoint};
pub use params::{tunable, ParamError, StiffnessMode, TouchParams, Workspace};

use nalgebra::{Point3, Unit, UnitQuaternion, Vector3};

/// One touch to make.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TouchRequest {
    /// Robot frame: the point above which to descend (moved along n to the safe height).
    pub target: Point3<f64>,
    /// Outward surface normal n in the robot frame; the approach is along −n.
    pub normal: Unit<Vector3<f64>>,
    /// TCP orientation for the descent.
    pub orientation: UnitQuaternion<f64>,
    /// Height along n (n·p, robot frame) of the plane where travelling is safe.
    pub safe_height_m: f64,
    /// Height along n of the lowest face the probe can meet.
    pub lowest_face_m: f64,
    /// Height along n down to which the descent may be quick (stiff, at the travel speed):
    /// just above the highest face the probe can meet. At or above the safe height: none.
    pub approach_until_m: f64,
    /// After the contact, stay on the surface pressing with the threshold force (phase
    /// `Pressing`) instead of retracting: the sliding strategies go on with
    /// [`TouchMachine::slide`] from there.
    pub stay_in_contact: bool,
}

/// One slide in contact, from `Pressing`: the equilibrium moves in the plane at
/// `slide_speed` to above `to`, holding the depth it pressed with, compliant along n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideRequest {
    /// Robot frame: the point to slide to (its height along n is ignored).
    pub to: Point3<f64>,
    /// Heights along n within this of the face the slide started on are that face; a drop
    /// below it ends the slide with a descent onto the face below (a hole), a rise above it
    /// with the contact there.
    pub face_tolerance_m: f64,
}

/// Why a slide stopped before its end and the probe was lifted to the safe height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlideStop {
    /// The force across the normal passed `slide_lateral_limit`: a wall met sideways.
    /// `peak_n` is the largest lateral force of the slide, `at` where the TCP was.
    Lateral { peak_n: f64, limit_n: f64, at: Point3<f64> },
    /// The force along the normal stayed outside its band (a quarter to 2.5 × the threshold)
    /// for `slide_band_timeout`: the probe lost the surface or is pressed into something.
    ForceBand { normal_force_n: f64, for_s: f64 },
    /// An input went stale or invalid mid-slide and came back within `sensor_grace`: the
    /// slide is not resumed from where it was (the probe may have moved meanwhile).
    SensorPause,
}

/// The external force and torque at the end effector as the sensor reports it, base frame;
/// `TouchParams::force_sign` turns it into the force on the end effector (franka reports the
/// force the robot applies to the environment: −1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchSample {
    pub stamp_s: f64,
    pub force: Vector3<f64>,
    pub torque: Vector3<f64>,
}

/// The measured TCP pose, base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseSample {
    pub stamp_s: f64,
    pub position: Point3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// A contact, with what a latency benchmark needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The measured TCP position at the crossing (the latest pose sample).
    pub position: Point3<f64>,
    /// The equilibrium commanded at the crossing (the last setpoint returned before it).
    pub equilibrium: Point3<f64>,
    /// Height of `position` along n.
    pub height_m: f64,
    /// The wrench sample that crossed the threshold, as received.
    pub sample: WrenchSample,
    /// Its tared force along n.
    pub normal_force_n: f64,
    /// The tared force across n then: a slide's contact pushed against a wall has the face at
    /// the wall's foot under it, not the one the wall's cell has.
    pub lateral_force_n: f64,
    /// Taken where a slide ended or rose onto a face, not at a descent's crossing.
    pub slid: bool,
    /// `now` of the `on_wrench` call that received the crossing sample.
    pub detected_s: f64,
    /// `now` when the stop setpoint was returned; equal to `detected_s` by construction.
    pub stop_emitted_s: f64,
}

/// How a touch ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TouchResult {
    Contact(Contact),
    /// The TCP descended past the lowest face minus the margin without contact.
    NoContact,
    /// Canceled; the probe was retracted to the safe height.
    Canceled,
    /// A slide stopped by its guard; the probe was lifted to the safe height.
    SlideStopped(SlideStop),
}

/// Which input a guard is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    Wrench,
    Pose,
    Clock,
}

/// A guard stopped the touch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Trip {
    /// |tared force| above the limit; the equilibrium was backed off along +n.
    Force { measured_n: f64, limit_n: f64 },
    /// The newest sample is older than the timeout; holding at the measured pose.
    Stale { what: Signal, age_s: f64 },
    /// A sample (or `now`) had a NaN or infinite value; holding at the measured pose.
    Invalid { what: Signal },
    /// The equilibrium reached its lowest point and neither contact nor the bottom followed
    /// (the workspace box cutting the descent, the arm not following, or a wrong
    /// `force_sign` that [`Trip::SignInverted`] did not catch); backed off along +n.
    Blocked { height_m: f64, normal_force_n: f64 },
    /// While descending, the tared force along the normal went the wrong way, to
    /// `normal_force_n` ≤ −`force_threshold`, and stayed there for
    /// [`SIGN_INVERTED_FOR_S`](machine::SIGN_INVERTED_FOR_S): the sensor's sign is the
    /// opposite of `force_sign` (pressing reads as pulling), so no contact would ever be seen;
    /// backed off along +n before pressing harder.
    SignInverted { normal_force_n: f64, force_sign: f64 },
    /// A retract ended `arrival_timeout` ago and the TCP is still `short_m` below the safe
    /// height (at `height_m`): the arm does not follow the equilibrium (controller not
    /// running, or the probe caught). The equilibrium stays at the safe height.
    RetractShort { height_m: f64, short_m: f64 },
    /// The controller refused the stiffness asked for (the caller has its reason).
    StiffnessRefused { compliant: bool },
    /// The controller did not answer the stiffness call within the profile's timeout.
    StiffnessTimeout { compliant: bool, waited_s: f64 },
}

/// The phases, as shown in feedback and logs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseKind {
    Idle,
    Rise,
    Travel,
    Tare,
    Descend,
    Release,
    Retract,
    Done,
    Tripped,
    /// Holding while a fault may clear (stale or invalid input, a retract not followed).
    Paused,
    /// Holding while the controller takes a new stiffness.
    Stiffen,
    /// On the surface after a touch that stays in contact, waiting for a slide.
    Pressing,
    /// Sliding in contact.
    Slide,
}

/// Something that happened while handling an input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// A phase was entered.
    Entered(PhaseKind),
    /// The threshold was crossed; the stop setpoint is in the same [`Output`].
    Contact(Contact),
    /// The touch ended (after the retract).
    Done(TouchResult),
    Tripped(Trip),
    /// A guard fired that may clear: holding, waiting up to `sensor_grace_s`.
    Paused(Trip),
    /// Fresh inputs again after `paused_s`: the touch goes on (restarted from a safe state).
    Resumed {
        paused_s: f64,
    },
}

/// What one input produced: the equilibrium to send now (if any) and events.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Output {
    pub setpoint: Option<Setpoint>,
    pub events: Vec<Event>,
    /// Set this stiffness on the controller and answer with
    /// [`TouchMachine::on_stiffness_ack`] ([`StiffnessMode::Acknowledged`] only).
    pub stiffness: Option<StiffnessRequest>,
}

/// A stiffness for the controller: the diagonal in the base frame axes (x, y, z, rx, ry, rz)
/// as in [`Setpoint`], and whether it is the soft normal one (descending) or the stiff one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessRequest {
    pub stiffness: [f64; 6],
    pub damping_ratio: [f64; 6],
    pub compliant: bool,
}

/// Misuse of the sans-IO interface, or a request that cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TouchError {
    #[error("a touch is running (phase {0:?})")]
    Busy(PhaseKind),
    #[error("no touch is running")]
    NotBusy,
    #[error("a slide starts only on the surface, after a touch that stays in contact (phase {0:?})")]
    NotPressing(PhaseKind),
    #[error("the last touch tripped ({0:?}); acknowledge it with reset() first")]
    Tripped(Trip),
    #[error("no TCP pose received yet")]
    NoPose,
    #[error("the TCP pose is {age_s:.3} s old")]
    StalePose { age_s: f64 },
    #[error("invalid request: {0}")]
    InvalidRequest(String),
    #[error("the point above the target {0:?} is outside the workspace")]
    OutsideWorkspace([f64; 3]),
    #[error("`now` is not finite: {0}")]
    InvalidTime(f64),
}

#[cfg(test)]
mod sim;
#[cfg(test)]
mod tests;
