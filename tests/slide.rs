//! Sliding searches on the simulated arm (issue 10): the spiral and the combined search of the
//! paper's Sec. 4.3 driven through the node's own driver against the simulated FR3, whose
//! probe rubs along the surface with friction, drops into holes and is stopped by walls.

use nalgebra::{Point3, Vector3};
use std::time::Duration;
use touch_locator::driver::{Input, Notice, Output};
use touch_locator::map::Map;
use touch_locator::msgs::{LocateHoleGoal, LocateHoleResult, Outcome};
use touch_locator::params::NodeParams;
use touch_locator::sim::node::{base_from_map, sim_goal, SimOptions};
use touch_locator::sim::pair::Pair;
use touch_locator::touch::PhaseKind;

mod common;
use common::{map_path, params};

const MAP: &str = "taskboard_connector";

fn pair(seed: u64, params: NodeParams) -> (Pair, LocateHoleGoal, Map) {
    let sim = SimOptions { seed, ..SimOptions::for_map(map_path(MAP)).unwrap() };
    let loaded = Map::load(map_path(MAP)).unwrap();
    let (goal, _) = sim_goal(&loaded, MAP, true).unwrap();
    (Pair::new(&sim, params).unwrap(), goal, loaded)
}

struct Slid {
    result: LocateHoleResult,
    sim_s: f64,
    path_m: f64,
    /// Largest force of the surface on the probe along the normal, and across it (N).
    peak_normal_n: f64,
    /// Distance in the plane from the reported hole to the true hole centre (m).
    hole_error_m: f64,
    /// The reported hole lies in the true goal region.
    in_goal: bool,
    /// Distance in the plane from hole_pose to the true hole centre (m).
    centre_error_m: f64,
    /// Why slides stopped short (the node's notices).
    stops: Vec<String>,
    /// Feedback path lengths in the order sent, and the phases seen.
    feedback_paths: Vec<f64>,
    phases: Vec<String>,
    /// Height of the TCP along the normal at the result, and the safe height.
    tcp_end_m: f64,
    safe_m: f64,
}

fn goal_radius_m(m: &Map) -> f64 {
    (m.goal_region().area_cells() as f64 * m.cell_area_m2() / std::f64::consts::PI).sqrt()
}

/// Runs a sliding goal; `during` is called every step (faults, cancels).
fn slide_with(strategy: &str, seed: u64, params: NodeParams, mut during: impl FnMut(&mut Pair)) -> Slid {
    let (mut p, mut goal, m) = pair(seed, params);
    goal.strategy = strategy.into();
    let n = base_from_map(&m) * Vector3::z();
    p.step();
    p.send(Input::Goal { goal, id: "slide".into() });
    let mut peak = 0.0f64;
    while p.result.is_none() {
        assert!(p.now < Duration::from_secs(200), "seed {seed}: no result after 200 s of sim time");
        p.step();
        during(&mut p);
        peak = peak.max(p.arm.plant().contact_force_n().dot(&n));
    }
    let (mut stops, mut feedback_paths, mut phases) = (Vec::new(), Vec::new(), Vec::new());
    for (_, o) in &p.outputs {
        match o {
            Output::Feedback(f) => {
                feedback_paths.push(f.path_length);
                if phases.last() != Some(&f.phase) {
                    phases.push(f.phase.clone());
                }
            }
            Output::Notice(Notice::SlideStopped { why }) => stops.push(why.clone()),
            _ => {}
        }
    }
    let result = p.result.clone().unwrap();
    let h = Point3::new(result.hole_position.x, result.hole_position.y, result.hole_position.z);
    let d = h - p.arm.plant().truth().hole_center;
    let c = &result.hole_pose.pose.position;
    let dc = Point3::new(c.x, c.y, c.z) - p.arm.plant().truth().hole_center;
    Slid {
        centre_error_m: (dc - n * n.dot(&dc)).norm(),
        in_goal: p.arm.plant().in_goal(&h),
        result,
        sim_s: p.now.as_secs_f64(),
        path_m: feedback_paths.last().copied().unwrap_or(0.0),
        peak_normal_n: peak,
        hole_error_m: (d - n * n.dot(&d)).norm(),
        stops,
        feedback_paths,
        phases,
        tcp_end_m: n.dot(&p.arm.plant().true_tcp().translation.vector),
        safe_m: p.arm.plant().truth().base_height_m + m.top_height_m() + 0.005,
    }
}

fn slide(strategy: &str, seed: u64, params: NodeParams) -> Slid {
    slide_with(strategy, seed, params, |_| {})
}

const SEEDS: std::ops::RangeInclusive<u64> = 1..=20;

/// The paper's claim (Sec. 4.3) on the simulated arm: over 20 placements anywhere on the
/// board, `combined` slides less and ends sooner than `spiral`, and with δr twice too coarse
/// it still finds the hole in every trial, those where the spiral steps over it too. Every
/// success is a drop into the true socket, never an edge.
#[test]
fn combined_slides_less_than_the_spiral_and_survives_a_coarse_one() {
    let radius_m = goal_radius_m(&Map::load(map_path(MAP)).unwrap());
    let mut table = Vec::new();
    for coarse in [1.0, 2.0] {
        let mut row = Vec::new();
        for strategy in ["spiral", "combined"] {
            let (mut succeeded, mut path_m, mut time_s) = (Vec::new(), 0.0, 0.0);
            for seed in SEEDS {
                let mut p = params();
                p.delta_r_m *= coarse;
                let r = slide(strategy, seed, p);
                let ok = r.result.outcome == Outcome::Succeeded.code();
                // Nothing is left pressing on the object: lifted, whatever the outcome.
                assert!((r.tcp_end_m - r.safe_m).abs() < 0.001, "{strategy} seed {seed}: TCP {} m", r.tcp_end_m);
                if ok {
                    assert!(r.in_goal, "{strategy} ×{coarse} seed {seed}: hole reported off the true socket");
                    assert!(r.hole_error_m <= radius_m + 1e-4, "{strategy} seed {seed}: {} m", r.hole_error_m);
                } else {
                    assert_eq!(
                        r.result.outcome,
                        Outcome::NotFound.code(),
                        "{strategy} seed {seed}: {}",
                        r.result.message
                    );
                }
                assert!(r.peak_normal_n < 15.0, "{strategy} seed {seed}: {} N", r.peak_normal_n);
                succeeded.push(ok);
                path_m += r.path_m / 20.0;
                time_s += r.sim_s / 20.0;
            }
            println!(
                "{strategy} ×{coarse}: {} of 20, path {:.1} mm, {:.1} s",
                succeeded.iter().filter(|&&s| s).count(),
                path_m * 1e3,
                time_s
            );
            row.push((succeeded, path_m, time_s));
        }
        table.push(row);
    }
    for row in &table {
        let (spiral, combined) = (&row[0], &row[1]);
        assert!(
            combined.1 < spiral.1 && combined.2 < spiral.2,
            "combined {:?} vs spiral {:?}",
            (combined.1, combined.2),
            (spiral.1, spiral.2)
        );
        assert!(combined.0.iter().all(|&s| s), "combined failed a trial");
    }
    // The coarse spiral steps over the socket in some trials; combined finds it in each.
    assert!(table[1][0].0.iter().any(|&s| !s), "the coarse spiral no longer misses: the test shows nothing");
}

/// On the way the spiral meets the collar and the label sideways: each time the lateral guard
/// stops the slide (never the normal force limit), the peak lateral force is told, the probe
/// lifts and the spiral goes on and finds the socket. Feedback shows the phase `spiral` and
/// a path that only grows.
#[test]
fn a_wall_met_sideways_stops_the_slide_by_the_lateral_guard_and_the_spiral_goes_on() {
    let r = slide("spiral", 1, params());
    assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{}", r.result.message);
    assert!(!r.stops.is_empty(), "no wall met on seed 1");
    for why in &r.stops {
        assert!(why.contains("above slide_lateral_limit 5.00 N"), "{why}");
    }
    let peak: f64 = r.result.message.split("(peak ").nth(1).and_then(|t| t.split(' ').next()).unwrap().parse().unwrap();
    assert!((5.0..15.0).contains(&peak), "{}", r.result.message);
    assert!(r.result.touches as usize == r.stops.len() + 1, "a touch down after each stop: {}", r.result.message);
    assert!(r.phases.contains(&"spiral".to_string()), "{:?}", r.phases);
    assert!(r.feedback_paths.windows(2).all(|w| w[1] >= w[0]));
    assert!(r.path_m > 0.05, "{} m", r.path_m);
}

/// Steps until the probe has slid `slid_s` seconds in total, then runs `then` once.
fn mid_slide(slid_s: f64, mut then: impl FnMut(&mut Pair)) -> impl FnMut(&mut Pair) {
    let (mut sliding_ms, mut done) = (0.0, false);
    move |p: &mut Pair| {
        if p.touch_phase() == Some(PhaseKind::Slide) {
            sliding_ms += 1.0;
        }
        if !done && sliding_ms >= slid_s * 1e3 {
            done = true;
            then(p);
        }
    }
}

/// A cancel while sliding lifts the probe to the safe height and ends CANCELED.
#[test]
fn a_cancel_mid_slide_lifts_to_the_safe_height_and_ends_canceled() {
    let m = Map::load(map_path(MAP)).unwrap();
    let n = base_from_map(&m) * Vector3::z();
    let mut tcp_at_cancel = None;
    let r = slide_with(
        "spiral",
        3,
        params(),
        mid_slide(1.0, |p| {
            assert_eq!(p.touch_phase(), Some(PhaseKind::Slide));
            tcp_at_cancel = Some(n.dot(&p.arm.plant().true_tcp().translation.vector));
            p.send(Input::Cancel);
        }),
    );
    assert_eq!(r.result.outcome, Outcome::Canceled.code(), "{}", r.result.message);
    assert!(tcp_at_cancel.unwrap() < r.safe_m - 0.004, "the probe was on the surface at the cancel");
    assert!((r.tcp_end_m - r.safe_m).abs() < 0.001, "TCP {} m at the result, safe {} m", r.tcp_end_m, r.safe_m);
    assert!(r.result.message.contains("retracted to the safe height"), "{}", r.result.message);
}

/// A wrench dropout mid-slide stops the slide: the arm holds; shorter than sensor_grace, the
/// probe then lifts, touches down at the spiral's next point and the search still ends in the
/// socket; longer, the goal ends SENSOR_FAULT with the arm held.
#[test]
fn a_wrench_dropout_mid_slide_stops_the_slide() {
    let cases = [
        ("combined", Duration::from_millis(200), Outcome::Succeeded, "1 sensor pauses ridden through"),
        ("spiral", Duration::from_secs(5), Outcome::SensorFault, "Wrench input stale"),
    ];
    for (strategy, gap, outcome, says) in cases {
        let r = slide_with(strategy, 2, params(), mid_slide(0.5, |p| p.wrench_gap = Some((p.now, p.now + gap))));
        assert_eq!(r.result.outcome, outcome.code(), "{strategy}: {}", r.result.message);
        assert!(r.result.message.contains(says), "{strategy}: {}", r.result.message);
        if outcome == Outcome::Succeeded {
            assert!(r.in_goal);
            assert!(r.stops.iter().any(|w| w.contains("paused mid-slide")), "{:?}", r.stops);
        }
    }
}

/// The bench's sliding model (exact contacts, no walls: a probe slid into a higher face
/// climbs it) and the simulated arm (friction, walls that lift the probe, the probe trailing
/// its equilibrium) on the same 20 placements: the path slid, mean of each, within a factor
/// of two of each other per strategy. The figures go into the note.
#[test]
fn the_bench_and_the_arm_slide_comparable_paths_on_the_same_placements() {
    use std::sync::Arc;
    use touch_locator::bench::{Noise, TouchModel};
    use touch_locator::registration::{Request, Search, Setup};
    use touch_locator::rng::Rng;
    let map = Arc::new(Map::load(map_path(MAP)).unwrap());
    for strategy in ["spiral", "combined"] {
        let (mut arm_m, mut bench_m) = (0.0, 0.0);
        for seed in SEEDS {
            let arm = slide(strategy, seed, params());
            let (p, goal, _) = pair(seed, params());
            let truth = p.arm.plant().truth();
            let guess = Point3::new(goal.initial_guess.x, goal.initial_guess.y, goal.initial_guess.z);
            let p0 = truth.placement.map_point(&guess).xy();
            let r0 = truth.placement.base_from_map;
            let mut model =
                TouchModel::at_map_point(map.clone(), r0, guess, goal.base_height, Noise::NONE, Rng::new(seed), p0);
            let mut search_params = params().search_params();
            search_params.strategy = strategy.parse().unwrap();
            let setup = Setup {
                base_from_map: r0,
                initial_guess: guess,
                base_height_m: Some(goal.base_height),
                prior_sigma_m: 0.0,
                yaw_uncertainty_rad: 0.0,
            };
            let mut search = Search::new(map.clone(), search_params, setup, seed).unwrap();
            let finish = loop {
                let obs = match search.poll() {
                    Request::Touch { target, .. } => model.touch(&target),
                    Request::Slide { to } => model.slide(&to),
                    Request::Finished(f) => break f,
                };
                search.observe(obs).unwrap();
            };
            assert!(finish.hole_position.is_some(), "bench {strategy} seed {seed}: {}", finish.message);
            arm_m += arm.path_m / 20.0;
            bench_m += model.slide_m / 20.0;
        }
        println!("{strategy}: arm {:.1} mm, bench {:.1} mm slid (mean of 20 placements)", arm_m * 1e3, bench_m * 1e3);
        assert!(arm_m < 2.0 * bench_m && bench_m < 2.0 * arm_m, "{strategy}: arm {arm_m} m, bench {bench_m} m");
    }
}

/// franka's `/joint_states` come at 30 Hz: the heights along a slide come 33 ms apart and up
/// to 33 ms old. Both sliding searches still end in the true socket on every placement tried.
#[test]
fn sliding_with_joint_states_at_30_hz_still_ends_in_the_socket() {
    for strategy in ["spiral", "combined"] {
        for seed in 1..=5 {
            let r = slide_with(strategy, seed, params(), |p| p.joint_state_every = 33);
            assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{strategy} seed {seed}: {}", r.result.message);
            assert!(r.in_goal, "{strategy} seed {seed}: the reported hole is off the socket");
        }
    }
}

/// The arm moves 0.85× or 1.2× every commanded displacement (a calibration error; the joint
/// states report the commanded position). Exact elimination cannot carry that: `combined`'s
/// exact hypotheses are eliminated and its probabilistic update (Eqs. 9–10) goes on alone,
/// so every search still ends in the true socket, none falls back to the plain spiral, and
/// combined slides less than the spiral under the same error on the same placements.
#[test]
fn under_a_displacement_error_combined_goes_on_with_the_probabilistic_update() {
    let m = Map::load(map_path(MAP)).unwrap();
    let n = base_from_map(&m) * Vector3::z();
    for scale in [0.85, 1.2] {
        let (mut alone, mut path) = (0, [0.0f64; 2]);
        for seed in 1..=10 {
            for (i, strategy) in ["combined", "spiral"].into_iter().enumerate() {
                let sim = SimOptions { seed, displacement_scale: scale, ..SimOptions::for_map(map_path(MAP)).unwrap() };
                let (mut goal, _) = sim_goal(&m, MAP, true).unwrap();
                goal.strategy = strategy.into();
                let mut p = Pair::new(&sim, params()).unwrap();
                p.step();
                p.send(Input::Goal { goal, id: "scaled".into() });
                let r = p.run_until_result(300.0).unwrap();
                let what = format!("{strategy} ×{scale} seed {seed}");
                assert_eq!(r.outcome, Outcome::Succeeded.code(), "{what}: {}", r.message);
                // Where the probe truly is: lifted straight up from the drop, over the socket
                // (the reported point is where the arm believes it is).
                let tcp = Point3::from(p.arm.plant().true_tcp().translation.vector);
                assert!(p.arm.plant().in_goal(&tcp), "{what}: the probe is not over the socket");
                assert!(n.dot(&tcp.coords) > p.arm.plant().truth().hole_center.z + 0.005, "{what}: not lifted");
                assert!(!r.message.contains("registration gave up"), "{what}: {}", r.message);
                alone += usize::from(r.message.contains("the probabilistic one (Eqs. 9-10) went on"));
                let slid = p.outputs.iter().rev().find_map(|(_, o)| match o {
                    Output::Feedback(f) => Some(f.path_length),
                    _ => None,
                });
                path[i] += slid.unwrap_or(0.0) / 10.0;
            }
        }
        println!(
            "×{scale}: the belief went on alone in {alone} of 10; combined {:.1} mm, spiral {:.1} mm",
            path[0] * 1e3,
            path[1] * 1e3
        );
        assert!(alone > 0, "×{scale}: the error no longer breaks the exact registration: the test shows nothing");
        assert!(
            path[0] < 0.5 * path[1],
            "×{scale}: combined slid {:.1} mm, spiral {:.1} mm",
            path[0] * 1e3,
            path[1] * 1e3
        );
    }
}

/// With `hole_tolerance`, both sliding searches centre in the socket after the drop: steps
/// on its floor towards each wall, the centre between them. Over 10 placements each,
/// hole_pose lies within 1 mm of the true socket centre (in the plane; the drop is up to the
/// goal region's 2 mm radius off), the drop stays `hole_position`, and no touch is added.
#[test]
fn with_hole_tolerance_the_sliding_searches_centre_between_the_socket_walls() {
    let mut np = params();
    np.hole_tolerance_m = 0.001;
    for strategy in ["spiral", "combined"] {
        let mut worst = 0.0f64;
        for seed in 1..=10 {
            let plain = slide(strategy, seed, params());
            let r = slide(strategy, seed, np.clone());
            let what = format!("{strategy} seed {seed}");
            assert_eq!(r.result.outcome, Outcome::Succeeded.code(), "{what}: {}", r.result.message);
            assert!(r.result.message.contains("centred between its walls"), "{what}: {}", r.result.message);
            assert!(r.in_goal, "{what}: the drop is not in the socket");
            assert_eq!(r.result.touches, plain.result.touches, "{what}: the centring touched");
            worst = worst.max(r.centre_error_m);
            assert!(r.centre_error_m < 0.001, "{what}: hole_pose {:.2} mm off", r.centre_error_m * 1e3);
            assert!((r.tcp_end_m - r.safe_m).abs() < 0.001, "{what}: not lifted at the end");
        }
        println!("{strategy}: hole_pose at most {:.2} mm from the socket centre", worst * 1e3);
    }
}

/// A sliding search that ends on the surface but not in the hole (here: max_slide_path spent)
/// lifts the probe to the safe height before it reports.
#[test]
fn a_sliding_search_that_ends_short_of_the_hole_lifts_the_probe_first() {
    let mut p = params();
    p.max_slide_path_m = 0.01;
    let r = slide("spiral", 1, p);
    assert_eq!(r.result.outcome, Outcome::NotFound.code(), "{}", r.result.message);
    assert!(r.result.message.contains("max_slide_path") && r.result.message.contains("lifted"), "{}", r.result.message);
    assert!((r.tcp_end_m - r.safe_m).abs() < 0.001, "TCP {} m at the result, safe {} m", r.tcp_end_m, r.safe_m);
}

/// Each controller profile that takes stiffness by a call (franka's example with its 0.2 s
/// target filter, CRISP, FZI), joint states at 30 Hz: both sliding searches end in the true
/// socket, the soft normal stiffness in force all along each slide (asked before the descent,
/// kept while pressing and sliding), the stiff one asked before every lift.
#[test]
fn every_controller_profile_slides_on_the_soft_normal_stiffness() {
    let soft = params().normal_stiffness_npm;
    for controller in ["franka_example", "crisp", "fzi_compliance"] {
        for strategy in ["spiral", "combined"] {
            let (mut p, mut goal, m) = pair(3, NodeParams { controller: controller.into(), ..params() });
            let n = base_from_map(&m) * Vector3::z();
            goal.strategy = strategy.into();
            p.stiffness_answer_after = Some(Duration::from_millis(20));
            p.joint_state_every = 33;
            p.step();
            p.send(Input::Goal { goal, id: controller.into() });
            let mut stiff_while_sliding = 0;
            while p.result.is_none() && p.now < Duration::from_secs(200) {
                p.step();
                let k = p.arm.plant().stiffness();
                let k_n = (0..3).map(|i| k[i] * n[i] * n[i]).sum::<f64>();
                if p.touch_phase() == Some(PhaseKind::Slide) && (k_n - soft).abs() > 0.01 * soft {
                    stiff_while_sliding += 1;
                }
            }
            let r = p.result.clone().expect("a result");
            assert_eq!(r.outcome, Outcome::Succeeded.code(), "{controller} {strategy}: {}", r.message);
            let h = Point3::new(r.hole_position.x, r.hole_position.y, r.hole_position.z);
            assert!(p.arm.plant().in_goal(&h), "{controller} {strategy}: off the socket");
            assert_eq!(stiff_while_sliding, 0, "{controller} {strategy}: ms slid without the soft normal stiffness");
            let calls = p.stiffness_calls.len();
            assert!(
                calls >= 2 * r.touches as usize,
                "{controller} {strategy}: {calls} calls for {} touches",
                r.touches
            );
        }
    }
}

/// The base height not given: the first touch's face and z₀ come from the map (Alg. 2's
/// candidates), and the sliding searches still end in the socket; with a displacement error
/// too, combined's registration gives up but keeps its best base height, so the drop into
/// the socket is still read as the goal.
#[test]
fn sliding_with_the_base_height_unknown_ends_in_the_socket() {
    let m = Map::load(map_path(MAP)).unwrap();
    for (strategy, scale) in [("spiral", 1.0), ("combined", 1.0), ("combined", 1.2)] {
        for seed in 1..=4 {
            let sim = SimOptions { seed, displacement_scale: scale, ..SimOptions::for_map(map_path(MAP)).unwrap() };
            let (mut goal, z0) = sim_goal(&m, MAP, false).unwrap();
            goal.strategy = strategy.into();
            let mut p = Pair::new(&sim, params()).unwrap();
            p.step();
            p.send(Input::Goal { goal, id: "unknown".into() });
            let r = p.run_until_result(300.0).unwrap();
            assert_eq!(r.outcome, Outcome::Succeeded.code(), "{strategy} ×{scale} seed {seed}: {}", r.message);
            assert!((r.base_height - z0).abs() < 0.001, "{strategy} seed {seed}: z0 {} against {z0}", r.base_height);
            let tcp = Point3::from(p.arm.plant().true_tcp().translation.vector);
            assert!(p.arm.plant().in_goal(&tcp), "{strategy} ×{scale} seed {seed}: not over the socket");
        }
    }
}
