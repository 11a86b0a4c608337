//! End to end over DDS: `touch_locator sim` and `touch_locator node` (this tree's binary) as
//! child processes, the task planner played here with `touch_locator::tools::client`.
//! Each test has a ROS domain of its own (10 + its index) and stops its processes at the
//! end; every wait is bounded. Opens DDS participants: run only inside a private network
//! namespace (tests/run.sh, or /work/shared/bin/netns-run). One rig at a time, whatever the
//! test harness's thread count: the searches run in real time and need the cores (two rigs
//! on a loaded 2-core host starve a sim past the rigs' 0.25 s `wrench_timeout`: SENSOR_FAULT).

use nalgebra::{Point3, Vector2, Vector3};
use ros2_client::action::GoalStatusEnum;
use ros2_client::rcl_interfaces::{
    GetParametersRequest, GetParametersResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Name, Parameter, ParameterValue, QosProfile, ServiceMapping, ServiceTypeName, Subscription};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use touch_locator::kinematics::Fr3Model;
use touch_locator::map::Map;
use touch_locator::msgs::{
    JointState, LocateHoleGoal, LocateHoleResult, PointStamped, PoseStamped, Quaternion, Touch, WrenchStamped,
};
use touch_locator::ros::context::{latched_qos, make_context_on, reliable_qos, sensor_qos};
use touch_locator::sim::node::{base_from_map, default_urdf_path, EQUILIBRIUM_TOPIC, JOINT_STATES_TOPIC, WRENCH_TOPIC};
use touch_locator::tools::client::{self, Children, ClientNode, GoalRun, LocateHoleClient};

/// The binary cargo built for these tests. The target folder may be shared with other
/// checkouts of this crate that write the same path: [`exe`] runs a private copy, taken once.
const EXE: &str = env!("CARGO_BIN_EXE_touch_locator");
/// Discovery of the node's action server.
const START_TIMEOUT: Duration = Duration::from_secs(60);
/// One whole search in real time (about 6 s a touch).
const SEARCH_TIMEOUT: Duration = Duration::from_secs(300);
const ACTION: &str = "/touch_locator/locate_hole";
/// The node's `clearance` parameter default (m).
fn clearance_m() -> f64 {
    touch_locator::params::NodeParams::default().clearance_m
}

/// A copy of [`EXE`] made at the first use, so a rebuild elsewhere cannot swap it mid-run.
fn exe() -> &'static Path {
    static COPY: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    COPY.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("touch_locator-e2e-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let copy = dir.join("touch_locator");
        std::fs::copy(EXE, &copy).unwrap();
        copy
    })
}

fn maps_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("maps")
}

/// Every sample of a stream, by arrival time, as a point: the equilibrium position, the
/// force, the TCP position of a joint state.
type SampleLog = Arc<Mutex<Vec<(Instant, Point3<f64>)>>>;

/// The node's own staleness limits (a real FR3's: 50 ms wrench, 100 ms pose), for the tests
/// that time gaps against them; the other rigs allow 250 ms (client::node_args).
const DEFAULT_TIMEOUTS: &[&str] = &["wrench_timeout:=0.05", "pose_timeout:=0.1"];
const WRENCH_TIMEOUT: Duration = Duration::from_millis(50);
const POSE_TIMEOUT: Duration = Duration::from_millis(100);

/// Logs every message of `sub` with its arrival time, as `f` makes it into a point.
fn log_stream<M: 'static + Send + Sync + serde::de::DeserializeOwned>(
    rt: &tokio::runtime::Runtime,
    sub: Subscription<M>,
    f: impl Fn(M) -> Option<Point3<f64>> + Send + 'static,
) -> SampleLog {
    let log = SampleLog::default();
    let out = log.clone();
    rt.spawn(async move {
        use futures::StreamExt;
        let stream = sub.async_stream();
        futures::pin_mut!(stream);
        while let Some(m) = stream.next().await {
            if let Some(p) = m.ok().and_then(|(m, _)| f(m)) {
                out.lock().unwrap().push((Instant::now(), p));
            }
        }
    });
    log
}

/// A sim and a node on a domain of their own, and a client.
struct Rig {
    children: Children,
    map: Map,
    /// The goal for the sim's defaults (base height known).
    goal: LocateHoleGoal,
    z0: f64,
    true_hole: Subscription<PointStamped>,
    true_map_pose: Subscription<PoseStamped>,
    touches: Subscription<Touch>,
    equilibrium: SampleLog,
    /// Wrench samples as they arrived (the point is the force).
    wrenches: SampleLog,
    /// Joint states as they arrived, as the TCP position (forward kinematics).
    tcp: SampleLog,
    action: LocateHoleClient,
    node: ClientNode,
    context: ros2_client::Context,
    rt: tokio::runtime::Runtime,
    /// When the rig was made (before any message).
    started: Instant,
    /// Held while the rig lives; released after `Drop` stopped the processes.
    _one_at_a_time: std::sync::MutexGuard<'static, ()>,
}

/// Serialises the rigs of this test binary (a failed test poisons it: ignored).
static RIGS: Mutex<()> = Mutex::new(());

struct RigSpec<'a> {
    domain: u16,
    map: &'a str,
    seed: u64,
    sim: bool,
    sim_args: &'a [&'a str],
    /// The node's `-p` parameters, after the rig's.
    node_params: &'a [&'a str],
}

impl<'a> RigSpec<'a> {
    fn new(domain: u16, map: &'a str) -> Self {
        RigSpec { domain, map, seed: 1, sim: true, sim_args: &[], node_params: &[] }
    }
}

impl Rig {
    fn start(spec: RigSpec) -> Rig {
        let one_at_a_time = RIGS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let started = Instant::now();
        let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
        let _in_rt = rt.enter();
        let map_path = Map::resolve(spec.map, &maps_dir());
        let map = Map::load(&map_path).unwrap();
        let (goal, z0) = client::sim_goal(&map, spec.map, true).unwrap();
        let env = [
            ("ROS_DOMAIN_ID", spec.domain.to_string()),
            ("RUST_LOG", "warn,rustdds=error,rustdds::dds::pubsub=off,ros2_client=error".into()),
        ];
        let mut children = Children::default();
        if spec.sim {
            let extra: Vec<String> = spec.sim_args.iter().map(|s| s.to_string()).collect();
            let args = client::sim_args(&map_path, spec.seed, z0, 1.0, &extra);
            children.spawn("sim", exe(), &args, &env).unwrap();
        }
        let params: Vec<String> = spec.node_params.iter().map(|s| s.to_string()).collect();
        children.spawn("node", exe(), &client::node_args(&maps_dir(), &params), &env).unwrap();

        let context = make_context_on(spec.domain, true).unwrap();
        let mut node = ClientNode::new(&context, "e2e_client").unwrap();
        let true_hole = node.subscribe("/touch_locator_sim/true_hole", latched_qos()).unwrap();
        let true_map_pose = node.subscribe("/touch_locator_sim/true_map_pose", latched_qos()).unwrap();
        let touches = node.subscribe("/touch_locator/touches", reliable_qos(100)).unwrap();
        let eq_sub: Subscription<PoseStamped> = node.subscribe(EQUILIBRIUM_TOPIC, reliable_qos(100)).unwrap();
        let equilibrium = log_stream(&rt, eq_sub, |p| {
            let pos = p.pose.position;
            Some(Point3::new(pos.x, pos.y, pos.z))
        });
        let wrench_sub = node.subscribe::<WrenchStamped>(WRENCH_TOPIC, sensor_qos()).unwrap();
        let wrenches = log_stream(&rt, wrench_sub, |w| Some(Point3::from(Vector3::from(w.wrench.force))));
        let model = Fr3Model::load(default_urdf_path()).unwrap();
        let joint_sub = node.subscribe::<JointState>(JOINT_STATES_TOPIC, sensor_qos()).unwrap();
        let tcp = log_stream(&rt, joint_sub, move |j| {
            let q = model.joints_from_state(&j.name, &j.position).ok()?;
            Some(Point3::from(model.forward(&q).translation.vector))
        });
        let action = node.locate_hole_client(ACTION).unwrap();
        let mut joint_states = node.subscribe::<JointState>(JOINT_STATES_TOPIC, sensor_qos()).unwrap();
        let rig = Rig {
            children,
            map,
            goal,
            z0,
            true_hole,
            true_map_pose,
            touches,
            equilibrium,
            wrenches,
            tcp,
            action,
            node,
            context,
            rt,
            started,
            _one_at_a_time: one_at_a_time,
        };
        rig.rt.block_on(rig.node.wait_for_action(&rig.action, START_TIMEOUT)).unwrap();
        if spec.sim {
            rig.wait_for_sim(&mut joint_states);
        }
        rig
    }

    /// Waits for the sim's joint states here, then a moment for the node to have them too:
    /// a goal before the node knows the TCP pose ends SENSOR_FAULT at once.
    fn wait_for_sim(&self, joint_states: &mut Subscription<JointState>) {
        let first = self.rt.block_on(client::next_message(joint_states, START_TIMEOUT));
        assert!(first.is_some(), "no joint states from the sim within {START_TIMEOUT:?}");
        std::thread::sleep(Duration::from_secs(1));
    }

    /// The map normal in the robot frame.
    fn normal(&self) -> Vector3<f64> {
        base_from_map(&self.map) * Vector3::z()
    }

    /// Sends a goal that must be accepted; returns its id.
    fn send(&self, goal: &LocateHoleGoal) -> ros2_client::action::GoalId {
        let (id, answer) = self.rt.block_on(client::send_goal(&self.action, goal, START_TIMEOUT)).unwrap();
        assert!(answer.accepted, "the node rejected goal {goal:?}");
        id
    }

    fn follow(&self, id: ros2_client::action::GoalId) -> GoalRun {
        let run = self.rt.block_on(client::follow_goal(&self.action, id, Some(&self.touches), SEARCH_TIMEOUT, |t| {
            eprintln!("  touch {}: on `{}` [{}]", t.index, t.region_name, t.phase)
        }));
        let run = run.unwrap();
        eprintln!("  result {}: {} ({} touches)", run.result.outcome, run.result.message, run.result.touches);
        run
    }

    fn run(&self, goal: &LocateHoleGoal) -> GoalRun {
        let id = self.send(goal);
        self.follow(id)
    }

    /// The sim's ground truth: the hole centre and the map pose (latched).
    fn truth(&self) -> (Point3<f64>, nalgebra::Isometry3<f64>) {
        let hole = self.rt.block_on(client::next_message(&self.true_hole, Duration::from_secs(10))).expect("true_hole");
        let pose = self
            .rt
            .block_on(client::next_message(&self.true_map_pose, Duration::from_secs(10)))
            .expect("true_map_pose");
        (hole.point.into(), pose.pose.to_isometry().unwrap())
    }

    /// The stiffness calls the sim (standing in for a controller) answered so far. The
    /// latched history may hold more than the last count: the highest is the total.
    fn sim_stiffness_calls(&mut self) -> u32 {
        let calls: Subscription<touch_locator::msgs::StringMsg> =
            self.node.subscribe("/touch_locator_sim/stiffness_calls", latched_qos()).unwrap();
        let mut count = 0u32;
        while let Some(m) = self.rt.block_on(client::next_message(&calls, Duration::from_secs(2))) {
            count = count.max(m.data.parse().expect("a count"));
        }
        count
    }

    /// Asserts SUCCEEDED with the reported hole position in the sim's true goal region.
    fn assert_in_true_hole(&self, r: &LocateHoleResult) {
        assert_eq!(r.outcome, LocateHoleResult::SUCCEEDED, "not SUCCEEDED: {}", r.message);
        let (centre, map_pose) = self.truth();
        let p: Point3<f64> = r.hole_position.into();
        let local = map_pose.inverse_transform_point(&p);
        let region = self.map.region_at(self.map.cell_of(Vector2::new(local.x, local.y)));
        let d = p - centre;
        let n = self.normal();
        let off_m = (d - n * n.dot(&d)).norm();
        assert_eq!(
            self.map.regions[region].name,
            self.map.regions[self.map.goal].name,
            "hole_position {p:?} is on `{}`, {:.2} mm from the true hole centre {centre:?}",
            self.map.regions[region].name,
            off_m * 1e3
        );
        eprintln!("  inside the true hole, {:.2} mm from its centre", off_m * 1e3);
    }

    /// Cancels a goal; the node's answer, within 10 s.
    async fn cancel(&self, id: ros2_client::action::GoalId) -> Result<ros2_client::action::CancelGoalResponse, String> {
        let call = self.action.async_cancel_goal(id, ros2_client::builtin_interfaces::Time::now());
        match tokio::time::timeout(Duration::from_secs(10), call).await {
            Ok(r) => r.map_err(|e| format!("{e:?}")),
            Err(_) => Err("no answer to the cancel within 10 s".into()),
        }
    }

    /// Equilibrium heights along the normal received since `since`.
    fn heights_since(&self, since: Instant) -> Vec<(Instant, f64)> {
        let n = self.normal();
        self.equilibrium
            .lock()
            .unwrap()
            .iter()
            .filter(|(t, _)| *t >= since)
            .map(|(t, p)| (*t, n.dot(&p.coords)))
            .collect()
    }

    /// The longest pause between two samples of `log`: (last sample before, first after).
    fn longest_gap(log: &SampleLog) -> (Instant, Instant) {
        let log = log.lock().unwrap();
        log.windows(2).map(|w| (w[0].0, w[1].0)).max_by_key(|(a, b)| *b - *a).expect("samples")
    }

    /// The TCP's height along the normal at `t` (the newest joint state before it) and its
    /// lowest height after it.
    fn tcp_height_at_and_lowest_after(&self, t: Instant) -> (f64, f64) {
        let n = self.normal();
        let log = self.tcp.lock().unwrap();
        let at = log.iter().rev().find(|(u, _)| *u <= t).map(|(_, p)| n.dot(&p.coords)).expect("a joint state before");
        let lowest = log.iter().filter(|(u, _)| *u > t).map(|(_, p)| n.dot(&p.coords)).fold(at, f64::min);
        (at, lowest)
    }

    fn poses(&self) -> Vec<(Instant, Point3<f64>)> {
        self.equilibrium.lock().unwrap().clone()
    }

    /// After a fault ended the goal at `ended`: 1.5 s later, no equilibrium pose since then
    /// has moved more than 1 mm from the last one before.
    fn assert_held_after(&self, ended: Instant) {
        let before = self.poses().last().map(|(_, p)| *p).unwrap();
        std::thread::sleep(Duration::from_millis(1500));
        let after: Vec<_> = self.poses().into_iter().filter(|(t, _)| *t > ended).collect();
        for (t, p) in &after {
            assert!(
                (p - before).norm() < 0.001,
                "equilibrium moved {:.2} mm after the fault",
                (p - before).norm() * 1e3
            );
            for (u, q) in &after {
                if *u >= *t + Duration::from_millis(300) {
                    assert!((q - p).norm() < 0.001, "equilibrium still moving");
                }
            }
        }
        eprintln!("  {} equilibrium poses after the result, none moved", after.len());
    }

    fn check_alive(&mut self) {
        if let Some((name, status)) = self.children.exited() {
            panic!("the {name} exited early: {status}");
        }
    }
}

impl Drop for Rig {
    fn drop(&mut self) {
        self.children.stop();
    }
}

/// A successful search, judged against the sim's ground truth; feedback and `~/touches`
/// one per touch.
fn search(domain: u16, map: &str, base_height_known: bool) {
    let mut rig = Rig::start(RigSpec::new(domain, map));
    let mut goal = rig.goal.clone();
    if !base_height_known {
        goal.base_height_known = false;
        goal.base_height = 0.0;
    }
    let run = rig.run(&goal);
    rig.check_alive();
    let r = &run.result;
    assert_eq!(run.status, GoalStatusEnum::Succeeded);
    rig.assert_in_true_hole(r);
    assert!(r.touches >= 1);
    assert_eq!(run.feedback.len(), r.touches as usize, "one feedback per touch: {:?}", run.feedback);
    let fb: Vec<u32> = run.feedback.iter().map(|f| f.touch).collect();
    assert_eq!(fb, (1..=r.touches).collect::<Vec<_>>(), "feedback touch counts");
    let idx: Vec<u32> = run.touches.iter().map(|t| t.index).collect();
    assert_eq!(idx, (1..=r.touches).collect::<Vec<_>>(), "one ~/touches message per touch");
    assert!(run.touches.iter().all(|t| t.contact_found), "every touch found the object");
    let (_, map_pose) = rig.truth();
    let true_z0 = rig.normal().dot(&map_pose.translation.vector);
    assert!((true_z0 - rig.z0).abs() < 1e-9, "the sim's base height {true_z0} is not the one asked {}", rig.z0);
    if base_height_known {
        assert!((r.base_height - rig.z0).abs() < 1e-9, "base height changed: {}", r.base_height);
    } else {
        assert!((r.base_height - true_z0).abs() < 0.001, "estimated base height {} m, true {true_z0} m", r.base_height);
        assert!(run.feedback[0].phase == "height_estimation", "first touch phase {}", run.feedback[0].phase);
    }
}

#[test]
fn t01_audio_socket_known_height() {
    search(11, "audio_socket", true);
}

#[test]
fn t02_taskboard_probe_known_height() {
    search(12, "taskboard_probe", true);
}

#[test]
fn t03_taskboard_connector_known_height() {
    search(13, "taskboard_connector", true);
}

#[test]
fn t04_audio_socket_unknown_height() {
    search(14, "audio_socket", false);
}

#[test]
fn t05_taskboard_probe_unknown_height() {
    search(15, "taskboard_probe", false);
}

/// The arm moves 1.2 times every commanded displacement: the probabilistic registration
/// (σ_d = 0.2) absorbs it. Two seeds, each must succeed.
#[test]
fn t06_probabilistic_under_displacement_error() {
    for (i, seed) in [1u64, 2].into_iter().enumerate() {
        let spec = RigSpec {
            seed,
            sim_args: &["--displacement-scale", "1.2"],
            ..RigSpec::new(16 + i as u16 * 10, "audio_socket")
        };
        let mut rig = Rig::start(spec);
        let goal = LocateHoleGoal { strategy: "probabilistic".into(), ..rig.goal.clone() };
        eprintln!("seed {seed}");
        let run = rig.run(&goal);
        rig.check_alive();
        // hole_position is where the arm believes it touched; with the calibration error it
        // really was 1.2 times as far (laterally) from the initial guess, where the sim
        // scales displacements from.
        let guess: Point3<f64> = goal.initial_guess.into();
        let n = rig.normal();
        let d = Point3::from(run.result.hole_position) - guess;
        let lateral = d - n * n.dot(&d);
        let truly = guess + n * n.dot(&d) + lateral * 1.2;
        let result = LocateHoleResult { hole_position: truly.into(), ..run.result.clone() };
        rig.assert_in_true_hole(&result);
    }
}

/// Cancel while descending below the safe height: CANCELED, and the last equilibrium pose
/// back at or above the safe height.
#[test]
fn t07_cancel_mid_descent_retracts() {
    let mut rig = Rig::start(RigSpec::new(17, "audio_socket"));
    let safe_m = rig.z0 + rig.map.top_height_m() + clearance_m();
    let sent = Instant::now();
    let id = rig.send(&rig.goal.clone());
    // Wait until the commanded probe is 2 mm below the safe height: mid-descent.
    let deadline = Instant::now() + Duration::from_secs(20);
    let low = loop {
        if let Some((_, h)) = rig.heights_since(sent).into_iter().find(|(_, h)| *h < safe_m - 0.002) {
            break h;
        }
        assert!(Instant::now() < deadline, "the probe did not descend below the safe height within 20 s");
        std::thread::sleep(Duration::from_millis(5));
    };
    let touches_before = rig.rt.block_on(async { client::next_message(&rig.touches, Duration::ZERO).await });
    assert!(touches_before.is_none(), "cancel meant mid-descent of the first touch, a touch completed");
    let cancel = rig.rt.block_on(rig.cancel(id));
    let cancel = cancel.expect("cancel answered");
    assert_eq!(cancel.goals_canceling.len(), 1, "cancel response {cancel:?}");
    let run = rig.follow(id);
    rig.check_alive();
    assert_eq!(run.result.outcome, LocateHoleResult::CANCELED, "{}", run.result.message);
    assert_eq!(run.status, GoalStatusEnum::Canceled);
    // The result can overtake the last equilibrium poses on a loaded host (another topic):
    // let them arrive before reading the last one.
    std::thread::sleep(Duration::from_millis(500));
    let heights = rig.heights_since(sent);
    let lowest = heights.iter().map(|(_, h)| *h).fold(f64::INFINITY, f64::min);
    let (_, last) = *heights.last().unwrap();
    eprintln!("  canceled at {low:.4} m, lowest {lowest:.4} m, last {last:.4} m, safe {safe_m:.4} m");
    assert!(last >= safe_m - 0.001, "last equilibrium {last:.4} m below the safe height {safe_m:.4} m");
}

/// SIGINT to the node mid-descent: it retracts to the safe height, ends the goal and exits
/// 0 within about a second (SHUTDOWN_WAIT); the goal's result says why.
#[test]
fn t16_sigint_mid_descent_retracts_then_exits() {
    let mut rig = Rig::start(RigSpec::new(26, "audio_socket"));
    let safe_m = rig.z0 + rig.map.top_height_m() + clearance_m();
    let sent = Instant::now();
    let id = rig.send(&rig.goal.clone());
    let deadline = Instant::now() + Duration::from_secs(20);
    while !rig.heights_since(sent).iter().any(|(_, h)| *h < safe_m - 0.002) {
        assert!(Instant::now() < deadline, "the probe did not descend below the safe height within 20 s");
        std::thread::sleep(Duration::from_millis(5));
    }
    let signaled = Instant::now();
    rig.children.interrupt("node");
    let status = rig.children.wait_exit("node", Duration::from_secs(5)).expect("the node exited");
    let took = signaled.elapsed();
    assert!(status.success(), "node exit status {status}");
    assert!(took < Duration::from_millis(2500), "the node took {took:?} to stop");
    std::thread::sleep(Duration::from_millis(300));
    let (_, last) = *rig.heights_since(sent).last().unwrap();
    eprintln!("  stopped in {took:?}, last equilibrium {last:.4} m, safe {safe_m:.4} m");
    assert!(last >= safe_m - 0.001, "last equilibrium {last:.4} m below the safe height {safe_m:.4} m");
    let _ = id;
}

/// A second goal while one runs is rejected; the first goes on and succeeds.
#[test]
fn t08_concurrent_goal_rejected() {
    let mut rig = Rig::start(RigSpec::new(18, "audio_socket"));
    let id = rig.send(&rig.goal.clone());
    std::thread::sleep(Duration::from_secs(1));
    let _in_rt = rig.rt.enter();
    let mut other = ClientNode::new(&rig.context, "e2e_second_client").unwrap();
    let second = other.locate_hole_client(ACTION).unwrap();
    // No wait_for_action: a node added to a participant that already matched the server sees
    // no new graph event; send_goal retries until the server answers.
    let (_, answer) = rig.rt.block_on(client::send_goal(&second, &rig.goal, START_TIMEOUT)).unwrap();
    assert!(!answer.accepted, "a second goal was accepted while one runs");
    let run = rig.follow(id);
    rig.check_alive();
    assert_eq!(run.status, GoalStatusEnum::Succeeded);
    rig.assert_in_true_hole(&run.result);
}

/// The wrench stops on the second approach, with the node's default staleness limits:
/// SENSOR_FAULT once the grace is over, at most 2 mm of descent (the arm's, and the
/// setpoints') after the last fresh sample, and the equilibrium held.
#[test]
fn t09_wrench_dropout_is_a_sensor_fault_and_holds() {
    let spec = RigSpec {
        sim_args: &["--fault", "dropout@2"],
        node_params: DEFAULT_TIMEOUTS,
        ..RigSpec::new(19, "audio_socket")
    };
    let mut rig = Rig::start(spec);
    let run = rig.run(&rig.goal.clone());
    let ended = Instant::now();
    rig.check_alive();
    assert_eq!(run.result.outcome, LocateHoleResult::SENSOR_FAULT, "{}", run.result.message);
    assert!(run.result.message.to_lowercase().contains("stale"), "{}", run.result.message);
    assert_eq!(run.result.touches, 1, "the fault comes on the second approach");
    rig.assert_held_after(ended);
    let last_fresh = rig.wrenches.lock().unwrap().last().expect("wrench samples").0;
    let (at, lowest) = rig.tcp_height_at_and_lowest_after(last_fresh);
    let heights = rig.heights_since(rig.started);
    let set_at = heights.iter().rev().find(|(t, _)| *t <= last_fresh).expect("a setpoint before").1;
    let set_lowest = heights.iter().filter(|(t, _)| *t > last_fresh).map(|(_, h)| *h).fold(set_at, f64::min);
    eprintln!(
        "  after the last fresh wrench sample: the arm descended {:.2} mm, the setpoints {:.2} mm",
        (at - lowest) * 1e3,
        (set_at - set_lowest) * 1e3
    );
    assert!(at - lowest <= 0.002, "the arm descended {:.2} mm after the last fresh sample", (at - lowest) * 1e3);
    assert!(set_at - set_lowest <= 0.002, "setpoints {:.2} mm lower", (set_at - set_lowest) * 1e3);
}

/// The joint states lose fr3_joint3 on the second approach: SENSOR_FAULT naming the joint,
/// the equilibrium held; a new goal while they stay broken ends the same way.
#[test]
fn t13_joint_states_missing_a_joint_are_a_sensor_fault_naming_it() {
    let mut rig = Rig::start(RigSpec { sim_args: &["--fault", "nojoint@2:3"], ..RigSpec::new(23, "audio_socket") });
    let run = rig.run(&rig.goal.clone());
    let ended = Instant::now();
    rig.check_alive();
    assert_eq!(run.result.outcome, LocateHoleResult::SENSOR_FAULT, "{}", run.result.message);
    assert!(run.result.message.contains("fr3_joint3"), "{}", run.result.message);
    assert_eq!(run.result.touches, 1, "the fault comes on the second approach");
    rig.assert_held_after(ended);
    let again = rig.run(&rig.goal.clone());
    assert_eq!(again.result.outcome, LocateHoleResult::SENSOR_FAULT, "{}", again.result.message);
    assert!(again.result.message.contains("fr3_joint3"), "{}", again.result.message);
    assert_eq!(again.result.touches, 0);
    eprintln!("  {}", again.result.message);
}

/// Which stream a gap is in.
#[derive(Clone, Copy)]
enum Stream {
    Wrench,
    JointStates,
}

/// A gap in one stream, longer than the node's default staleness limit for it but within
/// sensor_grace: the arm holds (no setpoint lower than the held one while the gap lasts), the
/// touch resumes from a safe state and the search succeeds in the true hole; feedback and
/// result count the pause.
fn gap_is_ridden_through(domain: u16, fault: &str, stream: Stream, gap: Duration) {
    let spec = RigSpec {
        sim_args: &["--fault", fault],
        node_params: DEFAULT_TIMEOUTS,
        ..RigSpec::new(domain, "audio_socket")
    };
    let mut rig = Rig::start(spec);
    let run = rig.run(&rig.goal.clone());
    rig.check_alive();
    let r = &run.result;
    assert_eq!(r.outcome, LocateHoleResult::SUCCEEDED, "{fault}: {}", r.message);
    rig.assert_in_true_hole(r);
    assert!(r.message.contains("sensor pauses ridden through"), "{fault}: {}", r.message);
    let pauses = run.feedback.iter().map(|f| f.sensor_pauses).max().unwrap_or(0);
    assert!(pauses >= 1, "{fault}: the feedback never counted a pause");
    let (log, timeout) = match stream {
        Stream::Wrench => (&rig.wrenches, WRENCH_TIMEOUT),
        Stream::JointStates => (&rig.tcp, POSE_TIMEOUT),
    };
    let (g0, g1) = Rig::longest_gap(log);
    let seen = g1 - g0;
    assert!(seen + Duration::from_millis(20) >= gap, "{fault}: the longest gap seen was {seen:?}");
    // The hold: from the node's pause on, its setpoints repeat one pose until the samples
    // return. Found in the setpoint stream itself (three equal ones in a row after g0), so
    // the check does not lean on when two DDS streams reached this client.
    let n = rig.normal();
    let during: Vec<(Instant, Point3<f64>)> =
        rig.poses().into_iter().filter(|(t, _)| *t > g0 && *t + Duration::from_millis(10) < g1).collect();
    let same = |a: &Point3<f64>, b: &Point3<f64>| (a - b).norm() < 1e-9;
    let start = during
        .windows(3)
        .position(|w| same(&w[0].1, &w[1].1) && same(&w[1].1, &w[2].1))
        .unwrap_or_else(|| panic!("{fault}: no held setpoints during the {seen:?} gap"));
    let (hold_at, held) = during[start];
    assert!(hold_at - g0 <= timeout + Duration::from_millis(150), "{fault}: the hold came {:?} after g0", hold_at - g0);
    for (_, p) in &during[start..] {
        let below_m = n.dot(&(held - p));
        assert!(below_m <= 1e-4, "{fault}: a setpoint {:.2} mm below the held one", below_m * 1e3);
        assert!(
            (p - held).norm() <= 5e-4,
            "{fault}: the setpoints moved {:.2} mm during the hold",
            (p - held).norm() * 1e3
        );
    }
    let held = &during[start..];
    eprintln!(
        "  {fault}: gap {seen:?}, {} setpoints held during it; {} touches, {pauses} pause(s): {}",
        held.len(),
        r.touches,
        r.message
    );
}

/// 150 ms without wrench samples on the second approach (mid-descent).
#[test]
fn t14_a_wrench_gap_mid_descent_is_ridden_through() {
    gap_is_ridden_through(24, "dropout@2:150", Stream::Wrench, Duration::from_millis(150));
}

/// 200 ms without joint states on the second approach.
#[test]
fn t15_a_joint_state_gap_is_ridden_through() {
    gap_is_ridden_through(25, "jointgap@2:200", Stream::JointStates, Duration::from_millis(200));
}

/// 150 ms without wrench samples on the second travel (mid-travel, between two touches).
#[test]
fn t17_a_wrench_gap_mid_travel_is_ridden_through() {
    gap_is_ridden_through(27, "dropout@t2:150", Stream::Wrench, Duration::from_millis(150));
}

/// The pose from the sim's `current_pose` topic (as franka_robot_state_broadcaster publishes
/// it) instead of the joint states: the search succeeds in the true hole.
#[test]
fn t18_the_pose_from_current_pose() {
    // No joint states reach the node: forward kinematics cannot stand in for the pose.
    let params = &["pose_source:=current_pose", "joint_states_topic:=/nowhere"];
    let spec = RigSpec { node_params: params, ..RigSpec::new(28, "audio_socket") };
    let mut rig = Rig::start(spec);
    let run = rig.run(&rig.goal.clone());
    rig.check_alive();
    rig.assert_in_true_hole(&run.result);
}

/// A force spike on the second approach: FORCE_LIMIT.
#[test]
fn t10_force_spike_is_a_force_limit() {
    let mut rig = Rig::start(RigSpec { sim_args: &["--fault", "spike@2:40"], ..RigSpec::new(20, "audio_socket") });
    let run = rig.run(&rig.goal.clone());
    rig.check_alive();
    assert_eq!(run.result.outcome, LocateHoleResult::FORCE_LIMIT, "{}", run.result.message);
    assert_eq!(run.result.touches, 1, "the spike comes on the second approach");
}

/// An unknown map and a quaternion that is not a rotation: INVALID_GOAL, naming the field.
#[test]
fn t11_invalid_goals_name_the_field() {
    let rig = Rig::start(RigSpec::new(21, "audio_socket"));
    let unknown = LocateHoleGoal { map: "no_such_map".into(), ..rig.goal.clone() };
    let run = rig.run(&unknown);
    assert_eq!(run.result.outcome, LocateHoleResult::INVALID_GOAL, "{}", run.result.message);
    assert!(
        run.result.message.contains("`map`") && run.result.message.contains("no_such_map"),
        "{}",
        run.result.message
    );
    let bad_q = LocateHoleGoal { map_orientation: Quaternion { x: 1.0, y: 1.0, z: 0.0, w: 0.0 }, ..rig.goal.clone() };
    let run = rig.run(&bad_q);
    assert_eq!(run.result.outcome, LocateHoleResult::INVALID_GOAL, "{}", run.result.message);
    assert!(run.result.message.contains("map_orientation"), "{}", run.result.message);
    assert_eq!(run.result.touches, 0);
    let bad_sigma = LocateHoleGoal { initial_guess_sigma: f64::NAN, ..rig.goal.clone() };
    let run = rig.run(&bad_sigma);
    assert_eq!(run.result.outcome, LocateHoleResult::INVALID_GOAL, "{}", run.result.message);
    assert!(run.result.message.contains("initial_guess_sigma"), "{}", run.result.message);
    // The node is still serving: a valid goal is accepted after the invalid ones.
    let (id, answer) = rig.rt.block_on(client::send_goal(&rig.action, &rig.goal, START_TIMEOUT)).unwrap();
    assert!(answer.accepted);
    let cancel = rig.rt.block_on(rig.cancel(id));
    assert_eq!(cancel.expect("cancel answered").goals_canceling.len(), 1);
}

/// Parameters through the parameter services: out of range refused, old value kept.
#[test]
fn t12_out_of_range_parameter_refused() {
    let mut rig = Rig::start(RigSpec { sim: false, ..RigSpec::new(22, "audio_socket") });
    let qos = QosProfile::publisher_default().history(ros2_client::qos::History::KeepLast { depth: 1 });
    let node = &mut rig.node.node;
    let set = node
        .create_client::<SetParametersRequest, SetParametersResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/touch_locator", "set_parameters").unwrap(),
            &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let get = node
        .create_client::<GetParametersRequest, GetParametersResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/touch_locator", "get_parameters").unwrap(),
            &ServiceTypeName::new("rcl_interfaces", "GetParameters"),
            qos.clone(),
            qos,
        )
        .unwrap();
    let rt = &rig.rt;
    let node = &rig.node.node;
    rt.block_on(async {
        let t = Duration::from_secs(30);
        client::rearmed_wait(t, || set.wait_for_service(node)).await.expect("set_parameters service");
        client::rearmed_wait(t, || get.wait_for_service(node)).await.expect("get_parameters service");
    });
    let set_one = |name: &str, value: ParameterValue| {
        let req = SetParametersRequest { parameter: vec![Parameter { name: name.into(), value }.into()] };
        rt.block_on(async {
            let id = set.async_send_request(req).await.unwrap();
            tokio::time::timeout(Duration::from_secs(10), set.async_receive_response(id)).await.unwrap().unwrap()
        })
        .results
    };
    let get_one = |name: &str| -> ParameterValue {
        let req = GetParametersRequest { names: vec![name.into()] };
        let resp = rt.block_on(async {
            let id = get.async_send_request(req).await.unwrap();
            tokio::time::timeout(Duration::from_secs(10), get.async_receive_response(id)).await.unwrap().unwrap()
        });
        assert_eq!(resp.values.len(), 1);
        resp.values[0].clone().into()
    };
    assert!(matches!(get_one("n_d"), ParameterValue::Integer(20)), "n_d default {:?}", get_one("n_d"));
    let r = set_one("n_d", ParameterValue::Integer(0));
    assert_eq!(r.len(), 1);
    assert!(!r[0].successful, "n_d = 0 accepted");
    assert!(r[0].reason.contains("range"), "reason: {}", r[0].reason);
    eprintln!("  n_d = 0 refused: {}", r[0].reason);
    assert!(matches!(get_one("n_d"), ParameterValue::Integer(20)), "n_d after the refusal {:?}", get_one("n_d"));
    let r = set_one("sigma_d", ParameterValue::Double(0.3));
    assert!(r[0].successful, "sigma_d = 0.3 refused: {}", r[0].reason);
    assert!(matches!(get_one("sigma_d"), ParameterValue::Double(v) if v == 0.3), "sigma_d {:?}", get_one("sigma_d"));
}

/// A goal on a 2048² map (audio_socket drawn at 0.02 mm, from a `map_dirs` folder): the
/// node loads it off its event loop, so the inputs stay fresh while it loads and the goal
/// runs its touch (it ended SENSOR_FAULT "stale" when the load held the loop).
#[test]
fn t19_a_large_map_loads_without_holding_the_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(maps_dir().join("audio_socket.yaml")).unwrap();
    assert!(text.contains("resolution: 0.0001 "), "the bundled map's resolution line changed");
    let big = dir.path().join("audio_socket_2048.yaml");
    std::fs::write(&big, text.replace("resolution: 0.0001 ", "resolution: 0.00001953125 ")).unwrap();
    assert_eq!(Map::load(&big).unwrap().width, 2048);
    let dirs = format!("map_dirs:=[{}]", dir.path().display());
    let params = [dirs.as_str()];
    let mut rig = Rig::start(RigSpec { node_params: &params, ..RigSpec::new(29, "audio_socket") });
    let goal = LocateHoleGoal { map: big.display().to_string(), max_touches: 1, ..rig.goal.clone() };
    let run = rig.run(&goal);
    rig.check_alive();
    assert_ne!(run.result.outcome, LocateHoleResult::SENSOR_FAULT, "{}", run.result.message);
    assert_eq!(run.result.touches, 1, "{}", run.result.message);
    assert!(run.touches.iter().all(|t| t.contact_found), "the touch found the object");
}

/// A search with `controller` against the sim standing in for that controller: it takes
/// stiffness only by the controller's own call (the setpoints' stiffness is ignored) and
/// counts the calls it answered. The node sets the travel stiffness to start and the soft
/// and the travel one around every descent; the search succeeds in the true hole, with
/// gentle contacts.
fn profile_search(domain: u16, controller: &str) {
    let param = format!("controller:={controller}");
    let params = [param.as_str()];
    let spec = RigSpec {
        sim_args: &["--controller", controller],
        node_params: &params,
        ..RigSpec::new(domain, "audio_socket")
    };
    let mut rig = Rig::start(spec);
    let run = rig.run(&rig.goal.clone());
    rig.check_alive();
    rig.assert_in_true_hole(&run.result);
    let count = rig.sim_stiffness_calls();
    let touches = run.result.touches;
    assert_eq!(count, 2 * touches + 1, "{controller}: stiffness calls for {touches} touches");
    let forces: Vec<f64> = run.touches.iter().map(|t| t.force_n).collect();
    assert!(forces.iter().all(|&f| f <= 4.5), "{controller}: contact forces {forces:?}");
}

/// franka's example controller: stiffness through its `set_cartesian_stiffness` service.
#[test]
fn t20_franka_example_profile_sets_stiffness_through_its_service() {
    profile_search(30, "franka_example");
}

/// FZI's compliance controller: a node `cartesian_compliance_controller` whose `stiffness.*`
/// parameters are the arm's stiffness, set by SetParameters; targets on its `target_frame`
/// taken only in its `robot_base_link` frame.
#[test]
fn t21_fzi_compliance_profile_sets_stiffness_through_its_parameters() {
    profile_search(31, "fzi_compliance");
}

/// crisp's Cartesian impedance controller: a node `cartesian_impedance_controller` whose
/// `task.k_pos_*` / `task.k_rot_*` parameters are the arm's stiffness; targets on
/// `/target_pose`, ignored while that topic has a second publisher.
#[test]
fn t22_crisp_profile_sets_stiffness_through_its_parameters() {
    profile_search(32, "crisp");
}

/// The sim turns the connector board 4° about its normal, unknown to the node (seed 102:
/// one where the turn moves an edge under a touch). The node's default goal, the yaw taken
/// as known, ends INCONSISTENT: the search needed the yaw. The same goal with
/// `yaw_uncertainty` 10° ends SUCCEEDED in the true hole, the true yaw within
/// `map_yaw ± map_yaw_spread` and the feedback counting the yaw hypotheses.
#[test]
fn t23_a_turned_object_needs_and_gets_a_yaw_range() {
    let yaw = 4f64.to_radians();
    let arg = yaw.to_string();
    let spec = RigSpec { seed: 102, sim_args: &["--yaw-error", &arg], ..RigSpec::new(33, "taskboard_connector") };
    let mut rig = Rig::start(spec);
    let known = rig.run(&rig.goal.clone());
    assert_eq!(known.result.outcome, LocateHoleResult::INCONSISTENT, "told 0: {}", known.result.message);
    assert!(known.feedback.iter().all(|f| f.yaw_hypotheses == 0), "no yaw searched, none counted");
    let goal = LocateHoleGoal { yaw_uncertainty: 10f64.to_radians(), ..rig.goal.clone() };
    let run = rig.run(&goal);
    rig.check_alive();
    let r = &run.result;
    rig.assert_in_true_hole(r);
    assert!(
        (r.map_yaw - yaw).abs() <= r.map_yaw_spread,
        "true yaw 4° outside {:.2}° ± {:.2}°",
        r.map_yaw.to_degrees(),
        r.map_yaw_spread.to_degrees()
    );
    assert!(run.feedback.iter().all(|f| f.yaw_hypotheses > 1), "{:?}", run.feedback);
}

/// The sliding searches over DDS (Sec. 4.3) on the connector board: `spiral` and `combined`
/// both end SUCCEEDED in the true socket, found on the drop into it; feedback shows the
/// phase `spiral` and the path slid; combined slides less. Then a cancel mid-slide lifts the
/// probe to the safe height and ends CANCELED.
#[test]
fn t24_spiral_and_combined_slide_into_the_socket_and_a_cancel_mid_slide_lifts() {
    let mut rig = Rig::start(RigSpec { seed: 3, ..RigSpec::new(34, "taskboard_connector") });
    let mut paths = Vec::new();
    for strategy in ["spiral", "combined"] {
        let goal = LocateHoleGoal { strategy: strategy.into(), ..rig.goal.clone() };
        let run = rig.run(&goal);
        rig.check_alive();
        let r = &run.result;
        assert_eq!(run.status, GoalStatusEnum::Succeeded, "{strategy}: {}", r.message);
        rig.assert_in_true_hole(r);
        assert!(run.feedback.iter().any(|f| f.phase == "spiral"), "{strategy}: no spiral phase in the feedback");
        let path: Vec<f64> = run.feedback.iter().map(|f| f.path_length).collect();
        assert!(path.windows(2).all(|w| w[1] >= w[0]), "{strategy}: path length went back: {path:?}");
        let last = run.touches.last().expect("a ~/touches message for the drop into the socket");
        assert_eq!(last.region_name, rig.map.goal_region().name, "{strategy}: the last record is the drop");
        // The spiral drops into it; combined's jump by Eq. 2 may touch down in it.
        assert!(last.phase == "spiral" || (strategy == "combined" && last.phase == "moving"), "{}", last.phase);
        // The result tells the path slid, as the feedback counted it.
        let slid_mm: f64 = r.message.split("slid ").nth(1).and_then(|t| t.split(' ').next()?.parse().ok()).unwrap();
        assert!((slid_mm - path.last().unwrap() * 1e3).abs() < 0.11, "{strategy}: {} against {path:?}", r.message);
        assert!(r.message.contains("lifted to the safe height"), "{strategy}: {}", r.message);
        paths.push(*path.last().unwrap());
        eprintln!(
            "  {strategy}: {} touches, {:.1} mm slid, {:.1} s",
            r.touches,
            path.last().unwrap() * 1e3,
            r.elapsed_s
        );
    }
    assert!(paths[1] < paths[0], "combined slid {} m, spiral {} m", paths[1], paths[0]);

    let safe_m = rig.z0 + rig.map.top_height_m() + clearance_m();
    let sent = Instant::now();
    let id = rig.send(&LocateHoleGoal { strategy: "spiral".into(), ..rig.goal.clone() });
    // Mid-slide: the equilibrium near the surface for two seconds after the first touch.
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let low: Vec<Instant> =
            rig.heights_since(sent).into_iter().filter(|(_, h)| *h < safe_m - 0.004).map(|(t, _)| t).collect();
        if low.first().is_some_and(|t| t.elapsed() > Duration::from_secs(2)) {
            break;
        }
        assert!(Instant::now() < deadline, "the probe did not slide within 30 s");
        std::thread::sleep(Duration::from_millis(10));
    }
    rig.rt.block_on(rig.cancel(id)).expect("cancel answered");
    let run = rig.follow(id);
    rig.check_alive();
    assert_eq!(run.result.outcome, LocateHoleResult::CANCELED, "{}", run.result.message);
    std::thread::sleep(Duration::from_millis(500));
    let (_, last) = *rig.heights_since(sent).last().unwrap();
    assert!(last >= safe_m - 0.001, "last equilibrium {last:.4} m below the safe height {safe_m:.4} m");
}

/// A wrench gap of 200 ms as the first slide starts (the sim's `dropout@s1:200`; the node's
/// own 50 ms `wrench_timeout`, as a real FR3's): the arm
/// holds, then the probe lifts, touches down at the spiral's next point and the combined
/// search still ends in the true socket, having ridden through one sensor pause.
#[test]
fn t25_a_wrench_gap_mid_slide_stops_the_slide_and_the_search_goes_on() {
    let spec = RigSpec {
        seed: 3,
        sim_args: &["--fault", "dropout@s1:200"],
        node_params: DEFAULT_TIMEOUTS,
        ..RigSpec::new(35, "taskboard_connector")
    };
    let mut rig = Rig::start(spec);
    let run = rig.run(&LocateHoleGoal { strategy: "combined".into(), ..rig.goal.clone() });
    rig.check_alive();
    let r = &run.result;
    assert_eq!(run.status, GoalStatusEnum::Succeeded, "{}", r.message);
    rig.assert_in_true_hole(r);
    assert!(r.message.contains("1 sensor pauses ridden through"), "{}", r.message);
    assert!(run.feedback.iter().any(|f| f.sensor_pauses == 1), "feedback counts the pause");
}

/// The acceptance of the sliding searches over DDS at full size (about 30 minutes, so not in
/// `tests/run.sh`): `../shared/bin/netns-run cargo test --release --offline --test e2e --
/// --ignored t26` (`TL_E2E_SEEDS=N` for fewer placements). On 20 placements of the connector
/// board (seeds 1–20), δr as tuned and 2× too coarse, `hole_tolerance` 1 mm: combined
/// slides less and ends sooner than the spiral on average, succeeds in every trial the
/// coarse spiral misses, every success is in the true socket, and hole_pose lies within 1 mm
/// of its centre.
#[test]
#[ignore]
fn t26_twenty_placements_spiral_against_combined_over_dds() {
    let seeds: u64 = std::env::var("TL_E2E_SEEDS").ok().and_then(|s| s.parse().ok()).unwrap_or(20);
    let coarse = format!("delta_r:={}", 2.0 * touch_locator::registration::SpiralParams::default().delta_r_m);
    for (k, factor) in ["1x", "2x"].into_iter().enumerate() {
        let mut params = vec!["hole_tolerance:=0.001"];
        if k == 1 {
            params.push(&coarse);
        }
        // strategy -> (successes, path, time) summed; the seeds each missed.
        let mut sums = [(0u32, 0.0f64, 0.0f64); 2];
        let mut missed: [Vec<u64>; 2] = [Vec::new(), Vec::new()];
        let mut worst_centre = 0.0f64;
        for seed in 1..=seeds {
            let domain = 100 + (2 * seed as u16 + k as u16) % 120;
            let mut rig =
                Rig::start(RigSpec { seed, node_params: &params, ..RigSpec::new(domain, "taskboard_connector") });
            let (centre, _) = rig.truth();
            for (i, strategy) in ["spiral", "combined"].into_iter().enumerate() {
                let run = rig.run(&LocateHoleGoal { strategy: strategy.into(), ..rig.goal.clone() });
                rig.check_alive();
                let r = &run.result;
                let path = run.feedback.last().map_or(0.0, |f| f.path_length);
                eprintln!(
                    "  δr {factor} seed {seed} {strategy}: {} {:.1} mm {:.1} s | {}",
                    r.outcome,
                    path * 1e3,
                    r.elapsed_s,
                    r.message
                );
                sums[i].1 += path;
                sums[i].2 += r.elapsed_s;
                if r.outcome == LocateHoleResult::SUCCEEDED {
                    rig.assert_in_true_hole(r);
                    let c: Point3<f64> = r.hole_pose.pose.position.into();
                    let d = c - centre;
                    let n = rig.normal();
                    let off = (d - n * n.dot(&d)).norm();
                    assert!(off < 0.001, "δr {factor} seed {seed} {strategy}: hole_pose {:.2} mm off", off * 1e3);
                    worst_centre = worst_centre.max(off);
                    sums[i].0 += 1;
                } else {
                    missed[i].push(seed);
                }
            }
        }
        let n = seeds as f64;
        for (i, strategy) in ["spiral", "combined"].into_iter().enumerate() {
            let (ok, path, time) = sums[i];
            eprintln!("δr {factor} {strategy}: {ok}/{seeds}, mean {:.1} mm, {:.1} s", path / n * 1e3, time / n);
        }
        eprintln!("δr {factor}: hole_pose at most {:.2} mm from the socket centre", worst_centre * 1e3);
        assert!(missed[1].is_empty(), "δr {factor}: combined missed seeds {:?}", missed[1]);
        assert!(sums[1].1 < sums[0].1 && sums[1].2 < sums[0].2, "δr {factor}: combined not shorter: {sums:?}");
    }
}
