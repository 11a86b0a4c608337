//! One `locate_hole` goal: the registration core and the guarded touch, glued (sans-IO).
//!
//! A [`Session`] owns a [`Search`] and a [`TouchMachine`]. Its driver (the ROS node, or a
//! bag replay) feeds wrench samples, TCP poses and the time; it returns the setpoints to
//! send and what happened ([`SessionEvent`]): a touch record and feedback after every touch,
//! and the result once. Nothing here reads a clock or does I/O, so a recorded search replays
//! exactly.

use crate::map::{Map, RegionId};
use crate::registration::{
    Finish, Observation, Outcome, ParamError, Phase, Progress, Request, Search, SearchParams, Setup,
};
use crate::touch::{
    Event, Output, PoseSample, Setpoint, Signal, SlideRequest, SlideStop, TouchError, TouchMachine, TouchParams,
    TouchRequest, TouchResult, Trip, WrenchSample,
};
use crate::tuning::{Range, Tunable};
use nalgebra::{Point3, Unit, UnitQuaternion, Vector3};
use std::sync::Arc;

/// How a goal ended; the codes of `LocateHole.action`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "SCREAMING_SNAKE_CASE")]
pub enum GoalOutcome {
    Succeeded = 0,
    NotFound = 1,
    Inconsistent = 2,
    ForceLimit = 3,
    SensorFault = 4,
    Canceled = 5,
    InvalidGoal = 6,
}

impl GoalOutcome {
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// The end of a goal.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalResult {
    pub outcome: GoalOutcome,
    pub message: String,
    pub hole_position: Option<Point3<f64>>,
    /// The located goal point (the centred estimate with `hole_tolerance`, else
    /// `hole_position`): the hole frame and `hole_pose`.
    pub hole_centre: Option<Point3<f64>>,
    pub touches: u32,
    pub elapsed_s: f64,
    pub base_height_m: Option<f64>,
    /// The object's yaw against the goal's orientation and its spread (rad, the result's
    /// `map_yaw`, `map_yaw_spread`; 0 when no yaw was searched).
    pub map_yaw_rad: f64,
    pub map_yaw_spread_rad: f64,
}

/// One completed touch (the `~/touches` message).
#[derive(Debug, Clone, PartialEq)]
pub struct TouchRecord {
    pub index: u32,
    pub target: Point3<f64>,
    pub contact: Option<Point3<f64>>,
    pub region: Option<RegionId>,
    pub region_name: String,
    pub force_n: f64,
    pub candidate_area_m2: f64,
    pub phase: Phase,
}

/// What a session produced.
#[derive(Debug, Clone, PartialEq)]
pub enum SessionEvent {
    Setpoint(Setpoint),
    /// The force threshold was crossed; the stop setpoint is the `Setpoint` before this.
    ContactDetected {
        normal_force_n: f64,
        detected_s: f64,
    },
    Touch(TouchRecord),
    Feedback(Progress),
    /// A touch paused on a fault that may clear (`pauses` so far in this goal).
    Paused {
        cause: String,
        pauses: u32,
    },
    /// Fresh inputs again after `paused_s`; the touch goes on from a safe state.
    Resumed {
        paused_s: f64,
    },
    /// Set this stiffness on the controller; answer with [`Session::on_stiffness_ack`].
    Stiffness(crate::touch::StiffnessRequest),
    /// A slide stopped short and the probe lifted (`why`); the search goes on with a touch.
    SlideStopped {
        why: String,
    },
    Finished(GoalResult),
}

/// A goal, validated.
#[derive(Debug, Clone)]
pub struct GoalSpec {
    pub map: Arc<Map>,
    pub setup: Setup,
    pub search: SearchParams,
    pub touch: TouchParams,
    /// TCP orientation while touching.
    pub orientation: UnitQuaternion<f64>,
    /// Clearance above the highest face for travelling (m).
    pub clearance_m: f64,
    /// Sensor pauses (faults ridden through) allowed in the goal before it ends SENSOR_FAULT.
    pub max_sensor_pauses: u32,
    pub seed: u64,
    /// The controller's stiffness call, as the messages name it (empty: stiffness travels in
    /// the setpoints, nothing is called).
    pub stiffness_call: String,
}

/// Safe height above the highest face of the map for travelling (m): default and range.
pub const DEFAULT_CLEARANCE_M: f64 = 0.005;
pub const CLEARANCE: Tunable = Tunable::new("clearance", "m", Range::real(0.002, false, 0.1, false));

/// Sensor pauses a goal may ride through: default and range.
pub const DEFAULT_MAX_SENSOR_PAUSES: u32 = 10;
pub const MAX_SENSOR_PAUSES: Tunable = Tunable::new("max_sensor_pauses", "", Range::Count { min: 0, max: 1000 });

/// Why a goal cannot start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StartError {
    #[error("{0}")]
    Tuning(#[from] ParamError),
    #[error("touch {index} cannot start: {source}")]
    Touch { index: u32, source: TouchError },
}

impl StartError {
    /// The goal outcome of a goal that could not start: a TCP pose that is missing or stale
    /// is the sensors' fault; everything else is the goal's.
    pub fn outcome(&self) -> GoalOutcome {
        match self {
            StartError::Touch { source: TouchError::NoPose | TouchError::StalePose { .. }, .. } => {
                GoalOutcome::SensorFault
            }
            _ => GoalOutcome::InvalidGoal,
        }
    }
}

/// How far below the initial guess a first touch may find the object when its base height
/// is unknown (m).
const UNKNOWN_DEPTH_M: f64 = 0.15;

/// The quick part of a descent stops this far above the highest face the probe can meet:
/// room for the arm to slow from the travel speed to the approach speed (m).
const APPROACH_MARGIN_M: f64 = 0.003;

mod slide;

/// A slide's contact with a force across the normal above this fraction of
/// `slide_lateral_limit` was pushed against a wall: it is not read as the face under it (far
/// above the friction of sliding: 0.15 × 3 N in the sim).
const PUSHED_FRACTION: f64 = 0.3;

/// A goal in progress.
pub struct Session {
    search: Search,
    touch: TouchMachine,
    normal: Unit<Vector3<f64>>,
    orientation: UnitQuaternion<f64>,
    clearance_m: f64,
    started_s: f64,
    /// The touch in flight: its target and phase.
    current: Option<(Point3<f64>, Phase)>,
    finished: Option<GoalResult>,
    /// The tuning of the goal in force; applied afresh to every touch after the first.
    tuning: (SearchParams, TouchParams),
    /// Whether the next touch is the goal's first (it runs with the machine made at start).
    first_touch: bool,
    last_pose: PoseSample,
    /// Why the newest joint state gave no pose (cleared by the next usable one).
    pose_unusable: Option<(&'static str, String)>,
    /// Sensor pauses so far, and how many the goal may have.
    pauses: u32,
    max_pauses: u32,
    /// The controller's stiffness call (for messages), and its last refusal.
    stiffness_call: String,
    stiffness_refusal: Option<String>,
    /// Sliding: the path slid in contact so far (m, in the plane), where the probe last was
    /// on the surface, and the slides stopped by the lateral guard (with the largest peak).
    path_m: f64,
    on_surface: Option<Point3<f64>>,
    lateral_stops: u32,
    lateral_peak_n: f64,
    /// A sliding search's result, held while the probe lifts off the surface.
    lifting: Option<GoalResult>,
}

impl Session {
    /// Starts a goal: the first touch's setpoint comes with the returned events.
    pub fn start(spec: GoalSpec, pose: PoseSample, now_s: f64) -> Result<(Session, Vec<SessionEvent>), StartError> {
        let normal = Unit::new_normalize(spec.setup.base_from_map * Vector3::z());
        let mut touch = TouchMachine::new(spec.touch.clone())?;
        let search = Search::new(spec.map.clone(), spec.search.clone(), spec.setup.clone(), spec.seed)?;
        touch.on_pose(pose, now_s);
        let mut s = Session {
            search,
            touch,
            normal,
            orientation: spec.orientation,
            clearance_m: spec.clearance_m,
            started_s: now_s,
            current: None,
            finished: None,
            tuning: (spec.search.clone(), spec.touch.clone()),
            first_touch: true,
            last_pose: pose,
            pose_unusable: None,
            pauses: 0,
            max_pauses: spec.max_sensor_pauses,
            stiffness_call: spec.stiffness_call.clone(),
            stiffness_refusal: None,
            path_m: 0.0,
            on_surface: None,
            lateral_stops: 0,
            lateral_peak_n: 0.0,
            lifting: None,
        };
        let mut events = Vec::new();
        s.next_touch(now_s, &mut events)?;
        Ok((s, events))
    }

    /// New tuning (σ_d, N_d, budget, touch thresholds and speeds), used from the next touch.
    /// The caller keeps the goal's own fields (its budget) in `search`.
    pub fn retune(&mut self, search: SearchParams, touch: TouchParams) {
        self.tuning = (search, touch);
    }

    /// Every touch after the first starts with the tuning in force and a fresh touch machine.
    fn apply_tuning(&mut self, now_s: f64) -> Result<(), StartError> {
        if std::mem::replace(&mut self.first_touch, false) {
            return Ok(());
        }
        let (search, touch) = self.tuning.clone();
        self.search.retune(search.sigma_d, search.n_d, search.max_touches)?;
        let mut machine = TouchMachine::new(touch)?;
        machine.on_pose(self.last_pose, now_s);
        machine.keep_stiffness_of(&self.touch);
        self.touch = machine;
        Ok(())
    }

    /// The path slid in contact so far (m; 0 for the touch strategies).
    pub fn path_length_m(&self) -> f64 {
        self.path_m
    }

    /// Faults ridden through so far in this goal.
    pub fn sensor_pauses(&self) -> u32 {
        self.pauses
    }

    pub fn is_finished(&self) -> bool {
        self.finished.is_some()
    }

    pub fn search(&self) -> &Search {
        &self.search
    }

    /// The phase of the touch in flight (for logs and timing).
    pub fn touch_phase(&self) -> crate::touch::PhaseKind {
        self.touch.phase()
    }

    /// Heights along n: where travelling is safe, and the lowest face the probe can meet.
    fn heights(&self) -> (f64, f64) {
        let map = self.search.map();
        let guess = self.normal.dot(&self.search.setup().initial_guess.coords);
        // Every base height still possible must be safe to travel over and reachable below.
        match self.search.base_height_range() {
            Some((lo, hi)) => (hi + map.top_height_m() + self.clearance_m, lo + map.bottom_height_m()),
            None => (guess, guess - UNKNOWN_DEPTH_M),
        }
    }

    /// Asks the search for the next move and starts its touch, or finishes.
    fn next_touch(&mut self, now_s: f64, events: &mut Vec<SessionEvent>) -> Result<(), StartError> {
        match self.search.poll() {
            Request::Finished(f) => {
                self.finish_search(f, now_s, events);
                Ok(())
            }
            Request::Slide { to } => self.slide_to(to, now_s, events),
            Request::Touch { target, phase } => {
                self.apply_tuning(now_s)?;
                let (safe, lowest) = self.heights();
                // Quick down to a little above the highest face the hypotheses allow here.
                let approach_until_m = self.search.highest_contact_m().map_or(f64::INFINITY, |h| h + APPROACH_MARGIN_M);
                let req = TouchRequest {
                    target,
                    normal: self.normal,
                    orientation: self.orientation,
                    safe_height_m: safe,
                    lowest_face_m: lowest,
                    approach_until_m,
                    stay_in_contact: self.search.params().strategy.slides(),
                };
                let index = self.search.touches() + 1;
                let _ = self.touch.reset();
                let out = self.touch.start(req, now_s).map_err(|source| StartError::Touch { index, source })?;
                self.current = Some((target, phase));
                self.handle(out, now_s, events);
                Ok(())
            }
        }
    }

    pub fn on_wrench(&mut self, sample: WrenchSample, now_s: f64) -> Vec<SessionEvent> {
        let out = self.touch.on_wrench(sample, now_s);
        self.collect(out, now_s)
    }

    pub fn on_pose(&mut self, sample: PoseSample, now_s: f64) -> Vec<SessionEvent> {
        if sample.position.coords.iter().chain(sample.orientation.coords.iter()).all(|v| v.is_finite()) {
            self.last_pose = sample;
        }
        self.pose_unusable = None;
        let out = self.touch.on_pose(sample, now_s);
        self.collect(out, now_s)
    }

    /// A joint state arrived that gives no pose (a joint missing, lengths that differ, ...):
    /// no pose for the touch machine, and if the pose then goes stale, the SENSOR_FAULT
    /// message says why.
    pub fn on_pose_unusable(&mut self, input: &'static str, reason: String) {
        self.pose_unusable = Some((input, reason));
    }

    pub fn tick(&mut self, now_s: f64) -> Vec<SessionEvent> {
        let out = self.touch.tick(now_s);
        self.collect(out, now_s)
    }

    /// The controller's answer to the last [`SessionEvent::Stiffness`]: taken, or refused
    /// with the controller's reason (or the caller's, when the call failed).
    pub fn on_stiffness_ack(&mut self, answer: Result<(), String>, now_s: f64) -> Vec<SessionEvent> {
        let ok = answer.is_ok();
        self.stiffness_refusal = answer.err();
        let out = self.touch.on_stiffness_ack(ok, now_s);
        self.collect(out, now_s)
    }

    /// Cancel: retract to the safe height, then CANCELED.
    pub fn cancel(&mut self, now_s: f64) -> Vec<SessionEvent> {
        let mut events = Vec::new();
        if self.finished.is_some() {
            return events;
        }
        match self.touch.cancel(now_s) {
            Ok(out) => self.handle(out, now_s, &mut events),
            Err(_) => self.finish(GoalOutcome::Canceled, "canceled between touches".into(), now_s, &mut events),
        }
        events
    }

    fn collect(&mut self, out: Output, now_s: f64) -> Vec<SessionEvent> {
        let mut events = Vec::new();
        if self.finished.is_none() {
            self.handle(out, now_s, &mut events);
        }
        events
    }

    fn handle(&mut self, out: Output, now_s: f64, events: &mut Vec<SessionEvent>) {
        if let Some(sp) = out.setpoint {
            events.push(SessionEvent::Setpoint(sp));
        }
        if let Some(k) = out.stiffness {
            events.push(SessionEvent::Stiffness(k));
        }
        for ev in out.events {
            match ev {
                Event::Done(TouchResult::Contact(c)) => {
                    let force = c.normal_force_n;
                    let slid = matches!(self.current, Some((_, Phase::Spiral)));
                    // Only where a slide ended: a descent's crossing (the drop into a hole) is
                    // read whatever the probe still carries sideways.
                    let limit_n = self.touch.params().slide_lateral_limit_n;
                    let pushed = slid && c.slid && c.lateral_force_n > PUSHED_FRACTION * limit_n;
                    let obs = if pushed { Observation::Pushed(c.position) } else { Observation::Contact(c.position) };
                    self.observed(obs, Some(c.position), force, now_s, events)
                }
                Event::Done(TouchResult::NoContact) => self.observed(Observation::NoContact, None, 0.0, now_s, events),
                Event::Done(TouchResult::SlideStopped(stop)) => self.slide_stopped(stop, now_s, events),
                Event::Done(TouchResult::Canceled) if self.lifting.is_some() => {
                    if let Some(mut r) = self.lifting.take() {
                        r.elapsed_s = now_s - self.started_s;
                        self.finished = Some(r.clone());
                        events.push(SessionEvent::Finished(r));
                    }
                }
                Event::Done(TouchResult::Canceled) => self.finish(
                    GoalOutcome::Canceled,
                    "canceled; the probe was retracted to the safe height".into(),
                    now_s,
                    events,
                ),
                Event::Tripped(trip) => {
                    let (outcome, mut msg) = trip_result(trip, self.pose_unusable.as_ref());
                    if let Trip::StiffnessRefused { .. } | Trip::StiffnessTimeout { .. } = trip {
                        msg = self.stiffness_message(trip, msg);
                    }
                    let grace_s = self.tuning.1.sensor_grace_s;
                    let clears = !matches!(
                        trip,
                        Trip::Force { .. }
                            | Trip::Blocked { .. }
                            | Trip::SignInverted { .. }
                            | Trip::StiffnessRefused { .. }
                            | Trip::StiffnessTimeout { .. }
                    );
                    if grace_s > 0.0 && clears {
                        msg += &format!(" (it did not clear within sensor_grace, {grace_s} s)");
                    }
                    self.finish(outcome, msg, now_s, events);
                }
                Event::Paused(cause) => {
                    self.pauses += 1;
                    let (_, why) = trip_result(cause, self.pose_unusable.as_ref());
                    if self.pauses > self.max_pauses {
                        let msg = format!(
                            "{why}; this was sensor pause {} of the goal, more than max_sensor_pauses ({})",
                            self.pauses, self.max_pauses
                        );
                        self.finish(GoalOutcome::SensorFault, msg, now_s, events);
                    } else {
                        events.push(SessionEvent::Paused { cause: why, pauses: self.pauses });
                    }
                }
                Event::Resumed { paused_s } => events.push(SessionEvent::Resumed { paused_s }),
                Event::Contact(c) => events
                    .push(SessionEvent::ContactDetected { normal_force_n: c.normal_force_n, detected_s: c.detected_s }),
                Event::Entered(_) => {}
            }
            if self.finished.is_some() {
                return;
            }
        }
    }

    fn observed(
        &mut self,
        obs: Observation,
        contact: Option<Point3<f64>>,
        force_n: f64,
        now_s: f64,
        events: &mut Vec<SessionEvent>,
    ) {
        let (target, phase) = self.current.take().unwrap_or((self.search.setup().initial_guess, Phase::Registration));
        let updates = self.search.slide_updates();
        let slid = phase == Phase::Spiral;
        if let Err(e) = self.search.observe(obs) {
            self.finish(GoalOutcome::SensorFault, format!("contact rejected: {e}"), now_s, events);
            return;
        }
        // The path in the plane from where the probe last was on the surface.
        if let (true, Some(to)) = (slid, contact) {
            self.slid_to(to);
        }
        self.on_surface = contact.filter(|_| self.search.params().strategy.slides());
        let progress = self.search.progress();
        let map = self.search.map();
        // A slide is recorded when it updated the registration (Eq. 12) or ended the search;
        // the points between are in the bag's setpoints and poses.
        let recorded = !slid || self.search.slide_updates() != updates || self.search.poll_finished();
        if recorded && !matches!(obs, Observation::Lifted | Observation::Walled(_)) {
            events.push(SessionEvent::Touch(TouchRecord {
                index: self.search.touches(),
                target,
                contact,
                region: progress.last_region,
                region_name: progress.last_region.map_or_else(String::new, |r| map.regions[r].name.clone()),
                force_n,
                candidate_area_m2: progress.candidate_area_m2,
                phase,
            }));
        }
        events.push(SessionEvent::Feedback(progress));
        if let Err(e) = self.next_touch(now_s, events) {
            self.finish(GoalOutcome::SensorFault, e.to_string(), now_s, events);
        }
    }

    fn finish_search(&mut self, f: Finish, now_s: f64, events: &mut Vec<SessionEvent>) {
        let outcome = match f.outcome {
            Outcome::Succeeded => GoalOutcome::Succeeded,
            Outcome::NotFound => GoalOutcome::NotFound,
            Outcome::Inconsistent => GoalOutcome::Inconsistent,
        };
        let mut message = f.message + &self.slide_summary();
        if self.pauses > 0 {
            message += &format!(" ({} sensor pauses ridden through)", self.pauses);
        }
        let r = GoalResult {
            outcome,
            message,
            hole_position: f.hole_position,
            hole_centre: f.hole_centre,
            touches: f.touches,
            elapsed_s: now_s - self.started_s,
            base_height_m: f.base_height_m,
            map_yaw_rad: f.yaw_rad,
            map_yaw_spread_rad: f.yaw_spread_rad,
        };
        self.end(r, now_s, events);
    }

    fn finish(&mut self, outcome: GoalOutcome, message: String, now_s: f64, events: &mut Vec<SessionEvent>) {
        let message = message + &self.slide_summary();
        let (map_yaw_rad, map_yaw_spread_rad) = self.search.yaw_result();
        let r = GoalResult {
            outcome,
            message,
            hole_position: None,
            hole_centre: None,
            touches: self.search.touches(),
            elapsed_s: now_s - self.started_s,
            base_height_m: self.search.base_height(),
            map_yaw_rad,
            map_yaw_spread_rad,
        };
        self.end(r, now_s, events);
    }
}

impl Session {
    /// A stiffness trip's message with the controller's call and its reason.
    fn stiffness_message(&self, trip: Trip, what: String) -> String {
        let call = &self.stiffness_call;
        match (trip, &self.stiffness_refusal) {
            (Trip::StiffnessRefused { .. }, Some(why)) => format!("{call}: {what}: {why}; holding position"),
            _ => format!("{call}: {what}; holding position"),
        }
    }
}

/// The outcome and message of a tripped touch; `pose_unusable` says which pose input gave no
/// pose and why, when it did not.
fn trip_result(trip: Trip, pose_unusable: Option<&(&'static str, String)>) -> (GoalOutcome, String) {
    match trip {
                Trip::Force { measured_n, limit_n } => (
                    GoalOutcome::ForceLimit,
                    format!("force {measured_n:.1} N above max_force {limit_n:.1} N; backed off along the normal"),
                ),
                Trip::Stale { what, age_s } => (
                    GoalOutcome::SensorFault,
                    match (pose_unusable, what) {
                        (Some((input, why)), Signal::Pose) => format!(
                            "Pose input stale ({:.0} ms old) while moving: {input} arrive but are unusable ({why}); holding position",
                            age_s * 1000.0
                        ),
                        _ => format!("{what:?} input stale ({:.0} ms old) while moving; holding position", age_s * 1000.0),
                    },
                ),
                Trip::Invalid { what } => {
                    (GoalOutcome::SensorFault, format!("{what:?} input had NaN or infinite values; holding position"))
                }
                Trip::Blocked { height_m, normal_force_n } => (
                    GoalOutcome::SensorFault,
                    format!("descent blocked at {height_m:.4} m with {normal_force_n:.2} N along n: check force_sign and the workspace bounds"),
                ),
                Trip::SignInverted { normal_force_n, force_sign } => (
                    GoalOutcome::SensorFault,
                    format!(
                        "the force along the normal went to {normal_force_n:.2} N while descending and stayed there: the \
                         wrench sign looks inverted (force_sign is {force_sign}; set force_sign:={}), or the wrench \
                         drifted that far since the tare; backed off along the normal",
                        -force_sign
                    ),
                ),
                Trip::StiffnessRefused { compliant } => {
                    (GoalOutcome::SensorFault, format!("the controller refused the {}", stiffness_name(compliant)))
                }
                Trip::StiffnessTimeout { compliant, waited_s } => (
                    GoalOutcome::SensorFault,
                    format!(
                        "the controller did not take the {} within {waited_s:.1} s (is it running, under that name?)",
                        stiffness_name(compliant)
                    ),
                ),
                Trip::RetractShort { height_m, short_m } => (
                    GoalOutcome::SensorFault,
                    format!(
                        "retract: the TCP stayed {:.1} mm short of the safe height (at {height_m:.4} m) after arrival_timeout: \
                         the arm does not follow the equilibrium (controller not running, or the probe caught); \
                         the equilibrium stays at the safe height",
                        short_m * 1000.0
                    ),
                ),
    }
}

fn stiffness_name(compliant: bool) -> &'static str {
    if compliant {
        "soft normal stiffness for the descent"
    } else {
        "travel stiffness"
    }
}
