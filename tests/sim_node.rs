//! The simulated FR3 node over DDS: a listener in the same process presses the probe onto the
//! object with a low stiffness and checks the wrench, the joint states and the ground truth.
//! Opens DDS participants: run it only inside a private network namespace (tests/run.sh).

use nalgebra::{Isometry3, Point3, Vector3};
use ros2_client::{NodeOptions, Publisher, Subscription};
use std::path::Path;
use std::sync::mpsc;
use std::time::{Duration, Instant};
use touch_locator::kinematics::{Fr3Model, JOINT_NAMES};
use touch_locator::msgs::{
    message_type_name, Header, ImpedanceSetpoint, JointState, PointStamped, PoseStamped, RosType, Time, WrenchStamped,
};
use touch_locator::params::RosArgs;
use touch_locator::ros::context::{latched_qos, make_context, node_name, reliable_qos, sensor_qos};
use touch_locator::sim::node::{
    default_urdf_path, run_sim, simulated_arm, SimOptions, EQUILIBRIUM_TOPIC, JOINT_STATES_TOPIC, SETPOINT_TOPIC,
    WRENCH_TOPIC,
};

const STIFFNESS_N_PER_M: f64 = 200.0;
const DEPTH_M: f64 = 0.005;
/// Bound of every wait: discovery on loopback plus a few seconds of motion.
const TIMEOUT: Duration = Duration::from_secs(30);

fn topic_name(name: &str) -> ros2_client::Name {
    ros2_client::Name::parse(name).unwrap()
}

fn subscribe<T: RosType + 'static>(
    node: &mut ros2_client::Node,
    name: &str,
    qos: ros2_client::QosProfile,
) -> Subscription<T> {
    let topic = node.create_topic(&topic_name(name), message_type_name::<T>(), &qos).unwrap();
    node.create_subscription(&topic, Some(qos)).unwrap()
}

fn advertise<T: RosType + serde::Serialize>(
    node: &mut ros2_client::Node,
    name: &str,
    qos: ros2_client::QosProfile,
) -> Publisher<T> {
    let topic = node.create_topic(&topic_name(name), message_type_name::<T>(), &qos).unwrap();
    node.create_publisher(&topic, Some(qos)).unwrap()
}

/// The newest message waiting, if any.
fn latest<T: serde::de::DeserializeOwned + 'static>(sub: &Subscription<T>) -> Option<T> {
    let mut last = None;
    while let Ok(Some((msg, _))) = sub.take() {
        last = Some(msg);
    }
    last
}

#[test]
fn the_sim_node_presses_with_the_commanded_stiffness_and_reports_truth() {
    assert!(
        touch_locator::tools::demo::in_private_netns(),
        "this test opens DDS participants: run it in a private network namespace (tests/run.sh or netns-run)"
    );
    let mut opts = SimOptions::for_map(Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/audio_socket.yaml")).unwrap();
    opts.seed = 11;
    opts.wrench_noise_n = 0.0;
    opts.wrench_bias_n = [0.0; 3];
    // The same options give the same arm: what the node simulates, known here.
    let arm = simulated_arm(&opts).unwrap();
    let truth = arm.plant().truth();
    let n = truth.placement.normal();
    let (clearance_m, _) = arm.clearance();
    let start = arm.plant().tcp();
    let surface = Point3::from(start.translation.vector - n * clearance_m);
    let target = Isometry3::from_parts((surface.coords - n * DEPTH_M).into(), start.rotation);

    let (stop_tx, stop_rx) = tokio::sync::oneshot::channel::<()>();
    let (done_tx, done_rx) = mpsc::channel();
    let sim = std::thread::spawn(move || {
        let runtime = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
        let result = runtime.block_on(run_sim(opts, RosArgs::default(), stop_rx));
        done_tx.send(result.map_err(|e| e.to_string())).unwrap();
    });

    let context = make_context(true).unwrap();
    let mut node =
        context.new_node(node_name("/", "sim_node_test").unwrap(), NodeOptions::new().enable_rosout(false)).unwrap();
    let wrench_sub = subscribe::<WrenchStamped>(&mut node, WRENCH_TOPIC, sensor_qos());
    let joints_sub = subscribe::<JointState>(&mut node, JOINT_STATES_TOPIC, reliable_qos(10));
    let hole_sub = subscribe::<PointStamped>(&mut node, "/touch_locator_sim/true_hole", latched_qos());
    let pose_pub = advertise::<PoseStamped>(&mut node, EQUILIBRIUM_TOPIC, reliable_qos(10));
    let setpoint_pub = advertise::<ImpedanceSetpoint>(&mut node, SETPOINT_TOPIC, reliable_qos(10));

    let header = || Header::new(Time::now(), "fr3_link0");
    let begin = Instant::now();
    let mut hole = None;
    let mut in_band = 0;
    let mut last_force = f64::NAN;
    let mut next_command = begin;
    // Commands are repeated every 100 ms: a volatile sample sent before discovery is lost.
    while begin.elapsed() < TIMEOUT && (hole.is_none() || in_band < 200) {
        if Instant::now() >= next_command {
            let mut stiffness = [STIFFNESS_N_PER_M; 6];
            stiffness[3..].fill(10.0);
            let setpoint =
                ImpedanceSetpoint { header: header(), pose: target.into(), stiffness, damping_ratio: [0.9; 6] };
            setpoint_pub.publish(setpoint).unwrap();
            pose_pub.publish(PoseStamped { header: header(), pose: target.into() }).unwrap();
            next_command += Duration::from_millis(100);
        }
        if let Some(h) = latest(&hole_sub) {
            hole = Some(h);
        }
        if let Some(w) = latest(&wrench_sub) {
            assert_eq!(w.header.frame_id, "fr3_link0");
            // franka's sign: the force the robot applies to the environment, −n when pressing.
            last_force = -Vector3::from(w.wrench.force).dot(&n);
            // Pressing DEPTH_M below the face at the commanded stiffness: k·d = 1 N.
            in_band = if (last_force - STIFFNESS_N_PER_M * DEPTH_M).abs() < 0.3 { in_band + 1 } else { 0 };
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    let hole = hole.expect("true_hole arrives (latched)");
    assert_eq!(hole.header.frame_id, "fr3_link0");
    assert!((Point3::from(hole.point) - truth.hole_center).norm() < 1e-9, "{hole:?} vs {:?}", truth.hole_center);
    assert!(in_band >= 200, "force·n settles at 1 ± 0.3 N; last {last_force} N after {:?}", begin.elapsed());

    let model = Fr3Model::load(default_urdf_path()).unwrap();
    let wait_joints = Instant::now();
    let state = loop {
        if let Some(state) = latest(&joints_sub) {
            break state;
        }
        assert!(wait_joints.elapsed() < TIMEOUT, "joint states arrive");
        std::thread::sleep(Duration::from_millis(5));
    };
    assert_eq!(state.name, JOINT_NAMES.map(String::from).to_vec());
    let q: [f64; 7] = state.position.clone().try_into().expect("seven positions");
    let fk = Point3::from(model.forward(&q).translation.vector);
    // At rest on the face: 5 mm of spring over 200 N/m against the stiff surface.
    assert!((fk - surface).norm() < 1e-3, "FK of the joint states {fk:?} vs the TCP resting on the face {surface:?}");
    assert_eq!(state.velocity.len(), 7);

    stop_tx.send(()).unwrap();
    let result = done_rx.recv_timeout(Duration::from_secs(10)).expect("run_sim stops when told");
    assert_eq!(result, Ok(()));
    sim.join().unwrap();
}
