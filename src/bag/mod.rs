//! MCAP bags in the rosbag2 layout: one per goal, recorded by the node, replayed offline.
//!
//! [`record`] is the node's hook: a cheap handle that hands CDR payloads to a writer thread
//! ([`writer`] holds the MCAP side: schemas, channels, chunks, metadata). [`read`] reads a
//! bag leniently (a truncated file yields its complete part), [`replay`] drives a
//! [`crate::session::Session`] from a bag's inputs on its recorded clock and compares what it
//! produces with the recorded outputs, [`info`] summarises a bag.
//!
//! The clock: every message's log time is `epoch_ns` (the node's start, wall clock) plus the
//! node's monotonic time since start in nanoseconds, exactly the `now` the node fed the
//! session ([`now_s`] inverts [`log_time_ns`] bit for bit). Besides the node's topics a bag
//! holds three internal channels replay needs: the 1 ms ticks ([`TICK_TOPIC`]), parameter
//! changes ([`PARAMS_TOPIC`]) and cancel requests ([`CANCEL_TOPIC`]).

mod compare;
pub mod info;
pub mod read;
pub mod record;
pub mod replay;
pub mod schema;
mod writer;

pub use writer::BagWriter;

use crate::ros::msgs::LocateHoleGoal;
use crate::ros::params::NodeParams;
use std::time::Duration;

/// Ticks of the driver loop, `builtin_interfaces/msg/Time` (the tick's time).
pub const TICK_TOPIC: &str = "/touch_locator/_replay/tick";
/// Parameters in force, `std_msgs/msg/String` (YAML), recorded when they change.
pub const PARAMS_TOPIC: &str = "/touch_locator/_replay/params";
/// Cancel requests the node acted on, `builtin_interfaces/msg/Time`.
pub const CANCEL_TOPIC: &str = "/touch_locator/_replay/cancel";

/// What a channel carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Role {
    Wrench,
    JointStates,
    Goal,
    Tick,
    Params,
    Cancel,
    EquilibriumPose,
    ImpedanceSetpoint,
    Touches,
    SearchRegion,
    Feedback,
    Result,
}

impl Role {
    pub const ALL: [Role; 12] = [
        Role::Wrench,
        Role::JointStates,
        Role::Goal,
        Role::Tick,
        Role::Params,
        Role::Cancel,
        Role::EquilibriumPose,
        Role::ImpedanceSetpoint,
        Role::Touches,
        Role::SearchRegion,
        Role::Feedback,
        Role::Result,
    ];

    /// The ROS type of its messages.
    pub fn type_name(self) -> &'static str {
        match self {
            Role::Wrench => "geometry_msgs/msg/WrenchStamped",
            Role::JointStates => "sensor_msgs/msg/JointState",
            Role::Goal => "touch_locator_msgs/action/LocateHole_Goal",
            Role::Tick | Role::Cancel => "builtin_interfaces/msg/Time",
            Role::Params => "std_msgs/msg/String",
            Role::EquilibriumPose => "geometry_msgs/msg/PoseStamped",
            Role::ImpedanceSetpoint => "touch_locator_msgs/msg/ImpedanceSetpoint",
            Role::Touches => "touch_locator_msgs/msg/Touch",
            Role::SearchRegion => "nav_msgs/msg/OccupancyGrid",
            Role::Feedback => "touch_locator_msgs/action/LocateHole_Feedback",
            Role::Result => "touch_locator_msgs/action/LocateHole_Result",
        }
    }

    /// The key naming it in the `touch_locator` metadata's topic table.
    pub fn key(self) -> &'static str {
        match self {
            Role::Wrench => "wrench",
            Role::JointStates => "joint_states",
            Role::Goal => "goal",
            Role::Tick => "tick",
            Role::Params => "params",
            Role::Cancel => "cancel",
            Role::EquilibriumPose => "equilibrium_pose",
            Role::ImpedanceSetpoint => "impedance_setpoint",
            Role::Touches => "touches",
            Role::SearchRegion => "search_region",
            Role::Feedback => "feedback",
            Role::Result => "result",
        }
    }

    pub fn from_key(key: &str) -> Option<Role> {
        Role::ALL.into_iter().find(|r| r.key() == key)
    }

    /// Whether the node subscribes to it with best-effort (sensor) QoS.
    fn best_effort(self) -> bool {
        matches!(self, Role::Wrench | Role::JointStates)
    }
}

/// The topic name of every role, as the node resolved them.
#[derive(Debug, Clone, PartialEq)]
pub struct Topics(pub Vec<(Role, String)>);

impl Topics {
    /// The node's default names under `/touch_locator`, for tests and tools.
    pub fn defaults(params: &NodeParams) -> Topics {
        Topics::new(
            &params.wrench_topic,
            &params.joint_states_topic,
            &params.equilibrium_pose_topic,
            "/touch_locator/impedance_setpoint",
            "/touch_locator/touches",
            "/touch_locator/locate_hole",
        )
    }

    /// From the resolved names of the node's topics and its action.
    pub fn new(wrench: &str, joints: &str, equilibrium: &str, setpoint: &str, touches: &str, action: &str) -> Topics {
        let node = action.rsplit_once('/').map_or("", |(ns, _)| ns);
        Topics(vec![
            (Role::Wrench, wrench.into()),
            (Role::JointStates, joints.into()),
            (Role::Goal, format!("{action}/_action/goal")),
            (Role::Tick, TICK_TOPIC.into()),
            (Role::Params, PARAMS_TOPIC.into()),
            (Role::Cancel, CANCEL_TOPIC.into()),
            (Role::EquilibriumPose, equilibrium.into()),
            (Role::ImpedanceSetpoint, setpoint.into()),
            (Role::Touches, touches.into()),
            (Role::SearchRegion, format!("{node}/search_region")),
            (Role::Feedback, format!("{action}/_action/feedback")),
            (Role::Result, format!("{action}/_action/result")),
        ])
    }

    pub fn name(&self, role: Role) -> Option<&str> {
        self.0.iter().find(|(r, _)| *r == role).map(|(_, n)| n.as_str())
    }
}

/// What a bag records about its goal at the start (the `touch_locator` metadata record).
#[derive(Debug, Clone)]
pub struct BagStart {
    pub goal: LocateHoleGoal,
    pub goal_id: String,
    pub seed: u64,
    pub params: NodeParams,
    pub map_path: String,
    /// The map file's text: a bag is self-contained.
    pub map_yaml: String,
    /// The robot model (URDF text) the node computed TCP poses with.
    pub urdf: String,
    pub epoch_ns: u64,
    pub topics: Topics,
}

/// Failures of recording, reading and replaying bags.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    #[error("bag {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    #[error("bag: {0}")]
    Format(String),
    #[error("bag: the writer thread stopped")]
    WriterGone,
}

/// The log time of a message the node handled `since_start` after it started.
pub fn log_time_ns(epoch_ns: u64, since_start: Duration) -> u64 {
    epoch_ns.saturating_add(u64::try_from(since_start.as_nanos()).unwrap_or(u64::MAX))
}

/// The node's `now` (s since start) of a message logged at `log_ns`: the same f64 the node
/// computed from its `Instant`, because both come from the same whole nanoseconds.
pub fn now_s(epoch_ns: u64, log_ns: u64) -> f64 {
    Duration::from_nanos(log_ns.saturating_sub(epoch_ns)).as_secs_f64()
}

/// The parameters as a YAML mapping (`name: value`), read back by [`params_from_yaml`].
pub fn params_yaml(p: &NodeParams) -> String {
    use ros2_client::ParameterValue as V;
    let mut map = serde_yaml::Mapping::new();
    for (name, value) in p.values() {
        let v = match value {
            V::Double(d) => serde_yaml::Value::from(d),
            V::Integer(i) => serde_yaml::Value::from(i),
            V::String(s) => serde_yaml::Value::from(s),
            V::Boolean(b) => serde_yaml::Value::from(b),
            V::DoubleArray(a) => serde_yaml::Value::Sequence(a.into_iter().map(serde_yaml::Value::from).collect()),
            other => serde_yaml::Value::from(format!("{other:?}")),
        };
        map.insert(serde_yaml::Value::from(name), v);
    }
    serde_yaml::to_string(&map).unwrap_or_default()
}

/// The parameters a bag recorded, over the defaults.
pub fn params_from_yaml(text: &str) -> Result<NodeParams, BagError> {
    let map: serde_yaml::Mapping = serde_yaml::from_str(text).map_err(|e| BagError::Format(format!("params: {e}")))?;
    let mut values = Vec::new();
    for (k, v) in &map {
        let name = k.as_str().ok_or_else(|| BagError::Format(format!("params: key {k:?} is not a string")))?;
        let value =
            crate::ros::params::yaml_to_value(v).map_err(|e| BagError::Format(format!("params `{name}`: {e}")))?;
        values.push((name.to_string(), value));
    }
    let mut p = NodeParams::default();
    p.apply("bag", &values).map_err(BagError::Format)?;
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bag_clock_round_trips_the_nodes_now_bit_for_bit() {
        let epoch = 1_765_000_000_123_456_789;
        for ns in [0u64, 1, 999, 1_000_000_001, 12_345_678_901, 86_400_000_000_017] {
            let d = Duration::from_nanos(ns);
            assert_eq!(now_s(epoch, log_time_ns(epoch, d)).to_bits(), d.as_secs_f64().to_bits());
        }
    }

    #[test]
    fn bag_params_round_trip_through_yaml() {
        let p =
            NodeParams { sigma_d: 0.1 + 0.2, max_touches: 17, record_dir: "/tmp/x".into(), ..NodeParams::default() };
        assert_eq!(params_from_yaml(&params_yaml(&p)).unwrap(), p);
    }
}
