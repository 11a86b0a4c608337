//! The simulated FR3 as a ROS 2 node (`touch_locator sim`): it listens to the impedance
//! controller's inputs, steps the [`Plant`] at 1 kHz of simulated time and publishes what
//! franka_ros2 publishes, plus the ground truth.
//!
//! | topic (default, remappable with `-r`) | type | QoS | dir |
//! |---|---|---|---|
//! | `/cartesian_impedance_example_controller/equilibrium_pose` | geometry_msgs/PoseStamped | reliable, depth 10 | in |
//! | `/touch_locator/impedance_setpoint` | touch_locator_msgs/ImpedanceSetpoint (stiffness only) | reliable, depth 10 | in |
//! | `/franka_robot_state_broadcaster/external_wrench_in_base_frame` | geometry_msgs/WrenchStamped | best effort, depth 1 | out |
//! | `/joint_states` | sensor_msgs/JointState | reliable, depth 10 | out |
//! | `~/true_hole` | geometry_msgs/PointStamped | latched | out |
//! | `~/true_map_pose` | geometry_msgs/PoseStamped | latched | out |
//!
//! Every header has frame `fr3_link0` and a stamp from [`SimClock::stamp`]: the wall clock at
//! the start plus simulated time (so the wall clock itself when `time_scale` is 1).
//! The wrench and joint states go out once per wake-up that ran at least one tick (every
//! millisecond of wall time at most, so 1 kHz at `time_scale` 1), from the last tick's state.
//! The latest stiffness applies with the latest equilibrium pose; the setpoint's own pose
//! and damping ratios are ignored (the plant has one damping ratio).

mod arm;
mod clock;
mod fault;
#[cfg(test)]
mod tests;

pub use arm::{FaultTrigger, SimArm, BASE_FRAME, HELD_STIFFNESS};
pub use clock::{SimClock, TimeScaleError, MAX_TICKS_PER_WAKE, TICK_S};
pub use fault::{
    ApproachCounter, Fault, SlideCounter, TravelCounter, Trigger, APPROACH_SPEED_MPS, APPROACH_ZONE_M,
    SPIKE_DURATION_S, TRAVEL_END_SPEED_MPS, TRAVEL_SPEED_MPS,
};

use crate::kinematics::{Fr3Model, KinematicsError};
use crate::map::{Map, MapError};
use crate::msgs::{
    message_type_name, ImpedanceSetpoint, JointState, LocateHoleGoal, PointStamped, PoseStamped, Quaternion, RosType,
    SetCartesianStiffnessRequest, SetCartesianStiffnessResponse, Time, WrenchStamped,
};
use crate::params::controller::{CRISP_STIFFNESS_PARAMETERS, FZI_STIFFNESS_PARAMETERS};
use crate::params::RosArgs;
use crate::rng::Rng;
use crate::ros::context::{latched_qos, make_context, node_name, reliable_qos, resolve, sensor_qos, RosError};
use crate::sim::{Placement, Plant, PlantConfig, PlantError};
use nalgebra::{Point3, Rotation3, UnitQuaternion, Vector3};
use ros2_client::{Node, NodeOptions, Publisher, QosProfile, Subscription};
use std::future::Future;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};
use tracing::{debug, info, warn};

/// The node's default name (`__node:=` renames it).
pub const NODE_NAME: &str = "touch_locator_sim";
/// Default topic names, as the node under test and franka_ros2 use them.
pub const EQUILIBRIUM_TOPIC: &str = "/cartesian_impedance_example_controller/equilibrium_pose";
pub const SETPOINT_TOPIC: &str = "/touch_locator/impedance_setpoint";
pub const WRENCH_TOPIC: &str = "/franka_robot_state_broadcaster/external_wrench_in_base_frame";
pub const JOINT_STATES_TOPIC: &str = "/joint_states";
/// The TCP pose as franka_robot_state_broadcaster publishes it (best effort, with the joint
/// states).
pub const CURRENT_POSE_TOPIC: &str = "/franka_robot_state_broadcaster/current_pose";
pub const TRUE_HOLE_TOPIC: &str = "~/true_hole";
pub const TRUE_MAP_POSE_TOPIC: &str = "~/true_map_pose";
/// In: a fault to inject now (`std_msgs/String` in the `--fault` syntax; its trigger is
/// ignored): `dropout@1:150`, `jointgap@1:200`, `nojoint@1:3:200`, `spike@1:40` ... (the soak
/// run's faults).
pub const INJECT_TOPIC: &str = "~/inject";
/// The stiffness calls the sim answered so far (`std_msgs/String`, the count), latched:
/// what a test checks the node made.
pub const STIFFNESS_CALLS_TOPIC: &str = "~/stiffness_calls";
/// franka's example controller's stiffness service, as the sim serves it.
pub const FRANKA_STIFFNESS_SERVICE: &str = "/cartesian_impedance_example_controller/set_cartesian_stiffness";
/// The simulated controllers (`--controller`).
pub const SIM_CONTROLLERS: &[&str] = &["generic", "franka_example", "crisp", "fzi_compliance"];
/// FZI's compliance controller, as the sim stands in for it: its node, target topic, base
/// link and stiffness parameters (with their defaults, cartesian_compliance_controller.cpp).
pub const FZI_NODE: &str = "cartesian_compliance_controller";
pub const FZI_TARGET_TOPIC: &str = "/cartesian_compliance_controller/target_frame";
pub const FZI_ROBOT_BASE_LINK: &str = "fr3_link0";
/// Defaults of FZI's `stiffness.*` (the profile's parameter names, in its order).
pub const FZI_STIFFNESS: [f64; 6] = [500.0, 500.0, 500.0, 50.0, 50.0, 50.0];

/// crisp_controllers' Cartesian impedance controller, as the sim stands in for it: its node,
/// its target topic (`target_pose` in the controller's namespace, QoS depth 1), ignored while
/// the topic has more than one publisher, and its stiffness parameters `task.k_pos_*`,
/// `task.k_rot_*` (read every update). The defaults are the stand-in's own, stiff, so that a
/// touch the node did not soften presses visibly harder.
pub const CRISP_NODE: &str = "cartesian_impedance_controller";
pub const CRISP_TARGET_TOPIC: &str = "/target_pose";
pub const CRISP_STIFFNESS: [f64; 6] = [1000.0, 1000.0, 1000.0, 30.0, 30.0, 30.0];

/// The stand-in for a controller whose stiffness is six double parameters of its node (FZI's
/// `stiffness.*`, crisp's `task.k_*`), set by `SetParameters` and read every cycle.
/// `pending` holds the values, whether they changed since applied, and how many were set.
struct ParamStandIn {
    _node: Node,
    pending: Arc<std::sync::Mutex<([f64; 6], bool, u32)>>,
}

impl ParamStandIn {
    fn new(
        context: &ros2_client::Context,
        name: &str,
        names: [&'static str; 6],
        defaults: [f64; 6],
    ) -> Result<ParamStandIn, RosError> {
        let pending = Arc::new(std::sync::Mutex::new((defaults, false, 0u32)));
        let ready = Arc::new(std::sync::atomic::AtomicBool::new(false));
        let (in_set, ready_in_set) = (pending.clone(), ready.clone());
        let options = names
            .iter()
            .zip(defaults)
            .fold(NodeOptions::new(), |o, (n, v)| o.declare_parameter(n, ros2_client::ParameterValue::Double(v)))
            .parameter_validator(Box::new(|_, v| match v {
                ros2_client::ParameterValue::Double(k) if k.is_finite() && *k >= 0.0 => Ok(()),
                _ => Err("a stiffness is a finite, non-negative double".into()),
            }))
            .parameter_set_action(Box::new(move |n, v| {
                let (Some(i), ros2_client::ParameterValue::Double(k)) = (names.iter().position(|p| *p == n), v) else {
                    return Ok(());
                };
                // ros2-client sets every declared value once at creation: not a call.
                if ready_in_set.load(std::sync::atomic::Ordering::Relaxed) {
                    let mut p = in_set.lock().unwrap_or_else(|e| e.into_inner());
                    p.0[i] = *k;
                    p.1 = true;
                    p.2 += 1;
                }
                Ok(())
            }));
        let mut node = context.new_node(node_name("/", name)?, options).map_err(dds("stand-in node"))?;
        ready.store(true, std::sync::atomic::Ordering::Relaxed);
        let spinner = node.spinner().map_err(dds("stand-in spinner"))?;
        tokio::spawn(async move {
            if let Err(e) = spinner.spin().await {
                warn!("controller stand-in spinner stopped: {e:?}");
            }
        });
        Ok(ParamStandIn { _node: node, pending })
    }
}
/// The default initial guess is this far above the map's top face (m).
pub const GUESS_ABOVE_TOP_M: f64 = 0.03;
/// The default base height puts the ready TCP this far above the top face (m).
pub const READY_ABOVE_TOP_M: f64 = 0.05;
/// Ground truth is republished this often (wall seconds).
const TRUTH_PERIOD_S: f64 = 1.0;

/// What the simulation is: the object, where it truly is, and the sensor.
#[derive(Debug, Clone, PartialEq)]
pub struct SimOptions {
    /// The map YAML file.
    pub map: PathBuf,
    /// Seed of the placement and the sensor noise.
    pub seed: u64,
    /// Rotation of the object about the map normal, unknown to the node (rad).
    pub yaw_error_rad: f64,
    /// True base-plane height z₀ along the map normal, robot frame (m).
    pub base_height_m: f64,
    /// The arm moves this times every commanded lateral displacement from the initial guess.
    pub displacement_scale: f64,
    /// Force noise, 1σ per component (N).
    pub wrench_noise_n: f64,
    /// Constant force offset (N), base frame.
    pub wrench_bias_n: [f64; 3],
    /// Simulated seconds per wall second.
    pub time_scale: f64,
    /// Robot-frame point whose map point is drawn uniformly over the map; `None`:
    /// [`default_initial_guess`].
    pub initial_guess: Option<[f64; 3]>,
    pub fault: Option<Fault>,
    /// The FR3 URDF; `None`: [`default_urdf_path`].
    pub urdf: Option<PathBuf>,
    /// The controller the sim stands in for: `generic` (the stiffness from
    /// `~/impedance_setpoint`), `franka_example` (only from its `set_cartesian_stiffness`
    /// service), `crisp` or `fzi_compliance` (only from their node's parameters); all but
    /// generic ignore the setpoints' stiffness, as those controllers have no such input.
    pub controller: String,
}

impl SimOptions {
    /// Defaults for a map: base height from [`default_base_height_m`], the plant's default
    /// sensor (noise 0.05 N, its bias), no yaw error, exact displacements, real time.
    pub fn for_map(map: impl Into<PathBuf>) -> Result<SimOptions, SimError> {
        let map_path = map.into();
        let map = Map::load(&map_path)?;
        let model = Fr3Model::load(default_urdf_path())?;
        let sensor = PlantConfig::default();
        Ok(SimOptions {
            base_height_m: default_base_height_m(&map, &model),
            map: map_path,
            seed: 0,
            yaw_error_rad: 0.0,
            displacement_scale: 1.0,
            wrench_noise_n: sensor.wrench_noise_n,
            wrench_bias_n: sensor.wrench_bias_n.into(),
            time_scale: 1.0,
            initial_guess: None,
            fault: None,
            urdf: None,
            controller: "generic".into(),
        })
    }
}

/// Why the simulator could not start or had to stop.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    Map(#[from] MapError),
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    #[error("plant: {0}")]
    Plant(#[from] PlantError),
    #[error(transparent)]
    Clock(#[from] TimeScaleError),
    #[error(transparent)]
    Ros(#[from] RosError),
    #[error("option `{field}`: {reason}")]
    Option { field: &'static str, reason: String },
}

/// `config/fr3.urdf` as [`crate::ros::resource::find_resource`] finds it (the current
/// directory, the install's share folder, the source tree).
pub fn default_urdf_path() -> PathBuf {
    crate::ros::resource::find_resource(Path::new("config/fr3.urdf"))
}

/// The map's orientation in the robot frame (R₀): the map file's, else the identity.
pub fn base_from_map(map: &Map) -> Rotation3<f64> {
    map.base_from_map.unwrap_or_else(Rotation3::identity)
}

/// The TCP of [`Fr3Model::ready_pose`].
pub fn ready_tcp(model: &Fr3Model) -> Point3<f64> {
    Point3::from(model.forward(&Fr3Model::ready_pose()).translation.vector)
}

/// A base height that puts the ready TCP [`READY_ABOVE_TOP_M`] above the map's top face.
pub fn default_base_height_m(map: &Map, model: &Fr3Model) -> f64 {
    let n = base_from_map(map) * Vector3::z();
    n.dot(&ready_tcp(model).coords) - map.top_height_m() - READY_ABOVE_TOP_M
}

/// The ready TCP moved along the map normal to `base_height_m` + top face +
/// [`GUESS_ABOVE_TOP_M`]: the sim's default initial guess, for a client to send the same.
pub fn default_initial_guess(map: &Map, model: &Fr3Model, base_height_m: f64) -> Point3<f64> {
    let n = base_from_map(map) * Vector3::z();
    let tcp = ready_tcp(model);
    let height = base_height_m + map.top_height_m() + GUESS_ABOVE_TOP_M;
    tcp + n * (height - n.dot(&tcp.coords))
}

/// The goal for the sim's defaults on `map` (named `map_name` in the goal): the sim's
/// initial guess and base height, the map's orientation (zeros for the identity), the
/// node's default strategy and budget. Returns the goal and the base height z₀ it assumes.
pub fn sim_goal(map: &Map, map_name: &str, base_height_known: bool) -> Result<(LocateHoleGoal, f64), SimError> {
    let model = Fr3Model::load(default_urdf_path())?;
    let z0 = default_base_height_m(map, &model);
    let guess = default_initial_guess(map, &model, z0);
    let r0 = base_from_map(map);
    let q = if r0 == Rotation3::identity() {
        Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }
    } else {
        UnitQuaternion::from_rotation_matrix(&r0).into()
    };
    let goal = LocateHoleGoal {
        map: map_name.to_string(),
        initial_guess: guess.into(),
        map_orientation: q,
        base_height_known,
        base_height: if base_height_known { z0 } else { 0.0 },
        strategy: String::new(),
        max_touches: 0,
        initial_guess_sigma: 0.0,
        yaw_uncertainty: 0.0,
    };
    Ok((goal, z0))
}

/// The simulated arm of `opts`, at the ready pose: loads the map and the URDF, draws the
/// placement from the seed. Deterministic: the same options give the same arm.
pub fn simulated_arm(opts: &SimOptions) -> Result<SimArm, SimError> {
    let map = Arc::new(Map::load(&opts.map)?);
    let model = Fr3Model::load(opts.urdf.clone().unwrap_or_else(default_urdf_path))?;
    let finite = |field: &'static str, values: &[f64]| match values.iter().all(|v| v.is_finite()) {
        true => Ok(()),
        false => Err(SimError::Option { field, reason: format!("{values:?} must be finite") }),
    };
    finite("base_height_m", &[opts.base_height_m])?;
    finite("yaw_error_rad", &[opts.yaw_error_rad])?;
    let guess = match opts.initial_guess {
        Some(g) => finite("initial_guess", &g).map(|()| Point3::from(g))?,
        None => default_initial_guess(&map, &model, opts.base_height_m),
    };
    let q0 = Fr3Model::ready_pose();
    let tcp = model.forward(&q0);
    let mut rng = Rng::stream(opts.seed, 1);
    let placement = Placement::draw(&map, base_from_map(&map), guess, opts.base_height_m, opts.yaw_error_rad, &mut rng);
    let cfg = PlantConfig {
        wrench_noise_n: opts.wrench_noise_n,
        wrench_bias_n: opts.wrench_bias_n.into(),
        displacement_scale: opts.displacement_scale,
        seed: opts.seed,
        ..PlantConfig::default()
    };
    let mut plant = Plant::new(map, placement, cfg, tcp)?;
    plant.set_displacement_origin(guess);
    let mut arm = SimArm::new(plant, model, q0, opts.fault)?;
    // After the arm's hold stiffness is commanded, so that it is in force from the start.
    arm.set_target_filter_s(target_filter_of(&opts.controller));
    Ok(arm)
}

/// The time constant the simulated controller low-passes its target and stiffness with:
/// franka's example filters both (0.005 per 1 kHz cycle); the others take them at once.
pub fn target_filter_of(controller: &str) -> f64 {
    match controller {
        "franka_example" => crate::params::controller::FRANKA_FILTER_S,
        _ => 0.0,
    }
}

/// The resolved topic names of a node.
#[derive(Debug, Clone, PartialEq)]
struct TopicNames {
    equilibrium: ros2_client::Name,
    setpoint: ros2_client::Name,
    wrench: ros2_client::Name,
    joint_states: ros2_client::Name,
    current_pose: ros2_client::Name,
    true_hole: ros2_client::Name,
    true_map_pose: ros2_client::Name,
    inject: ros2_client::Name,
    stiffness_calls: ros2_client::Name,
}

impl TopicNames {
    fn new(ros: &RosArgs, namespace: &str, node: &str, controller: &str) -> Result<TopicNames, RosError> {
        let name = |default: &str| resolve(&ros.remap_name(node, default), namespace, node);
        let target = match controller {
            "fzi_compliance" => FZI_TARGET_TOPIC,
            "crisp" => CRISP_TARGET_TOPIC,
            _ => EQUILIBRIUM_TOPIC,
        };
        Ok(TopicNames {
            equilibrium: name(target)?,
            setpoint: name(SETPOINT_TOPIC)?,
            wrench: name(WRENCH_TOPIC)?,
            joint_states: name(JOINT_STATES_TOPIC)?,
            current_pose: name(CURRENT_POSE_TOPIC)?,
            true_hole: name(TRUE_HOLE_TOPIC)?,
            true_map_pose: name(TRUE_MAP_POSE_TOPIC)?,
            inject: name(INJECT_TOPIC)?,
            stiffness_calls: name(STIFFNESS_CALLS_TOPIC)?,
        })
    }
}

/// The node's DDS endpoints.
struct Endpoints {
    equilibrium: Subscription<PoseStamped>,
    setpoint: Subscription<ImpedanceSetpoint>,
    wrench: Publisher<WrenchStamped>,
    joint_states: Publisher<JointState>,
    current_pose: Publisher<PoseStamped>,
    true_hole: Publisher<PointStamped>,
    true_map_pose: Publisher<PoseStamped>,
    inject: Subscription<crate::msgs::StringMsg>,
    /// franka's stiffness service, when the sim stands in for that controller.
    franka: Option<ros2_client::Server<SetCartesianStiffnessRequest, SetCartesianStiffnessResponse>>,
    stiffness_calls: Publisher<crate::msgs::StringMsg>,
    calls: std::cell::Cell<u32>,
    /// FZI's or crisp's stiffness parameters, when the sim stands in for one of them.
    parameters: Option<ParamStandIn>,
    /// FZI's rule: targets in another frame than this are dropped.
    required_frame: Option<&'static str>,
    /// crisp's rule: targets are ignored while this topic has more than one publisher.
    single_publisher: Option<SharedTopic>,
}

/// crisp's one-publisher rule: whether the target topic has more than one publisher, from
/// the graph, looked up at most every 100 ms (the discovered-writer list is copied per look).
struct SharedTopic {
    context: ros2_client::Context,
    topic: String,
    last: std::cell::Cell<Option<(Instant, bool)>>,
}

impl SharedTopic {
    fn shared(&self) -> bool {
        match self.last.get() {
            Some((at, shared)) if at.elapsed() < Duration::from_millis(100) => shared,
            _ => {
                let shared = crate::ros::graph::publishers(&self.context, &self.topic).len() > 1;
                self.last.set(Some((Instant::now(), shared)));
                shared
            }
        }
    }
}

fn dds<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> RosError + '_ {
    move |e| RosError::Dds(format!("{what}: {e:?}"))
}

fn publisher<T: RosType + serde::Serialize>(
    node: &mut Node,
    name: &ros2_client::Name,
    qos: QosProfile,
) -> Result<Publisher<T>, RosError> {
    let topic = node.create_topic(name, message_type_name::<T>(), &qos).map_err(dds(&name.to_string()))?;
    node.create_publisher(&topic, Some(qos)).map_err(dds(&name.to_string()))
}

fn subscription<T: RosType + 'static>(
    node: &mut Node,
    name: &ros2_client::Name,
    qos: QosProfile,
) -> Result<Subscription<T>, RosError> {
    let topic = node.create_topic(name, message_type_name::<T>(), &qos).map_err(dds(&name.to_string()))?;
    node.create_subscription(&topic, Some(qos)).map_err(dds(&name.to_string()))
}

impl Endpoints {
    fn new(
        node: &mut Node,
        names: &TopicNames,
        controller: &str,
        context: &ros2_client::Context,
    ) -> Result<Endpoints, RosError> {
        let parameters = match controller {
            "fzi_compliance" => Some(ParamStandIn::new(context, FZI_NODE, FZI_STIFFNESS_PARAMETERS, FZI_STIFFNESS)?),
            "crisp" => Some(ParamStandIn::new(context, CRISP_NODE, CRISP_STIFFNESS_PARAMETERS, CRISP_STIFFNESS)?),
            _ => None,
        };
        let required_frame = (controller == "fzi_compliance").then_some(FZI_ROBOT_BASE_LINK);
        let single_publisher = (controller == "crisp").then(|| SharedTopic {
            context: context.clone(),
            topic: names.equilibrium.to_string(),
            last: Default::default(),
        });
        // crisp's target subscription keeps one sample (rclcpp::QoS(1)).
        let target_depth = if controller == "crisp" { 1 } else { 10 };
        let franka = match controller {
            "franka_example" => {
                let qos = crate::ros::context::action_service_qos();
                let name = crate::ros::context::resolve(FRANKA_STIFFNESS_SERVICE, "/", NODE_NAME)?;
                let ty = ros2_client::ServiceTypeName::new("franka_msgs", "SetCartesianStiffness");
                let server = node
                    .create_server(ros2_client::ServiceMapping::Enhanced, &name, &ty, qos.clone(), qos)
                    .map_err(dds("stiffness service"))?;
                Some(server)
            }
            _ => None,
        };
        Ok(Endpoints {
            parameters,
            required_frame,
            single_publisher,
            franka,
            stiffness_calls: publisher(node, &names.stiffness_calls, latched_qos())?,
            calls: std::cell::Cell::new(0),
            equilibrium: subscription(node, &names.equilibrium, reliable_qos(target_depth))?,
            setpoint: subscription(node, &names.setpoint, reliable_qos(10))?,
            wrench: publisher(node, &names.wrench, sensor_qos())?,
            joint_states: publisher(node, &names.joint_states, reliable_qos(10))?,
            current_pose: publisher(node, &names.current_pose, sensor_qos())?,
            true_hole: publisher(node, &names.true_hole, latched_qos())?,
            true_map_pose: publisher(node, &names.true_map_pose, latched_qos())?,
            inject: subscription(node, &names.inject, reliable_qos(10))?,
        })
    }

    /// Applies every command received since the last call.
    fn take_commands(&self, arm: &mut SimArm) {
        while let Ok(Some((msg, _))) = self.inject.take() {
            match msg.data.parse::<Fault>() {
                Ok(fault) => {
                    info!(fault = %fault, time_s = arm.plant().time_s(), "fault injected on request");
                    arm.apply(fault);
                }
                Err(e) => warn!("inject refused: {e}"),
            }
        }
        loop {
            match self.equilibrium.take() {
                // FZI's rule: a target in another frame than robot_base_link is dropped.
                Ok(Some((msg, _))) if self.required_frame.is_some_and(|f| msg.header.frame_id != f) => {
                    warn!(
                        "Got target pose in wrong reference frame. Expected: {} but got {}",
                        self.required_frame.unwrap_or_default(),
                        msg.header.frame_id
                    )
                }
                // crisp's rule: while the topic has more than one publisher, targets are ignored.
                Ok(Some(_)) if self.single_publisher.as_ref().is_some_and(SharedTopic::shared) => {
                    warn!("more than one publisher on the target topic: target ignored")
                }
                Ok(Some((msg, _))) => match msg.pose.to_isometry() {
                    Ok(pose) => arm.set_equilibrium_pose(pose).unwrap_or_else(|e| warn!("equilibrium refused: {e}")),
                    Err(e) => warn!("equilibrium refused: {e}"),
                },
                Ok(None) => break,
                Err(e) => {
                    warn!("equilibrium pose: {e:?}");
                    break;
                }
            }
        }
        if let Some(stand_in) = &self.parameters {
            let mut p = stand_in.pending.lock().unwrap_or_else(|e| e.into_inner());
            if std::mem::replace(&mut p.1, false) {
                arm.set_stiffness(p.0).unwrap_or_else(|e| warn!("stiffness refused: {e}"));
                // One SetParameters call sets all six.
                let count = crate::msgs::StringMsg { data: (p.2 / 6).to_string() };
                if let Err(e) = self.stiffness_calls.publish(count) {
                    debug!("stiffness_calls publish: {e:?}");
                }
            }
        }
        if let Some(server) = &self.franka {
            while let Ok(Some((id, req))) = server.receive_request() {
                // As franka's controller: six finite, non-negative values, else refused.
                let k = req.cartesian_stiffness;
                let resp = if k.iter().all(|v| v.is_finite() && *v >= 0.0) {
                    arm.set_stiffness(k).unwrap_or_else(|e| warn!("stiffness refused: {e}"));
                    self.calls.set(self.calls.get() + 1);
                    let count = crate::msgs::StringMsg { data: self.calls.get().to_string() };
                    if let Err(e) = self.stiffness_calls.publish(count) {
                        debug!("stiffness_calls publish: {e:?}");
                    }
                    SetCartesianStiffnessResponse { success: true, error: String::new() }
                } else {
                    let error = "Cartesian stiffness must contain 6 finite, non-negative values.".to_string();
                    SetCartesianStiffnessResponse { success: false, error }
                };
                if let Err(e) = server.send_response(id, resp) {
                    warn!("stiffness response: {e:?}");
                }
            }
        }
        loop {
            match self.setpoint.take() {
                // franka's, crisp's and FZI's controllers take stiffness only by their own calls.
                Ok(Some(_)) if self.franka.is_some() || self.parameters.is_some() => {}
                Ok(Some((msg, _))) => {
                    arm.set_stiffness(msg.stiffness).unwrap_or_else(|e| warn!("impedance setpoint refused: {e}"))
                }
                Ok(None) => break,
                Err(e) => {
                    warn!("impedance setpoint: {e:?}");
                    break;
                }
            }
        }
    }

    fn publish_state(&self, arm: &mut SimArm, stamp: Time, ik_ok: &mut bool) {
        if let Some(wrench) = arm.wrench_message(stamp) {
            if let Err(e) = self.wrench.publish(wrench) {
                debug!("wrench publish: {e:?}");
            }
        }
        match (arm.update_joints(), *ik_ok) {
            (Ok(()), false) => {
                info!("inverse kinematics recovered");
                *ik_ok = true;
            }
            (Err(e), true) => {
                warn!("inverse kinematics failed, joint states hold the last solution: {e}");
                *ik_ok = false;
            }
            _ => {}
        }
        if arm.joint_states_paused() {
            return;
        }
        if let Err(e) = self.joint_states.publish(arm.joint_state_message(stamp)) {
            debug!("joint state publish: {e:?}");
        }
        if let Err(e) = self.current_pose.publish(arm.current_pose_message(stamp)) {
            debug!("current pose publish: {e:?}");
        }
    }

    fn publish_truth(&self, arm: &SimArm, stamp: Time) {
        if let Err(e) = self.true_hole.publish(arm.true_hole_message(stamp)) {
            debug!("true_hole publish: {e:?}");
        }
        if let Err(e) = self.true_map_pose.publish(arm.true_map_pose_message(stamp)) {
            debug!("true_map_pose publish: {e:?}");
        }
    }
}

/// Runs the simulated FR3 node until `stop` completes (or an error). Opens a DDS participant
/// with [`make_context`]`(true)` (loopback only).
pub async fn run_sim(opts: SimOptions, ros: RosArgs, stop: impl Future) -> anyhow::Result<()> {
    let mut arm = simulated_arm(&opts)?;
    let mut clock = SimClock::new(opts.time_scale, Time::now())?;
    let truth = arm.plant().truth();
    let hole = truth.hole_center;
    info!(
        map = %opts.map.display(), seed = opts.seed, base_height_m = truth.base_height_m,
        yaw_error_rad = opts.yaw_error_rad, fault = ?opts.fault.map(|f| f.to_string()),
        "simulated FR3: true hole centre ({:.5}, {:.5}, {:.5})", hole.x, hole.y, hole.z
    );
    let context = make_context(true)?;
    let base_name = ros.node_name(NODE_NAME).to_string();
    let namespace = ros.namespace(&base_name).to_string();
    let mut node = context
        .new_node(node_name(&namespace, &base_name)?, NodeOptions::new().enable_rosout(true))
        .map_err(dds("node"))?;
    let names = TopicNames::new(&ros, &namespace, &base_name, &opts.controller)?;
    if !SIM_CONTROLLERS.contains(&opts.controller.as_str()) {
        anyhow::bail!("--controller {}: the sim stands in for {}", opts.controller, SIM_CONTROLLERS.join(", "));
    }
    let endpoints = Endpoints::new(&mut node, &names, &opts.controller, &context)?;
    info!(node = %node.fully_qualified_name(), wrench = %names.wrench, joint_states = %names.joint_states,
        equilibrium = %names.equilibrium, setpoint = %names.setpoint, "sim node up");
    let spinner = node.spinner().map_err(dds("spinner"))?;
    let spin = async move {
        if let Err(e) = spinner.spin().await {
            warn!("spinner stopped: {e:?}");
        }
        std::future::pending::<()>().await
    };
    let drive = async {
        let start = Instant::now();
        let mut wake = tokio::time::interval(Duration::from_millis(1));
        wake.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
        let mut next_truth_s = 0.0;
        let mut ik_ok = true;
        loop {
            wake.tick().await;
            endpoints.take_commands(&mut arm);
            let elapsed_s = start.elapsed().as_secs_f64();
            let ticks = clock.due(elapsed_s);
            for _ in 0..ticks {
                if let Some(trigger) = arm.tick() {
                    debug!(fault = %trigger.fault, time_s = trigger.time_s, approach = arm.approaches(), "fault injected");
                }
            }
            if ticks > 0 {
                endpoints.publish_state(&mut arm, clock.stamp(), &mut ik_ok);
            }
            if elapsed_s >= next_truth_s {
                endpoints.publish_truth(&arm, clock.stamp());
                next_truth_s += TRUTH_PERIOD_S;
            }
        }
    };
    tokio::pin!(spin);
    tokio::select! {
        () = drive => {}
        () = &mut spin => {}
        _ = stop => info!("sim node stopping"),
    }
    // The node tells its spinner to stop when dropped: drop it while the spinner still lives.
    drop(endpoints);
    drop(node);
    Ok(())
}
