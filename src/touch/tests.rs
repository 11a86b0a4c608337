//! Unit tests: parameters, limiter, profiles, illegal calls and transitions, against a
//! kinematic TCP (the pose is the last setpoint) and a linear floor.

use super::motion::{self, Compliance, Segment};
use super::*;

const FLOOR_Z: f64 = 0.20;
const FLOOR_N_PER_M: f64 = 1000.0;

fn request() -> TouchRequest {
    TouchRequest {
        target: Point3::new(0.45, 0.0, 0.22),
        normal: Vector3::z_axis(),
        orientation: UnitQuaternion::identity(),
        safe_height_m: 0.22,
        lowest_face_m: FLOOR_Z,
        approach_until_m: f64::INFINITY,
        stay_in_contact: false,
    }
}

/// A TCP that follows every setpoint exactly; the wrench is `bias` plus a linear floor.
struct Kin {
    m: TouchMachine,
    now_s: f64,
    tcp: Point3<f64>,
    bias: Vector3<f64>,
    /// Reported force = sign × true force.
    sensor_sign: f64,
    floor: bool,
    events: Vec<Event>,
    last: Option<Setpoint>,
    /// The arm stops following the setpoints.
    frozen: bool,
}

impl Kin {
    fn new(params: TouchParams) -> Self {
        let m = TouchMachine::new(params).expect("valid params");
        let tcp = Point3::new(0.42, 0.0, 0.21);
        Kin {
            m,
            now_s: 0.0,
            tcp,
            bias: Vector3::zeros(),
            sensor_sign: -1.0, // franka's: the force on the environment
            floor: true,
            events: vec![],
            last: None,
            frozen: false,
        }
    }

    fn record(&mut self, out: Output) {
        if let Some(sp) = out.setpoint {
            if !self.frozen {
                self.tcp = sp.position;
            }
            self.last = Some(sp);
        }
        self.events.extend(out.events);
    }

    fn pose(&self) -> PoseSample {
        PoseSample { stamp_s: self.now_s, position: self.tcp, orientation: UnitQuaternion::identity() }
    }

    fn wrench(&self) -> WrenchSample {
        let depth = if self.floor { (FLOOR_Z - self.tcp.z).max(0.0) } else { 0.0 };
        let force = (Vector3::z() * FLOOR_N_PER_M * depth) * self.sensor_sign + self.bias;
        WrenchSample { stamp_s: self.now_s, force, torque: Vector3::zeros() }
    }

    fn step(&mut self) {
        self.now_s += 0.001;
        let out = self.m.on_pose(self.pose(), self.now_s);
        self.record(out);
        let out = self.m.on_wrench(self.wrench(), self.now_s);
        self.record(out);
        let out = self.m.tick(self.now_s);
        self.record(out);
    }

    fn start(&mut self) -> Result<(), TouchError> {
        self.step();
        let out = self.m.start(request(), self.now_s)?;
        self.record(out);
        Ok(())
    }

    fn run_until(&mut self, kind: PhaseKind) {
        while self.m.phase() != kind && self.now_s < 30.0 {
            self.step();
        }
        assert_eq!(self.m.phase(), kind, "never reached");
    }

    fn run(&mut self) {
        while self.m.is_busy() && self.now_s < 30.0 {
            self.step();
        }
    }

    fn entered(&self) -> Vec<PhaseKind> {
        self.events.iter().filter_map(|e| if let Event::Entered(k) = e { Some(*k) } else { None }).collect()
    }

    fn outcome(&self) -> Option<Result<TouchResult, Trip>> {
        self.events.iter().find_map(|e| match e {
            Event::Done(r) => Some(Ok(*r)),
            Event::Tripped(t) => Some(Err(*t)),
            _ => None,
        })
    }
}

#[test]
fn touch_params_validation_refusals() {
    assert_eq!(TouchParams::default().validate(), Ok(()));
    type Edit = fn(&mut TouchParams);
    let cases: [(Edit, &str); 16] = [
        (|p| p.force_threshold_n = 0.0, "force_threshold"),
        (|p| p.force_threshold_n = f64::NAN, "force_threshold"),
        (|p| p.max_force_n = 2.0, "max_force"),
        (|p| p.approach_speed_mps = -0.01, "approach_speed"),
        (|p| p.travel_speed_mps = 3.0, "travel_speed"),
        (|p| p.normal_stiffness_n_per_m = 0.0, "normal_stiffness"),
        (|p| p.lateral_stiffness_n_per_m = f64::INFINITY, "lateral_stiffness"),
        (|p| p.rotational_stiffness_nm_per_rad = 1000.0, "rotational_stiffness"),
        (|p| p.damping_ratio = 0.0, "damping_ratio"),
        (|p| p.wrench_timeout_s = 0.0, "wrench_timeout"),
        (|p| p.no_contact_margin_m = -0.001, "no_contact_margin"),
        (|p| p.tare_s = 0.0, "tare"),
        (|p| p.tare_min_samples = 0, "tare_min_samples"),
        (|p| p.backoff_m = 0.5, "backoff"),
        (|p| p.workspace.min.x = 0.9, "workspace_min"),
        (|p| p.force_sign = 0.5, "force_sign"),
    ];
    for (edit, name) in cases {
        let mut p = TouchParams::default();
        edit(&mut p);
        let err = p.validate().expect_err(name);
        assert_eq!(err.name, name, "{err}");
        assert!(!err.reason.is_empty());
        assert!(TouchMachine::new(p).is_err(), "{name}: the machine refuses it too");
    }
}

#[test]
fn touch_workspace_clamp_table() {
    let ws = Workspace { min: Point3::new(0.0, -1.0, 0.1), max: Point3::new(1.0, 1.0, 0.5) };
    let cases = [
        (Point3::new(0.5, 0.0, 0.3), Point3::new(0.5, 0.0, 0.3), false),
        (Point3::new(-0.1, 0.0, 0.3), Point3::new(0.0, 0.0, 0.3), true),
        (Point3::new(0.5, 2.0, 0.05), Point3::new(0.5, 1.0, 0.1), true),
        (Point3::new(1.0, -1.0, 0.5), Point3::new(1.0, -1.0, 0.5), false),
    ];
    for (p, want, clamped) in cases {
        assert_eq!(ws.clamp(&p), (want, clamped), "{p:?}");
    }
    let params = TouchParams { workspace: ws, ..TouchParams::default() };
    let pose = Pose { position: Point3::new(2.0, 0.0, 0.0), orientation: UnitQuaternion::identity() };
    let sp = motion::setpoint(&params, &pose, &Vector3::z_axis(), Compliance::Stiff);
    assert!(sp.clamped && sp.position == Point3::new(1.0, 0.0, 0.1));
}

#[test]
fn touch_stiffness_projection_table() {
    let p = TouchParams::default();
    let d = Unit::new_normalize(Vector3::new(1.0, 0.0, 1.0));
    let p = TouchParams { normal_stiffness_n_per_m: 200.0, lateral_stiffness_n_per_m: 2000.0, ..p };
    let cases = [
        (Vector3::z_axis(), Compliance::Compliant, [2000.0, 2000.0, 200.0]),
        (Vector3::x_axis(), Compliance::Compliant, [200.0, 2000.0, 2000.0]),
        (Vector3::z_axis(), Compliance::Stiff, [2000.0, 2000.0, 2000.0]),
        (d, Compliance::Compliant, [1100.0, 2000.0, 1100.0]),
    ];
    let pose = Pose { position: Point3::new(0.5, 0.0, 0.3), orientation: UnitQuaternion::identity() };
    for (n, c, want) in cases {
        let sp = motion::setpoint(&p, &pose, &n, c);
        for (got, want) in sp.stiffness.iter().zip(want) {
            assert!((got - want).abs() < 1e-9, "{n:?} {c:?}: {:?}", sp.stiffness);
        }
        assert_eq!(&sp.stiffness[3..], &[50.0; 3]);
        assert_eq!(sp.damping_ratio, [1.0; 6]);
    }
}

#[test]
fn touch_segment_profile() {
    let at = |x: f64| Pose { position: Point3::new(x, 0.0, 0.0), orientation: UnitQuaternion::identity() };
    let seg = Segment::new(at(0.0), at(0.1), 1.0, 0.05, 0.5);
    assert!((seg.duration_s - 2.0).abs() < 1e-12);
    assert!((seg.at(2.0).position.x - 0.05).abs() < 1e-12);
    assert_eq!(seg.at(0.0).position.x, 0.0);
    assert_eq!(seg.at(5.0), at(0.1));
    // A rotation slower than the translation sets the duration.
    let turned = Pose { orientation: UnitQuaternion::from_euler_angles(0.0, 0.0, 1.0), ..at(0.0) };
    let seg = Segment::new(at(0.0), turned, 0.0, 0.05, 0.5);
    assert!((seg.duration_s - 2.0).abs() < 1e-9);
    assert!((seg.at(1.0).orientation.angle() - 0.5).abs() < 1e-9);
}

#[test]
fn touch_illegal_calls_table() {
    type Case = (&'static str, fn(&mut Kin) -> Result<Output, TouchError>, fn(&TouchError) -> bool);
    let cases: [Case; 9] = [
        ("cancel idle", |k| k.m.cancel(k.now_s), |e| *e == TouchError::NotBusy),
        ("start without pose", |k| k.m.start(request(), 0.0), |e| *e == TouchError::NoPose),
        (
            "start twice",
            |k| {
                k.start()?;
                k.m.start(request(), k.now_s)
            },
            |e| *e == TouchError::Busy(PhaseKind::Rise),
        ),
        (
            "stale pose",
            |k| {
                k.step();
                k.m.start(request(), k.now_s + 1.0)
            },
            |e| matches!(e, TouchError::StalePose { age_s } if *age_s > 0.9),
        ),
        (
            "outside workspace",
            |k| {
                k.step();
                k.m.start(TouchRequest { target: Point3::new(2.0, 0.0, 0.22), ..request() }, k.now_s)
            },
            |e| matches!(e, TouchError::OutsideWorkspace(_)),
        ),
        (
            "face above safe height",
            |k| {
                k.step();
                k.m.start(TouchRequest { lowest_face_m: 0.3, ..request() }, k.now_s)
            },
            |e| matches!(e, TouchError::InvalidRequest(_)),
        ),
        (
            "NaN target",
            |k| {
                k.step();
                k.m.start(TouchRequest { target: Point3::new(f64::NAN, 0.0, 0.22), ..request() }, k.now_s)
            },
            |e| matches!(e, TouchError::InvalidRequest(_)),
        ),
        (
            "NaN now",
            |k| {
                k.step();
                k.m.start(request(), f64::NAN)
            },
            |e| matches!(e, TouchError::InvalidTime(_)),
        ),
        (
            "reset while busy",
            |k| {
                k.start()?;
                k.m.reset().map(|_| Output::default())
            },
            |e| *e == TouchError::Busy(PhaseKind::Rise),
        ),
    ];
    for (name, call, check) in cases {
        let mut k = Kin::new(TouchParams::default());
        let err = call(&mut k).expect_err(name);
        assert!(check(&err), "{name}: {err}");
    }
}

#[test]
fn touch_phase_sequence_with_bias() {
    let mut k = Kin::new(TouchParams::default());
    k.bias = Vector3::new(0.0, 1.0, 5.0);
    k.start().expect("start");
    k.run();
    use PhaseKind::*;
    assert_eq!(k.entered(), [Rise, Travel, Tare, Descend, Release, Retract, Done]);
    let Some(Ok(TouchResult::Contact(c))) = k.outcome() else { panic!("{:?}", k.outcome()) };
    // Linear floor: 3 N at 3 mm deep, bias removed by the tare.
    assert!((c.height_m - (FLOOR_Z - 0.003)).abs() < 1e-4, "{}", c.height_m);
    assert!((k.m.bias().expect("tared") - k.bias).norm() < 1e-9);
    assert_eq!(k.m.start(request(), k.now_s).map(|_| ()), Ok(()), "a new touch may start after Done");
}

#[test]
fn touch_opposite_sensor_sign_with_force_sign() {
    let mut k = Kin::new(TouchParams { force_sign: 1.0, ..TouchParams::default() });
    k.sensor_sign = 1.0;
    k.start().expect("start");
    k.run();
    assert!(matches!(k.outcome(), Some(Ok(TouchResult::Contact(_)))), "{:?}", k.outcome());
}

#[test]
fn touch_cancel_in_every_busy_phase_table() {
    use PhaseKind::*;
    for phase in [Rise, Travel, Tare, Descend, Release, Retract] {
        let mut k = Kin::new(TouchParams { release_s: 1.0, ..TouchParams::default() });
        k.start().expect("start");
        k.run_until(phase);
        if phase == Descend {
            k.step();
        }
        let out = k.m.cancel(k.now_s).expect("cancel");
        assert!(out.events.contains(&Event::Entered(Retract)), "{phase:?}");
        k.record(out);
        k.run();
        assert_eq!(k.outcome(), Some(Ok(TouchResult::Canceled)), "{phase:?}");
        assert!((k.tcp.z - 0.22).abs() < 1e-9, "{phase:?}: at {}", k.tcp.z);
        assert_eq!(k.m.cancel(k.now_s).map(|_| ()), Err(TouchError::NotBusy));
    }
}

#[test]
fn touch_guard_trips_table() {
    type Case = (&'static str, PhaseKind, fn(&mut Kin), fn(&Trip) -> bool);
    let cases: [Case; 5] = [
        (
            "force in rise",
            PhaseKind::Rise,
            |k| k.bias = Vector3::new(20.0, 0.0, 0.0),
            |t| matches!(t, Trip::Force { measured_n, .. } if *measured_n > 19.0),
        ),
        ("NaN pose", PhaseKind::Travel, |k| k.tcp.y = f64::NAN, |t| *t == Trip::Invalid { what: Signal::Pose }),
        ("NaN clock", PhaseKind::Tare, |k| k.now_s = f64::NAN, |t| *t == Trip::Invalid { what: Signal::Clock }),
        (
            "infinite wrench",
            PhaseKind::Descend,
            |k| k.bias.z = f64::INFINITY,
            |t| *t == Trip::Invalid { what: Signal::Wrench },
        ),
        (
            "samples stop",
            PhaseKind::Descend,
            |k| k.now_s += 0.2,
            |t| matches!(t, Trip::Stale { what: Signal::Wrench, age_s } if *age_s > 0.05),
        ),
    ];
    for (name, phase, inject, check) in cases {
        let mut k = Kin::new(TouchParams { sensor_grace_s: 0.0, ..TouchParams::default() });
        k.start().expect("start");
        k.run_until(phase);
        let before = k.tcp;
        inject(&mut k);
        // Without samples (the clock alone moves on) only `tick` sees the fault.
        if name == "samples stop" || name == "NaN clock" {
            let out = k.m.tick(k.now_s);
            k.record(out);
        } else {
            k.step();
        }
        let Some(Err(trip)) = k.outcome() else { panic!("{name}: {:?}", k.outcome()) };
        assert!(check(&trip), "{name}: {trip:?}");
        assert_eq!(k.m.phase(), PhaseKind::Tripped);
        let hold = k.last.expect("hold").position;
        assert!((hold - before).norm() < 0.006, "{name}: hold {hold:?} from {before:?}");
        assert_eq!(k.m.start(request(), 0.0).map(|_| ()), Err(TouchError::Tripped(trip)), "{name}");
        assert_eq!(k.m.reset(), Ok(()));
        assert_eq!(k.m.phase(), PhaseKind::Idle);
    }
}

#[test]
fn touch_invalid_samples_dropped_while_idle() {
    let mut k = Kin::new(TouchParams::default());
    let bad = WrenchSample { stamp_s: 0.0, force: Vector3::new(f64::NAN, 0.0, 0.0), torque: Vector3::zeros() };
    assert_eq!(k.m.on_wrench(bad, 0.0), Output::default());
    assert_eq!(k.m.tick(0.0), Output::default());
    k.start().expect("a good pose after the bad wrench starts fine");
}

/// The arm stops following mid-retract (controller stopped, probe caught): the touch does not
/// report itself retracted; after arrival_timeout it trips RetractShort and the equilibrium
/// stays at the safe height.
#[test]
fn a_retract_the_arm_does_not_follow_trips_instead_of_reporting_done() {
    for cancel in [false, true] {
        let mut k = Kin::new(TouchParams::default());
        k.start().expect("start");
        k.run_until(PhaseKind::Descend);
        for _ in 0..200 {
            k.step(); // 5 mm down
        }
        assert!(k.tcp.z < 0.22 - 0.004);
        if cancel {
            let out = k.m.cancel(k.now_s).expect("cancel");
            k.record(out);
        } else {
            k.run_until(PhaseKind::Retract);
        }
        assert_eq!(k.m.phase(), PhaseKind::Retract);
        k.frozen = true;
        let stuck_z = k.tcp.z;
        let t0 = k.now_s;
        k.run();
        let Some(Err(Trip::RetractShort { height_m, short_m })) = k.outcome() else {
            panic!("cancel {cancel}: {:?}", k.outcome())
        };
        assert!((height_m - stuck_z).abs() < 1e-12 && (short_m - (0.22 - stuck_z)).abs() < 1e-12);
        assert!(k.now_s - t0 >= TouchParams::default().arrival_timeout_s, "tripped after {} s", k.now_s - t0);
        assert!((k.last.as_ref().unwrap().position.z - 0.22).abs() < 1e-9, "the equilibrium left the safe height");
    }
}

/// A pull along the normal shorter than SIGN_INVERTED_FOR_S mid-descent (a knock: −5 N, as
/// read with the configured sign, for 5 ms) is no inverted sign: the touch goes on to its
/// contact. One that lasts trips SignInverted.
#[test]
fn touch_a_short_pull_mid_descent_is_not_an_inverted_sign() {
    for (pull_s, trips) in [(0.005, false), (SIGN_INVERTED_FOR_S + 0.005, true)] {
        let mut k = Kin::new(TouchParams::default());
        k.start().expect("start");
        k.run_until(PhaseKind::Descend);
        // force_sign −1: a reading of +5 N is a pull of 5 N along n.
        k.bias = Vector3::z() * 5.0;
        let until = k.now_s + pull_s;
        while k.now_s < until {
            k.step();
        }
        k.bias = Vector3::zeros();
        k.run();
        let outcome = k.outcome();
        if trips {
            assert!(matches!(outcome, Some(Err(Trip::SignInverted { .. }))), "{pull_s} s: {outcome:?}");
        } else {
            assert!(matches!(outcome, Some(Ok(TouchResult::Contact(_)))), "{pull_s} s: {outcome:?}");
        }
    }
}

/// A descent aimed far below the workspace (a face a map put at −1000 m) ends at the
/// workspace floor, BLOCKED once the clamped motion's end plus arrival_timeout has passed:
/// its duration comes from the motion as clamped (from the target, it was 11 hours).
#[test]
fn a_descent_below_the_workspace_is_timed_by_the_clamped_motion() {
    let mut k = Kin::new(TouchParams::default());
    k.floor = false;
    k.step();
    let out = k.m.start(TouchRequest { lowest_face_m: -1000.0, ..request() }, k.now_s).expect("start");
    k.record(out);
    k.run();
    assert!(!k.m.is_busy(), "still {:?} after {} s", k.m.phase(), k.now_s);
    let floor = TouchParams::default().workspace.min.z;
    assert!(matches!(k.outcome(), Some(Err(Trip::Blocked { .. }))), "{:?}", k.outcome());
    let p = TouchParams::default();
    assert!(k.now_s < (0.21 - floor) / p.approach_speed_mps + p.arrival_timeout_s + 1.0, "at {} s", k.now_s);
    assert!(k.tcp.z >= floor - 1e-9, "below the workspace: {}", k.tcp.z);
}

/// A controller that takes stiffness by a call: each change is asked for once and the touch
/// holds until the answer and `settle_s` after it. The first touch asks three times (stiff
/// to rise, soft to descend, stiff to retract); a touch that keeps the controller's
/// stiffness from the one before asks twice. No descent runs before the soft stiffness was
/// acknowledged; the setpoints meanwhile keep the stiffness in force.
#[test]
fn an_acknowledged_stiffness_is_asked_before_each_descent_and_after() {
    let mode = StiffnessMode::Acknowledged { settle_s: 0.2, timeout_s: 1.0 };
    let params = TouchParams { stiffness_mode: mode, ..TouchParams::default() };
    let ack_after_s = 0.05;
    // Starts a touch on `k` and runs it, answering every request `ack_after_s` later; the
    // requests, with when they were made.
    let run = |k: &mut Kin| -> Vec<(f64, StiffnessRequest)> {
        let mut asked: Vec<(f64, StiffnessRequest)> = Vec::new();
        let mut outs = vec![k.m.start(request(), k.now_s).expect("start")];
        let mut pending: Option<f64> = None;
        loop {
            for out in outs.drain(..) {
                if let Some(r) = out.stiffness {
                    asked.push((k.now_s, r));
                    pending = Some(k.now_s);
                }
                if let (Some(sp), PhaseKind::Stiffen) = (&out.setpoint, k.m.phase()) {
                    let asked_for = asked.last().expect("asked").1;
                    assert_ne!(sp.stiffness, asked_for.stiffness, "the setpoint keeps the stiffness in force");
                }
                k.record(out);
            }
            if !k.m.is_busy() || k.now_s > 30.0 {
                return asked;
            }
            k.now_s += 0.001;
            let (p, w) = (k.pose(), k.wrench());
            outs = vec![k.m.on_pose(p, k.now_s), k.m.on_wrench(w, k.now_s), k.m.tick(k.now_s)];
            if pending.is_some_and(|t| k.now_s >= t + ack_after_s) {
                pending = None;
                outs.push(k.m.on_stiffness_ack(true, k.now_s));
            }
        }
    };
    let mut k = Kin::new(params.clone());
    k.step();
    let first = run(&mut k);
    assert!(matches!(k.outcome(), Some(Ok(TouchResult::Contact(_)))), "{:?}", k.outcome());
    let kinds: Vec<bool> = first.iter().map(|(_, r)| r.compliant).collect();
    assert_eq!(kinds, [false, true, false], "stiff to rise, soft to descend, stiff to retract");
    let p = TouchParams::default();
    assert_eq!(first[1].1.stiffness[2], p.normal_stiffness_n_per_m, "soft along n");
    assert_eq!(first[0].1.stiffness[2], p.lateral_stiffness_n_per_m, "stiff along n");
    // The descent comes after the wait for the soft stiffness.
    let entered = k.entered();
    let descend_at = entered.iter().position(|e| *e == PhaseKind::Descend).expect("descended");
    assert!(entered[..descend_at].contains(&PhaseKind::Stiffen));
    // A second touch with the stiffness kept asks twice.
    let mut next = TouchMachine::new(params).expect("params");
    next.on_pose(k.pose(), k.now_s);
    next.keep_stiffness_of(&k.m);
    k.m = next;
    k.events.clear();
    let second = run(&mut k);
    assert_eq!(second.iter().map(|(_, r)| r.compliant).collect::<Vec<_>>(), [true, false]);
    assert!(matches!(k.outcome(), Some(Ok(TouchResult::Contact(_)))), "{:?}", k.outcome());
}

/// No answer within the timeout, or a refusal: the touch trips holding where it is, and
/// never descends. An answer nobody waits for is ignored.
#[test]
fn an_unanswered_or_refused_stiffness_trips_before_the_descent() {
    let mode = StiffnessMode::Acknowledged { settle_s: 0.0, timeout_s: 0.5 };
    let params = TouchParams { stiffness_mode: mode, ..TouchParams::default() };
    let mut k = Kin::new(params.clone());
    k.step();
    let out = k.m.start(request(), k.now_s).expect("start");
    k.record(out);
    let before = k.tcp;
    k.run();
    let Some(Err(Trip::StiffnessTimeout { compliant: false, waited_s })) = k.outcome() else {
        panic!("{:?}", k.outcome())
    };
    assert!((0.5..0.51).contains(&waited_s), "{waited_s}");
    assert!((k.tcp - before).norm() < 1e-9, "it held");

    let mut k = Kin::new(params);
    k.step();
    let out = k.m.start(request(), k.now_s).expect("start");
    k.record(out);
    let out = k.m.on_stiffness_ack(false, k.now_s);
    k.record(out);
    assert_eq!(k.outcome(), Some(Err(Trip::StiffnessRefused { compliant: false })));
    assert!(!k.entered().contains(&PhaseKind::Descend));
    // After the trip an answer is ignored.
    let out = k.m.on_stiffness_ack(true, k.now_s);
    assert_eq!(out, Output::default());
}

/// Stiffness in the setpoints (the generic profile): nothing is asked, no phase waits.
#[test]
fn stiffness_in_the_setpoints_asks_nothing() {
    let mut k = Kin::new(TouchParams::default());
    k.step();
    let out = k.m.start(request(), k.now_s).expect("start");
    assert!(out.stiffness.is_none());
    k.record(out);
    k.run();
    assert!(!k.entered().contains(&PhaseKind::Stiffen));
    assert!(matches!(k.outcome(), Some(Ok(TouchResult::Contact(_)))), "{:?}", k.outcome());
}

mod slide;
