//! The simulated pair (STYLE.md): the node's logic (`Session`: the registration core and
//! the guarded touch) against the simulated arm's physics (`Plant`) on a fake clock, no DDS.
//! Checks what a user sees of a search: it succeeds inside the true hole on every bundled
//! map, contact forces stay under force_threshold + 1 N, and the motion is quick.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::path::Path;
use std::sync::Arc;
use touch_locator::kinematics::Fr3Model;
use touch_locator::map::Map;
use touch_locator::registration::{SearchParams, Setup, StrategyKind};
use touch_locator::rng::Rng;
use touch_locator::driver::gate::OutputGate;
use touch_locator::session::{GoalOutcome, GoalResult, GoalSpec, Session, SessionEvent};
use touch_locator::sim::node::{default_base_height_m, default_initial_guess};
use touch_locator::sim::plant::{Placement, Plant, PlantConfig};
use touch_locator::touch::{PoseSample, TouchParams, WrenchSample};

struct Run {
    result: GoalResult,
    /// Height along the normal of the last setpoint sent (through the node's rate limit).
    last_setpoint_m: f64,
    /// The height the session retracts to between touches.
    safe_m: f64,
    /// Height of the TCP (as measured) when the goal was canceled.
    tcp_at_cancel_m: Option<f64>,
    peak_contact_n: f64,
    sim_s: f64,
    true_hole: Point3<f64>,
    hole_radius_m: f64,
    normal: Vector3<f64>,
}

fn run(map_name: &str, strategy: StrategyKind, known: bool, seed: u64, touch: TouchParams) -> Run {
    run_with(map_name, strategy, known, seed, touch, None, false)
}

/// The pair, with the session's events routed through the node's `OutputGate` as the node
/// sends them; `cancel_at_s` cancels the goal at that sim time.
fn run_with(
    map_name: &str,
    strategy: StrategyKind,
    known: bool,
    seed: u64,
    touch: TouchParams,
    cancel_at_s: Option<f64>,
    controller_stops_at_cancel: bool,
) -> Run {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = Arc::new(Map::load(root.join("maps").join(format!("{map_name}.yaml"))).unwrap());
    let model = Fr3Model::load(root.join("config/fr3.urdf")).unwrap();
    let r0 = map.base_from_map.unwrap_or_else(nalgebra::Rotation3::identity);
    let z0 = default_base_height_m(&map, &model);
    let guess = default_initial_guess(&map, &model, z0);
    let mut rng = Rng::new(seed);
    let placement = Placement::draw(&map, r0, guess, z0, 0.0, &mut rng);
    let tcp0 = model.forward(&Fr3Model::ready_pose());
    let mut plant = Plant::new(map.clone(), placement, PlantConfig { seed, ..PlantConfig::default() }, tcp0).unwrap();
    plant.set_displacement_origin(guess);
    let truth = plant.truth();
    let tcp_rot = UnitQuaternion::from_rotation_matrix(&r0)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let spec = GoalSpec {
        map: map.clone(),
        setup: Setup { base_from_map: r0, initial_guess: guess, base_height_m: known.then_some(z0) },
        search: SearchParams { strategy, ..SearchParams::default() },
        touch,
        orientation: tcp_rot,
        clearance_m: 0.005,
        seed,
    };
    let pose = |p: &Plant, t: f64| {
        let tcp = p.tcp();
        PoseSample { stamp_s: t, position: tcp.translation.vector.into(), orientation: tcp.rotation }
    };
    let (mut session, events) = Session::start(spec, pose(&plant, 0.0), 0.0).unwrap();
    let mut gate = OutputGate::default();
    let mut events = gate.route(events, 0.0, false);
    let mut cancel_at_s = cancel_at_s;
    let mut last_setpoint_m = f64::NAN;
    let mut tcp_at_cancel_m = None;
    let n = r0 * Vector3::z();
    let safe_m = z0 + map.top_height_m() + 0.005;
    let dt = 0.001;
    let mut t = 0.0;
    let mut peak: f64 = 0.0;
    let mut phase_s: std::collections::BTreeMap<String, f64> = Default::default();
    loop {
        for ev in events.drain(..) {
            match ev {
                SessionEvent::Setpoint(_) if controller_stops_at_cancel && cancel_at_s.is_none() => {}
                SessionEvent::Setpoint(sp) => {
                    let iso = Isometry3::from_parts(Translation3::from(sp.position.coords), sp.orientation);
                    plant.set_equilibrium(iso, sp.stiffness).unwrap();
                    last_setpoint_m = n.dot(&sp.position.coords);
                }
                SessionEvent::Finished(result) => {
                    if std::env::var_os("PAIR_PHASES").is_some() {
                        eprintln!("{map_name} seed {seed} phase times: {phase_s:?}");
                    }
                    let hole_radius_m =
                        (map.goal_region().area_cells() as f64 * map.cell_area_m2() / std::f64::consts::PI).sqrt();
                    return Run {
                        result,
                        last_setpoint_m,
                        safe_m,
                        tcp_at_cancel_m,
                        peak_contact_n: peak,
                        sim_s: t,
                        true_hole: truth.hole_center,
                        hole_radius_m,
                        normal: n,
                    };
                }
                _ => {}
            }
        }
        assert!(t < 300.0, "{map_name} seed {seed}: no result after {t} s of sim time");
        plant.step(dt);
        t += dt;
        *phase_s.entry(format!("{:?}", session.touch_phase())).or_default() += dt;
        peak = peak.max(plant.contact_force_n().dot(&n));
        let w = plant.wrench().unwrap();
        let from_wrench = session.on_wrench(WrenchSample { stamp_s: t, force: w.force_n, torque: w.torque_nm }, t);
        events.extend(gate.route(from_wrench, t, true));
        events.extend(gate.route(session.on_pose(pose(&plant, t), t), t, false));
        events.extend(gate.route(session.tick(t), t, false));
        if cancel_at_s.is_some_and(|c| t >= c) {
            cancel_at_s = None;
            tcp_at_cancel_m = Some(n.dot(&plant.tcp().translation.vector));
            events.extend(gate.route(session.cancel(t), t, false));
        }
    }
}

fn inside(r: &Run) -> bool {
    let Some(h) = r.result.hole_position else { return false };
    let d = h - r.true_hole;
    (d - r.normal * r.normal.dot(&d)).norm() <= r.hole_radius_m
}

#[test]
fn searches_succeed_inside_the_true_hole_on_every_map_with_gentle_contacts() {
    let touch = TouchParams::default();
    let mut per_touch = Vec::new();
    for map in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
        for seed in 1..=3 {
            let r = run(map, StrategyKind::Informed, true, seed, touch.clone());
            assert_eq!(r.result.outcome, GoalOutcome::Succeeded, "{map} seed {seed}: {}", r.result.message);
            assert!(
                inside(&r),
                "{map} seed {seed}: hole_position {:?} not in the true hole {:?}",
                r.result.hole_position,
                r.true_hole
            );
            assert!(
                r.peak_contact_n <= touch.force_threshold_n + 1.0,
                "{map} seed {seed}: contact force peaked at {:.2} N",
                r.peak_contact_n
            );
            per_touch.push((map, r.sim_s / r.result.touches as f64));
            eprintln!(
                "{map} seed {seed}: {} touches, {:.2} s sim, {:.2} s/touch, peak {:.2} N",
                r.result.touches,
                r.sim_s,
                r.sim_s / r.result.touches as f64,
                r.peak_contact_n
            );
        }
    }
    // Simulated time (deterministic), not wall clock: the motion defaults keep a touch short.
    let audio: Vec<f64> = per_touch.iter().filter(|(m, _)| *m == "audio_socket").map(|(_, s)| *s).collect();
    let mean = audio.iter().sum::<f64>() / audio.len() as f64;
    eprintln!("audio_socket: {mean:.2} s of simulated time per touch");
    assert!(mean <= 1.0, "audio_socket: {mean:.2} s per touch at the default motion parameters");
}

#[test]
fn unknown_base_height_is_estimated_in_the_loop() {
    for map in ["audio_socket", "taskboard_probe"] {
        let r = run(map, StrategyKind::Informed, false, 4, TouchParams::default());
        assert_eq!(r.result.outcome, GoalOutcome::Succeeded, "{map}: {}", r.result.message);
        assert!(inside(&r), "{map}");
    }
}

/// Cancel at every 3 ms of the first touch (rise, travel, tare, quick approach, descent,
/// release, retract): CANCELED every time, and the last setpoint sent — the equilibrium the
/// controller is left holding — is at or above the safe height. Routed through the node's
/// rate limit: a retract shorter than one stream period once left the last sent setpoint
/// below the safe height (seen in CI as e2e t07).
#[test]
fn a_cancel_anywhere_in_a_touch_leaves_the_probe_at_the_safe_height() {
    let full = run("audio_socket", StrategyKind::Informed, true, 5, TouchParams::default());
    let first_touch_s = full.sim_s / full.result.touches as f64;
    let mut cancels = 0;
    let mut c = 0.002;
    while c < first_touch_s {
        let r = run_with("audio_socket", StrategyKind::Informed, true, 5, TouchParams::default(), Some(c), false);
        assert_eq!(r.result.outcome, GoalOutcome::Canceled, "cancel at {c:.3} s: {}", r.result.message);
        assert!(
            r.last_setpoint_m >= r.safe_m - 1e-9,
            "cancel at {c:.3} s: last setpoint at {:.5} m, below the safe height {:.5} m",
            r.last_setpoint_m,
            r.safe_m
        );
        cancels += 1;
        c += 0.003;
    }
    assert!(cancels > 100, "only {cancels} cancel times tried");
}

/// The controller stops taking setpoints at the cancel: where the probe was more than
/// arrival_tolerance below the safe height, the goal does not end CANCELED with "retracted";
/// it ends SENSOR_FAULT saying how far short the probe stayed. Cancels every 20 ms of a touch.
#[test]
fn a_retract_the_arm_does_not_follow_ends_in_a_sensor_fault_not_canceled() {
    let touch = TouchParams::default();
    let full = run("audio_socket", StrategyKind::Informed, true, 5, touch.clone());
    let (mut faults, mut c) = (0, 0.01);
    while c < full.sim_s / full.result.touches as f64 {
        let r = run_with("audio_socket", StrategyKind::Informed, true, 5, touch.clone(), Some(c), true);
        let short_m = r.safe_m - r.tcp_at_cancel_m.unwrap();
        if short_m > touch.arrival_tolerance_m + 1e-4 {
            assert_eq!(
                r.result.outcome,
                GoalOutcome::SensorFault,
                "cancel at {c:.2} s, {short_m:.4} m short: {}",
                r.result.message
            );
            assert!(r.result.message.contains("short of the safe height"), "{}", r.result.message);
            faults += 1;
        } else if short_m < touch.arrival_tolerance_m - 1e-4 {
            assert_eq!(
                r.result.outcome,
                GoalOutcome::Canceled,
                "cancel at {c:.2} s, {short_m:.4} m short: {}",
                r.result.message
            );
        }
        c += 0.02;
    }
    assert!(faults >= 5, "only {faults} cancels with the probe low");
}
