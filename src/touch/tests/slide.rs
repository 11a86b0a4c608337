//! Sliding in contact, against a rigid surface: the TCP goes where the equilibrium is, but
//! not into the floor (a step down at `hole_from_x`) nor past a wall at `wall_x`; the wrench is
//! the controller's spring force on the environment (franka's sign) from the stiffness sent.

use super::*;

const HOLE_DEPTH_M: f64 = 0.005;

struct Surface {
    m: TouchMachine,
    now_s: f64,
    tcp: Point3<f64>,
    eq: Point3<f64>,
    k: [f64; 3],
    hole_from_x: f64,
    wall_x: f64,
    /// Samples NaN while set (a broken sensor).
    nan_wrench: bool,
    events: Vec<Event>,
}

impl Surface {
    fn new() -> Self {
        let m = TouchMachine::new(TouchParams::default()).expect("valid params");
        let tcp = Point3::new(0.42, 0.0, 0.21);
        Surface {
            m,
            now_s: 0.0,
            tcp,
            eq: tcp,
            k: [2000.0; 3],
            hole_from_x: f64::INFINITY,
            wall_x: f64::INFINITY,
            nan_wrench: false,
            events: vec![],
        }
    }

    fn floor_z(&self, x: f64) -> f64 {
        if x >= self.hole_from_x {
            FLOOR_Z - HOLE_DEPTH_M
        } else {
            FLOOR_Z
        }
    }

    fn record(&mut self, out: Output) {
        if let Some(sp) = out.setpoint {
            self.eq = sp.position;
            self.k = [sp.stiffness[0], sp.stiffness[1], sp.stiffness[2]];
            let x = sp.position.x.min(self.wall_x);
            self.tcp = Point3::new(x, sp.position.y, sp.position.z.max(self.floor_z(x)));
        }
        self.events.extend(out.events);
    }

    fn wrench(&self) -> WrenchSample {
        let d = self.eq - self.tcp;
        let mut force = Vector3::new(self.k[0] * d.x, self.k[1] * d.y, self.k[2] * d.z);
        if self.nan_wrench {
            force.x = f64::NAN;
        }
        WrenchSample { stamp_s: self.now_s, force, torque: Vector3::zeros() }
    }

    fn step(&mut self) {
        self.now_s += 0.001;
        let pose = PoseSample { stamp_s: self.now_s, position: self.tcp, orientation: UnitQuaternion::identity() };
        let out = self.m.on_pose(pose, self.now_s);
        self.record(out);
        let out = self.m.on_wrench(self.wrench(), self.now_s);
        self.record(out);
        let out = self.m.tick(self.now_s);
        self.record(out);
    }

    /// A touch that stays in contact, run until the probe presses on the floor.
    fn pressing() -> Surface {
        let mut s = Surface::new();
        s.step();
        let out = s.m.start(TouchRequest { stay_in_contact: true, ..request() }, s.now_s).expect("start");
        s.record(out);
        s.run_until(PhaseKind::Pressing);
        s
    }

    fn slide_to(&mut self, dx: f64) {
        let to = Point3::new(self.tcp.x + dx, self.tcp.y, 0.3);
        let out = self.m.slide(SlideRequest { to, face_tolerance_m: 0.001 }, self.now_s).expect("slide");
        self.record(out);
        assert_eq!(self.m.phase(), PhaseKind::Slide);
    }

    fn run_until(&mut self, kind: PhaseKind) {
        let t0 = self.now_s;
        while self.m.phase() != kind && self.now_s < t0 + 10.0 {
            self.step();
        }
        assert_eq!(self.m.phase(), kind, "never reached; entered {:?}", self.entered());
    }

    fn run_idle(&mut self) {
        let t0 = self.now_s;
        while self.m.is_busy() && self.now_s < t0 + 10.0 {
            self.step();
        }
    }

    fn entered(&self) -> Vec<PhaseKind> {
        self.events.iter().filter_map(|e| if let Event::Entered(k) = e { Some(*k) } else { None }).collect()
    }

    fn results(&self) -> Vec<TouchResult> {
        self.events.iter().filter_map(|e| if let Event::Done(r) = e { Some(*r) } else { None }).collect()
    }

    fn trips(&self) -> Vec<Trip> {
        self.events.iter().filter_map(|e| if let Event::Tripped(t) = e { Some(*t) } else { None }).collect()
    }
}

#[test]
fn a_touch_that_stays_in_contact_presses_on_and_slides_to_its_end() {
    let mut s = Surface::pressing();
    assert!(!s.m.is_busy(), "pressing waits for the next move");
    let [first] = s.results()[..] else { panic!("{:?}", s.results()) };
    let TouchResult::Contact(c) = first else { panic!("{first:?}") };
    assert!((c.height_m - FLOOR_Z).abs() < 1e-9, "contact at the floor: {}", c.height_m);
    // Pressing: the equilibrium threshold / k_n below the floor, compliant along n.
    let p = TouchParams::default();
    assert!((s.eq.z - (FLOOR_Z - p.force_threshold_n / p.normal_stiffness_n_per_m)).abs() < 1e-9, "{}", s.eq.z);
    assert_eq!(s.k[2], p.normal_stiffness_n_per_m);
    let x0 = s.tcp.x;
    s.slide_to(0.002);
    let started = s.now_s;
    s.run_until(PhaseKind::Pressing);
    // 2 mm at slide_speed, the depth held all along.
    assert!((s.now_s - started - 0.002 / p.slide_speed_mps).abs() < 0.01, "{} s", s.now_s - started);
    assert!((s.tcp.x - x0 - 0.002).abs() < 1e-9 && (s.tcp.z - FLOOR_Z).abs() < 1e-9, "{:?}", s.tcp);
    let TouchResult::Contact(end) = s.results()[1] else { panic!("{:?}", s.results()) };
    assert!((end.position.x - x0 - 0.002).abs() < 1e-9 && (end.height_m - FLOOR_Z).abs() < 1e-9);
    assert!(s.trips().is_empty());
}

#[test]
fn a_drop_below_the_face_descends_onto_the_face_below_and_presses_there() {
    let mut s = Surface::pressing();
    s.hole_from_x = s.tcp.x + 0.001;
    s.slide_to(0.003);
    s.run_until(PhaseKind::Pressing);
    let entered = s.entered();
    let slide = entered.iter().rposition(|k| *k == PhaseKind::Slide).unwrap();
    assert_eq!(entered[slide + 1], PhaseKind::Descend, "{entered:?}");
    let TouchResult::Contact(c) = s.results()[1] else { panic!("{:?}", s.results()) };
    assert!((c.height_m - (FLOOR_Z - HOLE_DEPTH_M)).abs() < 1e-9, "contact in the hole at {}", c.height_m);
    assert!(c.position.x >= s.hole_from_x && c.position.x < s.hole_from_x + 0.0005, "dropped at {}", c.position.x);
}

#[test]
fn a_wall_met_sideways_lifts_the_probe_with_the_peak_lateral_force() {
    let mut s = Surface::pressing();
    s.wall_x = s.tcp.x + 0.001;
    let safe_m = request().safe_height_m;
    s.slide_to(0.005);
    s.run_idle();
    let [_, TouchResult::SlideStopped(SlideStop::Lateral { peak_n, limit_n, at })] = s.results()[..] else {
        panic!("{:?}", s.results())
    };
    assert_eq!(limit_n, TouchParams::default().slide_lateral_limit_n);
    assert!(peak_n > limit_n && peak_n < limit_n + 0.1, "peak {peak_n} N");
    assert!((at.x - s.wall_x).abs() < 1e-9);
    assert!(s.trips().is_empty(), "no force limit: {:?}", s.trips());
    assert!((s.tcp.z - safe_m).abs() < 1e-6, "lifted to the safe height: {}", s.tcp.z);
    assert_eq!(s.m.phase(), PhaseKind::Done);
}

#[test]
fn a_normal_force_out_of_its_band_lifts_the_probe() {
    let mut s = Surface::pressing();
    s.slide_to(0.004);
    // The floor gives way under the probe while the TCP holds its height (a soft surface):
    // the spring's pull no longer presses on anything for slide_band_timeout.
    s.k[2] = 0.0;
    let mut steps = 0;
    while s.m.phase() == PhaseKind::Slide && steps < 1000 {
        s.now_s += 0.001;
        let pose = PoseSample { stamp_s: s.now_s, position: s.tcp, orientation: UnitQuaternion::identity() };
        let w = WrenchSample { stamp_s: s.now_s, force: Vector3::zeros(), torque: Vector3::zeros() };
        let out = s.m.on_pose(pose, s.now_s);
        s.events.extend(out.events);
        let out = s.m.on_wrench(w, s.now_s);
        s.events.extend(out.events);
        let out = s.m.tick(s.now_s);
        s.events.extend(out.events);
        steps += 1;
    }
    let band_ms = TouchParams::default().slide_band_timeout_s * 1e3;
    assert!((steps as f64 - band_ms).abs() <= 2.0, "left the slide after {steps} ms");
    s.run_idle();
    assert!(matches!(s.results()[1], TouchResult::SlideStopped(SlideStop::ForceBand { .. })), "{:?}", s.results());
}

#[test]
fn a_fault_mid_slide_holds_then_lifts_once_it_clears() {
    let mut s = Surface::pressing();
    s.slide_to(0.004);
    for _ in 0..100 {
        s.step();
    }
    s.nan_wrench = true;
    s.step();
    assert_eq!(s.m.phase(), PhaseKind::Paused);
    let held = s.eq;
    for _ in 0..100 {
        s.step();
    }
    assert_eq!(s.eq, held, "the arm holds while paused");
    s.nan_wrench = false;
    s.run_idle();
    assert!(s.events.iter().any(|e| matches!(e, Event::Resumed { .. })));
    assert_eq!(s.results()[1], TouchResult::SlideStopped(SlideStop::SensorPause), "{:?}", s.results());
    assert!((s.tcp.z - request().safe_height_m).abs() < 1e-6);
}

#[test]
fn a_cancel_while_pressing_or_sliding_retracts() {
    for sliding in [false, true] {
        let mut s = Surface::pressing();
        if sliding {
            s.slide_to(0.004);
            s.step();
        }
        let out = s.m.cancel(s.now_s).expect("cancel from the surface");
        s.record(out);
        s.run_idle();
        assert_eq!(s.results().last(), Some(&TouchResult::Canceled), "sliding {sliding}");
        assert!((s.tcp.z - request().safe_height_m).abs() < 1e-6);
    }
}

#[test]
fn a_slide_starts_only_on_the_surface_and_with_a_sane_request() {
    let mut s = Surface::new();
    s.step();
    let req = SlideRequest { to: Point3::new(0.45, 0.0, 0.2), face_tolerance_m: 0.001 };
    assert_eq!(s.m.slide(req, s.now_s), Err(TouchError::NotPressing(PhaseKind::Idle)));
    let mut s = Surface::pressing();
    let bad = [
        SlideRequest { to: Point3::new(f64::NAN, 0.0, 0.2), ..req },
        SlideRequest { face_tolerance_m: 0.0, ..req },
        SlideRequest { face_tolerance_m: f64::INFINITY, ..req },
    ];
    for r in bad {
        assert!(matches!(s.m.slide(r, s.now_s), Err(TouchError::InvalidRequest(_))), "{r:?}");
    }
    let outside = SlideRequest { to: Point3::new(5.0, 0.0, 0.2), ..req };
    assert!(matches!(s.m.slide(outside, s.now_s), Err(TouchError::OutsideWorkspace(_))));
    assert_eq!(s.m.phase(), PhaseKind::Pressing, "a refused slide leaves the probe pressing");
    // A touch that does not stay ends off the surface: no slide from there.
    let mut k = Surface::new();
    k.step();
    let out = k.m.start(request(), k.now_s).expect("start");
    k.record(out);
    k.run_idle();
    assert_eq!(k.m.slide(req, k.now_s), Err(TouchError::NotPressing(PhaseKind::Done)));
}

#[test]
fn a_fault_during_the_retract_of_a_cancel_after_a_slide_still_ends_canceled() {
    let mut s = Surface::pressing();
    s.slide_to(0.004);
    for _ in 0..50 {
        s.step();
    }
    let out = s.m.cancel(s.now_s).expect("cancel mid-slide");
    s.record(out);
    s.run_until(PhaseKind::Retract);
    s.step();
    s.nan_wrench = true;
    s.step();
    assert_eq!(s.m.phase(), PhaseKind::Paused);
    s.nan_wrench = false;
    s.run_idle();
    assert_eq!(s.results().last(), Some(&TouchResult::Canceled), "{:?}", s.results());
}

#[test]
fn the_guards_watch_a_probe_pressing_on_the_surface() {
    // The force limit: backed off, tripped.
    let mut s = Surface::pressing();
    s.eq.z -= 0.01;
    s.k[2] = 2000.0;
    let out = s.m.on_wrench(s.wrench(), s.now_s);
    s.record(out);
    assert!(matches!(s.trips()[..], [Trip::Force { .. }]), "{:?}", s.trips());
    // A NaN sample before the first slide: the touch's contact stands, the probe lifts.
    let mut s = Surface::pressing();
    s.nan_wrench = true;
    s.step();
    assert_eq!(s.m.phase(), PhaseKind::Paused);
    s.nan_wrench = false;
    s.run_idle();
    let [TouchResult::Contact(_), TouchResult::Contact(c)] = s.results()[..] else { panic!("{:?}", s.results()) };
    assert!((c.height_m - FLOOR_Z).abs() < 1e-9);
    assert!((s.tcp.z - request().safe_height_m).abs() < 1e-6);
}
