//! The touch state machine: phases, transitions and guards.

use super::motion::{self, at_height, height, Compliance, Pose, Segment};
use super::params::{ParamError, StiffnessMode, TouchParams};
use super::{Contact, Event, Output, PhaseKind, PoseSample, Signal, TouchError, TouchRequest, TouchResult, Trip};
use super::{Setpoint, SlideRequest, SlideStop, StiffnessRequest, WrenchSample};
use nalgebra::Vector3;
use tracing::debug;

mod faults;
mod slide;
mod stiffness;
pub use slide::SLIDE_BAND;
use stiffness::AfterStiffen;

/// Where the touch is; the data each phase needs travels with it.
#[derive(Debug, Clone, PartialEq)]
enum Phase {
    Idle,
    Rise {
        seg: Segment,
    },
    Travel {
        seg: Segment,
    },
    /// Settle for `settle_s`, then average the raw force over `tare_s`.
    Tare {
        hold: Pose,
        t0_s: f64,
        sum: Vector3<f64>,
        count: u32,
    },
    /// Quick and stiff down to just above the highest face the probe can meet.
    Approach {
        seg: Segment,
    },
    /// `seg` ends at the equilibrium's lowest point, below the bottom (see [`TouchMachine::start`]).
    Descend {
        seg: Segment,
    },
    /// Holding at the contact while the force decays. `measured`: the contact's position is
    /// from a pose sample at most [`CONTACT_POSE_AGE_S`] old at the crossing, or taken after it.
    Release {
        hold: Pose,
        t0_s: f64,
        contact: Contact,
        measured: bool,
    },
    Retract {
        seg: Segment,
        then: TouchResult,
    },
    Done {
        result: TouchResult,
        hold: Pose,
    },
    Tripped {
        trip: Trip,
        hold: Pose,
    },
    /// Holding `hold` while the controller takes the stiffness for `want` (asked at `t0_s`,
    /// answered at `acked_s`); `next` follows `settle_s` after the answer.
    Stiffen {
        hold: Pose,
        want: Compliance,
        next: AfterStiffen,
        t0_s: f64,
        acked_s: Option<f64>,
    },
    /// On the surface after a touch that stays in contact: holding `hold` (pressing with about
    /// the threshold force, compliant); `contact` is the newest measurement there, `face_m`
    /// the height of the face it is on (the contact that came to rest on it).
    Pressing {
        hold: Pose,
        contact: Contact,
        face_m: f64,
    },
    /// Sliding in contact ([`slide`]): the equilibrium moves along `seg` in the plane,
    /// compliant along n; `face_m` is the height of the face the slide started on.
    Slide {
        seg: Segment,
        face_m: f64,
        tolerance_m: f64,
        band_since_s: Option<f64>,
        peak_lateral_n: f64,
    },
    /// A guard fired that may clear (an input stale or invalid, a retract not followed):
    /// holding `hold` since `since_s`, for up to `sensor_grace_s`; then `resume`, or the trip.
    Paused {
        cause: Trip,
        hold: Pose,
        since_s: f64,
        resume: Resume,
    },
}

/// How a paused touch carries on once its inputs are fresh again.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Resume {
    /// From the start (rise to the safe height, travel, a new tare, descend): a touch cut
    /// short is never counted.
    Restart,
    /// The contact stands (it was judged on fresh samples): retract, then this result.
    Retract(TouchResult),
    /// The retract's equilibrium is at the safe height: done once the TCP arrives there.
    Arrive(TouchResult),
}

impl Phase {
    fn kind(&self) -> PhaseKind {
        match self {
            Phase::Idle => PhaseKind::Idle,
            Phase::Rise { .. } => PhaseKind::Rise,
            Phase::Travel { .. } => PhaseKind::Travel,
            Phase::Tare { .. } => PhaseKind::Tare,
            Phase::Approach { .. } | Phase::Descend { .. } => PhaseKind::Descend,
            Phase::Release { .. } => PhaseKind::Release,
            Phase::Retract { .. } => PhaseKind::Retract,
            Phase::Done { .. } => PhaseKind::Done,
            Phase::Tripped { .. } => PhaseKind::Tripped,
            Phase::Paused { .. } => PhaseKind::Paused,
            Phase::Stiffen { .. } => PhaseKind::Stiffen,
            Phase::Pressing { .. } => PhaseKind::Pressing,
            Phase::Slide { .. } => PhaseKind::Slide,
        }
    }

    fn busy(&self) -> bool {
        !matches!(self, Phase::Idle | Phase::Done { .. } | Phase::Tripped { .. } | Phase::Pressing { .. })
    }

    /// Whether the guards watch the inputs: while busy, and while pressing on the surface
    /// (waiting for the next slide, or for a new touch that lifts it).
    fn guarded(&self) -> bool {
        self.busy() || matches!(self, Phase::Pressing { .. })
    }

    /// The equilibrium to command at `now_s`, and how stiff.
    fn equilibrium(&self, now_s: f64) -> Option<(Pose, Compliance)> {
        match self {
            Phase::Idle => None,
            Phase::Rise { seg } | Phase::Travel { seg } | Phase::Approach { seg } | Phase::Retract { seg, .. } => {
                Some((seg.at(now_s), Compliance::Stiff))
            }
            Phase::Tare { hold, .. } | Phase::Done { hold, .. } => Some((*hold, Compliance::Stiff)),
            Phase::Descend { seg } | Phase::Slide { seg, .. } => Some((seg.at(now_s), Compliance::Compliant)),
            Phase::Release { hold, .. }
            | Phase::Tripped { hold, .. }
            | Phase::Paused { hold, .. }
            | Phase::Pressing { hold, .. } => Some((*hold, Compliance::Compliant)),
            // The setpoint keeps the stiffness in force until the controller has the new one.
            Phase::Stiffen { hold, want, .. } => Some((*hold, want.other())),
        }
    }
}

/// A contact is measured from the pose sample of its crossing when that sample is at most
/// this old; else (joint states at 30 Hz, or late) the probe holds at the contact estimated
/// from the equilibrium and the spring's deflection, and the first pose sample taken after the
/// crossing gives the height (s).
pub const CONTACT_POSE_AGE_S: f64 = 0.01;

/// The force along the normal must stay at −`force_threshold` or below for this long (ten
/// samples at 1 kHz) while descending before the sign is called inverted: a single noisy
/// sample or a knock is shorter. The probe presses on meanwhile: 0.2 N more in the pair
/// test, 0.9 N on the touch machine's stiff floor (s).
pub const SIGN_INVERTED_FOR_S: f64 = 0.01;

/// The touch being made.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Active {
    req: TouchRequest,
    started_s: f64,
    /// Raw force averaged during the tare (zero before it).
    bias: Vector3<f64>,
    /// The last equilibrium returned, after clamping.
    commanded: Pose,
    /// Where the controller's equilibrium was at `filtered_s`: `commanded` itself, or, when
    /// the controller low-passes its targets (`target_filter_s` = τ), the filter's state,
    /// followed as the controller runs it: each target held until the next one.
    filtered: nalgebra::Point3<f64>,
    filtered_s: f64,
    /// A slide has started in this touch: a fault from now on lifts the probe and ends the
    /// slide ([`SlideStop::SensorPause`]) instead of restarting the touch at its target.
    sliding: bool,
}

impl Active {
    fn new(req: TouchRequest, from: Pose, now_s: f64) -> Active {
        let position = from.position;
        Active {
            req,
            started_s: now_s,
            bias: Vector3::zeros(),
            commanded: from,
            filtered: position,
            filtered_s: now_s,
            sliding: false,
        }
    }

    /// The controller's equilibrium at `now_s`, the last target having been `commanded`
    /// since `filtered_s`: x += (1 − e^(−Δt/τ)) (target − x).
    fn filtered_at(&self, now_s: f64, tau_s: f64) -> nalgebra::Point3<f64> {
        if tau_s <= 0.0 {
            return self.commanded.position;
        }
        let alpha = 1.0 - (-(now_s - self.filtered_s).max(0.0) / tau_s).exp();
        self.filtered + (self.commanded.position - self.filtered) * alpha
    }
}

/// One guarded touch at a time; see the [module docs](super).
#[derive(Debug, Clone)]
pub struct TouchMachine {
    params: TouchParams,
    phase: Phase,
    active: Option<Active>,
    wrench: Option<WrenchSample>,
    pose: Option<PoseSample>,
    /// Tared force along n of the newest wrench sample, and across n.
    normal_force_n: f64,
    lateral_force_n: f64,
    /// Since when the force along n has been at −threshold or below while descending.
    wrong_way_since_s: Option<f64>,
    /// The stiffness the controller acknowledged last ([`StiffnessMode::Acknowledged`]).
    applied: Option<Compliance>,
}

impl TouchMachine {
    /// A machine with validated parameters.
    pub fn new(params: TouchParams) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(TouchMachine {
            params,
            phase: Phase::Idle,
            active: None,
            wrench: None,
            pose: None,
            normal_force_n: 0.0,
            lateral_force_n: 0.0,
            wrong_way_since_s: None,
            applied: None,
        })
    }

    pub fn params(&self) -> &TouchParams {
        &self.params
    }

    pub fn phase(&self) -> PhaseKind {
        self.phase.kind()
    }

    /// Whether a touch is running (neither idle, done, tripped nor pressing on the surface
    /// waiting for a slide; the guards still watch the inputs while pressing).
    pub fn is_busy(&self) -> bool {
        self.phase.busy()
    }

    /// The tare of the current (or last) touch: the raw force averaged above the target.
    pub fn bias(&self) -> Option<Vector3<f64>> {
        self.active.map(|a| a.bias)
    }

    /// Starts a touch from the measured TCP pose; returns the first setpoint.
    ///
    /// The rise goes along n to exactly the safe height (down to it, when the TCP starts above),
    /// so the travel is in the safe plane. Until the tare, the force guard sees the raw force.
    ///
    /// The descent moves the equilibrium down to `lowest_face − margin − threshold / k_n`: a
    /// TCP resting on anything above the bottom then presses with at least the threshold, and a
    /// free TCP passes the bottom (no contact).
    pub fn start(&mut self, req: TouchRequest, now_s: f64) -> Result<Output, TouchError> {
        match &self.phase {
            Phase::Tripped { trip, .. } => return Err(TouchError::Tripped(*trip)),
            p if p.busy() => return Err(TouchError::Busy(p.kind())),
            _ => {}
        }
        if !now_s.is_finite() {
            return Err(TouchError::InvalidTime(now_s));
        }
        check_request(&req)?;
        let pose = self.pose.ok_or(TouchError::NoPose)?;
        let age_s = now_s - pose.stamp_s;
        if age_s > self.timeout(Signal::Pose) {
            return Err(TouchError::StalePose { age_s });
        }
        let above = at_height(&req.target, &req.normal, req.safe_height_m);
        if !self.params.workspace.contains(&above) {
            return Err(TouchError::OutsideWorkspace([above.x, above.y, above.z]));
        }
        let from = Pose { position: pose.position, orientation: pose.orientation };
        self.active = Some(Active::new(req, from, now_s));
        self.normal_force_n = 0.0;
        let mut out = Output::default();
        let next = self.stiffen(from, Compliance::Stiff, AfterStiffen::Rise, now_s).unwrap_or_else(|| self.rise(now_s));
        self.enter(next, &mut out);
        self.emit(now_s, &mut out);
        Ok(out)
    }

    /// The rise along n from the measured pose to exactly the safe height.
    fn rise(&self, now_s: f64) -> Phase {
        let Some(a) = self.active else { return Phase::Idle };
        let from = Pose { position: self.measured().position, orientation: self.measured().orientation };
        let to = Pose { position: at_height(&from.position, &a.req.normal, a.req.safe_height_m), ..from };
        Phase::Rise { seg: self.segment(from, to, now_s, self.params.travel_speed_mps) }
    }

    /// Leaves the current motion and retracts to the safe height, then `Done(Canceled)`.
    pub fn cancel(&mut self, now_s: f64) -> Result<Output, TouchError> {
        if !self.phase.busy() && !matches!(self.phase, Phase::Pressing { .. }) {
            return Err(TouchError::NotBusy);
        }
        if !now_s.is_finite() {
            return Err(TouchError::InvalidTime(now_s));
        }
        let mut out = Output::default();
        let next = self.retract(TouchResult::Canceled, now_s);
        self.enter(next, &mut out);
        self.emit(now_s, &mut out);
        Ok(out)
    }

    /// Back to idle after a touch ended or tripped (acknowledges the trip).
    pub fn reset(&mut self) -> Result<(), TouchError> {
        if self.phase.busy() {
            return Err(TouchError::Busy(self.phase.kind()));
        }
        debug!(from = ?self.phase.kind(), "touch reset");
        self.phase = Phase::Idle;
        self.active = None;
        Ok(())
    }

    /// A wrench sample. Returns the stop setpoint at once when it crosses the threshold, and the
    /// hold or back-off setpoint when it trips a guard.
    pub fn on_wrench(&mut self, sample: WrenchSample, now_s: f64) -> Output {
        let mut out = Output::default();
        let finite = sample.stamp_s.is_finite() && all_finite(&sample.force) && all_finite(&sample.torque);
        if !finite {
            self.reject(Signal::Wrench, now_s, &mut out);
            return out;
        }
        self.wrench = Some(sample);
        let Some(a) = self.active.filter(|_| self.phase.guarded()) else { return out };
        let force = (sample.force - a.bias) * self.params.force_sign;
        self.normal_force_n = force.dot(&a.req.normal);
        self.lateral_force_n = (force - a.req.normal.into_inner() * self.normal_force_n).norm();
        if let Phase::Tare { t0_s, sum, count, .. } = &mut self.phase {
            if now_s >= *t0_s + self.params.settle_s {
                *sum += sample.force;
                *count += 1;
            }
        }
        let magnitude_n = force.norm();
        if magnitude_n > self.params.max_force_n {
            self.trip(Trip::Force { measured_n: magnitude_n, limit_n: self.params.max_force_n }, now_s, &mut out);
        } else if matches!(self.phase, Phase::Descend { .. } | Phase::Approach { .. })
            && self.normal_force_n >= self.params.force_threshold_n
        {
            self.contact(sample, now_s, &mut out);
        } else if matches!(self.phase, Phase::Slide { .. }) {
            self.slide_forces(force, now_s, &mut out);
        } else if let Some(since_s) = self.wrong_way(now_s) {
            if now_s - since_s >= SIGN_INVERTED_FOR_S {
                let trip =
                    Trip::SignInverted { normal_force_n: self.normal_force_n, force_sign: self.params.force_sign };
                self.trip(trip, now_s, &mut out);
            }
        }
        out
    }

    /// Since when the force along n has been at −threshold or below in the descent (only the
    /// compliant descent: the stiff approach ends above the highest face), `None` when it is
    /// not now.
    fn wrong_way(&mut self, now_s: f64) -> Option<f64> {
        let wrong =
            matches!(self.phase, Phase::Descend { .. }) && self.normal_force_n <= -self.params.force_threshold_n;
        self.wrong_way_since_s = if wrong { Some(self.wrong_way_since_s.unwrap_or(now_s)) } else { None };
        self.wrong_way_since_s
    }

    /// A TCP pose sample. Returns a hold setpoint when it is invalid during a touch.
    pub fn on_pose(&mut self, sample: PoseSample, now_s: f64) -> Output {
        let mut out = Output::default();
        let q = sample.orientation.coords;
        if !(sample.stamp_s.is_finite() && all_finite(&sample.position.coords) && all_finite(&q)) {
            self.reject(Signal::Pose, now_s, &mut out);
            return out;
        }
        self.pose = Some(sample);
        let normal = self.active.map(|a| a.req.normal);
        if let (Phase::Release { contact, measured, .. }, Some(n)) = (&mut self.phase, normal) {
            if !*measured && sample.stamp_s > contact.detected_s {
                contact.position = sample.position;
                contact.height_m = height(&sample.position, &n);
                *measured = true;
                debug!(height_m = contact.height_m, "contact measured after the stop");
            }
        }
        out
    }

    /// Advances the profiles, checks the timeouts, and returns the equilibrium for `now_s`.
    pub fn tick(&mut self, now_s: f64) -> Output {
        let mut out = Output::default();
        if self.phase.guarded() {
            if !now_s.is_finite() {
                self.trip(Trip::Invalid { what: Signal::Clock }, now_s, &mut out);
                return out;
            }
            if let Phase::Paused { .. } = self.phase {
                self.paused(now_s, &mut out);
                self.emit(now_s, &mut out);
                return out;
            }
            if let Some(trip) = self.stale(now_s) {
                self.trip(trip, now_s, &mut out);
                return out;
            }
            // Zero-length segments end at once; a few steps cover any chain of them.
            for _ in 0..8 {
                if !self.step(now_s, &mut out) {
                    break;
                }
            }
        }
        self.emit(now_s, &mut out);
        out
    }

    /// One transition, if one is due; whether it happened.
    fn step(&mut self, now_s: f64, out: &mut Output) -> bool {
        let Some(a) = self.active else { return false };
        let p = &self.params;
        let n = a.req.normal;
        let bottom_m = a.req.lowest_face_m - p.no_contact_margin_m;
        let next = match &self.phase {
            Phase::Rise { seg } if seg.finished(now_s) => {
                let above = Pose {
                    position: at_height(&a.req.target, &n, a.req.safe_height_m),
                    orientation: a.req.orientation,
                };
                Phase::Travel { seg: self.segment(seg.to, above, now_s, p.travel_speed_mps) }
            }
            Phase::Travel { seg } if seg.finished(now_s) => {
                Phase::Tare { hold: seg.to, t0_s: now_s, sum: Vector3::zeros(), count: 0 }
            }
            Phase::Tare { hold, t0_s, sum, count }
                if now_s >= t0_s + p.settle_s + p.tare_s && *count >= p.tare_min_samples =>
            {
                let bias = sum / f64::from(*count);
                self.active = Some(Active { bias, ..a });
                debug!(bias = ?bias, "touch tared");
                if a.req.approach_until_m < height(&hold.position, &n) - p.arrival_tolerance_m {
                    let to = Pose { position: at_height(&hold.position, &n, a.req.approach_until_m), ..*hold };
                    Phase::Approach { seg: self.segment(*hold, to, now_s, p.travel_speed_mps) }
                } else {
                    self.to_descent(*hold, now_s)
                }
            }
            Phase::Approach { seg } if seg.finished(now_s) => self.to_descent(seg.to, now_s),
            Phase::Stiffen { .. } => match self.stiffen_step(now_s, out) {
                Ok(next) => next,
                Err(changed) => return changed,
            },
            Phase::Descend { seg } => {
                let tcp_m = height(&self.measured().position, &n);
                if tcp_m <= bottom_m {
                    self.retract(TouchResult::NoContact, now_s)
                } else if now_s >= seg.end_s() + p.arrival_timeout_s {
                    let trip = Trip::Blocked { height_m: tcp_m, normal_force_n: self.normal_force_n };
                    Phase::Tripped { trip, hold: self.backoff() }
                } else {
                    return false;
                }
            }
            Phase::Release { contact, measured: true, .. } if a.req.stay_in_contact => {
                Phase::Pressing { hold: self.pressing_at(contact), contact: *contact, face_m: contact.height_m }
            }
            Phase::Slide { .. } => match self.slide_step(now_s) {
                Some(next) => next,
                None => return false,
            },
            Phase::Release { t0_s, contact, measured: true, hold }
                if self.normal_force_n <= 0.5 * p.force_threshold_n || now_s >= t0_s + p.release_s =>
            {
                let then = TouchResult::Contact(*contact);
                self.stiffen(*hold, Compliance::Stiff, AfterStiffen::Retract(then), now_s)
                    .unwrap_or_else(|| self.retract(then, now_s))
            }
            Phase::Retract { seg, then } if seg.finished(now_s) => {
                let tcp_m = height(&self.measured().position, &n);
                let short_m = height(&seg.to.position, &n) - tcp_m;
                if short_m <= p.arrival_tolerance_m {
                    Phase::Done { result: *then, hold: seg.to }
                } else if now_s < seg.end_s() + p.arrival_timeout_s {
                    return false;
                } else {
                    let (then, hold) = (*then, seg.to);
                    return self.pause_or_trip(
                        Trip::RetractShort { height_m: tcp_m, short_m },
                        hold,
                        Resume::Arrive(then),
                        now_s,
                        out,
                    );
                }
            }
            _ => return false,
        };
        self.enter(next, out);
        true
    }

    /// The descent from `from`, once the controller has the soft normal stiffness.
    fn to_descent(&self, from: Pose, now_s: f64) -> Phase {
        self.stiffen(from, Compliance::Compliant, AfterStiffen::Descend, now_s)
            .unwrap_or_else(|| self.descend(from, now_s))
    }

    /// The slow, compliant part of the descent, from `from` to the equilibrium's lowest point.
    fn descend(&self, from: Pose, now_s: f64) -> Phase {
        let Some(a) = self.active else { return Phase::Idle };
        let p = &self.params;
        let bottom_m = a.req.lowest_face_m - p.no_contact_margin_m;
        let lowest_m = bottom_m - p.force_threshold_n / p.normal_stiffness_n_per_m;
        let to = Pose { position: at_height(&from.position, &a.req.normal, lowest_m), ..from };
        Phase::Descend { seg: self.segment(from, to, now_s, p.approach_speed_mps) }
    }

    /// The crossing: stop at the measured contact point (the release), in this very call.
    fn contact(&mut self, sample: WrenchSample, now_s: f64, out: &mut Output) {
        let Some(a) = self.active else { return };
        let tcp = self.measured();
        let contact = Contact {
            position: tcp.position,
            equilibrium: a.commanded.position,
            height_m: height(&tcp.position, &a.req.normal),
            sample,
            normal_force_n: self.normal_force_n,
            lateral_force_n: self.lateral_force_n,
            slid: false,
            detected_s: now_s,
            stop_emitted_s: now_s,
        };
        debug!(height_m = contact.height_m, force_n = contact.normal_force_n, "touch contact");
        out.events.push(Event::Contact(contact));
        let measured = self.pose.is_some_and(|p| now_s - p.stamp_s <= CONTACT_POSE_AGE_S);
        let position = if measured {
            tcp.position
        } else {
            // The TCP presses the spring by force / stiffness above the equilibrium; the quick
            // approach is stiff along n (the lateral stiffness), the descent compliant.
            let k_n = match self.phase {
                Phase::Approach { .. } => self.params.lateral_stiffness_n_per_m,
                _ => self.params.normal_stiffness_n_per_m,
            };
            let deflection_m = self.normal_force_n / k_n;
            a.filtered_at(now_s, self.params.target_filter_s) + a.req.normal.into_inner() * deflection_m
        };
        let hold = Pose { position, orientation: a.req.orientation };
        self.enter(Phase::Release { hold, t0_s: now_s, contact, measured }, out);
        self.emit(now_s, out);
    }

    /// Ends the touch with `trip`: back off along +n after a force, hold at the measured pose
    /// after a sensor fault.
    fn trip(&mut self, trip: Trip, now_s: f64, out: &mut Output) {
        let hold = match trip {
            Trip::Force { .. } | Trip::Blocked { .. } | Trip::SignInverted { .. } => self.backoff(),
            Trip::Stale { .. } | Trip::Invalid { .. } => self.measured(),
            Trip::RetractShort { .. } | Trip::StiffnessRefused { .. } | Trip::StiffnessTimeout { .. } => {
                self.active.map_or_else(|| self.measured(), |a| a.commanded)
            }
        };
        // A broken clock is not a fault that clears: it trips at once (a pause needs time).
        let clears = matches!(trip, Trip::Stale { .. } | Trip::Invalid { what: Signal::Wrench | Signal::Pose });
        if clears && now_s.is_finite() {
            // After a slide began, a fault on the surface ends the slide (the probe lifts, the
            // search touches down again); a retract keeps its own result (a cancel, a lift).
            let sliding = self.active.is_some_and(|a| a.sliding);
            let slide_paused = Resume::Retract(TouchResult::SlideStopped(SlideStop::SensorPause));
            let resume = match self.phase {
                Phase::Retract { then, .. } => Resume::Retract(then),
                Phase::Stiffen { next: AfterStiffen::Retract(then), .. } if sliding => Resume::Retract(then),
                Phase::Pressing { contact, .. } if !sliding => Resume::Retract(TouchResult::Contact(contact)),
                Phase::Slide { .. } | Phase::Pressing { .. } => slide_paused,
                Phase::Descend { .. } | Phase::Release { .. } if sliding => slide_paused,
                Phase::Release { contact, measured: true, .. } => Resume::Retract(TouchResult::Contact(contact)),
                _ => Resume::Restart,
            };
            self.pause_or_trip(trip, hold, resume, now_s, out);
        } else {
            self.enter(Phase::Tripped { trip, hold }, out);
        }
        self.emit(now_s, out);
    }

    /// The newest measured TCP pose (the commanded one before any arrived).
    fn measured(&self) -> Pose {
        match (self.pose, self.active) {
            (Some(p), _) => Pose { position: p.position, orientation: p.orientation },
            (None, Some(a)) => a.commanded,
            (None, None) => {
                Pose { position: nalgebra::Point3::origin(), orientation: nalgebra::UnitQuaternion::identity() }
            }
        }
    }

    /// The measured pose moved `backoff_m` along +n.
    fn backoff(&self) -> Pose {
        let tcp = self.measured();
        let up = self.active.map_or(Vector3::zeros(), |a| a.req.normal.into_inner() * self.params.backoff_m);
        Pose { position: tcp.position + up, ..tcp }
    }

    /// From the measured TCP position (so a pressing equilibrium is let go at once) straight
    /// along +n up to the safe height; never down.
    fn retract(&self, then: TouchResult, now_s: f64) -> Phase {
        let Some(a) = self.active else { return Phase::Idle };
        let from = Pose { position: self.measured().position, orientation: a.commanded.orientation };
        let h = height(&from.position, &a.req.normal).max(a.req.safe_height_m);
        let to = Pose { position: at_height(&from.position, &a.req.normal, h), ..from };
        Phase::Retract { seg: self.segment(from, to, now_s, self.params.travel_speed_mps), then }
    }

    /// A segment between the ends as the limiter will clamp them: its duration (and every
    /// timeout after its end) comes from the motion that can happen, not from a target far
    /// outside the workspace.
    fn segment(&self, from: Pose, to: Pose, now_s: f64, speed_mps: f64) -> Segment {
        let clamp = |p: Pose| Pose { position: self.params.workspace.clamp(&p.position).0, ..p };
        Segment::new(clamp(from), clamp(to), now_s, speed_mps, self.params.rotation_speed_radps)
    }

    fn enter(&mut self, next: Phase, out: &mut Output) {
        debug!(from = ?self.phase.kind(), to = ?next.kind(), "touch phase");
        out.events.push(Event::Entered(next.kind()));
        match &next {
            Phase::Done { result, .. } => out.events.push(Event::Done(*result)),
            Phase::Pressing { contact, .. } => out.events.push(Event::Done(TouchResult::Contact(*contact))),
            Phase::Tripped { trip, .. } => out.events.push(Event::Tripped(*trip)),
            Phase::Stiffen { hold, want, .. } => {
                let normal = self.active.map_or_else(Vector3::z_axis, |a| a.req.normal);
                let sp = motion::setpoint(&self.params, hold, &normal, *want);
                let compliant = *want == Compliance::Compliant;
                out.stiffness =
                    Some(StiffnessRequest { stiffness: sp.stiffness, damping_ratio: sp.damping_ratio, compliant });
            }
            _ => {}
        }
        self.phase = next;
    }

    /// Puts this instant's equilibrium, through the limiter, into `out`.
    fn emit(&mut self, now_s: f64, out: &mut Output) {
        let Some((pose, compliance)) = self.phase.equilibrium(now_s) else { return };
        let Some(a) = self.active.as_mut() else { return };
        let sp: Setpoint = motion::setpoint(&self.params, &pose, &a.req.normal, compliance);
        a.filtered = a.filtered_at(now_s, self.params.target_filter_s);
        a.filtered_s = now_s;
        a.commanded = Pose { position: sp.position, orientation: sp.orientation };
        out.setpoint = Some(sp);
    }
}

fn all_finite<D: nalgebra::Dim, S: nalgebra::RawStorage<f64, D>>(
    v: &nalgebra::Matrix<f64, D, nalgebra::U1, S>,
) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn check_request(req: &TouchRequest) -> Result<(), TouchError> {
    let bad = |reason: &str| Err(TouchError::InvalidRequest(reason.to_string()));
    if !all_finite(&req.target.coords) || !req.safe_height_m.is_finite() || !req.lowest_face_m.is_finite() {
        return bad("target and heights must be finite");
    }
    if !all_finite(&req.normal.into_inner()) || (req.normal.norm() - 1.0).abs() > 1e-6 {
        return bad("normal must be a finite unit vector");
    }
    if !all_finite(&req.orientation.coords) || (req.orientation.coords.norm() - 1.0).abs() > 1e-6 {
        return bad("orientation must be a finite unit quaternion");
    }
    if req.lowest_face_m >= req.safe_height_m {
        return bad("lowest_face_m must be below safe_height_m");
    }
    Ok(())
}
