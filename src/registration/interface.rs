//! The values of the search's sans-IO interface: the set-up given, the requests made, the
//! observations fed back, and the progress and result reported.

use crate::map::RegionId;
use nalgebra::{Point3, Rotation3};

/// Where the object is believed to be, per goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    /// R₀: map frame orientation in the robot frame.
    pub base_from_map: Rotation3<f64>,
    /// Robot frame: the believed goal point, raised along the normal to a safe height.
    pub initial_guess: Point3<f64>,
    /// z₀ along the normal, when known.
    pub base_height_m: Option<f64>,
    /// The vision prior (m, 0 = none): the map point under `initial_guess` is believed to be
    /// the goal point p_g give or take a Gaussian of this σ per axis ([`Search`] docs).
    pub prior_sigma_m: f64,
    /// Half-range of the object's yaw about the map normal around `base_from_map`'s (rad, 0 =
    /// known exactly): `informed` and `robust` search (placement, yaw) pairs ([`yaw`]).
    pub yaw_uncertainty_rad: f64,
}

/// What the search is doing, as shown in action feedback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    HeightEstimation,
    Registration,
    Spiral,
    Moving,
}

impl Phase {
    pub fn as_str(self) -> &'static str {
        match self {
            Phase::HeightEstimation => "height_estimation",
            Phase::Registration => "registration",
            Phase::Spiral => "spiral",
            Phase::Moving => "moving",
        }
    }
}

/// The next thing to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// Go to `target` (robot frame, safe height), descend along −n until contact, report it.
    Touch { target: Point3<f64>, phase: Phase },
    /// Stay in contact and slide to above `to`; report the contact where the slide ended
    /// (early, where the probe dropped into a face it cannot leave).
    Slide { to: Point3<f64> },
    /// The search is over.
    Finished(Finish),
}

/// What a touch found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Observation {
    /// The contact point, robot frame.
    Contact(Point3<f64>),
    /// Descended past the lowest face without contact.
    NoContact,
    /// A slide stopped short (a wall met sideways, a sensor pause) and the probe was lifted
    /// to the safe height: nothing measured. The sweep goes on with a touch at its next point.
    Lifted,
    /// A slide's contact taken while the probe was pushed sideways (against a wall): the face
    /// under it may be the wall's foot, not the one its cell has, so it is not read; the sweep
    /// goes on from there.
    Pushed(Point3<f64>),
    /// A slide stopped by the lateral guard against a wall, the probe measured there (robot
    /// frame); it was lifted to the safe height. The sweep goes on as after [`Observation::Lifted`];
    /// while centring in the hole the point is a wall's ([`super::walls`]).
    Walled(Point3<f64>),
}

/// How a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "SCREAMING_SNAKE_CASE")]
pub enum Outcome {
    Succeeded,
    /// Touch budget spent.
    NotFound,
    /// Every hypothesis eliminated.
    Inconsistent,
}

/// The result of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Finish {
    pub outcome: Outcome,
    /// The contact inside the goal region (robot frame), on success.
    pub hole_position: Option<Point3<f64>>,
    /// The located goal point p_g (robot frame), on success: the centred estimate when
    /// `hole_tolerance` asked for one and it was reached, else `hole_position`.
    pub hole_centre: Option<Point3<f64>>,
    pub touches: u32,
    /// z₀ used (estimated when it was unknown).
    pub base_height_m: Option<f64>,
    /// The object's yaw against the given orientation and its spread ([`Search::yaw_result`]).
    pub yaw_rad: f64,
    pub yaw_spread_rad: f64,
    pub message: String,
}

/// A snapshot for feedback and plots.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    pub touches: u32,
    pub phase: Phase,
    pub last_contact: Option<Point3<f64>>,
    pub last_region: Option<RegionId>,
    pub candidate_area_m2: f64,
    /// The believed goal point, robot frame, at the goal face's height.
    pub estimate: Option<Point3<f64>>,
    /// Distinct yaws among the surviving hypotheses; 0 when no yaw is searched.
    pub yaw_hypotheses: u32,
}

/// Misuse of the sans-IO interface (a bug in the driver, never a panic).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SearchError {
    #[error("observation fed while no touch was requested")]
    NotWaiting,
    #[error("contact point has a non-finite coordinate: {0:?}")]
    NonFinite([f64; 3]),
    #[error("a touch was reported lifted or pushed, or a pushed contact was not finite; only a slide's can be")]
    LiftedTouch,
}
