//! A simulated pair: the touch machine against a point-mass plant under Cartesian impedance,
//! with a stiff floor, stepped at 1 kHz on a fake clock.
//!
//! Plant: mass 1.5 kg (apparent, per axis) pulled by `K (x_eq − x) − D ẋ` with the setpoint's
//! diagonal stiffness and `D = 2ζ√(K m)`; a floor plane of stiffness 2·10⁴ N/m (probe and part
//! compliance) and damping 20 N·s/m pushes back along its normal. The wrench the machine sees
//! is the floor force plus a constant bias and ±0.05 N of seeded noise.

use super::*;
use crate::rng::Rng;

const DT_S: f64 = 0.001;
const SUBSTEPS: u32 = 10;
const MASS_KG: f64 = 1.5;
const FLOOR_STIFFNESS: f64 = 2.0e4;
const FLOOR_DAMPING: f64 = 20.0;
const BIAS_N: Vector3<f64> = Vector3::new(0.4, -0.3, 1.1);

pub(super) struct Plant {
    pub x: Point3<f64>,
    v: Vector3<f64>,
    orientation: UnitQuaternion<f64>,
    setpoint: Option<Setpoint>,
    /// Floor plane: unit normal and height along it.
    pub floor: Option<(Unit<Vector3<f64>>, f64)>,
    /// An extra external force over a time window (start, end, force).
    pub spike: Option<(f64, f64, Vector3<f64>)>,
    rng: Rng,
}

impl Plant {
    fn new(x: Point3<f64>, seed: u64) -> Self {
        let orientation = UnitQuaternion::identity();
        Plant { x, v: Vector3::zeros(), orientation, setpoint: None, floor: None, spike: None, rng: Rng::new(seed) }
    }

    /// Force of the environment on the end effector.
    fn contact_force(&self, x: &Point3<f64>, v: &Vector3<f64>, now_s: f64) -> Vector3<f64> {
        let mut f = Vector3::zeros();
        if let Some((n, h)) = self.floor {
            let depth = h - x.coords.dot(&n);
            if depth > 0.0 {
                f += n.into_inner() * (FLOOR_STIFFNESS * depth - FLOOR_DAMPING * v.dot(&n)).max(0.0);
            }
        }
        match self.spike {
            Some((t0, t1, s)) if (t0..t1).contains(&now_s) => f + s,
            _ => f,
        }
    }

    fn step(&mut self, now_s: f64) {
        let h = DT_S / f64::from(SUBSTEPS);
        for _ in 0..SUBSTEPS {
            let mut f = self.contact_force(&self.x, &self.v, now_s);
            if let Some(sp) = &self.setpoint {
                for i in 0..3 {
                    let k = sp.stiffness[i];
                    let d = 2.0 * sp.damping_ratio[i] * (k * MASS_KG).sqrt();
                    f[i] += k * (sp.position[i] - self.x[i]) - d * self.v[i];
                }
            }
            self.v += f / MASS_KG * h;
            self.x += self.v * h;
        }
    }

    fn wrench(&mut self, now_s: f64) -> WrenchSample {
        let noise = Vector3::from_fn(|_, _| self.rng.range(-0.05, 0.05));
        // As franka reports it: the force the robot applies to the environment.
        let force = -self.contact_force(&self.x, &self.v, now_s) + BIAS_N + noise;
        WrenchSample { stamp_s: now_s, force, torque: Vector3::zeros() }
    }

    fn pose(&self, now_s: f64) -> PoseSample {
        PoseSample { stamp_s: now_s, position: self.x, orientation: self.orientation }
    }

    fn apply(&mut self, out: &Output) {
        if let Some(sp) = out.setpoint {
            self.orientation = sp.orientation;
            self.setpoint = Some(sp);
        }
    }
}

/// What the harness does with the wrench stream at each step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Feed {
    Normal,
    Silent,
    NaN,
}

pub(super) struct Pair {
    pub machine: TouchMachine,
    pub plant: Plant,
    pub now_s: f64,
    pub events: Vec<(f64, Event)>,
    pub setpoints: Vec<Setpoint>,
    pub peak_normal_n: f64,
    pub feed: Feed,
    normal: Unit<Vector3<f64>>,
}

impl Pair {
    pub fn new(params: TouchParams, start: Point3<f64>, seed: u64) -> Self {
        let machine = TouchMachine::new(params).expect("valid params");
        let plant = Plant::new(start, seed);
        let (events, setpoints) = (Vec::new(), Vec::new());
        Pair {
            machine,
            plant,
            now_s: 0.0,
            events,
            setpoints,
            peak_normal_n: 0.0,
            feed: Feed::Normal,
            normal: Vector3::z_axis(),
        }
    }

    fn record(&mut self, out: Output) {
        self.plant.apply(&out);
        self.setpoints.extend(out.setpoint);
        self.events.extend(out.events.into_iter().map(|e| (self.now_s, e)));
    }

    /// One millisecond: plant, pose, wrench, tick.
    pub fn step(&mut self) {
        self.plant.step(self.now_s);
        self.now_s += DT_S;
        let now_s = self.now_s;
        let pose = self.plant.pose(now_s);
        let out = self.machine.on_pose(pose, now_s);
        self.record(out);
        let mut w = self.plant.wrench(now_s);
        let true_normal_n = -(w.force - BIAS_N).dot(&self.normal);
        self.peak_normal_n = self.peak_normal_n.max(true_normal_n);
        let out = match self.feed {
            Feed::Normal => self.machine.on_wrench(w, now_s),
            Feed::Silent => Output::default(),
            Feed::NaN => {
                w.force.x = f64::NAN;
                self.machine.on_wrench(w, now_s)
            }
        };
        self.record(out);
        let out = self.machine.tick(now_s);
        self.record(out);
    }

    pub fn start(&mut self, req: TouchRequest) {
        self.normal = req.normal;
        // Let the first pose sample in.
        self.step();
        let out = self.machine.start(req, self.now_s).expect("start");
        self.record(out);
    }

    /// Steps until the machine is not busy (or `max_s` passed).
    pub fn run(&mut self, max_s: f64) {
        while self.machine.is_busy() && self.now_s < max_s {
            self.step();
        }
    }

    pub fn run_until(&mut self, kind: PhaseKind, max_s: f64) {
        while self.machine.phase() != kind && self.now_s < max_s {
            self.step();
        }
    }

    pub fn done(&self) -> Option<TouchResult> {
        self.events.iter().find_map(|(_, e)| match e {
            Event::Done(r) => Some(*r),
            _ => None,
        })
    }

    pub fn trip(&self) -> Option<Trip> {
        self.events.iter().find_map(|(_, e)| match e {
            Event::Tripped(t) => Some(*t),
            _ => None,
        })
    }
}

/// Floor at z = 0.20; start off to the side below the safe height.
pub(super) const FLOOR_Z: f64 = 0.20;
pub(super) const SAFE_Z: f64 = 0.22;

pub(super) fn request() -> TouchRequest {
    TouchRequest {
        target: Point3::new(0.45, 0.02, SAFE_Z),
        normal: Vector3::z_axis(),
        orientation: UnitQuaternion::identity(),
        safe_height_m: SAFE_Z,
        lowest_face_m: FLOOR_Z,
        approach_until_m: f64::INFINITY,
        stay_in_contact: false,
    }
}

pub(super) fn floor_pair(params: TouchParams, seed: u64) -> Pair {
    let mut pair = Pair::new(params, Point3::new(0.42, 0.0, 0.21), seed);
    pair.plant.floor = Some((Vector3::z_axis(), FLOOR_Z));
    pair
}

fn contact_of(pair: &Pair) -> Contact {
    match pair.done() {
        Some(TouchResult::Contact(c)) => c,
        other => panic!("expected a contact, got {other:?} (trip {:?})", pair.trip()),
    }
}

#[test]
fn sim_touch_contact_within_half_mm_and_peak_below_threshold_plus_1n() {
    let mut pair = floor_pair(TouchParams::default(), 1);
    pair.start(request());
    pair.run(20.0);
    let c = contact_of(&pair);
    assert!((c.height_m - FLOOR_Z).abs() < 0.0005, "contact at {} m", c.height_m);
    assert!(pair.peak_normal_n <= 3.0 + 1.0, "peak {} N", pair.peak_normal_n);
    assert!(c.normal_force_n >= 3.0 && c.stop_emitted_s == c.detected_s);
    assert!(c.equilibrium.z < c.position.z, "the equilibrium presses below the contact");
    let bias = pair.machine.bias().expect("tared");
    assert!((bias - BIAS_N).norm() < 0.05, "bias {bias:?}");
    assert!((pair.plant.x.z - SAFE_Z).abs() < 0.002, "retracted to {}", pair.plant.x.z);
    assert!((pair.plant.x.xy() - request().target.xy()).norm() < 0.002);
    assert!(pair.trip().is_none());
}

#[test]
fn sim_touch_stop_setpoint_returned_by_the_crossing_sample() {
    let mut pair = floor_pair(TouchParams::default(), 2);
    pair.start(request());
    pair.run(20.0);
    let c = contact_of(&pair);
    let (at_s, _) = pair.events.iter().find(|(_, e)| matches!(e, Event::Contact(_))).expect("contact event");
    assert_eq!(*at_s, c.detected_s);
    assert_eq!(c.sample.stamp_s, c.detected_s, "no sample between crossing and stop");
}

#[test]
fn sim_touch_tilted_normal_contact_along_n() {
    let n = Unit::new_normalize(Vector3::new(0.0, 0.3, 1.0));
    let mut pair = Pair::new(TouchParams::default(), Point3::new(0.42, 0.0, 0.21), 3);
    pair.plant.floor = Some((n, FLOOR_Z));
    let target = Point3::new(0.45, 0.02, 0.0);
    pair.start(TouchRequest { target, normal: n, safe_height_m: SAFE_Z, lowest_face_m: FLOOR_Z, ..request() });
    pair.run(20.0);
    let c = contact_of(&pair);
    assert!((c.height_m - FLOOR_Z).abs() < 0.0005, "contact at {} m", c.height_m);
    let lateral = (c.position - target) - n.into_inner() * (c.position - target).dot(&n);
    assert!(lateral.norm() < 0.002, "contact {lateral:?} off the line through the target");
}

#[test]
fn sim_touch_force_spike_trips_and_backs_off() {
    let mut pair = floor_pair(TouchParams::default(), 4);
    pair.start(request());
    pair.run_until(PhaseKind::Descend, 10.0);
    let t = pair.now_s + 0.1;
    pair.plant.spike = Some((t, t + 0.05, Vector3::new(0.0, 0.0, 20.0)));
    pair.run(20.0);
    let Some(Trip::Force { measured_n, limit_n }) = pair.trip() else { panic!("no force trip: {:?}", pair.trip()) };
    assert!(measured_n > limit_n && limit_n == 15.0);
    let (trip_s, _) = pair.events.iter().find(|(_, e)| matches!(e, Event::Tripped(_))).copied().expect("trip");
    assert!(trip_s >= t && trip_s < t + 0.002, "tripped at {trip_s}");
    let hold = pair.setpoints.last().expect("hold");
    assert!(hold.position.z > pair.plant.x.z, "held at {:?} below the TCP {:?}", hold.position, pair.plant.x);
    assert_eq!(pair.machine.phase(), PhaseKind::Tripped);
    assert!(pair.done().is_none());
}

#[test]
fn sim_touch_wrench_stops_mid_descent_trips_stale_and_holds() {
    let mut pair = floor_pair(TouchParams { sensor_grace_s: 0.0, ..TouchParams::default() }, 5);
    pair.start(request());
    pair.run_until(PhaseKind::Descend, 10.0);
    for _ in 0..200 {
        pair.step();
    }
    pair.feed = Feed::Silent;
    let silent_s = pair.now_s;
    pair.run(20.0);
    let Some(Trip::Stale { what: Signal::Wrench, age_s }) = pair.trip() else { panic!("{:?}", pair.trip()) };
    assert!(age_s > 0.05 && age_s < 0.052, "age {age_s}");
    let (trip_s, _) = pair.events.iter().find(|(_, e)| matches!(e, Event::Tripped(_))).copied().expect("trip");
    assert!(trip_s - silent_s < 0.052);
    // The hold is the TCP pose measured just before the trip; the plant stays there.
    let hold = pair.setpoints.last().expect("hold").position;
    assert!((hold - pair.plant.x).norm() < 0.001, "hold {hold:?}, tcp {:?}", pair.plant.x);
    for _ in 0..500 {
        pair.step();
    }
    assert_eq!(pair.setpoints.last().map(|s| s.position), Some(hold), "hold kept");
}

/// With the default sensor_grace a gap in the wrench mid-descent pauses the touch: it holds
/// (no setpoint below the hold), resumes from the start when samples return (a new rise,
/// tare and descent) and ends with the contact; a gap past the grace trips as before.
#[test]
fn sim_touch_wrench_gap_mid_descent_pauses_then_resumes_or_trips_past_the_grace() {
    for (gap_s, resumes) in [(0.15, true), (0.9, false)] {
        let mut pair = floor_pair(TouchParams::default(), 9);
        pair.start(request());
        pair.run_until(PhaseKind::Descend, 10.0);
        for _ in 0..100 {
            pair.step();
        }
        pair.feed = Feed::Silent;
        let silent_s = pair.now_s;
        while pair.now_s < silent_s + gap_s {
            pair.step();
        }
        let paused_s =
            pair.events.iter().find(|(_, e)| matches!(e, Event::Paused(_))).map(|(t, _)| *t).expect("paused");
        assert!(paused_s - silent_s < 0.052, "paused {:.3} s after the last sample", paused_s - silent_s);
        let n = request().normal;
        let held: Vec<f64> = pair.setpoints.iter().map(|s| n.dot(&s.position.coords)).collect();
        let hold_m = n.dot(&pair.setpoints.last().expect("hold").position.coords);
        assert!(held.iter().rev().take(50).all(|&h| h >= hold_m - 1e-12), "held still");
        pair.feed = Feed::Normal;
        pair.run(30.0);
        if resumes {
            assert!(pair.events.iter().any(|(_, e)| matches!(e, Event::Resumed { .. })), "resumed");
            assert!(matches!(pair.done(), Some(TouchResult::Contact(_))), "{:?} {:?}", pair.done(), pair.trip());
        } else {
            assert!(matches!(pair.trip(), Some(Trip::Stale { what: Signal::Wrench, .. })), "{:?}", pair.trip());
        }
    }
}

#[test]
fn sim_touch_nan_wrench_trips_invalid() {
    let mut pair = floor_pair(TouchParams { sensor_grace_s: 0.0, ..TouchParams::default() }, 6);
    pair.start(request());
    pair.run_until(PhaseKind::Descend, 10.0);
    pair.feed = Feed::NaN;
    pair.step();
    assert_eq!(pair.trip(), Some(Trip::Invalid { what: Signal::Wrench }));
    let hold = pair.setpoints.last().expect("hold").position;
    assert!((hold - pair.plant.x).norm() < 0.001);
}

#[test]
fn sim_touch_no_floor_ends_no_contact_after_margin() {
    let mut pair = Pair::new(TouchParams::default(), Point3::new(0.42, 0.0, 0.21), 7);
    pair.start(request());
    let mut lowest_z = f64::INFINITY;
    while pair.machine.is_busy() && pair.now_s < 20.0 {
        pair.step();
        lowest_z = lowest_z.min(pair.plant.x.z);
    }
    assert_eq!(pair.done(), Some(TouchResult::NoContact));
    let bottom = FLOOR_Z - 0.01;
    assert!(lowest_z <= bottom && lowest_z > bottom - 0.003, "lowest {lowest_z}");
    assert!((pair.plant.x.z - SAFE_Z).abs() < 0.002);
}

#[test]
fn sim_touch_cancel_mid_descent_retracts_then_canceled() {
    let mut pair = floor_pair(TouchParams::default(), 8);
    pair.start(request());
    pair.run_until(PhaseKind::Descend, 10.0);
    for _ in 0..500 {
        pair.step();
    }
    let out = pair.machine.cancel(pair.now_s).expect("cancel while descending");
    let first = out.setpoint.expect("retract setpoint");
    assert!(first.stiffness[2] > 1000.0, "retract is stiff along n");
    pair.record(out);
    let from = pair.setpoints.len() - 1;
    pair.run(20.0);
    assert_eq!(pair.done(), Some(TouchResult::Canceled));
    assert!(pair.trip().is_none());
    let heights: Vec<f64> = pair.setpoints[from..].iter().map(|s| s.position.z).collect();
    assert!(heights.windows(2).all(|w| w[1] >= w[0]), "retract only rises");
    assert!((pair.plant.x.z - SAFE_Z).abs() < 0.002, "at {}", pair.plant.x.z);
}

#[test]
fn sim_touch_workspace_clamps_the_descent() {
    // The box floor at 0.192 is above the bottom (0.19): the descent is cut short, honestly.
    let mut params = TouchParams::default();
    params.workspace.min.z = 0.192;
    let mut pair = Pair::new(params.clone(), Point3::new(0.42, 0.0, 0.21), 9);
    pair.start(request());
    let mut lowest_z = f64::INFINITY;
    while pair.machine.is_busy() && pair.now_s < 20.0 {
        pair.step();
        lowest_z = lowest_z.min(pair.plant.x.z);
    }
    assert!(matches!(pair.trip(), Some(Trip::Blocked { .. })), "{:?}", pair.trip());
    // The descent is planned to the box floor (its timing from the motion as clamped), so
    // the limiter has nothing left to cut; the floor is where it ends.
    let ws = params.workspace;
    assert!(pair.setpoints.iter().all(|s| ws.contains(&s.position)));
    let lowest = pair.setpoints.iter().map(|s| s.position.z).fold(f64::INFINITY, f64::min);
    assert_eq!(lowest, 0.192);
    assert!(lowest_z > 0.1915, "lowest {lowest_z}");
}

/// A sensor whose sign is the opposite of `force_sign`: pressing reads as pulling. The
/// first descent stops once the force along the normal has gone the wrong way by the
/// threshold for SIGN_INVERTED_FOR_S, and backs off: the true peak stays within 2 N of the
/// threshold (4.7 N on this stiff floor), far below max_force.
#[test]
fn sim_touch_inverted_force_sign_stops_the_first_descent() {
    let params = TouchParams { force_sign: -TouchParams::DEFAULT.force_sign, ..TouchParams::default() };
    let threshold_n = params.force_threshold_n;
    let mut pair = floor_pair(params, 10);
    pair.start(request());
    pair.run(30.0);
    let Some(Trip::SignInverted { normal_force_n, force_sign }) = pair.trip() else { panic!("{:?}", pair.trip()) };
    assert!(normal_force_n <= -threshold_n && force_sign == 1.0, "{normal_force_n} {force_sign}");
    assert!(pair.peak_normal_n < threshold_n + 2.0, "the probe pressed {:.2} N before stopping", pair.peak_normal_n);
}

#[test]
fn sim_touch_is_deterministic() {
    let run = |seed| {
        let mut pair = floor_pair(TouchParams::default(), seed);
        pair.start(request());
        pair.run(20.0);
        (pair.events, pair.setpoints)
    };
    assert_eq!(run(11), run(11));
}
