//! The node's ROS parameters: one typed struct, validated on every change.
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
mod file;
#[cfg(test)]
mod tests;

pub use args::{parse_param_value, parse_ros_args, yaml_to_value, ParamOverride, Remap, RosArgs};
pub use file::load_params_file;

use crate::registration::{SearchParams, SpiralParams, StrategyKind};
use ros2_client::{NodeOptions, ParameterValue};
use std::fmt;

/// Parameters every ros2-client node has; accepted in params files and on the command line,
/// handled by ros2-client itself.
pub const BUILTIN_PARAMETERS: &[&str] = &["use_sim_time"];

/// The values a parameter may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// A finite real between `min` and `max`; an `open_` end is excluded.
    Real { min: f64, open_min: bool, max: f64, open_max: bool },
    /// An integer in `min..=max`.
    Count { min: u32, max: u32 },
    /// +1.0 or −1.0.
    Sign,
    /// Three finite reals, each within ±`limit`.
    Box3 { limit: f64 },
    /// One of the strategy names of [`StrategyKind`].
    Strategy,
    /// A ROS topic or service name (absolute, relative or `~/` private); `optional` allows "".
    RosName { optional: bool },
    /// A file-system path; `optional` allows "".
    Path { optional: bool },
}

impl Range {
    const fn real(min: f64, open_min: bool, max: f64, open_max: bool) -> Range {
        Range::Real { min, open_min, max, open_max }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Range::Real { min, open_min, max, open_max } => {
                write!(f, "{}{min}, {max}{}", if open_min { '(' } else { '[' }, if open_max { ')' } else { ']' })
            }
            Range::Count { min, max } => write!(f, "integer {min}..={max}"),
            Range::Sign => f.write_str("1.0 or -1.0"),
            Range::Box3 { limit } => write!(f, "3 reals within ±{limit}"),
            Range::Strategy => {
                let names: Vec<_> = StrategyKind::ALL.iter().map(|k| k.as_str()).collect();
                write!(f, "one of {}", names.join(", "))
            }
            Range::RosName { optional } => f.write_str(if optional { "a ROS name, \"\" = off" } else { "a ROS name" }),
            Range::Path { optional } => f.write_str(if optional { "a path, \"\" = off" } else { "a path" }),
        }
    }
}

/// Name, description and range of one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub range: Range,
}

impl ParamSpec {
    /// The description followed by the range, as shown to operators.
    pub fn describe(&self) -> String {
        format!("{} Range: {}.", self.description.trim(), self.range)
    }
}

/// Conversion between a field and its `ParameterValue`, with the range check.
trait ParamField: Sized {
    fn to_value(&self) -> ParameterValue;
    fn from_value(value: &ParameterValue, range: &Range) -> Result<Self, String>;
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
    fn from_value(value: &ParameterValue, range: &Range) -> Result<Self, String> {
        let x = as_real(value).ok_or_else(|| format!("expects a double, got {}", shown(value)))?;
        let ok = match *range {
            Range::Real { min, open_min, max, open_max } => {
                x.is_finite() && if open_min { x > min } else { x >= min } && if open_max { x < max } else { x <= max }
            }
            Range::Sign => x == 1.0 || x == -1.0,
            _ => x.is_finite(),
        };
        if ok {
            Ok(x)
        } else {
            Err(format!("{x} is out of range {range}"))
        }
    }
}

impl ParamField for u32 {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::Integer(i64::from(*self))
    }
    fn from_value(value: &ParameterValue, range: &Range) -> Result<Self, String> {
        let ParameterValue::Integer(i) = *value else {
            return Err(format!("expects an integer, got {}", shown(value)));
        };
        let (min, max) = match *range {
            Range::Count { min, max } => (min, max),
            _ => (0, u32::MAX),
        };
        u32::try_from(i).ok().filter(|n| (min..=max).contains(n)).ok_or_else(|| format!("{i} is out of range {range}"))
    }
}

impl ParamField for [f64; 3] {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::DoubleArray(self.to_vec())
    }
    fn from_value(value: &ParameterValue, range: &Range) -> Result<Self, String> {
        let reals: Option<Vec<f64>> = match value {
            ParameterValue::DoubleArray(a) => Some(a.clone()),
            ParameterValue::IntegerArray(a) => a.iter().map(|i| as_real(&ParameterValue::Integer(*i))).collect(),
            _ => None,
        };
        let reals = reals.ok_or_else(|| format!("expects a double array [x, y, z], got {}", shown(value)))?;
        let limit = match *range {
            Range::Box3 { limit } => limit,
            _ => f64::INFINITY,
        };
        match <[f64; 3]>::try_from(reals) {
            Ok(xyz) if xyz.iter().all(|c| c.is_finite() && c.abs() <= limit) => Ok(xyz),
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
    fn from_value(value: &ParameterValue, range: &Range) -> Result<Self, String> {
        let ParameterValue::String(s) = value else {
            return Err(format!("expects a string, got {}", shown(value)));
        };
        let ok = match *range {
            Range::RosName { optional } => (optional && s.is_empty()) || is_ros_name(s),
            Range::Path { optional } => optional || !s.is_empty(),
            _ => true,
        };
        if ok {
            Ok(s.clone())
        } else {
            Err(format!("{s:?} is not {range}"))
        }
    }
}

impl ParamField for StrategyKind {
    fn to_value(&self) -> ParameterValue {
        ParameterValue::String(self.as_str().to_string())
    }
    fn from_value(value: &ParameterValue, _range: &Range) -> Result<Self, String> {
        match value {
            ParameterValue::String(s) => s.parse(),
            _ => Err(format!("expects a strategy name (string), got {}", shown(value))),
        }
    }
}

/// Declares [`NodeParams`], its defaults, [`SPECS`] and the by-name accessors from one table.
macro_rules! node_params {
    ($( $(#[doc = $doc:literal])+ $field:ident ($ros:literal): $ty:ty = $default:expr, $range:expr; )+) => {
        /// Every ROS parameter of the node, typed. Field names carry units; the ROS names
        /// (in parentheses in the docs) are those of SPEC.md.
        #[derive(Debug, Clone, PartialEq)]
        pub struct NodeParams {
            $( $(#[doc = $doc])+ #[doc = concat!("\n\nROS parameter `", $ros, "`.")] pub $field: $ty, )+
        }

        impl Default for NodeParams {
            fn default() -> Self {
                NodeParams { $( $field: $default, )+ }
            }
        }

        /// Every parameter, in declaration order.
        pub const SPECS: &[ParamSpec] =
            &[$( ParamSpec { name: $ros, description: concat!($($doc),+), range: $range }, )+];

        impl NodeParams {
            /// The current value of parameter `name` (its ROS name).
            pub fn get(&self, name: &str) -> Option<ParameterValue> {
                match name {
                    $( $ros => Some(ParamField::to_value(&self.$field)), )+
                    _ => None,
                }
            }

            /// Sets one field, checking type and range but not the relations between fields.
            fn put(&mut self, name: &str, value: &ParameterValue) -> Result<(), String> {
                match name {
                    $( $ros => {
                        self.$field = <$ty as ParamField>::from_value(value, &$range)?;
                        Ok(())
                    } )+
                    _ => Err("no such parameter".to_string()),
                }
            }
        }
    };
}

node_params! {
    /// Relative spread of the displacement length, fraction of ‖d‖ (the paper's "20" is 0.20).
    sigma_d ("sigma_d"): f64 = 0.2, Range::real(0.0, false, 1.0, false);
    /// Number of displacement lengths sampled, N_d.
    n_d ("n_d"): u32 = 20, Range::Count { min: 1, max: 200 };
    /// Default probe-choice strategy of a goal.
    strategy ("strategy"): StrategyKind = StrategyKind::Informed, Range::Strategy;
    /// Default touch budget of a goal.
    max_touches ("max_touches"): u32 = 60, Range::Count { min: 1, max: 10_000 };
    /// Force along the normal that counts as contact (N).
    force_threshold_n ("force_threshold"): f64 = 3.0, Range::real(0.0, true, 50.0, false);
    /// Force that aborts the goal FORCE_LIMIT (N); must exceed force_threshold.
    max_force_n ("max_force"): f64 = 15.0, Range::real(0.0, true, 100.0, false);
    /// Descent speed while probing (m/s).
    approach_speed_mps ("approach_speed"): f64 = 0.025, Range::real(0.0, true, 0.05, false);
    /// Speed of free moves above the object (m/s).
    travel_speed_mps ("travel_speed"): f64 = 0.1, Range::real(0.0, true, 0.25, false);
    /// Safe height above the highest face of the map (m).
    clearance_m ("clearance"): f64 = 0.005, Range::real(0.002, false, 0.1, false);
    /// Impedance stiffness along the approach direction (N/m).
    normal_stiffness_npm ("normal_stiffness"): f64 = 1500.0, Range::real(10.0, false, 3000.0, false);
    /// Impedance stiffness across the approach direction (N/m).
    lateral_stiffness_npm ("lateral_stiffness"): f64 = 2000.0, Range::real(10.0, false, 5000.0, false);
    /// Age after which the wrench counts as stale: SENSOR_FAULT (s).
    wrench_timeout_s ("wrench_timeout"): f64 = 0.05, Range::real(0.001, true, 1.0, false);
    /// Lower corner of the allowed TCP box, robot base frame [x, y, z] (m).
    workspace_min_m ("workspace_min"): [f64; 3] = [0.2, -0.6, 0.0], Range::Box3 { limit: 1.5 };
    /// Upper corner of the allowed TCP box, robot base frame [x, y, z] (m); above workspace_min.
    workspace_max_m ("workspace_max"): [f64; 3] = [0.8, 0.6, 0.8], Range::Box3 { limit: 1.5 };
    /// Spiral radial increment per step δr (m), Eq. 11.
    delta_r_m ("delta_r"): f64 = 3e-5, Range::real(0.0, true, 0.001, false);
    /// Spiral turns per step γ, Eq. 11.
    gamma ("gamma"): f64 = 0.01, Range::real(0.0, true, 0.5, true);
    /// Registration update spacing along the spiral δ_min (m), Eq. 12.
    delta_min_m ("delta_min"): f64 = 5e-4, Range::real(0.0, true, 0.01, false);
    /// Directory of the bundled maps, resolved against the working directory.
    maps_dir ("maps_dir"): String = "maps".into(), Range::Path { optional: false };
    /// Directory for one MCAP bag per goal; "" = no recording.
    record_dir ("record_dir"): String = String::new(), Range::Path { optional: true };
    /// Sign applied to the measured wrench: -1.0 for sensors reporting the reaction force.
    force_sign ("force_sign"): f64 = 1.0, Range::Sign;
    /// Input: external wrench on the end effector, base frame (geometry_msgs/WrenchStamped).
    wrench_topic ("wrench_topic"): String =
        "/franka_robot_state_broadcaster/external_wrench_in_base_frame".into(), Range::RosName { optional: false };
    /// Input: joint states (sensor_msgs/JointState).
    joint_states_topic ("joint_states_topic"): String = "/joint_states".into(), Range::RosName { optional: false };
    /// Output: equilibrium pose of the impedance controller (geometry_msgs/PoseStamped).
    equilibrium_pose_topic ("equilibrium_pose_topic"): String =
        "/cartesian_impedance_example_controller/equilibrium_pose".into(), Range::RosName { optional: false };
    /// Output: pose with stiffness (touch_locator_msgs/ImpedanceSetpoint).
    setpoint_topic ("setpoint_topic"): String = "~/impedance_setpoint".into(), Range::RosName { optional: false };
    /// Output: one touch_locator_msgs/Touch per completed touch.
    touches_topic ("touches_topic"): String = "~/touches".into(), Range::RosName { optional: false };
    /// franka_msgs/srv/SetCartesianStiffness service to call; "" = off.
    stiffness_service ("stiffness_service"): String = String::new(), Range::RosName { optional: true };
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
    pub fn set(&mut self, name: &str, value: &ParameterValue) -> Result<(), String> {
        let mut next = self.clone();
        next.put(name, value).map_err(|reason| format!("parameter `{name}`: {reason}"))?;
        next.check_relations().map_err(|reason| format!("parameter `{name}`: {reason}"))?;
        *self = next;
        Ok(())
    }

    /// Whether [`NodeParams::set`] would accept the value (the body of a validator).
    pub fn check(&self, name: &str, value: &ParameterValue) -> Result<(), String> {
        self.clone().set(name, value)
    }

    /// Applies overrides from `source` (a file, "command line") all or nothing: relations
    /// are checked once all are set, so their order does not matter. Built-in parameters
    /// ([`BUILTIN_PARAMETERS`]) are returned for the caller to declare.
    pub fn apply(
        &mut self,
        source: &str,
        overrides: &[(String, ParameterValue)],
    ) -> Result<Vec<(String, ParameterValue)>, String> {
        let mut next = self.clone();
        let mut builtins = Vec::new();
        for (name, value) in overrides {
            if BUILTIN_PARAMETERS.contains(&name.as_str()) {
                builtins.push((name.clone(), value.clone()));
                continue;
            }
            next.put(name, value).map_err(|reason| format!("{source}: parameter `{name}`: {reason}"))?;
        }
        next.check_relations().map_err(|reason| format!("{source}: {reason}"))?;
        *self = next;
        Ok(builtins)
    }

    /// The rules that involve two parameters.
    fn check_relations(&self) -> Result<(), String> {
        if self.max_force_n <= self.force_threshold_n {
            return Err(format!(
                "max_force ({} N) must exceed force_threshold ({} N)",
                self.max_force_n, self.force_threshold_n
            ));
        }
        if (0..3).any(|i| self.workspace_min_m[i] >= self.workspace_max_m[i]) {
            return Err(format!(
                "workspace_min {:?} must be below workspace_max {:?} on every axis",
                self.workspace_min_m, self.workspace_max_m
            ));
        }
        Ok(())
    }

    /// Every parameter's current value, in declaration order.
    pub fn values(&self) -> Vec<(&'static str, ParameterValue)> {
        SPECS.iter().filter_map(|spec| Some((spec.name, self.get(spec.name)?))).collect()
    }

    /// `options` with every parameter declared at its current value.
    pub fn declare_all(&self, options: NodeOptions) -> NodeOptions {
        self.values().into_iter().fold(options, |options, (name, value)| options.declare_parameter(name, value))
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
                ..SpiralParams::default()
            },
            ..SearchParams::default()
        }
    }
}
