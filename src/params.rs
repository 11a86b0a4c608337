//! The node's ROS parameters: one table, validated on every change.
//!
//! Each entry names the core field it tunes; the core struct owns the default, the range and
//! the unit ([`crate::touch::tunable`], [`crate::registration::tunable`]), so the ROS
//! declarations, the refusal texts, the params-file reader, the bag's parameter record and
//! `config/touch_locator.yaml` ([`params_file_text`]) all come from one place.
//!
//! ros2-client 0.12 declares parameters by name and value only
//! (`NodeOptions::declare_parameter`), checks each set with one validator closure
//! (`NodeOptions::parameter_validator`, `Fn(&str, &ParameterValue) -> Result<(), String>`,
//! the `Err` text becomes the `reason` of a refused `set_parameters`) and then runs the set
//! action. [`NodeParams::check`] and [`NodeParams::set`] are those two closures' bodies.
//! Its `describe_parameters` answers "(description missing, not implemented)", so the
//! descriptions and ranges here reach operators through [`declarations`], the refusal
//! reasons and `config/touch_locator.yaml`.
//!
//! Command line (`--ros-args`) and params-file handling, which ros2-client leaves to the
//! node, are in [`args`] and [`file`].

mod args;
pub mod controller;
mod file;
#[cfg(test)]
mod tests;

pub use args::{parse_param_value, parse_ros_args, yaml_to_value, ParamOverride, Remap, RosArgs};
pub use file::{load_params_file, params_from_text};

use crate::registration::{tunable as search, SearchParams, SpiralParams, StrategyKind};
use crate::touch::{tunable as touch, TouchParams, Workspace};
pub use crate::tuning::{ParamError, Range, Tunable};
use nalgebra::Point3;
use ros2_client::ParameterValue;

/// Parameters every ros2-client node has; accepted in params files and on the command line,
/// handled by ros2-client itself.
pub const BUILTIN_PARAMETERS: &[&str] = &["use_sim_time"];

/// Name, description and range of one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub tunable: Tunable,
}

impl ParamSpec {
    /// The description followed by the range, as shown to operators.
    pub fn describe(&self) -> String {
        format!("{} Range: {}.", self.description.trim(), self.tunable.range_text())
    }
}

/// Conversion between a field and its `ParameterValue`, with the range check.
trait ParamField: Sized {
    fn to_value(&self) -> ParameterValue;
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String>;
}

/// `string "abc"`, `integer 20` …: what a refusal says it got.
fn shown(value: &ParameterValue) -> String {
    match value {
        ParameterValue::NotSet => "no value".into(),
        ParameterValue::Boolean(b) => format!("bool {b}"),
        ParameterValue::Integer(i) => format!("integer {i}"),
        ParameterValue::Double(d) => format!("double {d}"),
        ParameterValue::String(s) => format!("string {s:?}"),
        ParameterValue::ByteArray(a) => format!("byte array {a:?}"),
        ParameterValue::BooleanArray(a) => format!("bool array {a:?}"),
        ParameterValue::IntegerArray(a) => format!("integer array {a:?}"),
        ParameterValue::DoubleArray(a) => format!("double array {a:?}"),
        ParameterValue::StringArray(a) => format!("string array {a:?}"),
    }
}

/// An integer stands for the double of the same value (`200` for `200.0` in a YAML file).
fn as_real(value: &ParameterValue) -> Option<f64> {
    match *value {
        ParameterValue::Double(d) => Some(d),
        ParameterValue::Integer(i) if i.unsigned_abs() < (1 << 53) => Some(i as f64),
        _ => None,
    }
}

impl ParamField for f64 {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::Double(*self)
    }
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String> {
        let x = as_real(value).ok_or_else(|| format!("expects a double, got {}", shown(value)))?;
        t.real(x).map_err(|e| e.reason)
    }
}

impl ParamField for u32 {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::Integer(i64::from(*self))
    }
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String> {
        let ParameterValue::Integer(i) = *value else {
            return Err(format!("expects an integer, got {}", shown(value)));
        };
        u32::try_from(i).ok().filter(|&n| t.range.contains_count(n)).ok_or_else(|| t.out_of_range(i).reason)
    }
}

impl ParamField for [f64; 3] {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::DoubleArray(self.to_vec())
    }
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String> {
        let range = t.range_text();
        let reals: Option<Vec<f64>> = match value {
            ParameterValue::DoubleArray(a) => Some(a.clone()),
            ParameterValue::IntegerArray(a) => a.iter().map(|i| as_real(&ParameterValue::Integer(*i))).collect(),
            _ => None,
        };
        let reals = reals.ok_or_else(|| format!("expects a double array [x, y, z], got {}", shown(value)))?;
        match <[f64; 3]>::try_from(reals) {
            Ok(xyz) if xyz.iter().all(|&c| t.range.contains_real(c)) => Ok(xyz),
            _ => Err(format!("{} is not {range}", shown(value))),
        }
    }
}

/// A topic or service name as ROS accepts it: tokens of `[A-Za-z0-9_]` not starting with a
/// digit, separated by single `/`, optionally absolute (`/`) or private (`~/`).
pub fn is_ros_name(name: &str) -> bool {
    let body = name.strip_prefix("~/").or_else(|| name.strip_prefix('/')).unwrap_or(name);
    !body.is_empty()
        && body.split('/').all(|token| {
            token.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && token.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        })
}

impl ParamField for String {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::String(self.clone())
    }
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String> {
        let ParameterValue::String(s) = value else {
            return Err(format!("expects a string, got {}", shown(value)));
        };
        let range = t.range;
        let ok = match range {
            Range::RosName { optional } => (optional && s.is_empty()) || is_ros_name(s),
            Range::FrameId => !s.starts_with(['/', '~']) && is_ros_name(s),
            Range::Path { optional } => optional || !s.is_empty(),
            Range::OneOf(names) => names.contains(&s.as_str()),
            _ => true,
        };
        if ok {
            Ok(s.clone())
        } else {
            Err(format!("{s:?} is not {range}"))
        }
    }
}

impl ParamField for Vec<String> {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::StringArray(self.clone())
    }
    fn from_value(value: &ParameterValue, t: &Tunable) -> Result<Self, String> {
        match value {
            ParameterValue::StringArray(a) if !a.is_empty() && a.iter().all(|s| !s.is_empty()) => Ok(a.clone()),
            ParameterValue::String(s) if !s.is_empty() => Ok(vec![s.clone()]),
            _ => Err(format!("{} is not {}", shown(value), t.range_text())),
        }
    }
}

impl ParamField for StrategyKind {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::String(self.as_str().to_string())
    }
    fn from_value(value: &ParameterValue, _t: &Tunable) -> Result<Self, String> {
        match value {
            ParameterValue::String(s) => s.parse(),
            _ => Err(format!("expects a strategy name (string), got {}", shown(value))),
        }
    }
}

/// Declares [`NodeParams`], its defaults, [`SPECS`] and the by-name accessors from one table
/// whose entries name the [`Tunable`] (ROS name, unit, range) that the core declares.
macro_rules! node_params {
    ($( $(#[doc = $doc:literal])+ $field:ident : $ty:ty = $default:expr, $tunable:expr; )+) => {
        /// Every ROS parameter of the node, typed. Field names carry units; the ROS names are
        /// those of SPEC.md (see [`SPECS`]).
        #[derive(Debug, Clone, PartialEq)]
        pub struct NodeParams {
            $( $(#[doc = $doc])+ pub $field: $ty, )+
        }

        impl Default for NodeParams {
            fn default() -> Self {
                NodeParams { $( $field: $default, )+ }
            }
        }

        /// Every parameter, in declaration order.
        pub const SPECS: &[ParamSpec] =
            &[$( ParamSpec { name: $tunable.name, description: concat!($($doc),+), tunable: $tunable }, )+];

        impl NodeParams {
            /// The current value of parameter `name` (its ROS name).
            pub fn get(&self, name: &str) -> Option<ParameterValue> {
                $( if name == $tunable.name { return Some(ParamField::to_value(&self.$field)); } )+
                None
            }

            /// Sets one field, checking type and range but not the relations between fields.
            fn put(&mut self, name: &str, value: &ParameterValue) -> Result<(), String> {
                $( if name == $tunable.name {
                    self.$field = <$ty as ParamField>::from_value(value, &$tunable)?;
                    return Ok(());
                } )+
                Err("no such parameter".to_string())
            }
        }
    };
}

/// Tunables the node owns itself (files and topics).
pub mod node_tunable {
    use crate::tuning::{Range, Tunable};
    const fn name(name: &'static str, optional: bool) -> Tunable {
        Tunable { name, unit: "", range: Range::RosName { optional } }
    }
    const fn path(name: &'static str, optional: bool) -> Tunable {
        Tunable { name, unit: "", range: Range::Path { optional } }
    }
    pub const MAPS_DIR: Tunable = path("maps_dir", false);
    pub const MAP_DIRS: Tunable = Tunable { name: "map_dirs", unit: "", range: Range::Paths };
    pub const RECORD_DIR: Tunable = path("record_dir", true);
    pub const WRENCH_TOPIC: Tunable = name("wrench_topic", false);
    pub const JOINT_STATES_TOPIC: Tunable = name("joint_states_topic", false);
    pub const POSE_SOURCE: Tunable =
        Tunable { name: "pose_source", unit: "", range: Range::OneOf(&["joint_states", "current_pose"]) };
    pub const CURRENT_POSE_TOPIC: Tunable = name("current_pose_topic", false);
    pub const EQUILIBRIUM_POSE_TOPIC: Tunable = name("equilibrium_pose_topic", false);
    pub const SETPOINT_TOPIC: Tunable = name("setpoint_topic", false);
    pub const TOUCHES_TOPIC: Tunable = name("touches_topic", false);
    pub const STIFFNESS_SERVICE: Tunable = name("stiffness_service", true);
    pub const CONTROLLER: Tunable =
        Tunable { name: "controller", unit: "", range: Range::OneOf(super::controller::NAMES) };
    pub const CONTROLLER_NAME: Tunable = name("controller_name", true);
    pub const OBJECT_FRAME: Tunable = Tunable { name: "object_frame", unit: "", range: Range::FrameId };
    pub const HOLE_FRAME: Tunable = Tunable { name: "hole_frame", unit: "", range: Range::FrameId };
}

use node_tunable as node;

/// The robot base frame: the FR3's base, parent of every frame and pose the node sends.
pub const BASE_FRAME: &str = "fr3_link0";

node_params! {
    /// Relative spread of the displacement length, fraction of ‖d‖ (the paper's "20" is 0.20).
    sigma_d: f64 = SearchParams::default().sigma_d, search::SIGMA_D;
    /// Number of displacement lengths sampled, N_d.
    n_d: u32 = SearchParams::default().n_d, search::N_D;
    /// Default probe-choice strategy of a goal (a goal's `strategy` field overrides it).
    strategy: StrategyKind = SearchParams::default().strategy, search::STRATEGY;
    /// Default touch budget of a goal (a goal's `max_touches` field overrides it).
    max_touches: u32 = SearchParams::default().max_touches, search::MAX_TOUCHES;
    /// Force along the normal that counts as contact.
    force_threshold_n: f64 = TouchParams::DEFAULT.force_threshold_n, touch::FORCE_THRESHOLD;
    /// Force that aborts the goal FORCE_LIMIT; must exceed force_threshold.
    max_force_n: f64 = TouchParams::DEFAULT.max_force_n, touch::MAX_FORCE;
    /// Descent speed while probing.
    approach_speed_mps: f64 = TouchParams::DEFAULT.approach_speed_mps, touch::APPROACH_SPEED;
    /// Speed of free moves above the object.
    travel_speed_mps: f64 = TouchParams::DEFAULT.travel_speed_mps, touch::TRAVEL_SPEED;
    /// Safe height above the highest face of the map.
    clearance_m: f64 = crate::session::DEFAULT_CLEARANCE_M, crate::session::CLEARANCE;
    /// Impedance stiffness along the approach direction.
    normal_stiffness_npm: f64 = TouchParams::DEFAULT.normal_stiffness_n_per_m, touch::NORMAL_STIFFNESS;
    /// Impedance stiffness across the approach direction.
    lateral_stiffness_npm: f64 = TouchParams::DEFAULT.lateral_stiffness_n_per_m, touch::LATERAL_STIFFNESS;
    /// Age after which the wrench or pose counts as stale: the arm holds (then sensor_grace).
    wrench_timeout_s: f64 = TouchParams::DEFAULT.wrench_timeout_s, touch::WRENCH_TIMEOUT;
    /// Age after which the TCP pose (the joint states) counts as stale: the arm holds.
    pose_timeout_s: f64 = TouchParams::DEFAULT.pose_timeout_s, touch::POSE_TIMEOUT;
    /// How long a stale or invalid input, or a retract the arm does not follow, may last before
    /// the goal ends SENSOR_FAULT; the arm holds, then the touch resumes from a safe state. 0: at once.
    sensor_grace_s: f64 = TouchParams::DEFAULT.sensor_grace_s, touch::SENSOR_GRACE;
    /// Sensor pauses a goal may ride through before it ends SENSOR_FAULT.
    max_sensor_pauses: u32 = crate::session::DEFAULT_MAX_SENSOR_PAUSES, crate::session::MAX_SENSOR_PAUSES;
    /// Lower corner of the allowed TCP box, robot base frame [x, y, z].
    workspace_min_m: [f64; 3] = Workspace::DEFAULT_MIN_M, touch::WORKSPACE_MIN;
    /// Upper corner of the allowed TCP box, robot base frame [x, y, z]; above workspace_min.
    workspace_max_m: [f64; 3] = Workspace::DEFAULT_MAX_M, touch::WORKSPACE_MAX;
    /// Spiral radial increment per step δr, Eq. 11.
    delta_r_m: f64 = SpiralParams::default().delta_r_m, search::DELTA_R;
    /// Spiral turns per step γ, Eq. 11.
    gamma: f64 = SpiralParams::default().gamma, search::GAMMA;
    /// Registration update spacing along the spiral δ_min, Eq. 12.
    delta_min_m: f64 = SpiralParams::default().delta_min_m, search::DELTA_MIN;
    /// Speed of the probe in the plane while sliding in contact (spiral, combined).
    slide_speed_mps: f64 = TouchParams::DEFAULT.slide_speed_mps, touch::SLIDE_SPEED;
    /// A force across the normal above this while sliding is a wall met sideways: the probe
    /// lifts and touches down at the spiral's next point. Below max_force.
    slide_lateral_limit_n: f64 = TouchParams::DEFAULT.slide_lateral_limit_n, touch::SLIDE_LATERAL_LIMIT;
    /// A sliding goal ends NOT_FOUND once this much path was slid in contact.
    max_slide_path_m: f64 = SpiralParams::default().max_path_m, search::MAX_SLIDE_PATH;
    /// Once a touch finds the goal region, keep touching until the hole's centre is located
    /// to this, then report it as the hole frame and hole_pose (paper, informed; read when a
    /// goal starts). spiral and combined, when > 0, feel the hole's walls from its floor after
    /// the drop and report the midpoint between them. 0 = stop at that touch (or drop), whose
    /// point is then the hole: anywhere in the goal region, up to its radius from the centre.
    hole_tolerance_m: f64 = SearchParams::default().hole_tolerance_m, search::HOLE_TOLERANCE;
    /// With a goal's yaw_uncertainty: once a touch finds the goal region, keep touching until
    /// the object's yaw is known to ± this (map_yaw_spread; informed, robust; read when a goal
    /// starts). 0 = stop at that touch: map_yaw is then what the search's touches told.
    yaw_tolerance_rad: f64 = SearchParams::default().yaw_tolerance_rad, search::YAW_TOLERANCE;
    /// Directory of the bundled maps, resolved against the working directory.
    maps_dir: String = "maps".into(), node::MAPS_DIR;
    /// Directories a goal's `map` path may name a file in (symlinks resolved), besides maps_dir.
    map_dirs: Vec<String> = vec!["maps".into()], node::MAP_DIRS;
    /// Directory for one MCAP bag per goal; "" = no recording.
    record_dir: String = String::new(), node::RECORD_DIR;
    /// Sign applied to the measured wrench: -1.0 (the default) for franka's external wrench,
    /// the force the robot applies to the environment; 1.0 for a sensor that reports the
    /// force on the end effector.
    force_sign: f64 = TouchParams::DEFAULT.force_sign, touch::FORCE_SIGN;
    /// Input: external wrench at the end effector, base frame (geometry_msgs/WrenchStamped),
    /// signed as force_sign says.
    wrench_topic: String = "/franka_robot_state_broadcaster/external_wrench_in_base_frame".into(), node::WRENCH_TOPIC;
    /// Input: joint states (sensor_msgs/JointState).
    joint_states_topic: String = "/joint_states".into(), node::JOINT_STATES_TOPIC;
    /// Where the TCP pose comes from, read at start-up: joint_states (forward kinematics of
    /// the URDF) or current_pose (geometry_msgs/PoseStamped of the TCP in the base frame, as
    /// franka_robot_state_broadcaster publishes O_T_EE: the URDF's TCP only when Desk's end
    /// effector is the Franka Hand; the probe offset is added to it).
    pose_source: String = "joint_states".into(), node::POSE_SOURCE;
    /// Input when pose_source is current_pose (geometry_msgs/PoseStamped).
    current_pose_topic: String = "/franka_robot_state_broadcaster/current_pose".into(), node::CURRENT_POSE_TOPIC;
    /// Output: equilibrium pose of the impedance controller (geometry_msgs/PoseStamped).
    equilibrium_pose_topic: String =
        "/cartesian_impedance_example_controller/equilibrium_pose".into(), node::EQUILIBRIUM_POSE_TOPIC;
    /// Output: pose with stiffness (touch_locator_msgs/ImpedanceSetpoint).
    setpoint_topic: String = "~/impedance_setpoint".into(), node::SETPOINT_TOPIC;
    /// Output: one touch_locator_msgs/Touch per completed touch.
    touches_topic: String = "~/touches".into(), node::TOUCHES_TOPIC;
    /// franka_msgs/srv/SetCartesianStiffness service of the franka_example profile; "" = the
    /// controller's own (`<controller_name>/set_cartesian_stiffness`).
    stiffness_service: String = String::new(), node::STIFFNESS_SERVICE;
    /// The Cartesian impedance controller driven, read at start-up: generic (the pose on
    /// equilibrium_pose_topic, stiffness in every impedance setpoint), franka_example,
    /// crisp or fzi_compliance (their own topics, frame rules and stiffness calls).
    controller: String = "generic".into(), node::CONTROLLER;
    /// The controller's fully qualified node name; "" = the profile's usual one.
    controller_name: String = String::new(), node::CONTROLLER_NAME;
    /// tf2 frame of the located object on /tf_static (the map frame where the registration
    /// places it), child of the robot base frame; ~/search_region is drawn in it.
    object_frame: String = "touch_locator/object".into(), node::OBJECT_FRAME;
    /// tf2 frame of the located hole on /tf_static (the hole point with the map's
    /// orientation), child of the robot base frame, broadcast when a goal succeeds.
    hole_frame: String = "touch_locator/hole".into(), node::HOLE_FRAME;
}

impl NodeParams {
    /// The controller profile these parameters name, its targets in `base_frame`.
    pub fn controller_profile(&self, base_frame: &str) -> controller::Profile {
        let args = controller::ProfileArgs {
            controller: &self.controller,
            controller_name: &self.controller_name,
            equilibrium_pose_topic: &self.equilibrium_pose_topic,
            stiffness_service: &self.stiffness_service,
            base_frame,
        };
        // `controller` is validated against the profile names when set.
        controller::profile_of(controller::Kind::parse(&self.controller).unwrap_or(controller::Kind::Generic), args)
    }

    /// Whether `pose_source` names the measured pose (`current_pose`), not the joint states.
    pub fn pose_from_current_pose(&self) -> bool {
        self.pose_source == "current_pose"
    }
}

/// Every parameter with its default value and description (range included), for declaration.
pub fn declarations() -> Vec<(&'static str, ParameterValue, String)> {
    let defaults = NodeParams::default();
    SPECS.iter().filter_map(|spec| Some((spec.name, defaults.get(spec.name)?, spec.describe()))).collect()
}

/// The spec of parameter `name`.
pub fn spec(name: &str) -> Option<&'static ParamSpec> {
    SPECS.iter().find(|s| s.name == name)
}

impl NodeParams {
    /// Sets parameter `name` if its type, range and the relations between parameters allow;
    /// otherwise returns the reason and keeps every old value.
    pub fn set(&mut self, name: &str, value: &ParameterValue) -> Result<(), ParamsError> {
        let refused = |reason: String| ParamsError::Set { name: name.to_string(), reason };
        let mut next = self.clone();
        next.put(name, value).map_err(refused)?;
        next.check_relations().map_err(refused)?;
        *self = next;
        Ok(())
    }

    /// Whether [`NodeParams::set`] would accept the value (the body of a validator).
    pub fn check(&self, name: &str, value: &ParameterValue) -> Result<(), ParamsError> {
        self.clone().set(name, value)
    }

    /// Applies overrides from `source` (a file, "command line") all or nothing: relations
    /// are checked once all are set, so their order does not matter. Built-in parameters
    /// ([`BUILTIN_PARAMETERS`]) are returned for the caller to declare.
    pub fn apply(
        &mut self,
        source: &str,
        overrides: &[(String, ParameterValue)],
    ) -> Result<Vec<(String, ParameterValue)>, ParamsError> {
        let refused = |reason: String| ParamsError::Refused { source_name: source.to_string(), reason };
        let mut next = self.clone();
        let mut builtins = Vec::new();
        for (name, value) in overrides {
            if BUILTIN_PARAMETERS.contains(&name.as_str()) {
                builtins.push((name.clone(), value.clone()));
                continue;
            }
            next.put(name, value).map_err(|reason| refused(format!("parameter `{name}`: {reason}")))?;
        }
        next.check_relations().map_err(refused)?;
        *self = next;
        Ok(builtins)
    }

    /// The rules that involve two parameters: the core structs' own validation.
    fn check_relations(&self) -> Result<(), String> {
        let base = BASE_FRAME;
        if self.object_frame == self.hole_frame {
            return Err(format!("object_frame and hole_frame are both {:?}: they must differ", self.hole_frame));
        }
        if let Some(name) = [&self.object_frame, &self.hole_frame].into_iter().find(|f| f.as_str() == base) {
            return Err(format!(
                "{name:?} is the robot base frame: object_frame and hole_frame must be the node's own"
            ));
        }
        self.touch_params().validate().map_err(|e| e.reason)?;
        self.search_params().validate().map_err(|e| e.reason)
    }

    /// Every parameter's current value, in declaration order.
    pub fn values(&self) -> Vec<(&'static str, ParameterValue)> {
        SPECS.iter().filter_map(|spec| Some((spec.name, self.get(spec.name)?))).collect()
    }

    /// The search tuning these parameters set, the rest at its defaults.
    pub fn search_params(&self) -> SearchParams {
        SearchParams {
            strategy: self.strategy,
            max_touches: self.max_touches,
            sigma_d: self.sigma_d,
            n_d: self.n_d,
            spiral: SpiralParams {
                delta_r_m: self.delta_r_m,
                gamma: self.gamma,
                delta_min_m: self.delta_min_m,
                max_path_m: self.max_slide_path_m,
                ..SpiralParams::default()
            },
            hole_tolerance_m: self.hole_tolerance_m,
            yaw_tolerance_rad: self.yaw_tolerance_rad,
            ..SearchParams::default()
        }
    }

    /// The touch tuning these parameters set, the rest at its defaults.
    pub fn touch_params(&self) -> TouchParams {
        TouchParams {
            force_threshold_n: self.force_threshold_n,
            max_force_n: self.max_force_n,
            approach_speed_mps: self.approach_speed_mps,
            travel_speed_mps: self.travel_speed_mps,
            normal_stiffness_n_per_m: self.normal_stiffness_npm,
            lateral_stiffness_n_per_m: self.lateral_stiffness_npm,
            wrench_timeout_s: self.wrench_timeout_s,
            pose_timeout_s: self.pose_timeout_s,
            sensor_grace_s: self.sensor_grace_s,
            workspace: Workspace { min: Point3::from(self.workspace_min_m), max: Point3::from(self.workspace_max_m) },
            force_sign: self.force_sign,
            slide_speed_mps: self.slide_speed_mps,
            slide_lateral_limit_n: self.slide_lateral_limit_n,
            ..TouchParams::DEFAULT
        }
    }

    /// The workspace box these parameters set.
    pub fn workspace(&self) -> Workspace {
        self.touch_params().workspace
    }

    /// The parameters as a YAML mapping (`name: value`), read back by [`NodeParams::from_yaml`]
    /// (a bag's parameter record).
    pub fn to_yaml(&self) -> String {
        let mut map = serde_yaml::Mapping::new();
        for (name, value) in self.values() {
            map.insert(serde_yaml::Value::from(name), value_to_yaml(value));
        }
        serde_yaml::to_string(&map).unwrap_or_default()
    }

    /// Parameters from [`NodeParams::to_yaml`]'s text, over the defaults.
    pub fn from_yaml(text: &str) -> Result<NodeParams, ParamsError> {
        let bad = |reason: String| ParamsError::Record { reason };
        let map: serde_yaml::Mapping = serde_yaml::from_str(text).map_err(|e| bad(e.to_string()))?;
        let mut values = Vec::new();
        for (k, v) in &map {
            let name = k.as_str().ok_or_else(|| bad("a key is not a string".into()))?;
            let value = yaml_to_value(v).map_err(|e| bad(format!("`{name}`: {e}")))?;
            values.push((name.to_string(), value));
        }
        let mut p = NodeParams::default();
        p.apply("recorded parameters", &values).map_err(|e| bad(e.to_string()))?;
        Ok(p)
    }
}

fn value_to_yaml(value: ParameterValue) -> serde_yaml::Value {
    use serde_yaml::Value as Y;
    match value {
        ParameterValue::Double(d) => Y::from(d),
        ParameterValue::Integer(i) => Y::from(i),
        ParameterValue::String(s) => Y::from(s),
        ParameterValue::Boolean(b) => Y::from(b),
        ParameterValue::DoubleArray(a) => Y::Sequence(a.into_iter().map(Y::from).collect()),
        ParameterValue::StringArray(a) => Y::Sequence(a.into_iter().map(Y::from).collect()),
        other => Y::from(format!("{other:?}")),
    }
}

/// Why parameters from a file, the command line or a record were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamsError {
    /// A `ros2 param set` refused.
    #[error("parameter `{name}`: {reason}")]
    Set { name: String, reason: String },
    /// A `--ros-args` section that rcl would refuse.
    #[error("--ros-args: {reason}")]
    Args { reason: String },
    /// A params file that cannot be read or holds a refused value; names the file.
    #[error("{file}: {reason}")]
    File { file: String, reason: String },
    /// A value out of range or of the wrong type, from `source` (a file, the command line).
    #[error("{source_name}: {reason}")]
    Refused { source_name: String, reason: String },
    /// A bag's parameter record that does not parse.
    #[error("recorded parameters: {reason}")]
    Record { reason: String },
}

/// `config/touch_locator.yaml` as the table gives it: every parameter at its default, with its
/// description and range (a test keeps the committed file equal to this).
pub fn params_file_text() -> String {
    let mut out = String::from(
        "# Parameters of the touch_locator node, ROS 2 params-file format:\n\
         #   touch_locator node --ros-args --params-file config/touch_locator.yaml\n\
         # The key is the node's fully qualified name; for a node started with __ns:=/robot write\n\
         # `/robot/touch_locator:` (or `/**/touch_locator:` for any namespace).\n\
         # Every value below is the built-in default, generated from the parameter table\n\
         # (`touch_locator params > config/touch_locator.yaml`); ranges are checked on load and\n\
         # on `ros2 param set`.\n\
         touch_locator:\n  ros__parameters:\n",
    );
    let defaults = NodeParams::default();
    for spec in SPECS {
        let Some(value) = defaults.get(spec.name) else { continue };
        let value = match value {
            ParameterValue::DoubleArray(a) => {
                let items: Vec<String> = a.into_iter().map(|v| yaml_scalar(ParameterValue::Double(v))).collect();
                format!("[{}]", items.join(", "))
            }
            ParameterValue::StringArray(a) => {
                let items: Vec<String> = a.into_iter().map(|v| yaml_scalar(ParameterValue::String(v))).collect();
                format!("[{}]", items.join(", "))
            }
            other => yaml_scalar(other),
        };
        out += &format!("    # {}\n    {}: {value}\n", spec.describe(), spec.name);
    }
    out
}

/// One value as a YAML scalar (quoted where YAML would read it as something else).
fn yaml_scalar(value: ParameterValue) -> String {
    serde_yaml::to_string(&value_to_yaml(value)).unwrap_or_default().trim_end().to_string()
}
