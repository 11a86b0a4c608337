//! The `touch_locator` ROS 2 node: a thin pump of the [`Driver`] over DDS.
//!
//! One loop takes what arrives (wrench samples, joint states, goals, cancels, a 1 ms tick),
//! stamps it with the node's clock, hands it to the driver and sends what the driver returns:
//! setpoints on the equilibrium-pose and impedance-setpoint topics (a contact stop goes out
//! from the very wrench sample that crossed), touches, search regions, feedback, results,
//! and the bag records to the recorder thread. Parameter changes arrive through
//! ros2-client's validator and set-action closures into a [`ParamStore`]; the loop hands a
//! changed store to the driver before the next input. Results are sent by tasks of their own
//! (ros2-client's `send_result_response` waits for the client to ask), so the loop never
//! blocks on a client.

use super::context::{action_qos, latched_qos, make_context, reliable_qos, resolve, sensor_qos, RosError};
use super::controller::StiffnessClient;
use super::params::{make_node, ParamStore};
use crate::bag::record::{BagEvent, BagSink};
use crate::driver::maps::SharedMaps;
use crate::driver::record::Topics;
use crate::driver::{Driver, DriverConfig, Input, Notice, Output};
use crate::kinematics::Fr3Model;
use crate::map::LoadBudget;
use crate::msgs::{
    ImpedanceSetpoint, JointState, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, MarkerArray, OccupancyGrid,
    Outcome, PoseStamped, TfMessage, Touch, WrenchStamped,
};
use crate::params::{NodeParams, RosArgs};
use anyhow::{Context as _, Result};
use futures::future::FusedFuture as _;
use futures::{FutureExt as _, StreamExt};
use ros2_client::action::{self, AsyncActionServer, ExecutingGoalHandle, GoalEndStatus, NewGoalHandle};
use ros2_client::qos::History;
use ros2_client::{ActionTypeName, MessageTypeName, Node, Publisher, ServiceMapping};
use std::path::PathBuf;
use std::sync::Arc;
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

/// The node's publishers and its action server.
struct Outputs {
    equilibrium: Publisher<PoseStamped>,
    setpoint: Publisher<ImpedanceSetpoint>,
    touches: Publisher<Touch>,
    search_region: Publisher<OccupancyGrid>,
    /// `/tf_static` and `~/markers`, both latched.
    tf_static: Publisher<TfMessage>,
    markers: Publisher<MarkerArray>,
    server: Arc<Server>,
    /// The controller's stiffness call, and where its answers go (to `Inputs::stiffness_acks`).
    stiffness: Arc<StiffnessClient>,
    stiffness_timeout: Duration,
    stiffness_acks: mpsc::Sender<(u64, Result<(), String>)>,
    /// The number of the last stiffness call: only its answer goes to the driver (a late
    /// answer to an earlier call, one the touch gave up on, must not count for a later one).
    stiffness_calls: std::sync::atomic::AtomicU64,
    /// For a controller that ignores a shared target topic: who else publishes there.
    target_graph: Option<TargetGraph>,
    /// Results being sent (each waits for its client to ask); awaited briefly at shutdown.
    results: std::sync::Mutex<Vec<tokio::task::JoinHandle<()>>>,
}

/// Inputs as ros2-client gives them.
struct Inputs {
    wrench: ros2_client::Subscription<WrenchStamped>,
    joints: ros2_client::Subscription<JointState>,
    /// The measured TCP pose, when `pose_source` is `current_pose`.
    current_pose: Option<ros2_client::Subscription<PoseStamped>>,
    goals: mpsc::Receiver<NewGoalHandle<LocateHoleGoal>>,
    cancels: mpsc::Receiver<action::CancelHandle>,
    /// The controller's answers to the stiffness calls, numbered as the calls are.
    stiffness_acks: mpsc::Receiver<(u64, Result<(), String>)>,
}

/// The target topic of a single-publisher controller, and this node's writer on it.
struct TargetGraph {
    context: ros2_client::Context,
    owners: super::graph::WriterOwners,
    topic: String,
    own: ros2_client::Gid,
}

impl TargetGraph {
    fn others(&self) -> Vec<String> {
        super::graph::other_publishers(&self.context, &self.owners, &self.topic, self.own)
    }
}

/// The goal the action server is executing, with its log spans.
struct ActiveGoal {
    handle: Handle,
    span: tracing::Span,
    touch_span: tracing::Span,
    /// Latency from receiving a crossing wrench sample to publishing its stop (s).
    stop_latency_s: Vec<f64>,
}

/// Runs the node until `stop` resolves.
pub async fn run_node(cli: NodeOptionsCli, stop: impl std::future::Future<Output = ()>) -> Result<()> {
    let name = cli.ros.node_name("touch_locator").to_string();
    let namespace = cli.ros.namespace(&name).to_string();
    let params = super::params::initial_params(&cli.ros, &name)?;
    let kinematics = Fr3Model::load(&cli.urdf).with_context(|| format!("robot model {}", cli.urdf.display()))?;
    // Bags carry the model the poses were computed with.
    let urdf = std::fs::read_to_string(&cli.urdf).with_context(|| format!("robot model {}", cli.urdf.display()))?;
    let store = Arc::new(ParamStore::new(params.clone()));
    let context = make_context(cli.force_loopback)?;
    let mut node = make_node(&context, &namespace, &name, &params, store.clone())?;
    let spinner = node.spinner().map_err(|e| anyhow::anyhow!("spinner: {e:?}"))?;
    tokio::spawn(async move {
        if let Err(e) = spinner.spin().await {
            warn!("spinner stopped: {e:?}");
        }
    });
    let (inputs, outputs, topics) = open_io(&mut node, &context, &cli.ros, &namespace, &name, &params)?;
    let epoch_ns = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64);
    let config = DriverConfig { kinematics, urdf, topics, epoch_ns, first_seed: 1, params };
    let maps = SharedMaps::default();
    let driver = Driver::new(config, Box::new(maps.clone()));
    pump(driver, maps, inputs, outputs, store, stop).await
}

/// Subscriptions, publishers and the action server, on the names the parameters and remaps give.
fn open_io(
    node: &mut Node,
    context: &ros2_client::Context,
    ros: &RosArgs,
    namespace: &str,
    name: &str,
    p: &NodeParams,
) -> Result<(Inputs, Outputs, Topics)> {
    let topic = |node: &mut Node, param: &str, pkg: &str, ty: &str| -> Result<(rustdds::Topic, String)> {
        let n = resolve(&ros.remap_name(name, param), namespace, name)?;
        let t = node
            .create_topic(&n, MessageTypeName::new(pkg, ty), &reliable_qos(10))
            .map_err(|e| anyhow::anyhow!("topic {n}: {e:?}"))?;
        Ok((t, n.to_string()))
    };
    let (wrench_topic, wrench_name) = topic(node, &p.wrench_topic, "geometry_msgs", "WrenchStamped")?;
    let (joints_topic, joints_name) = topic(node, &p.joint_states_topic, "sensor_msgs", "JointState")?;
    let current_pose = if p.pose_from_current_pose() {
        let (t, n) = topic(node, &p.current_pose_topic, "geometry_msgs", "PoseStamped")?;
        // franka_robot_state_broadcaster publishes it best-effort, depth 1, at 1 kHz.
        Some((node.create_subscription(&t, Some(sensor_qos())).map_err(dds)?, n))
    } else {
        None
    };
    // The target pose goes where the controller profile says (generic: equilibrium_pose_topic).
    let profile = p.controller_profile(crate::driver::outputs::BASE_FRAME);
    let (eq_topic, eq_name) = topic(node, &profile.target_topic, "geometry_msgs", "PoseStamped")?;
    let (sp_topic, sp_name) = topic(node, &p.setpoint_topic, "touch_locator_msgs", "ImpedanceSetpoint")?;
    let (touches_topic, touches_name) = topic(node, &p.touches_topic, "touch_locator_msgs", "Touch")?;
    let (region_topic, _) = topic(node, "~/search_region", "nav_msgs", "OccupancyGrid")?;
    let (tf_topic, _) = topic(node, crate::driver::record::TF_STATIC_TOPIC, "tf2_msgs", "TFMessage")?;
    let (markers_topic, _) = topic(node, "~/markers", "visualization_msgs", "MarkerArray")?;
    let action_name = resolve(&ros.remap_name(name, "~/locate_hole"), namespace, name)?;
    let server: Arc<Server> = Arc::new(AsyncActionServer::new(
        node.create_action_server(
            ServiceMapping::Enhanced,
            &action_name,
            &ActionTypeName::new("touch_locator_msgs", "LocateHole"),
            action_qos(),
        )
        .map_err(dds)?,
    ));
    let (goal_tx, goals) = mpsc::channel(8);
    let (cancel_tx, cancels) = mpsc::channel(8);
    let (ack_tx, stiffness_acks) = mpsc::channel(8);
    spawn_receivers(server.clone(), goal_tx, cancel_tx);
    let joints_qos = sensor_qos().history(History::KeepLast { depth: 10 });
    let inputs = Inputs {
        wrench: node.create_subscription(&wrench_topic, Some(sensor_qos())).map_err(dds)?,
        joints: node.create_subscription(&joints_topic, Some(joints_qos)).map_err(dds)?,
        current_pose: None,
        goals,
        cancels,
        stiffness_acks,
    };
    let equilibrium: Publisher<PoseStamped> =
        node.create_publisher(&eq_topic, Some(reliable_qos(profile.target_depth))).map_err(dds)?;
    let target_graph = match profile.single_publisher {
        true => Some(TargetGraph {
            context: context.clone(),
            owners: super::graph::WriterOwners::watch(node, context)?,
            topic: eq_name.clone(),
            own: equilibrium.gid(),
        }),
        false => None,
    };
    let outputs = Outputs {
        equilibrium,
        setpoint: node.create_publisher(&sp_topic, Some(reliable_qos(10))).map_err(dds)?,
        touches: node.create_publisher(&touches_topic, Some(reliable_qos(100))).map_err(dds)?,
        search_region: node.create_publisher(&region_topic, Some(reliable_qos(10))).map_err(dds)?,
        // As tf2's static broadcaster: reliable, transient local, depth 1.
        tf_static: node.create_publisher(&tf_topic, Some(latched_qos())).map_err(dds)?,
        markers: node.create_publisher(&markers_topic, Some(latched_qos())).map_err(dds)?,
        server,
        results: std::sync::Mutex::new(Vec::new()),
        stiffness: Arc::new(StiffnessClient::open(node, &profile)?),
        // The touch machine trips at profile.timeout_s; the call gives up a little later.
        stiffness_timeout: Duration::from_secs_f64(profile.timeout_s + 0.5),
        stiffness_acks: ack_tx,
        stiffness_calls: Default::default(),
        target_graph,
    };
    info!(node = %node.fully_qualified_name(), action = %action_name, domain = node.domain_id(), "touch_locator ready");
    let topics = Topics::new(&wrench_name, &joints_name, &eq_name, &sp_name, &touches_name, &action_name.to_string())
        .with_controller(&profile);
    let (topics, inputs) = match current_pose {
        Some((sub, name)) => (topics.with_pose_source(p, &name), Inputs { current_pose: Some(sub), ..inputs }),
        None => (topics, inputs),
    };
    Ok((inputs, outputs, topics))
}

/// How long a shutdown waits for the goal in progress to retract.
const SHUTDOWN_WAIT: Duration = Duration::from_secs(1);
/// How long a goal's map may take to load (off the event loop) before the goal is refused.
const MAP_LOAD_BUDGET: Duration = Duration::from_secs(5);

/// A goal whose map loads on a blocking thread; it goes to the driver when the load ends.
struct Preload {
    handle: NewGoalHandle<LocateHoleGoal>,
    goal: LocateHoleGoal,
    task: tokio::task::JoinHandle<()>,
}

impl Preload {
    /// Starts loading `goal`'s map with the parameters in force now.
    fn start(
        handle: NewGoalHandle<LocateHoleGoal>,
        goal: LocateHoleGoal,
        maps: &SharedMaps,
        store: &ParamStore,
    ) -> Preload {
        let (maps, params, name) = (maps.clone(), store.snapshot(), goal.map.clone());
        let task = tokio::task::spawn_blocking(move || {
            let deadline = Instant::now() + MAP_LOAD_BUDGET;
            let spent = || Instant::now() > deadline;
            maps.preload(&name, &params, LoadBudget::new(MAP_LOAD_BUDGET.as_secs_f64(), &spent));
        });
        Preload { handle, goal, task }
    }
}

/// SIGINT or SIGTERM.
async fn stop_signal() {
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()).ok();
    let term = async {
        match term.as_mut() {
            Some(t) => {
                t.recv().await;
            }
            None => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = term => {}
    }
}

/// What arrived, and what the pump must answer on the action server for it.
// Made and consumed once per loop turn: boxing the input would buy nothing.
#[allow(clippy::large_enum_variant)]
enum Arrival {
    Input(Input),
    Goal(NewGoalHandle<LocateHoleGoal>, LocateHoleGoal),
    /// The map of the goal in `Preload` is loaded (or failed to).
    MapLoaded,
    Nothing,
}

/// The loop: DDS in → driver → DDS out and recorder, until `stop`.
async fn pump(
    mut driver: Driver,
    maps: SharedMaps,
    mut inputs: Inputs,
    outputs: Outputs,
    store: Arc<ParamStore>,
    stop: impl std::future::Future<Output = ()>,
) -> Result<()> {
    let start = Instant::now();
    let clock = || start.elapsed();
    let wrenches = inputs.wrench.async_stream();
    let joints = inputs.joints.async_stream();
    // No current-pose subscription: a stream that never yields.
    let poses = futures::stream::iter(inputs.current_pose.as_ref().map(|s| s.async_stream()))
        .flatten()
        .chain(futures::stream::pending());
    tokio::pin!(wrenches, joints, poses, stop);
    let mut tick = tokio::time::interval(Duration::from_millis(1));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let (mut sink, mut active, mut params_seen) = (BagSink::default(), None::<ActiveGoal>, 0);
    let mut preload: Option<Preload> = None;
    // The first stop signal retracts a goal in progress (for up to SHUTDOWN_WAIT); a second
    // one, or the wait running out, stops at once with the arm holding its last equilibrium.
    let mut stopping: Option<tokio::time::Instant> = None;
    // Made once stopping began: a signal handler made earlier would see the first signal too.
    let mut second: futures::future::Fuse<futures::future::BoxFuture<'static, ()>> =
        futures::future::Fuse::terminated();
    loop {
        if stopping.is_some() && !driver.busy() {
            break;
        }
        // In order, not at random: a cancel or goal before the sensors, and every sample
        // that came in before the tick that checks their age. A long decision (a yaw
        // search's) holds the loop; the samples that arrived meanwhile are read first, so
        // the hold does not look like a sensor gap.
        let arrival = tokio::select! {
            biased;
            _ = &mut stop, if stopping.is_none() => {
                stopping = Some(tokio::time::Instant::now() + SHUTDOWN_WAIT);
                if !driver.busy() { break }
                second = stop_signal().boxed().fuse();
                info!("stopping: retracting the goal in progress first (a second signal stops at once)");
                Arrival::Input(Input::Shutdown)
            }
            _ = &mut second, if !second.is_terminated() => { warn!("second stop signal: stopping now, the arm holds"); break }
            _ = tokio::time::sleep_until(stopping.unwrap_or_else(tokio::time::Instant::now)), if stopping.is_some() => {
                warn!("stopping: the retract did not end within {SHUTDOWN_WAIT:?}; the arm holds");
                break
            }
            Some(g) = inputs.goals.recv() => match outputs.server.get_new_goal(g.clone()) {
                Some(goal) => Arrival::Goal(g, goal),
                None => { warn!("goal vanished before it was read"); Arrival::Nothing }
            },
            Some(c) = inputs.cancels.recv() => cancel_arrival(&outputs.server, c, active.as_ref()).await,
            Some((call, answer)) = inputs.stiffness_acks.recv() => {
                if call == outputs.stiffness_calls.load(std::sync::atomic::Ordering::Acquire) {
                    Arrival::Input(Input::StiffnessAck(answer))
                } else {
                    warn!("a late answer to stiffness call {call}, an earlier one than the last, dropped: {answer:?}");
                    Arrival::Nothing
                }
            }
            Some(w) = wrenches.next() => match w {
                Ok((msg, _)) => Arrival::Input(Input::Wrench(msg)),
                Err(e) => { warn!("wrench sample unreadable: {e:?}"); Arrival::Nothing }
            },
            Some(j) = joints.next() => match j {
                Ok((msg, _)) => Arrival::Input(Input::JointState(msg)),
                Err(e) => { warn!("joint state unreadable: {e:?}"); Arrival::Nothing }
            },
            Some(c) = poses.next() => match c {
                Ok((msg, _)) => Arrival::Input(Input::CurrentPose(msg)),
                Err(e) => { warn!("current pose unreadable: {e:?}"); Arrival::Nothing }
            },
            _ = async {
                match preload.as_mut() {
                    Some(p) => (&mut p.task).await,
                    None => std::future::pending().await,
                }
            }, if preload.is_some() => Arrival::MapLoaded,
            _ = tick.tick() => Arrival::Input(Input::Tick),
        };
        let at = clock();
        if let Some(p) = store.changed_since(&mut params_seen) {
            let out = driver.handle(Input::Params(p), at);
            send(&outputs, &mut sink, &mut active, out, None, at, &clock).await;
        }
        let (input, new_goal) = match arrival {
            Arrival::Input(i) => (i, None),
            Arrival::Goal(g, _) if preload.is_some() => {
                reject(&outputs.server, g, "one goal at a time: another goal's map is loading").await;
                continue;
            }
            // The driver rejects a goal while another runs; else the map loads first, off the loop.
            Arrival::Goal(g, goal) if !driver.busy() => {
                preload = Some(Preload::start(g, goal, &maps, &store));
                continue;
            }
            Arrival::Goal(g, goal) => (Input::Goal { goal, id: format!("{:?}", g.goal_id()) }, Some(g)),
            Arrival::MapLoaded => match preload.take() {
                Some(Preload { handle: g, goal, .. }) => {
                    if let Some(graph) = &outputs.target_graph {
                        driver.handle(Input::TargetPublishers(graph.others()), at);
                    }
                    (Input::Goal { goal, id: format!("{:?}", g.goal_id()) }, Some(g))
                }
                None => continue,
            },
            Arrival::Nothing => continue,
        };
        let out = driver.handle(input, at);
        send(&outputs, &mut sink, &mut active, out, new_goal, at, &clock).await;
        if active.is_none() && driver.busy() {
            // The action server did not take the goal (accept failed): stop it, retracting.
            warn!("the goal in progress has no action handle: canceling it");
            let out = driver.handle(Input::Cancel, clock());
            send(&outputs, &mut sink, &mut active, out, None, clock(), &clock).await;
        }
    }
    if let Some(p) = preload.take() {
        reject(&outputs.server, p.handle, "the node is stopping").await;
    }
    let out = driver.shutdown(clock());
    send(&outputs, &mut sink, &mut active, out, None, clock(), &clock).await;
    // Let the results in flight reach their clients (they asked already, as clients do).
    let pending: Vec<_> = std::mem::take(&mut *outputs.results.lock().unwrap_or_else(|p| p.into_inner()));
    let _ = tokio::time::timeout(Duration::from_millis(500), futures::future::join_all(pending)).await;
    info!("touch_locator stopping");
    Ok(())
}

/// Answers a cancel request: accepted for the goal in progress (the driver retracts), else none.
async fn cancel_arrival(server: &Arc<Server>, c: action::CancelHandle, active: Option<&ActiveGoal>) -> Arrival {
    match active {
        Some(a) if c.contains_goal(&a.handle.goal_id()) => {
            info!(parent: &a.span, "cancel requested: retracting");
            if let Err(e) = server.respond_to_cancel_requests(&c, std::iter::once(a.handle.goal_id())).await {
                warn!("cancel response failed: {e:?}");
            }
            Arrival::Input(Input::Cancel)
        }
        _ => {
            if let Err(e) = server.respond_to_cancel_requests(&c, std::iter::empty()).await {
                warn!("cancel response failed: {e:?}");
            }
            Arrival::Nothing
        }
    }
}

/// Sends the driver's outputs of one input that arrived `at`.
async fn send(
    outputs: &Outputs,
    sink: &mut BagSink,
    active: &mut Option<ActiveGoal>,
    out: Vec<Output>,
    mut new_goal: Option<NewGoalHandle<LocateHoleGoal>>,
    at: Duration,
    clock: &impl Fn() -> Duration,
) {
    for o in out {
        match o {
            Output::Accepted => {
                let Some(g) = new_goal.take() else { continue };
                *active = accept(&outputs.server, g).await;
            }
            Output::Rejected { reason } => {
                let Some(g) = new_goal.take() else { continue };
                reject(&outputs.server, g, &reason).await;
            }
            Output::Setpoint { pose, setpoint, contact_stop } => {
                publish(&outputs.equilibrium, pose, "equilibrium pose");
                publish(&outputs.setpoint, setpoint, "impedance setpoint");
                if let (true, Some(a)) = (contact_stop, active.as_mut()) {
                    a.stop_latency_s.push((clock() - at).as_secs_f64());
                }
            }
            Output::Touch(msg) => {
                if let Some(a) = active.as_mut() {
                    let c = &msg.contact;
                    info!(parent: &a.touch_span, touch = msg.index, region = %msg.region_name, phase = %msg.phase,
                        "touch {}: contact ({:.4}, {:.4}, {:.4}) on `{}`, {:.1} mm² left",
                        msg.index, c.x, c.y, c.z, msg.region_name, msg.candidate_area * 1e6);
                    a.touch_span = info_span!(parent: &a.span, "touch", n = msg.index + 1);
                }
                publish(&outputs.touches, msg, "touch");
            }
            Output::SearchRegion(grid) => publish(&outputs.search_region, grid, "search region"),
            Output::Tf(tf) => publish(&outputs.tf_static, tf, "static transforms"),
            Output::Markers(m) => publish(&outputs.markers, m, "markers"),
            Output::Feedback(msg) => {
                let Some(a) = active.as_ref() else { continue };
                if let Err(e) = outputs.server.publish_feedback(a.handle.clone(), msg).await {
                    warn!("feedback not published: {e:?}");
                }
            }
            Output::Result(msg) => {
                if let Some(a) = active.take() {
                    let task = finish_goal(&outputs.server, a, msg);
                    let mut results = outputs.results.lock().unwrap_or_else(|p| p.into_inner());
                    results.retain(|t| !t.is_finished());
                    results.push(task);
                }
                give_back_freed_memory();
            }
            Output::Record(r) => log_bag(sink.apply(r)),
            Output::Notice(n) => log_notice(&n, active.as_ref()),
            Output::Stiffness(k) => {
                let what = if k.compliant { "soft normal" } else { "travel" };
                info!("setting the {what} stiffness {:?} on the controller", k.stiffness);
                let (client, timeout, acks) =
                    (outputs.stiffness.clone(), outputs.stiffness_timeout, outputs.stiffness_acks.clone());
                let call = outputs.stiffness_calls.fetch_add(1, std::sync::atomic::Ordering::AcqRel) + 1;
                tokio::spawn(async move {
                    let answer = client.call(k.stiffness, timeout).await;
                    if let Err(why) = &answer {
                        warn!("the controller did not take the {what} stiffness: {why}");
                    }
                    let _ = acks.send((call, answer)).await;
                });
            }
        }
    }
}

fn publish<T: serde::Serialize + std::fmt::Debug>(publisher: &Publisher<T>, msg: T, what: &str) {
    if let Err(e) = publisher.publish(msg) {
        warn!("{what} not published: {e:?}");
    }
}

/// Rejects a goal on the action server (the action protocol carries no reason: it is logged).
async fn reject(server: &Arc<Server>, g: NewGoalHandle<LocateHoleGoal>, reason: &str) {
    info!(goal = ?g.goal_id(), "goal rejected: {reason}");
    if let Err(e) = server.reject_goal(g).await {
        warn!("reject failed: {e:?}");
    }
}

/// Accepts and starts executing a goal on the action server.
async fn accept(server: &Arc<Server>, g: NewGoalHandle<LocateHoleGoal>) -> Option<ActiveGoal> {
    let id = g.goal_id();
    let accepted = match server.accept_goal(g).await {
        Ok(a) => a,
        Err(e) => {
            warn!("accept failed: {e:?}");
            return None;
        }
    };
    match server.start_executing_goal(accepted).await {
        Ok(handle) => {
            let span = info_span!("goal", id = %format!("{id:?}"));
            let touch_span = info_span!(parent: &span, "touch", n = 1);
            Some(ActiveGoal { handle, span, touch_span, stop_latency_s: Vec::new() })
        }
        Err(e) => {
            warn!("execute failed: {e:?}");
            None
        }
    }
}

fn log_notice(n: &Notice, active: Option<&ActiveGoal>) {
    let span = active.map_or_else(tracing::Span::current, |a| a.span.clone());
    let touch_span = active.map_or_else(tracing::Span::current, |a| a.touch_span.clone());
    match n {
        Notice::GoalStarted { map, strategy, initial_guess: g } => {
            info!(parent: &span, strategy = %strategy, "goal accepted: {map} from ({:.3}, {:.3}, {:.3})", g[0], g[1], g[2])
        }
        Notice::GoalRefused { outcome, message } => warn!(parent: &span, "goal refused ({outcome:?}): {message}"),
        Notice::GoalWaitingForPose { topic } => info!(parent: &span, "goal waits for the first pose on {topic}"),
        Notice::ContactDetected { normal_force_n } => debug!(parent: &touch_span, "contact at {normal_force_n:.2} N"),
        Notice::PoseInputUnusable { what, topic, why } => {
            warn!("{what} on {topic} unusable: {why}; the TCP pose is not updated")
        }
        Notice::PoseInputUsable { what, topic } => info!("{what} on {topic} usable again"),
        Notice::Paused { cause, pauses } => warn!(parent: &touch_span, "holding (sensor pause {pauses}): {cause}"),
        Notice::SlideStopped { why } => warn!(parent: &touch_span, "slide stopped: {why}"),
        Notice::Resumed { paused_s } => {
            info!(parent: &touch_span, "inputs fresh again after {:.0} ms: the touch resumes", paused_s * 1e3)
        }
    }
}

/// Hands the heap's free pages back to the system once a goal is over (its bag closed, its
/// map and candidate sets dropped). Without it glibc keeps the high-water mark of every
/// goal's transient peaks (map loading, the bag's attachment) in its arenas, one per thread
/// that allocated: measured over 40 soak goals, bytes in use stayed at 6–8 MB while the arenas
/// grew from 11 to 20 MB and the RSS by 7 MB. A goal's end is the one moment a pause of a
/// millisecond costs nothing: the arm is held.
fn give_back_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn malloc_trim(pad: usize) -> i32;
        }
        // SAFETY: malloc_trim only releases free memory; it takes a padding size, nothing else.
        unsafe {
            malloc_trim(0);
        }
    }
}

fn log_bag(event: Option<BagEvent>) {
    match event {
        Some(BagEvent::Recording(path)) => info!("recording this goal to {}", path.display()),
        Some(BagEvent::Written(path)) => info!("bag written: {}", path.display()),
        Some(BagEvent::NotRecording(e)) => warn!("not recording: {e}"),
        Some(BagEvent::NotClosed(e)) => warn!("bag not closed cleanly: {e}"),
        None => {}
    }
}

fn finish_goal(server: &Arc<Server>, a: ActiveGoal, r: LocateHoleResult) -> tokio::task::JoinHandle<()> {
    let mut lat = a.stop_latency_s.clone();
    lat.sort_by(f64::total_cmp);
    let p99 = lat.get(((lat.len() as f64 * 0.99) as usize).min(lat.len().saturating_sub(1))).copied();
    let outcome = r.outcome();
    info!(parent: &a.span, outcome = ?outcome, touches = r.touches, elapsed_s = r.elapsed_s,
        "goal ended {:?}: {} (contact-stop latency p99 {:?} µs over {} stops)", outcome, r.message, p99.map(|v| (v * 1e6).round()), lat.len());
    let status = match outcome {
        Some(Outcome::Succeeded) => GoalEndStatus::Succeeded,
        Some(Outcome::Canceled) => GoalEndStatus::Canceled,
        _ => GoalEndStatus::Aborted,
    };
    let server = server.clone();
    tokio::spawn(
        async move {
            match tokio::time::timeout(Duration::from_secs(60), server.send_result_response(a.handle, status, r)).await
            {
                Ok(Ok(())) => {}
                Ok(Err(e)) => warn!("result not sent: {e:?}"),
                Err(_) => warn!("result not sent: the client did not ask for it within 60 s"),
            }
        }
        .instrument(a.span),
    )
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

fn dds<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow::Error::new(RosError::Dds(format!("{e:?}")))
}
