use super::*;
use crate::kinematics::JOINT_NAMES;
use crate::params::parse_ros_args;
use nalgebra::Isometry3;
use ros2_client::qos::{History, Reliability};

fn map_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("maps").join(format!("{name}.yaml"))
}

/// audio_socket with a perfect sensor.
fn exact_options(map: &str) -> SimOptions {
    let mut opts = SimOptions::for_map(map_path(map)).unwrap();
    opts.seed = 7;
    opts.wrench_noise_n = 0.0;
    opts.wrench_bias_n = [0.0; 3];
    opts
}

fn normal(arm: &SimArm) -> nalgebra::Vector3<f64> {
    arm.plant().truth().placement.normal()
}

/// Commands the arm straight along −n to `depth_m` below the face under the TCP.
fn press(arm: &mut SimArm, depth_m: f64) {
    let (clearance_m, _) = arm.clearance();
    let tcp = arm.plant().tcp();
    let target =
        Isometry3::from_parts((tcp.translation.vector - normal(arm) * (clearance_m + depth_m)).into(), tcp.rotation);
    arm.set_equilibrium_pose(target).unwrap();
}

fn run(arm: &mut SimArm, seconds: f64) -> Vec<FaultTrigger> {
    (0..(seconds / TICK_S).round() as usize).filter_map(|_| arm.tick()).collect()
}

/// The pressing force along n, from the published wrench (franka's sign: the force on the
/// environment, so pressing reads negative).
fn force_along_n(arm: &mut SimArm) -> Option<f64> {
    let n = normal(arm);
    let w = arm.wrench_message(Time::ZERO)?;
    Some(-nalgebra::Vector3::from(w.wrench.force).dot(&n))
}

#[test]
fn faults_parse_and_print() {
    let cases = [
        ("dropout@3", Some(Fault::WrenchDropout { at: Trigger::Approach(3) })),
        ("spike@2:40", Some(Fault::ForceSpike { at: Trigger::Approach(2), magnitude_n: 40.0 })),
        ("spike@1:-5.5", Some(Fault::ForceSpike { at: Trigger::Approach(1), magnitude_n: -5.5 })),
        ("dropout@0", None),
        ("dropout", None),
        ("spike@2", None),
        ("spike@x:3", None),
        ("spike@1:nan", None),
        ("stall@1", None),
        ("nojoint@2:3", Some(Fault::JointMissing { at: Trigger::Approach(2), joint: 3, duration_s: None })),
        ("nojoint@2:0", None),
        ("nojoint@2:8", None),
        ("nojoint@2", None),
        ("dropout@2:150", Some(Fault::WrenchGap { at: Trigger::Approach(2), duration_s: 0.15 })),
        ("jointgap@1:200", Some(Fault::JointGap { at: Trigger::Approach(1), duration_s: 0.2 })),
        ("dropout@2:0", None),
        ("jointgap@2", None),
        ("jointgap@2:-5", None),
        ("dropout@t2:150", Some(Fault::WrenchGap { at: Trigger::Travel(2), duration_s: 0.15 })),
        ("nojoint@t1:4:300", Some(Fault::JointMissing { at: Trigger::Travel(1), joint: 4, duration_s: Some(0.3) })),
        ("nojoint@1:4:0", None),
        ("nojoint@1:4:5:6", None),
        ("dropout@t0:150", None),
        ("dropout@tt1", None),
        ("dropout@s1:200", Some(Fault::WrenchGap { at: Trigger::Slide(1), duration_s: 0.2 })),
        ("dropout@s0:200", None),
        ("dropout@ss1", None),
        ("dropout@1:150:3", None),
    ];
    for (text, expected) in cases {
        let parsed = text.parse::<Fault>();
        assert_eq!(parsed.clone().ok(), expected, "{text}: {parsed:?}");
        if let Some(fault) = expected {
            assert_eq!(fault.to_string().parse::<Fault>(), Ok(fault));
        } else {
            assert!(parsed.unwrap_err().contains(text));
        }
    }
}

#[test]
fn approaches_count_entries_into_the_zone_while_moving_towards_the_face() {
    let mm = 1e-3;
    // (clearance m, speed towards m/s, expected approach number)
    let steps: [(f64, f64, Option<u32>); 12] = [
        (50.0 * mm, 0.01, None),    // far above
        (3.5 * mm, 0.01, None),     // not yet in the zone
        (2.9 * mm, 0.01, Some(1)),  // enters, descending: approach 1
        (1.0 * mm, 0.01, None),     // still the same approach
        (-0.1 * mm, 0.0, None),     // in contact
        (1.0 * mm, -0.01, None),    // rising, still in the zone
        (3.1 * mm, -0.01, None),    // left the zone: re-armed
        (2.0 * mm, 0.0005, None),   // enters too slowly
        (1.5 * mm, 0.002, Some(2)), // speeds up inside: approach 2
        (8.0 * mm, 0.0, None),      // slid off onto a lower face: re-armed
        (1.0 * mm, 0.0, None),      // slid onto a higher face, not moving towards it
        (0.5 * mm, 0.01, Some(3)),  // then descends onto it
    ];
    let mut counter = ApproachCounter::default();
    for (i, (clearance, speed, expected)) in steps.into_iter().enumerate() {
        assert_eq!(counter.observe(clearance, speed), expected, "step {i}");
    }
    assert_eq!(counter.count(), 3);
}

#[test]
fn travels_count_fast_moves_across_the_plane_above_the_face() {
    let mm = 1e-3;
    // (clearance m, lateral speed m/s, expected travel number)
    let steps: [(f64, f64, Option<u32>); 9] = [
        (20.0 * mm, 0.0, None),     // held
        (20.0 * mm, 0.01, None),    // accelerating, not yet a travel
        (20.0 * mm, 0.05, Some(1)), // travel 1
        (20.0 * mm, 0.1, None),     // the same travel
        (20.0 * mm, 0.001, None),   // stopped: re-armed
        (1.0 * mm, 0.05, None),     // sliding in contact is no travel
        (1.0 * mm, 0.001, None),
        (10.0 * mm, 0.03, Some(2)), // travel 2
        (10.0 * mm, 0.01, None),    // slowing, not yet stopped
    ];
    let mut counter = TravelCounter::default();
    for (i, (clearance, speed, expected)) in steps.into_iter().enumerate() {
        assert_eq!(counter.observe(clearance, speed), expected, "step {i}");
    }
    assert_eq!(counter.count(), 2);
}

/// A timed missing joint fires on the first travel and ends after its duration; the joint
/// states name all seven joints again.
#[test]
fn a_timed_missing_joint_fires_on_its_travel_and_ends() {
    let mut opts = exact_options("audio_socket");
    opts.fault = Some(Fault::JointMissing { at: Trigger::Travel(1), joint: 4, duration_s: Some(0.2) });
    let mut arm = simulated_arm(&opts).unwrap();
    assert!(run(&mut arm, 0.5).is_empty(), "held: no travel");
    let tcp = arm.plant().tcp();
    let side = nalgebra::Vector3::x() * 0.01;
    arm.set_equilibrium_pose(Isometry3::from_parts((tcp.translation.vector + side).into(), tcp.rotation)).unwrap();
    let triggers = run(&mut arm, 0.1);
    assert_eq!(triggers.len(), 1, "{triggers:?}");
    assert_eq!(arm.travels(), 1);
    let names = |arm: &mut SimArm| arm.joint_state_message(Time::ZERO).name;
    assert!(!names(&mut arm).contains(&"fr3_joint4".to_string()));
    run(&mut arm, 0.25);
    assert_eq!(names(&mut arm).len(), 7, "the joint is back after 0.2 s");
}

#[test]
fn the_clock_sub_steps_late_wake_ups_and_falls_behind_after_stalls() {
    let epoch = Time::new(1_700_000_000, 0);
    let mut clock = SimClock::new(1.0, epoch).unwrap();
    assert_eq!(clock.due(0.0), 0);
    assert_eq!((1..=5).map(|ms| clock.due(ms as f64 * 1e-3)).collect::<Vec<_>>(), vec![1; 5]);
    assert_eq!(clock.due(0.0054), 0, "no tick before the next millisecond");
    assert_eq!(clock.due(0.025), 20, "a late wake-up runs the missed ticks");
    assert_eq!(clock.ticks(), 25);
    assert!((clock.wall_until_next_tick_s(0.0252) - 0.0008).abs() < 1e-9);
    // A 2 s stall: at most MAX_TICKS_PER_WAKE, the rest of the wall time is given up.
    assert_eq!(clock.due(2.025), MAX_TICKS_PER_WAKE);
    assert_eq!(clock.due(2.026), 1, "after a stall, real time resumes");
    assert!((clock.sim_time_s() - (26 + MAX_TICKS_PER_WAKE) as f64 * TICK_S).abs() < 1e-12);
    // At time scale 1 the stamps stay on the wall clock across the stall.
    let stamp_s = (clock.stamp().to_nanos() - epoch.to_nanos()) as f64 * 1e-9;
    assert!((stamp_s - 2.026).abs() < 1e-6, "{stamp_s}");

    let mut fast = SimClock::new(10.0, epoch).unwrap();
    assert_eq!(fast.due(0.001), 10);
    assert_eq!(fast.due(0.0105), 95);
    assert!((fast.stamp().to_nanos() - epoch.to_nanos() - 105_000_000).abs() < 2, "stamps are simulated time");
    let mut slow = SimClock::new(0.5, epoch).unwrap();
    assert_eq!((1..=4).map(|ms| slow.due(ms as f64 * 1e-3)).collect::<Vec<_>>(), vec![0, 1, 0, 1]);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(SimClock::new(bad, epoch).is_err(), "{bad}");
    }
}

#[test]
fn joint_states_name_the_fr3_joints_in_order_and_match_the_plant_tcp() {
    let opts = exact_options("audio_socket");
    let mut arm = simulated_arm(&opts).unwrap();
    let model = Fr3Model::load(default_urdf_path()).unwrap();
    let first = arm.joint_state_message(Time::ZERO);
    assert_eq!(first.name, JOINT_NAMES.map(String::from).to_vec());
    assert_eq!(first.position, Fr3Model::ready_pose().to_vec());
    assert_eq!(first.velocity, vec![0.0; 7]);
    assert!(first.effort.is_empty());
    assert_eq!(first.header.frame_id, BASE_FRAME);

    press(&mut arm, 0.005);
    run(&mut arm, 0.2);
    arm.update_joints().unwrap();
    let state = arm.joint_state_message(Time::new(1, 0));
    let q: [f64; 7] = state.position.clone().try_into().unwrap();
    let fk = model.forward(&q).translation.vector;
    let tcp = arm.plant().tcp().translation.vector;
    assert!((fk - tcp).norm() < 1e-5, "FK {fk:?} vs plant TCP {tcp:?}");
    assert_eq!(state.header.stamp, Time::new(1, 0));
    // Descending: joint velocities are the difference quotient, nonzero.
    let dt = 0.2;
    for ((v, q), q0) in state.velocity.iter().zip(q).zip(&first.position) {
        assert!((v - (q - q0) / dt).abs() < 1e-9);
    }
    assert!(state.velocity.iter().any(|v| v.abs() > 1e-3));
}

#[test]
fn the_wrench_is_in_the_base_frame_with_franka_sensor_qos() {
    let mut arm = simulated_arm(&exact_options("audio_socket")).unwrap();
    let msg = arm.wrench_message(Time::new(3, 4)).unwrap();
    assert_eq!(msg.header.frame_id, "fr3_link0");
    assert_eq!(msg.header.stamp, Time::new(3, 4));
    assert_eq!(nalgebra::Vector3::from(msg.wrench.force), nalgebra::Vector3::zeros(), "free air, exact sensor");
    let qos = sensor_qos();
    assert_eq!(qos.reliability, Reliability::BestEffort);
    assert_eq!(qos.history, History::KeepLast { depth: 1 });
}

#[test]
fn pressing_with_a_low_stiffness_settles_at_stiffness_times_depth() {
    let mut arm = simulated_arm(&exact_options("audio_socket")).unwrap();
    assert_eq!(arm.stiffness(), HELD_STIFFNESS);
    arm.set_stiffness([200.0, 200.0, 200.0, 10.0, 10.0, 10.0]).unwrap();
    press(&mut arm, 0.005);
    assert!(run(&mut arm, 3.0).is_empty(), "no fault configured");
    let force = force_along_n(&mut arm).unwrap();
    assert!((force - 1.0).abs() < 0.05, "force·n {force}");
    assert_eq!(arm.approaches(), 1);
    assert!(arm.set_stiffness([f64::NAN; 6]).is_err());
    assert_eq!(arm.stiffness()[0], 200.0, "a refused stiffness changes nothing");
}

#[test]
fn a_dropout_starts_on_its_approach_and_lasts() {
    let mut opts = exact_options("audio_socket");
    opts.fault = Some(Fault::WrenchDropout { at: Trigger::Approach(1) });
    let mut arm = simulated_arm(&opts).unwrap();
    press(&mut arm, 0.005);
    let triggers = run(&mut arm, 1.0);
    assert_eq!(triggers.len(), 1);
    assert_eq!(triggers[0].fault, Fault::WrenchDropout { at: Trigger::Approach(1) });
    assert!(arm.wrench_message(Time::ZERO).is_none());
    run(&mut arm, 1.0);
    assert!(arm.wrench_message(Time::ZERO).is_none());
}

#[test]
fn a_spike_fires_on_the_second_approach_only() {
    let mut opts = exact_options("audio_socket");
    opts.fault = Some(Fault::ForceSpike { at: Trigger::Approach(2), magnitude_n: 40.0 });
    let mut arm = simulated_arm(&opts).unwrap();
    let start = arm.plant().tcp();
    press(&mut arm, 0.005);
    assert!(run(&mut arm, 1.0).is_empty(), "the first approach is not the faulty one");
    arm.set_equilibrium_pose(start).unwrap();
    run(&mut arm, 1.0);
    press(&mut arm, 0.005);
    let mut spiked = None;
    for _ in 0..2000 {
        if let Some(trigger) = arm.tick() {
            spiked = Some((trigger, force_along_n(&mut arm).unwrap()));
            break;
        }
    }
    let (trigger, force) = spiked.expect("the second approach fires the spike");
    assert_eq!(trigger.fault.trigger(), Trigger::Approach(2));
    assert!(force > 39.0, "spiked force·n {force}");
    run(&mut arm, SPIKE_DURATION_S + 0.5);
    let resting = force_along_n(&mut arm).unwrap();
    // Held stiffness 2000 N/m × 5 mm, in series with the surface.
    let kc = crate::sim::plant::PlantConfig::default().contact_stiffness_n_per_m;
    let expected = 2000.0 * 0.005 * kc / (kc + 2000.0);
    assert!((resting - expected).abs() < 0.5, "the spike is over: expected {expected:.2} N, got {resting}");
}

#[test]
fn the_same_options_give_the_same_arm_and_the_default_guess_is_over_the_map() {
    for map in ["audio_socket", "taskboard_probe"] {
        let opts = exact_options(map);
        let (a, b) = (simulated_arm(&opts).unwrap(), simulated_arm(&opts).unwrap());
        assert_eq!(a.plant().truth(), b.plant().truth(), "{map}");
        let m = Map::load(&opts.map).unwrap();
        let model = Fr3Model::load(default_urdf_path()).unwrap();
        let truth = a.plant().truth();
        assert!((truth.base_height_m - opts.base_height_m).abs() < 1e-12);
        let guess = default_initial_guess(&m, &model, opts.base_height_m);
        let g = truth.placement.map_point(&guess);
        let size = m.size_m();
        assert!((0.0..size.x).contains(&g.x) && (0.0..size.y).contains(&g.y), "{map}: guess over the map {g:?}");
        assert!((g.z - m.top_height_m() - GUESS_ABOVE_TOP_M).abs() < 1e-9, "{map}: guess height {}", g.z);
        let (clearance, _) = a.clearance();
        assert!(clearance >= READY_ABOVE_TOP_M - 1e-9, "{map}: ready TCP {clearance} above the face under it");
        let hole = a.true_hole_message(Time::ZERO);
        assert_eq!(Point3::from(hole.point), truth.hole_center);
        let pose = a.true_map_pose_message(Time::ZERO).pose.to_isometry().unwrap();
        assert!((pose.translation.vector - truth.placement.map_origin.coords).norm() < 1e-12);
        let rotation_error =
            pose.rotation.to_rotation_matrix().matrix() - truth.placement.true_base_from_map().matrix();
        assert!(rotation_error.amax() < 1e-9, "{map}");
    }
}

#[test]
fn bad_options_are_refused_with_the_field() {
    let mut opts = exact_options("audio_socket");
    opts.initial_guess = Some([0.4, f64::NAN, 0.4]);
    assert!(matches!(simulated_arm(&opts), Err(SimError::Option { field: "initial_guess", .. })));
    let mut opts = exact_options("audio_socket");
    opts.displacement_scale = 0.0;
    assert!(matches!(simulated_arm(&opts), Err(SimError::Plant(_))));
    let mut opts = exact_options("audio_socket");
    opts.map = PathBuf::from("/nonexistent/map.yaml");
    assert!(matches!(simulated_arm(&opts), Err(SimError::Map(_))));
}

#[test]
fn topic_names_follow_remaps_and_the_namespace() {
    let args: Vec<String> =
        ["--ros-args", "-r", "__ns:=/arm", "-r", "/joint_states:=/franka/joint_states", "-r", "~/true_hole:=hole"]
            .map(String::from)
            .to_vec();
    let ros = parse_ros_args(&args).unwrap();
    let node = ros.node_name(NODE_NAME);
    let names = TopicNames::new(&ros, ros.namespace(node), node, "generic").unwrap();
    assert_eq!(names.joint_states.to_string(), "/franka/joint_states");
    assert_eq!(names.true_hole.to_string(), "/arm/hole");
    assert_eq!(names.true_map_pose.to_string(), "/arm/touch_locator_sim/true_map_pose");
    assert_eq!(names.wrench.to_string(), WRENCH_TOPIC);
    let plain = TopicNames::new(&RosArgs::default(), "/", NODE_NAME, "generic").unwrap();
    assert_eq!(plain.true_hole.to_string(), "/touch_locator_sim/true_hole");
    assert_eq!(plain.setpoint.to_string(), SETPOINT_TOPIC);
}
