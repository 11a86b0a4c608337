//! The `touch_locator` ROS 2 node: topics, the `locate_hole` action, parameters.
//!
//! One driver loop pumps the pure [`Session`]: wrench samples and joint states go in as they
//! arrive (a contact stop is published from the very wrench sample that crossed the
//! threshold), a 1 ms tick advances the motion, setpoints go out on the equilibrium-pose and
//! impedance-setpoint topics. Goals and cancels arrive through channels fed by their own
//! tasks, results are sent by tasks of their own (ros2-client's `send_result_response`
//! waits for the client to ask), so the loop never blocks on a client.

use super::context::{action_qos, make_context, node_name, reliable_qos, resolve, sensor_qos, RosError};
use super::goal::{feedback_msg, goal_spec, result_msg, search_region_msg, touch_msg, touch_params, MapCache};
use super::msgs::{
    ImpedanceSetpoint, JointState, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, OccupancyGrid, PoseStamped,
    Time, Touch, WrenchStamped,
};
use super::params::{load_params_file, NodeParams, RosArgs};
use super::recording::{BagContext, GoalBag};
use super::route::{setpoint_msgs, OutputGate, BASE_FRAME};
use crate::bag::{log_time_ns, Role, Topics};
use crate::kinematics::Fr3Model;
use crate::session::{GoalOutcome, GoalResult, Session, SessionEvent};
use crate::touch::{PoseSample, Setpoint, WrenchSample};
use anyhow::{Context as _, Result};
use futures::StreamExt;
use ros2_client::action::{self, AsyncActionServer, ExecutingGoalHandle, GoalEndStatus, NewGoalHandle};
use ros2_client::qos::History;
use ros2_client::{ActionTypeName, MessageTypeName, Node, NodeOptions, ParameterValue, Publisher, ServiceMapping};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};
use tokio::sync::mpsc;
use tracing::{debug, info, info_span, warn, Instrument};

type Server = AsyncActionServer<LocateHoleGoal, LocateHoleResult, LocateHoleFeedback>;
type Handle = ExecutingGoalHandle<LocateHoleGoal>;

/// What the node is started with.
#[derive(Debug, Clone)]
pub struct NodeOptionsCli {
    pub ros: RosArgs,
    pub urdf: PathBuf,
    /// Restrict DDS to loopback whatever the environment says.
    pub force_loopback: bool,
}

/// A bundled file (`config/…`, `maps/…`): as given when it exists, else in the crate's own
/// folder (so the binary works from any directory of a source checkout).
pub fn find_resource(path: &std::path::Path) -> PathBuf {
    if path.exists() || path.is_absolute() {
        return path.to_path_buf();
    }
    let bundled = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    if bundled.exists() {
        bundled
    } else {
        path.to_path_buf()
    }
}

/// The parameters from the defaults, `--params-file`s and `-p` overrides, in that order.
pub fn initial_params(ros: &RosArgs, node: &str) -> Result<NodeParams> {
    let mut params = NodeParams::default();
    for file in &ros.params_files {
        let values = load_params_file(file, node).map_err(anyhow::Error::msg)?;
        params.apply(&file.display().to_string(), &values).map_err(anyhow::Error::msg)?;
    }
    let overrides = ros.param_overrides(node);
    params.apply("--ros-args -p", &overrides).map_err(anyhow::Error::msg)?;
    Ok(params)
}

struct Outputs {
    equilibrium: Publisher<PoseStamped>,
    setpoint: Publisher<ImpedanceSetpoint>,
    touches: Publisher<Touch>,
    search_region: Publisher<OccupancyGrid>,
}

impl Outputs {
    fn publish_setpoint(&self, sp: &Setpoint) -> (PoseStamped, ImpedanceSetpoint) {
        let (pose, setpoint) = setpoint_msgs(sp, Time::now());
        if let Err(e) = self.equilibrium.publish(pose.clone()) {
            warn!("equilibrium pose not published: {e:?}");
        }
        if let Err(e) = self.setpoint.publish(setpoint.clone()) {
            warn!("impedance setpoint not published: {e:?}");
        }
        (pose, setpoint)
    }
}

/// The goal being executed.
struct Active {
    handle: Handle,
    session: Session,
    span: tracing::Span,
    /// The span of the touch in flight (a child of the goal's).
    touch_span: tracing::Span,
    /// Latency from receiving a crossing wrench sample to publishing its stop (s).
    stop_latency_s: Vec<f64>,
    bag: GoalBag,
}

/// Runs the node until `stop` resolves.
pub async fn run_node(cli: NodeOptionsCli, stop: impl std::future::Future<Output = ()>) -> Result<()> {
    let name = cli.ros.node_name("touch_locator").to_string();
    let namespace = cli.ros.namespace(&name).to_string();
    let params = Arc::new(Mutex::new(initial_params(&cli.ros, &name)?));
    let kin = Fr3Model::load(&cli.urdf).with_context(|| format!("robot model {}", cli.urdf.display()))?;
    // Bags carry the model the poses were computed with.
    let urdf = std::fs::read_to_string(&cli.urdf).with_context(|| format!("robot model {}", cli.urdf.display()))?;

    let context = make_context(cli.force_loopback)?;
    let snapshot = lock(&params).clone();
    let (validator_params, setter_params) = (params.clone(), params.clone());
    // ros2-client runs the set action for every declared value at creation: log only later sets.
    let ready = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let ready_in_setter = ready.clone();
    let options = snapshot
        .declare_all(NodeOptions::new().enable_rosout(true))
        .parameter_validator(Box::new(move |n, v| lock(&validator_params).check(n, v)))
        .parameter_set_action(Box::new(move |n, v| {
            let r = lock(&setter_params).set(n, v);
            if r.is_ok() && ready_in_setter.load(std::sync::atomic::Ordering::Relaxed) {
                info!("parameter {n} = {}", show(v));
            }
            r
        }));
    let mut node =
        context.new_node(node_name(&namespace, &name)?, options).map_err(|e| anyhow::anyhow!("node: {e:?}"))?;
    ready.store(true, std::sync::atomic::Ordering::Relaxed);
    let spinner = node.spinner().map_err(|e| anyhow::anyhow!("spinner: {e:?}"))?;
    tokio::spawn(async move {
        if let Err(e) = spinner.spin().await {
            warn!("spinner stopped: {e:?}");
        }
    });

    let topic = |node: &Node, param: &str, pkg: &str, ty: &str| -> Result<(rustdds::Topic, String)> {
        let remapped = cli.ros.remap_name(&name, param);
        let n = resolve(&remapped, &namespace, &name)?;
        let t = node
            .create_topic(&n, MessageTypeName::new(pkg, ty), &reliable_qos(10))
            .map_err(|e| anyhow::anyhow!("topic {n}: {e:?}"))?;
        Ok((t, n.to_string()))
    };
    let (wrench_topic, wrench_name) = topic(&node, &snapshot.wrench_topic, "geometry_msgs", "WrenchStamped")?;
    let (joints_topic, joints_name) = topic(&node, &snapshot.joint_states_topic, "sensor_msgs", "JointState")?;
    let (eq_topic, eq_name) = topic(&node, &snapshot.equilibrium_pose_topic, "geometry_msgs", "PoseStamped")?;
    let (sp_topic, sp_name) = topic(&node, &snapshot.setpoint_topic, "touch_locator_msgs", "ImpedanceSetpoint")?;
    let (touches_topic, touches_name) = topic(&node, &snapshot.touches_topic, "touch_locator_msgs", "Touch")?;
    let (region_topic, _) = topic(&node, "~/search_region", "nav_msgs", "OccupancyGrid")?;
    let wrench_sub = node.create_subscription::<WrenchStamped>(&wrench_topic, Some(sensor_qos())).map_err(dds)?;
    let joints_sub = node
        .create_subscription::<JointState>(&joints_topic, Some(sensor_qos().history(History::KeepLast { depth: 10 })))
        .map_err(dds)?;
    let outputs = Outputs {
        equilibrium: node.create_publisher(&eq_topic, Some(reliable_qos(10))).map_err(dds)?,
        setpoint: node.create_publisher(&sp_topic, Some(reliable_qos(10))).map_err(dds)?,
        touches: node.create_publisher(&touches_topic, Some(reliable_qos(100))).map_err(dds)?,
        search_region: node.create_publisher(&region_topic, Some(reliable_qos(10))).map_err(dds)?,
    };
    let action_name = resolve(&cli.ros.remap_name(&name, "~/locate_hole"), &namespace, &name)?;
    let topics = Topics::new(&wrench_name, &joints_name, &eq_name, &sp_name, &touches_name, &action_name.to_string());
    let server: Arc<Server> = Arc::new(AsyncActionServer::new(
        node.create_action_server(
            ServiceMapping::Enhanced,
            &action_name,
            &ActionTypeName::new("touch_locator_msgs", "LocateHole"),
            action_qos(),
        )
        .map_err(dds)?,
    ));
    info!(node = %node.fully_qualified_name(), action = %action_name, domain = node.domain_id(), "touch_locator ready");

    let (goal_tx, mut goal_rx) = mpsc::channel::<NewGoalHandle<LocateHoleGoal>>(8);
    let (cancel_tx, mut cancel_rx) = mpsc::channel(8);
    spawn_receivers(server.clone(), goal_tx, cancel_tx);

    // The session's clock: seconds since `start`, from whole nanoseconds (bags record those).
    let start = Instant::now();
    let epoch_ns = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| log_time_ns(0, d));
    let clock = || start.elapsed();
    let wrenches = wrench_sub.async_stream();
    let joints = joints_sub.async_stream();
    tokio::pin!(wrenches, joints);
    let mut tick = tokio::time::interval(Duration::from_millis(1));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut maps = MapCache::default();
    let mut last_pose: Option<PoseSample> = None;
    let mut last_joints: Option<(JointState, Duration)> = None;
    let mut active: Option<Active> = None;
    let mut goals_started: u64 = 0;
    let mut gate = OutputGate::default();
    // Why the newest joint state gave no pose, if it did not (warned once per reason).
    let mut joint_problem: Option<String> = None;
    tokio::pin!(stop);
    loop {
        // Every branch says when it happened: the `now` fed to the session.
        let (at, events, from_wrench): (Duration, Vec<SessionEvent>, bool) = tokio::select! {
            _ = &mut stop => break,
            Some(w) = wrenches.next() => match w {
                Ok((msg, _)) => {
                    let at = clock();
                    let t = at.as_secs_f64();
                    let (force, torque) = msg.wrench.to_vectors();
                    // Staleness is judged by arrival time: robot and host clocks may differ.
                    let sample = WrenchSample { stamp_s: t, force, torque };
                    match &mut active {
                        Some(a) => {
                            a.bag.record(Role::Wrench, at, Some(msg.header.stamp), &msg);
                            (at, a.session.on_wrench(sample, t), true)
                        }
                        None => (at, Vec::new(), false),
                    }
                }
                Err(e) => { warn!("wrench sample unreadable: {e:?}"); (clock(), Vec::new(), false) }
            },
            Some(j) = joints.next() => match j {
                Ok((msg, _)) => {
                    let at = clock();
                    let t = at.as_secs_f64();
                    if let Some(a) = &mut active {
                        a.bag.record(Role::JointStates, at, Some(msg.header.stamp), &msg);
                    }
                    match kin.joints_from_state(&msg.name, &msg.position) {
                        Ok(q) => {
                            if joint_problem.take().is_some() {
                                info!("joint states on {} usable again", joints_name);
                            }
                            let tcp = kin.forward(&q);
                            let sample = PoseSample { stamp_s: t, position: tcp.translation.vector.into(), orientation: tcp.rotation };
                            last_pose = Some(sample);
                            last_joints = Some((msg, at));
                            (at, active.as_mut().map_or_else(Vec::new, |a| a.session.on_pose(sample, t)), false)
                        }
                        Err(e) => {
                            let why = e.to_string();
                            if joint_problem.as_deref() != Some(why.as_str()) {
                                warn!("joint state on {} unusable: {why}; the TCP pose is not updated", joints_name);
                                joint_problem = Some(why.clone());
                            }
                            if let Some(a) = &mut active {
                                a.session.on_pose_unusable(why);
                            }
                            (at, Vec::new(), false)
                        }
                    }
                }
                Err(e) => { warn!("joint state unreadable: {e:?}"); (clock(), Vec::new(), false) }
            },
            _ = tick.tick() => {
                let at = clock();
                if let Some(a) = &mut active {
                    // Retune between touches: σ_d, N_d and thresholds apply from the next touch.
                    // Read under the lock, not cloned: this runs every 1 ms.
                    let p = lock(&params);
                    a.bag.tick(at, &p);
                    a.session.retune(p.search_params(), touch_params(&p));
                    drop(p);
                    (at, a.session.tick(at.as_secs_f64()), false)
                } else { (at, Vec::new(), false) }
            },
            Some(g) = goal_rx.recv() => {
                let at = clock();
                if active.is_some() {
                    info!(goal = ?g.goal_id(), "second goal rejected: one goal at a time");
                    if let Err(e) = server.reject_goal(g).await { warn!("reject failed: {e:?}"); }
                    (at, Vec::new(), false)
                } else {
                    if last_pose.is_none() {
                        // A goal right after start-up: give the joint states a moment to arrive.
                        let deadline = tokio::time::Instant::now() + Duration::from_secs(2);
                        while last_pose.is_none() {
                            match tokio::time::timeout_at(deadline, joints.next()).await {
                                Ok(Some(Ok((msg, _)))) => {
                                    let jat = clock();
                                    match kin.joints_from_state(&msg.name, &msg.position) {
                                        Ok(q) => {
                                            let tcp = kin.forward(&q);
                                            let position = tcp.translation.vector.into();
                                            last_pose = Some(PoseSample { stamp_s: jat.as_secs_f64(), position, orientation: tcp.rotation });
                                            last_joints = Some((msg, jat));
                                            joint_problem = None;
                                        }
                                        Err(e) => joint_problem = Some(e.to_string()),
                                    }
                                }
                                Ok(Some(Err(_))) => {}
                                Ok(None) | Err(_) => break,
                            }
                        }
                    }
                    let at = clock();
                    goals_started += 1;
                    let p = lock(&params).clone();
                    // The newest joint state decides: an unusable one means the pose is not known now.
                    let pose = match (&joint_problem, last_pose) {
                        (Some(why), _) => Err(format!("joint states on {joints_name} arrive but are unusable: {why}")),
                        (None, Some(pose)) => Ok(pose),
                        (None, None) => Err(format!("no joint states on {joints_name} within 2 s of the goal: the TCP pose is unknown (is joint_states_topic right?)")),
                    };
                    match start_goal(&server, g, &p, &mut maps, pose, at.as_secs_f64(), goals_started).await {
                        Ok(Some((mut a, ev, goal))) => {
                            let ctx = BagContext { epoch_ns, urdf: &urdf, topics: &topics, last_joints: last_joints.as_ref() };
                            let id = format!("{:?}", a.handle.goal_id());
                            a.bag = GoalBag::start(&ctx, &goal, id, goals_started, &p, a.session.search().map(), at);
                            gate = OutputGate::default();
                            active = Some(a);
                            (at, ev, false)
                        }
                        Ok(None) => (at, Vec::new(), false),
                        Err(e) => { warn!("goal not started: {e}"); (at, Vec::new(), false) }
                    }
                }
            },
            Some(c) = cancel_rx.recv() => {
                let c: action::CancelHandle = c;
                match &mut active {
                    Some(a) if c.contains_goal(&a.handle.goal_id()) => {
                        info!(parent: &a.span, "cancel requested: retracting");
                        if let Err(e) = server.respond_to_cancel_requests(&c, std::iter::once(a.handle.goal_id())).await {
                            warn!("cancel response failed: {e:?}");
                        }
                        let at = clock();
                        a.bag.cancel(at);
                        (at, a.session.cancel(at.as_secs_f64()), false)
                    }
                    _ => {
                        if let Err(e) = server.respond_to_cancel_requests(&c, std::iter::empty()).await {
                            warn!("cancel response failed: {e:?}");
                        }
                        (clock(), Vec::new(), false)
                    }
                }
            },
        };
        let routed = gate.route(events, at.as_secs_f64(), from_wrench);
        let Some(a) = &mut active else { continue };
        if let Some(r) = send_outputs(&server, &outputs, a, routed, at, from_wrench, clock).await {
            if let Some(mut a) = active.take() {
                let msg = result_msg(&r);
                std::mem::replace(&mut a.bag, GoalBag::off()).finish(Some(&msg), at);
                finish_goal(&server, a, r);
            }
        }
    }
    if let Some(a) = active.take() {
        a.bag.finish(None, clock());
    }
    info!("touch_locator stopping");
    Ok(())
}

/// Publishes and records a step's routed events; returns the result when the goal ended.
async fn send_outputs(
    server: &Arc<Server>,
    outputs: &Outputs,
    a: &mut Active,
    events: Vec<SessionEvent>,
    at: Duration,
    from_wrench: bool,
    clock: impl Fn() -> Duration,
) -> Option<GoalResult> {
    let stop = from_wrench
        && matches!(events.first(), Some(SessionEvent::Setpoint(_)))
        && events.iter().any(|e| matches!(e, SessionEvent::ContactDetected { .. }));
    let mut finished = None;
    for ev in events {
        match ev {
            SessionEvent::Setpoint(sp) => {
                let (pose, setpoint) = outputs.publish_setpoint(&sp);
                if stop && from_wrench {
                    a.stop_latency_s.push((clock() - at).as_secs_f64());
                }
                a.bag.record(Role::EquilibriumPose, at, Some(pose.header.stamp), &pose);
                a.bag.record(Role::ImpedanceSetpoint, at, Some(setpoint.header.stamp), &setpoint);
            }
            SessionEvent::Touch(rec) => {
                info!(parent: &a.touch_span, touch = rec.index, region = %rec.region_name, phase = rec.phase.as_str(),
                    "touch {}: contact {:?} on `{}`, {:.1} mm² left", rec.index, rec.contact.map(|c| [c.x, c.y, c.z]), rec.region_name, rec.candidate_area_m2 * 1e6);
                a.touch_span = info_span!(parent: &a.span, "touch", n = rec.index + 1);
                let msg = touch_msg(&rec, Time::now(), BASE_FRAME);
                if let Err(e) = outputs.touches.publish(msg.clone()) {
                    warn!("touch not published: {e:?}");
                }
                a.bag.record(Role::Touches, at, Some(msg.header.stamp), &msg);
                let grid = search_region_msg(a.session.search(), Time::now());
                if let Err(e) = outputs.search_region.publish(grid.clone()) {
                    warn!("search region not published: {e:?}");
                }
                a.bag.record(Role::SearchRegion, at, Some(grid.header.stamp), &grid);
                a.bag.flush();
            }
            SessionEvent::Feedback(p) => {
                let msg = feedback_msg(&p);
                a.bag.record(Role::Feedback, at, None, &msg);
                if let Err(e) = server.publish_feedback(a.handle.clone(), msg).await {
                    warn!("feedback not published: {e:?}");
                }
            }
            SessionEvent::Finished(r) => finished = Some(r),
            SessionEvent::ContactDetected { normal_force_n, .. } => {
                debug!(parent: &a.touch_span, "contact at {normal_force_n:.2} N")
            }
        }
    }
    finished
}

/// Validates and accepts a goal; an invalid one is accepted and ended INVALID_GOAL at once.
async fn start_goal(
    server: &Arc<Server>,
    g: NewGoalHandle<LocateHoleGoal>,
    p: &NodeParams,
    maps: &mut MapCache,
    pose: Result<PoseSample, String>,
    now_s: f64,
    seed: u64,
) -> Result<Option<(Active, Vec<SessionEvent>, LocateHoleGoal)>, String> {
    let id = g.goal_id();
    let goal = server.get_new_goal(g.clone()).ok_or("goal vanished before it was read")?;
    let span = info_span!("goal", id = %format!("{id:?}"), map = %goal.map);
    let accepted = server.accept_goal(g).await.map_err(|e| format!("accept: {e:?}"))?;
    let handle = server.start_executing_goal(accepted).await.map_err(|e| format!("execute: {e:?}"))?;
    let spec = goal_spec(&goal, p, maps, seed);
    let fail = |outcome: GoalOutcome, message: String| GoalResult {
        outcome,
        message,
        hole_position: None,
        touches: 0,
        elapsed_s: 0.0,
        base_height_m: None,
    };
    let started = match (spec, pose) {
        (Err(e), _) => Err(fail(GoalOutcome::InvalidGoal, e)),
        (Ok(_), Err(why)) => Err(fail(GoalOutcome::SensorFault, why)),
        (Ok(spec), Ok(pose)) => {
            let strategy = spec.search.strategy;
            match Session::start(spec, pose, now_s) {
                Ok((session, events)) => {
                    info!(parent: &span, strategy = %strategy, "goal accepted: {} from ({:.3}, {:.3}, {:.3})", goal.map, goal.initial_guess.x, goal.initial_guess.y, goal.initial_guess.z);
                    Ok((session, events))
                }
                Err(e) => {
                    let outcome = if e.0.contains("TCP pose") || e.0.contains("pose is") {
                        GoalOutcome::SensorFault
                    } else {
                        GoalOutcome::InvalidGoal
                    };
                    Err(fail(outcome, e.0))
                }
            }
        }
    };
    match started {
        Ok((session, events)) => {
            let touch_span = info_span!(parent: &span, "touch", n = 1);
            let a = Active { handle, session, span, touch_span, stop_latency_s: Vec::new(), bag: GoalBag::off() };
            Ok(Some((a, events, goal)))
        }
        Err(r) => {
            warn!(parent: &span, "goal refused: {}", r.message);
            spawn_result(server.clone(), handle, r);
            Ok(None)
        }
    }
}

fn finish_goal(server: &Arc<Server>, a: Active, r: GoalResult) {
    let mut lat = a.stop_latency_s.clone();
    lat.sort_by(f64::total_cmp);
    let p99 = lat.get(((lat.len() as f64 * 0.99) as usize).min(lat.len().saturating_sub(1))).copied();
    info!(parent: &a.span, outcome = ?r.outcome, touches = r.touches, elapsed_s = r.elapsed_s,
        "goal ended {:?}: {} (contact-stop latency p99 {:?} µs over {} stops)", r.outcome, r.message, p99.map(|v| (v * 1e6).round()), lat.len());
    spawn_result(server.clone(), a.handle, r);
}

fn spawn_result(server: Arc<Server>, handle: Handle, r: GoalResult) {
    let status = match r.outcome {
        GoalOutcome::Succeeded => GoalEndStatus::Succeeded,
        GoalOutcome::Canceled => GoalEndStatus::Canceled,
        _ => GoalEndStatus::Aborted,
    };
    let msg = result_msg(&r);
    tokio::spawn(
        async move {
            match tokio::time::timeout(Duration::from_secs(60), server.send_result_response(handle, status, msg)).await
            {
                Ok(Ok(())) => {}
                Ok(Err(e)) => warn!("result not sent: {e:?}"),
                Err(_) => warn!("result not sent: the client did not ask for it within 60 s"),
            }
        }
        .in_current_span(),
    );
}

fn spawn_receivers(
    server: Arc<Server>,
    goals: mpsc::Sender<NewGoalHandle<LocateHoleGoal>>,
    cancels: mpsc::Sender<action::CancelHandle>,
) {
    let s = server.clone();
    tokio::spawn(async move {
        loop {
            match s.receive_new_goal().await {
                Ok(g) => {
                    if goals.send(g).await.is_err() {
                        break;
                    }
                }
                Err(e) => warn!("goal request unreadable: {e:?}"),
            }
        }
    });
    tokio::spawn(async move {
        loop {
            match server.receive_cancel_request().await {
                Ok(c) => {
                    if cancels.send(c).await.is_err() {
                        break;
                    }
                }
                Err(e) => warn!("cancel request unreadable: {e:?}"),
            }
        }
    });
}

fn lock(p: &Mutex<NodeParams>) -> std::sync::MutexGuard<'_, NodeParams> {
    p.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn dds<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow::Error::new(RosError::Dds(format!("{e:?}")))
}

fn show(v: &ParameterValue) -> String {
    match v {
        ParameterValue::Double(d) => d.to_string(),
        ParameterValue::Integer(i) => i.to_string(),
        ParameterValue::String(s) => format!("{s:?}"),
        ParameterValue::Boolean(b) => b.to_string(),
        other => format!("{other:?}"),
    }
}
