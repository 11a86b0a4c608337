//! The simulated pair (STYLE.md): the node's own driver against the simulated arm (plant
//! physics, IK joint states, faults) on a fake clock, no DDS (`touch_locator::sim::pair`).
//! Checks what a user sees of a search: it succeeds inside the true hole on every bundled
//! map, contact forces stay under force_threshold + 1 N, the motion is quick, cancels leave
//! the probe at the safe height, and a goal's own fields hold against a live retune.

use nalgebra::{Point3, Vector3};
use std::time::Duration;
use touch_locator::driver::Input;
use touch_locator::map::Map;
use touch_locator::msgs::{LocateHoleGoal, LocateHoleResult, Outcome};
use touch_locator::params::NodeParams;
use touch_locator::sim::node::{base_from_map, sim_goal, SimOptions};
use touch_locator::sim::pair::Pair;
use touch_locator::touch::TouchParams;

mod common;
use common::{map_path, params};

/// A pair on `map` with the sim's seed, and the sim's default goal for it.
fn pair(map: &str, seed: u64, known: bool, params: NodeParams) -> (Pair, LocateHoleGoal, Map) {
    let sim = SimOptions { seed, ..SimOptions::for_map(map_path(map)).unwrap() };
    let loaded = Map::load(map_path(map)).unwrap();
    let (goal, _) = sim_goal(&loaded, map, known).unwrap();
    (Pair::new(&sim, params).unwrap(), goal, loaded)
}

/// Whether the result's hole position lies within the goal region's equivalent radius of the
/// sim's true hole centre, in the map plane.
fn in_true_hole(p: &Pair, m: &Map, r: &LocateHoleResult) -> bool {
    let n = base_from_map(m) * Vector3::z();
    let h = Point3::new(r.hole_position.x, r.hole_position.y, r.hole_position.z);
    let d = h - p.arm.plant().truth().hole_center;
    let radius = (m.goal_region().area_cells() as f64 * m.cell_area_m2() / std::f64::consts::PI).sqrt();
    (d - n * n.dot(&d)).norm() <= radius
}

struct Run {
    result: LocateHoleResult,
    /// Height along the normal of the last setpoint sent.
    last_setpoint_m: f64,
    /// The height the node retracts to between touches.
    safe_m: f64,
    /// Height of the TCP (true) when the goal was canceled.
    tcp_at_cancel_m: Option<f64>,
    peak_contact_n: f64,
    sim_s: f64,
    inside_true_hole: bool,
}

/// Runs a goal; `cancel_at_s` cancels it then, and `controller_stops_at_cancel` makes the
/// controller ignore every setpoint from the cancel on.
fn run(map: &str, strategy: &str, known: bool, seed: u64, cancel_at_s: Option<f64>, stops: bool) -> Run {
    let (mut p, mut goal, m) = pair(map, seed, known, params());
    goal.strategy = strategy.into();
    let n = base_from_map(&m) * Vector3::z();
    let z0 = p.arm.plant().truth().placement.base_height_m();
    let safe_m = z0 + m.top_height_m() + 0.005;
    p.step();
    p.send(Input::Goal { goal, id: "pair".into() });
    let (mut peak, mut tcp_at_cancel_m, mut cancel_at_s) = (0.0f64, None, cancel_at_s);
    while p.result.is_none() {
        assert!(p.now < Duration::from_secs(300), "{map} seed {seed}: no result after 300 s of sim time");
        p.step();
        peak = peak.max(p.arm.plant().contact_force_n().dot(&n));
        if cancel_at_s.is_some_and(|c| p.now.as_secs_f64() >= c) && p.result.is_none() {
            cancel_at_s = None;
            tcp_at_cancel_m = Some(n.dot(&p.arm.plant().true_tcp().translation.vector));
            p.controller_follows = !stops;
            p.send(Input::Cancel);
        }
    }
    let last = p.outputs.iter().rev().find_map(|(_, o)| match o {
        touch_locator::driver::Output::Setpoint { pose, .. } => Some(pose.pose.position),
        _ => None,
    });
    let last_setpoint_m = last.map_or(f64::NAN, |q| n.dot(&Vector3::new(q.x, q.y, q.z)));
    let result = p.result.clone().unwrap();
    let inside_true_hole = result.outcome == Outcome::Succeeded.code() && in_true_hole(&p, &m, &result);
    Run {
        result,
        last_setpoint_m,
        safe_m,
        tcp_at_cancel_m,
        peak_contact_n: peak,
        sim_s: p.now.as_secs_f64(),
        inside_true_hole,
    }
}

#[test]
fn searches_succeed_inside_the_true_hole_on_every_map_with_gentle_contacts() {
    let touch = TouchParams::default();
    let mut audio = Vec::new();
    for map in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
        for seed in 1..=3 {
            let r = run(map, "informed", true, seed, None, false);
            assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{map} seed {seed}: {}", r.result.message);
            assert!(
                r.inside_true_hole,
                "{map} seed {seed}: hole_position {:?} not in the true hole",
                r.result.hole_position
            );
            assert!(
                r.peak_contact_n <= touch.force_threshold_n + 1.0,
                "{map} seed {seed}: contact force peaked at {:.2} N",
                r.peak_contact_n
            );
            let per_touch = r.sim_s / f64::from(r.result.touches);
            eprintln!(
                "{map} seed {seed}: {} touches, {:.2} s sim, {per_touch:.2} s/touch, peak {:.2} N",
                r.result.touches, r.sim_s, r.peak_contact_n
            );
            if map == "audio_socket" {
                audio.push(per_touch);
            }
        }
    }
    // Simulated time (deterministic), not wall clock: the motion defaults keep a touch short.
    let mean = audio.iter().sum::<f64>() / audio.len() as f64;
    assert!(mean <= 1.0, "audio_socket: {mean:.2} s per touch at the default motion parameters");
}

/// A goal may ask for `robust` by name: the driver runs it like any touching strategy and
/// it ends in the true hole.
#[test]
fn a_robust_goal_succeeds_inside_the_true_hole() {
    for map in ["audio_socket", "taskboard_connector"] {
        for seed in 1..=2 {
            let r = run(map, "robust", true, seed, None, false);
            assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{map} seed {seed}: {}", r.result.message);
            assert!(r.inside_true_hole, "{map} seed {seed}: {:?} not in the true hole", r.result.hole_position);
        }
    }
}

#[test]
fn unknown_base_height_is_estimated_in_the_loop() {
    for map in ["audio_socket", "taskboard_probe"] {
        let r = run(map, "informed", false, 4, None, false);
        assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{map}: {}", r.result.message);
        assert!(r.inside_true_hole, "{map}");
    }
}

/// Cancel at every 3 ms of the first touch (rise, travel, tare, quick approach, descent,
/// release, retract): CANCELED every time, and the last setpoint sent — the equilibrium the
/// controller is left holding — is at or above the safe height (the rate gate once held back
/// the last setpoint of a retract shorter than one stream period: CI's e2e t07).
#[test]
fn a_cancel_anywhere_in_a_touch_leaves_the_probe_at_the_safe_height() {
    let full = run("audio_socket", "informed", true, 5, None, false);
    let first_touch_s = full.sim_s / f64::from(full.result.touches);
    let (mut cancels, mut c) = (0, 0.003);
    while c < first_touch_s {
        let r = run("audio_socket", "informed", true, 5, Some(c), false);
        assert_eq!(r.result.outcome, Outcome::Canceled.code(), "cancel at {c:.3} s: {}", r.result.message);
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
    let tol = TouchParams::default().arrival_tolerance_m;
    let full = run("audio_socket", "informed", true, 5, None, false);
    let (mut faults, mut c) = (0, 0.01);
    while c < full.sim_s / f64::from(full.result.touches) {
        let r = run("audio_socket", "informed", true, 5, Some(c), true);
        let short_m = r.safe_m - r.tcp_at_cancel_m.unwrap();
        let code = r.result.outcome;
        if short_m > tol + 1e-4 {
            assert_eq!(
                code,
                Outcome::SensorFault.code(),
                "cancel at {c:.2} s, {short_m:.4} m short: {}",
                r.result.message
            );
            assert!(r.result.message.contains("short of the safe height"), "{}", r.result.message);
            faults += 1;
        } else if short_m < tol - 1e-4 {
            assert_eq!(
                code,
                Outcome::Canceled.code(),
                "cancel at {c:.2} s, {short_m:.4} m short: {}",
                r.result.message
            );
        }
        c += 0.02;
    }
    assert!(faults >= 5, "only {faults} cancels with the probe low");
}

/// The retune rule: a live parameter change applies from the next touch, but a goal's own
/// `max_touches` and `strategy` hold for that goal (the node used to overwrite the budget
/// with the parameter every tick: a goal of 2 touches ran 9).
#[test]
fn a_goals_own_budget_and_strategy_hold_against_a_live_retune() {
    let (mut p, mut goal, _) = pair("audio_socket", 1, true, params());
    goal.max_touches = 2;
    goal.strategy = "paper".into();
    p.step();
    p.send(Input::Goal { goal, id: "budget".into() });
    p.run_for(0.2);
    let retuned = NodeParams { max_touches: 60, strategy: "informed".parse().unwrap(), sigma_d: 0.3, ..params() };
    p.send(Input::Params(retuned.clone()));
    let r = p.run_until_result(300.0).expect("a result");
    assert_eq!(r.outcome, Outcome::NotFound.code(), "{}", r.message);
    assert_eq!(r.touches, 2, "{}", r.message);
    assert_eq!(p.touches(), 2);
    assert_eq!(p.driver.params(), &retuned, "the node's parameters did change");
    // Without a goal budget the parameter's is used (and a retune to 3 applies mid-goal).
    let (mut p, goal, _) = pair("audio_socket", 1, true, params());
    p.step();
    p.send(Input::Goal { goal, id: "param budget".into() });
    p.send(Input::Params(NodeParams { max_touches: 3, ..params() }));
    let r = p.run_until_result(300.0).expect("a result");
    assert!(r.touches <= 3, "{} touches: {}", r.touches, r.message);
}

/// Heights along n of the setpoints sent in `[from, to)`.
fn setpoint_heights(p: &Pair, n: &Vector3<f64>, from: Duration, to: Duration) -> Vec<f64> {
    p.outputs
        .iter()
        .filter(|(t, _)| *t >= from && *t < to)
        .filter_map(|(_, o)| match o {
            touch_locator::driver::Output::Setpoint { pose, .. } => {
                let q = pose.pose.position;
                Some(n.dot(&Vector3::new(q.x, q.y, q.z)))
            }
            _ => None,
        })
        .collect()
}

/// A gap of `gap_ms` in the wrench (or, `joints`, the joint states) from the moment `when`
/// holds during touch 2 or later; the run's result, the TCP height when the gap opened and
/// the lowest setpoint during it (heights along n).
fn run_with_gap(
    when: touch_locator::touch::PhaseKind,
    gap_ms: u64,
    joints: bool,
    params: NodeParams,
) -> (LocateHoleResult, f64, f64, bool, Pair) {
    let (mut p, goal, m) = pair("audio_socket", 1, true, params);
    let n = base_from_map(&m) * Vector3::z();
    p.step();
    p.send(Input::Goal { goal, id: "gap".into() });
    assert!(p.run_until(60.0, |p| p.touches() >= 1 && p.touch_phase() == Some(when)), "never reached {when:?}");
    p.run_for(0.02); // into the phase
    let start = p.now;
    let window = Some((start, start + Duration::from_millis(gap_ms)));
    if joints {
        p.joint_gap = window;
    } else {
        p.wrench_gap = window;
    }
    let tcp_at_gap_m = n.dot(&p.arm.plant().true_tcp().translation.vector);
    p.run_for(gap_ms as f64 / 1000.0);
    // From the pause on (a stale input is noticed wrench_timeout after its last sample), the
    // arm holds: the lowest setpoint until the gap closes, against the first (the hold).
    let paused_at = p.outputs.iter().find_map(|(t, o)| {
        let paused = matches!(o, touch_locator::driver::Output::Notice(touch_locator::driver::Notice::Paused { .. }));
        (*t >= start && paused).then_some(*t)
    });
    let lowest = match paused_at {
        Some(at) => {
            let held = setpoint_heights(&p, &n, at, p.now);
            let hold_m = held.first().copied().unwrap_or(f64::NAN);
            held.into_iter().fold(f64::INFINITY, f64::min) - hold_m + tcp_at_gap_m
        }
        None => f64::NAN, // no pause: the goal ended at the fault
    };
    let result = p.run_until_result(300.0).expect("a result");
    let truth = p.arm.plant().truth();
    let h = Point3::new(result.hole_position.x, result.hole_position.y, result.hole_position.z);
    let d = h - truth.hole_center;
    let radius = (m.goal_region().area_cells() as f64 * m.cell_area_m2() / std::f64::consts::PI).sqrt();
    let inside = (d - n * n.dot(&d)).norm() <= radius;
    (result, tcp_at_gap_m, lowest, inside, p)
}

/// Transient faults are ridden through: a 150 ms wrench gap mid-travel and mid-descent and a
/// 200 ms joint-state gap mid-descent each end SUCCEEDED in the true hole; while the inputs
/// are missing no setpoint goes below where the probe was (it holds); the feedback and the
/// result count the pause.
#[test]
fn a_short_input_gap_is_ridden_through_and_the_search_succeeds() {
    use touch_locator::touch::PhaseKind::{Descend, Travel};
    for (when, gap_ms, joints) in [(Travel, 150, false), (Descend, 150, false), (Descend, 200, true)] {
        let what = format!("{gap_ms} ms {} gap in {when:?}", if joints { "joint-state" } else { "wrench" });
        let (r, tcp_m, lowest_m, inside, p) = run_with_gap(when, gap_ms, joints, params());
        assert_eq!(r.outcome, Outcome::Succeeded.code(), "{what}: {}", r.message);
        assert!(inside, "{what}: not in the true hole");
        assert!(lowest_m >= tcp_m - 1e-9, "{what}: a setpoint {:.3} mm below the hold", (tcp_m - lowest_m) * 1e3);
        assert!(r.message.contains("1 sensor pauses ridden through"), "{what}: {}", r.message);
        let most = p
            .outputs
            .iter()
            .filter_map(|(_, o)| match o {
                touch_locator::driver::Output::Feedback(f) => Some(f.sensor_pauses),
                _ => None,
            })
            .max();
        assert_eq!(most, Some(1), "{what}: feedback counts the pause");
    }
}

/// A gap that outlasts `sensor_grace` ends the goal SENSOR_FAULT, the probe held within 2 mm
/// of where it was when the samples stopped; with sensor_grace 0 the first stale sample does.
#[test]
fn a_gap_past_the_grace_ends_sensor_fault_with_the_probe_held() {
    use touch_locator::touch::PhaseKind::Descend;
    let (r, tcp_m, _, _, p) = run_with_gap(Descend, 5_000, false, params());
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(r.message.contains("sensor_grace") && r.message.contains("stale"), "{}", r.message);
    let m = Map::load(map_path("audio_socket")).unwrap();
    let n = base_from_map(&m) * Vector3::z();
    let now_m = n.dot(&p.arm.plant().true_tcp().translation.vector);
    assert!(tcp_m - now_m <= 0.002, "descended {:.2} mm after the last fresh sample", (tcp_m - now_m) * 1e3);
    assert!(r.elapsed_s > 0.0);
    let (r, _, _, _, _) = run_with_gap(Descend, 5_000, false, NodeParams { sensor_grace_s: 0.0, ..params() });
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(!r.message.contains("sensor_grace"), "no grace, no pause: {}", r.message);
}

/// More pauses than `max_sensor_pauses` in one goal end it SENSOR_FAULT.
#[test]
fn more_pauses_than_allowed_end_the_goal() {
    use touch_locator::touch::PhaseKind::Travel;
    let (r, ..) = run_with_gap(Travel, 150, false, NodeParams { max_sensor_pauses: 0, ..params() });
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(r.message.contains("max_sensor_pauses (0)"), "{}", r.message);
}

/// franka's `/joint_states` merge: 30 Hz, and one sample in 15 lost on the way. On default
/// parameters the search succeeds in the true hole: a lost sample pauses the touch and the
/// next one resumes it, and a contact whose crossing pose is older than 10 ms is measured
/// from the first pose after the stop, so the contact heights are right.
#[test]
fn joint_states_at_30_hz_losing_one_in_15_still_find_the_hole() {
    for seed in [1, 2] {
        let (mut p, goal, m) = pair("audio_socket", seed, true, params());
        p.joint_state_every = 33;
        p.lose_every_nth_joint_state = 15;
        p.run_for(0.1);
        p.send(Input::Goal { goal, id: "30 Hz".into() });
        let r = p.run_until_result(600.0).expect("a result");
        assert_eq!(r.outcome, Outcome::Succeeded.code(), "seed {seed}: {}", r.message);
        assert!(in_true_hole(&p, &m, &r), "seed {seed}: not in the true hole");
        eprintln!("seed {seed}: {} touches, {:.1} s: {}", r.touches, p.now.as_secs_f64(), r.message);
    }
}

/// A wrench whose sign is the opposite of `force_sign` (franka's convention with the sign
/// left at the other one): the first descent ends SENSOR_FAULT saying the sign looks
/// inverted, no touch counted, and the probe never pressed harder than the threshold + 1 N.
#[test]
fn an_inverted_wrench_sign_ends_the_first_descent_with_a_message() {
    let defaults = params();
    let threshold_n = defaults.force_threshold_n;
    let flipped = NodeParams { force_sign: -defaults.force_sign, ..defaults };
    let (mut p, goal, m) = pair("audio_socket", 3, true, flipped);
    let n = base_from_map(&m) * Vector3::z();
    p.run_for(0.1);
    p.send(Input::Goal { goal, id: "inverted".into() });
    let mut peak = 0.0f64;
    while p.result.is_none() && p.now < Duration::from_secs(60) {
        p.step();
        peak = peak.max(p.arm.plant().contact_force_n().dot(&n));
    }
    let r = p.result.clone().expect("a result within 60 s");
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(r.message.contains("inverted") && r.message.contains("force_sign"), "{}", r.message);
    assert_eq!(r.touches, 0);
    assert!(peak < threshold_n + 1.0, "pressed {peak:.2} N");
    eprintln!("peak {peak:.2} N: {}", r.message);
}

/// The pose from franka's `current_pose` (PoseStamped) instead of the joint states: the
/// search succeeds in the true hole, the same as with forward kinematics; a current pose
/// whose orientation is not a unit quaternion gives no pose (the goal waits for one, then
/// ends SENSOR_FAULT naming the topic and why).
#[test]
fn the_pose_can_come_from_current_pose() {
    let with_current = NodeParams { pose_source: "current_pose".into(), ..params() };
    let (mut p, goal, m) = pair("audio_socket", 4, true, with_current.clone());
    p.run_for(0.1);
    p.send(Input::Goal { goal: goal.clone(), id: "current_pose".into() });
    let r = p.run_until_result(300.0).expect("a result");
    assert_eq!(r.outcome, Outcome::Succeeded.code(), "{}", r.message);
    assert!(in_true_hole(&p, &m, &r), "not in the true hole");

    // Only broken current poses reach the driver: it never gets a pose.
    let (mut p, goal, _) = pair("audio_socket", 4, true, with_current);
    let mut broken = p.arm.current_pose_message(touch_locator::msgs::Time::ZERO);
    broken.pose.orientation.w = 3.0;
    p.send(Input::CurrentPose(broken));
    p.send(Input::Goal { goal, id: "broken".into() });
    let mut result = None;
    for _ in 0..5000 {
        p.send(Input::Tick);
        p.now += Duration::from_millis(1);
        if let Some(r) = p.result.clone() {
            result = Some(r);
            break;
        }
    }
    let r = result.expect("the goal ended");
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(r.message.contains("current_pose"), "{}", r.message);
    eprintln!("{}", r.message);
}

/// Every controller profile that takes stiffness by a call (franka's example by its service,
/// CRISP and FZI's compliance controller by their parameters), against a simulated
/// controller that has a stiffness only once its call was answered and ignores the
/// setpoints' stiffness (franka's low-passes target and stiffness, τ ≈ 0.2 s), with joint
/// states at franka's 30 Hz: the search succeeds in the true hole, the soft normal stiffness
/// is in force at every contact, the calls are one travel stiffness to start and then a soft
/// and a travel one per touch, and the contact force stays within force_threshold + 1 N.
#[test]
fn every_controller_profile_sets_the_soft_stiffness_before_each_descent() {
    let p0 = params();
    let soft = p0.normal_stiffness_npm;
    for controller in ["franka_example", "crisp", "fzi_compliance"] {
        let params = NodeParams { controller: controller.into(), ..params() };
        let (mut p, goal, m) = pair("audio_socket", 3, true, params);
        let n = base_from_map(&m) * Vector3::z();
        p.stiffness_answer_after = Some(Duration::from_millis(20));
        p.joint_state_every = 33;
        p.step();
        p.send(Input::Goal { goal, id: controller.into() });
        let mut peak = 0.0f64;
        while p.result.is_none() && p.now < Duration::from_secs(300) {
            p.step();
            peak = peak.max(p.arm.plant().contact_force_n().dot(&n));
        }
        let r = p.result.clone().expect("a result");
        assert_eq!(r.outcome, Outcome::Succeeded.code(), "{controller}: {}", r.message);
        assert!(in_true_hole(&p, &m, &r), "{controller}: not in the true hole");
        assert_eq!(p.stiffness_at_contacts.len(), r.touches as usize, "{controller}: one contact per touch");
        // franka's filter: 1 s of settling leaves e^(−1/0.2) ≈ 0.7 % of the step.
        let in_force = |k: f64| (k - soft).abs() <= 0.01 * soft;
        assert!(p.stiffness_at_contacts.iter().all(|&k| in_force(k)), "{controller}: {:?}", p.stiffness_at_contacts);
        let kinds: Vec<bool> = p.stiffness_calls.iter().map(|(_, k)| k.compliant).collect();
        let mut expected = vec![false];
        for _ in 0..r.touches {
            expected.extend([true, false]);
        }
        assert_eq!(kinds, expected, "{controller}: travel, then soft and travel per touch");
        assert!(peak <= p0.force_threshold_n + 1.0, "{controller}: peak contact force {peak:.2} N");
        eprintln!(
            "{controller}: {} touches, {} stiffness calls, peak {peak:.2} N, {:.1} s simulated",
            r.touches,
            kinds.len(),
            p.now.as_secs_f64()
        );
    }
}

/// A controller that never answers the stiffness call: the goal ends SENSOR_FAULT before
/// the first move, naming the call; nothing was pressed.
#[test]
fn a_controller_that_never_answers_ends_the_goal_naming_its_call() {
    let params = NodeParams { controller: "franka_example".into(), ..params() };
    let (mut p, goal, _) = pair("audio_socket", 3, true, params);
    p.stiffness_answer_after = None;
    p.step();
    p.send(Input::Goal { goal, id: "silent".into() });
    let r = p.run_until_result(10.0).expect("a result");
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(
        r.message.contains("service /cartesian_impedance_example_controller/set_cartesian_stiffness")
            && r.message.contains("did not take the travel stiffness within 2.0 s"),
        "{}",
        r.message
    );
    assert_eq!(r.touches, 0);
    assert_eq!(p.stiffness_calls.len(), 1);
}

/// The last `/tf_static` message of a run, and the markers arrays in order.
fn scene_of(p: &Pair) -> (Option<touch_locator::msgs::TfMessage>, Vec<touch_locator::msgs::MarkerArray>) {
    use touch_locator::driver::Output;
    let mut tf = None;
    let mut markers = Vec::new();
    for (_, o) in &p.outputs {
        match o {
            Output::Tf(m) => tf = Some(m.clone()),
            Output::Markers(m) => markers.push(m.clone()),
            _ => {}
        }
    }
    (tf, markers)
}

/// With `hole_tolerance` the node keeps touching once it has found the hole until it has
/// located the centre; the hole frame and `hole_pose` are then within a millimetre of the
/// true hole. Without it they are the touch that found the hole (anywhere in the region).
#[test]
fn the_hole_frame_lies_within_a_millimetre_of_the_true_hole() {
    use touch_locator::msgs::Marker;
    const TOLERANCE_M: f64 = 0.0008;
    for (map, strategy, tolerance_m) in [
        ("audio_socket", "informed", TOLERANCE_M),
        ("audio_socket", "paper", TOLERANCE_M),
        ("taskboard_probe", "informed", TOLERANCE_M),
        ("taskboard_connector", "informed", TOLERANCE_M),
        ("audio_socket", "informed", 0.0),
        ("audio_socket", "probabilistic", TOLERANCE_M),
    ] {
        for seed in 1..=4 {
            let params = NodeParams { hole_tolerance_m: tolerance_m, ..params() };
            let (mut p, mut goal, m) = pair(map, seed, seed % 2 == 1, params);
            goal.strategy = strategy.into();
            p.step();
            p.send(Input::Goal { goal, id: "scene".into() });
            let r = p.run_until_result(300.0).expect("a result");
            let what = format!("{map} {strategy} tolerance {tolerance_m} seed {seed}");
            assert_eq!(r.outcome, Outcome::Succeeded.code(), "{what}: {}", r.message);
            let n = base_from_map(&m) * Vector3::z();
            let truth = p.arm.plant().truth().hole_center;
            let in_plane = |q: Point3<f64>| {
                let d = q - truth;
                (d - n * n.dot(&d)).norm()
            };
            let (tf, markers) = scene_of(&p);
            let tf = tf.expect("a /tf_static message");
            let frame = |child: &str| {
                tf.transforms.iter().find(|t| t.child_frame_id == child).map(|t| {
                    let v = &t.transform.translation;
                    Point3::new(v.x, v.y, v.z)
                })
            };
            let hole = frame("touch_locator/hole").expect("the hole frame after SUCCEEDED");
            let object = frame("touch_locator/object").expect("the object frame");
            assert!(tf.transforms.iter().all(|t| t.header.frame_id == "fr3_link0"));
            let pose = &r.hole_pose.pose.position;
            assert_eq!((pose.x, pose.y, pose.z), (hole.x, hole.y, hole.z), "{what}: hole_pose is the hole frame");
            assert_eq!(r.hole_pose.header.frame_id, "fr3_link0");
            let touched = Point3::new(r.hole_position.x, r.hole_position.y, r.hole_position.z);
            eprintln!(
                "{what}: {} touches, hole frame {:.3} mm, touch that found it {:.3} mm from the true hole; {}",
                r.touches,
                in_plane(hole) * 1e3,
                in_plane(touched) * 1e3,
                r.message
            );
            if tolerance_m > 0.0 && strategy != "probabilistic" {
                assert!(in_plane(hole) <= 1e-3, "{what}: hole frame {:.3} mm off", in_plane(hole) * 1e3);
                assert!(r.message.contains("centred on it"), "{what}: {}", r.message);
                // The object frame is the same belief: it puts the goal cell's centre at the hole frame.
                let c = m.cell_center(m.goal_cell);
                let goal_in_robot = object + base_from_map(&m) * Vector3::new(c.x, c.y, m.goal_region().height_m);
                assert!(
                    in_plane(goal_in_robot) <= 1e-3,
                    "{what}: object frame {:.3} mm off",
                    in_plane(goal_in_robot) * 1e3
                );
            } else {
                assert_eq!(hole, touched, "{what}: without centring the hole frame is the touch that found it");
            }
            // Markers: cleared at the start, then one whole picture per touch and one at the end.
            assert_eq!(markers[0].markers.len(), 1);
            assert_eq!(markers[0].markers[0].action, Marker::DELETEALL);
            assert_eq!(markers.len(), r.touches as usize + 2, "{what}");
            let last = markers.last().expect("markers");
            assert_eq!(last.markers[0].action, Marker::DELETEALL);
            let touches: Vec<_> = last.markers.iter().filter(|k| k.ns == "touches").collect();
            assert_eq!(touches.iter().map(|k| k.id).collect::<Vec<_>>(), (1..=r.touches as i32).collect::<Vec<_>>());
            for ns in ["faces", "goal", "estimate"] {
                assert_eq!(last.markers.iter().filter(|k| k.ns == ns).count(), 1, "{what}: {ns}");
            }
            let faces = last.markers.iter().find(|k| k.ns == "faces").expect("faces");
            assert!(!faces.points.is_empty() && faces.points.len() == faces.colors.len());
            assert_eq!((faces.pose.position.x, faces.pose.position.y), (object.x, object.y));
        }
    }
}

/// A goal with a vision prior (`initial_guess_sigma`) reaches the search through the driver:
/// the sim places the object anywhere on the map, mostly far outside a 2 mm prior, and the
/// search still ends in the true hole (the prior narrows, it never excludes).
#[test]
fn a_goal_with_a_vision_prior_still_finds_a_hole_placed_far_from_it() {
    for (strategy, seed) in [("informed", 1), ("informed", 2), ("probabilistic", 3)] {
        let (mut p, mut goal, m) = pair("audio_socket", seed, true, params());
        goal.strategy = strategy.into();
        goal.initial_guess_sigma = 0.002;
        p.step();
        p.send(Input::Goal { goal, id: "prior".into() });
        let r = p.run_until_result(300.0).expect("a result");
        assert_eq!(r.outcome, Outcome::Succeeded.code(), "{strategy} seed {seed}: {}", r.message);
        assert!(in_true_hole(&p, &m, &r), "{strategy} seed {seed}: {:?}", r.hole_position);
    }
}

/// A goal's `yaw_uncertainty` reaches the search through the driver. The sim turns the
/// connector board 4° about its normal: told ±10°, the search ends in the true hole with
/// the yaw in `map_yaw ± map_yaw_spread`, the hole pose turned by it, and the feedback
/// counting the yaws left (the whole grid at first, never more later); told 0 (the same
/// placement), the touches
/// stop fitting the map and it ends INCONSISTENT. (Seeds 102 and 114 are two where 4° moves
/// an edge under a touch: mostly a 4° turn goes unnoticed, the touches lying close to where
/// the search starts; which seeds those are moved with the maps' opening books, 105 and 118
/// before them.)
#[test]
fn a_turned_object_is_found_through_the_driver_when_the_goal_gives_a_yaw_range() {
    use touch_locator::driver::Output;
    let yaw = 4f64.to_radians();
    for seed in [102, 114] {
        let mk = || {
            let sim = SimOptions {
                seed,
                yaw_error_rad: yaw,
                ..SimOptions::for_map(map_path("taskboard_connector")).unwrap()
            };
            let m = Map::load(map_path("taskboard_connector")).unwrap();
            let (goal, _) = sim_goal(&m, "taskboard_connector", true).unwrap();
            (Pair::new(&sim, params()).unwrap(), goal, m)
        };
        let (mut p, mut goal, m) = mk();
        goal.yaw_uncertainty = 10f64.to_radians();
        p.step();
        p.send(Input::Goal { goal, id: "yaw".into() });
        let r = p.run_until_result(300.0).expect("a result");
        assert_eq!(r.outcome, Outcome::Succeeded.code(), "seed {seed}: {}", r.message);
        assert!(in_true_hole(&p, &m, &r), "seed {seed}: {:?}", r.hole_position);
        assert!(
            (r.map_yaw - yaw).abs() <= r.map_yaw_spread && r.map_yaw_spread < 20f64.to_radians(),
            "seed {seed}: true yaw 4° outside {:.2}° ± {:.2}°",
            r.map_yaw.to_degrees(),
            r.map_yaw_spread.to_degrees()
        );
        // The hole pose is the nominal orientation turned by map_yaw about the normal.
        let q = r.hole_pose.pose.orientation;
        let got = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z));
        let nominal = nalgebra::UnitQuaternion::from_rotation_matrix(&base_from_map(&m));
        assert!((got.angle_to(&nominal) - r.map_yaw.abs()).abs() < 1e-6, "hole_pose not turned by map_yaw");
        let left: Vec<u32> = p
            .outputs
            .iter()
            .filter_map(|(_, o)| if let Output::Feedback(f) = o { Some(f.yaw_hypotheses) } else { None })
            .collect();
        let grid = touch_locator::registration::yaw::yaws(&m, 10f64.to_radians()).len() as u32;
        assert!(left.first().is_some_and(|&n| n == grid), "seed {seed}: feedback yaws {left:?}, grid {grid}");
        assert!(left.windows(2).all(|w| w[1] <= w[0]), "seed {seed}: {left:?}");
        // S_s counts a first-touch cell once, whichever yaws still allow it: never more
        // than the map.
        let extent_m2 = (m.width * m.height) as f64 * m.cell_area_m2();
        let areas: Vec<f64> = p
            .outputs
            .iter()
            .filter_map(|(_, o)| if let Output::Feedback(f) = o { Some(f.candidate_area) } else { None })
            .collect();
        assert!(areas.iter().all(|&a| a > 0.0 && a <= extent_m2), "seed {seed}: {areas:?} of {extent_m2}");

        let (mut p, goal, _) = mk();
        p.step();
        p.send(Input::Goal { goal, id: "no yaw".into() });
        let r = p.run_until_result(300.0).expect("a result");
        assert_eq!(r.outcome, Outcome::Inconsistent.code(), "seed {seed}, told 0: {}", r.message);
        assert_eq!((r.map_yaw, r.map_yaw_spread), (0.0, 0.0));
    }
}
