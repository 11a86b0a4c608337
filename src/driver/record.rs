//! What a goal's bag holds, as the driver says it: the channels ([`Role`], [`Topics`]), the
//! start record ([`BagStart`]) and the events ([`Record`]) a recorder writes (`crate::bag`).
//!
//! The clock: every message's log time is `epoch_ns` (the node's start, wall clock) plus the
//! node's monotonic time since start in nanoseconds, exactly the `now` the node fed the
//! driver ([`now_s`] inverts [`log_time_ns`] bit for bit). Besides the node's topics a bag
//! holds three internal channels replay needs: the 1 ms ticks ([`TICK_TOPIC`]), parameter
//! changes ([`PARAMS_TOPIC`]) and cancel requests ([`CANCEL_TOPIC`]).

use crate::map::MapSources;
use crate::msgs::{to_cdr, LocateHoleGoal, LocateHoleResult, Time};
use crate::params::NodeParams;
use serde::Serialize;
use std::sync::Arc;
use std::time::Duration;

/// Ticks of the driver loop, `builtin_interfaces/msg/Time` (the tick's time).
pub const TICK_TOPIC: &str = "/touch_locator/_replay/tick";
/// Parameters in force, `std_msgs/msg/String` (YAML), recorded when they change.
pub const PARAMS_TOPIC: &str = "/touch_locator/_replay/params";
/// Cancel requests the node acted on, `builtin_interfaces/msg/Time`.
pub const CANCEL_TOPIC: &str = "/touch_locator/_replay/cancel";
/// The node's shutdown (SIGINT, SIGTERM) while a goal ran, `builtin_interfaces/msg/Time`.
pub const SHUTDOWN_TOPIC: &str = "/touch_locator/_replay/shutdown";
/// The controller's answers to the stiffness calls, `std_msgs/msg/String`: `ok`, or
/// `refused: <reason>` (only with a profile that sets stiffness by a call).
pub const STIFFNESS_ACK_TOPIC: &str = "/touch_locator/_replay/stiffness_ack";

/// Where tf2 listeners read static frames.
pub const TF_STATIC_TOPIC: &str = "/tf_static";

/// What a channel carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Role {
    Wrench,
    JointStates,
    CurrentPose,
    Goal,
    Tick,
    Params,
    Cancel,
    Shutdown,
    EquilibriumPose,
    ImpedanceSetpoint,
    Touches,
    SearchRegion,
    Feedback,
    Result,
    StiffnessAck,
    /// `/tf_static`: the located object's and hole's frames.
    TfStatic,
    /// `~/markers`: the search drawn for RViz and Foxglove.
    Markers,
}

impl Role {
    pub const ALL: [Role; 17] = [
        Role::Wrench,
        Role::JointStates,
        Role::CurrentPose,
        Role::Goal,
        Role::Tick,
        Role::Params,
        Role::Cancel,
        Role::Shutdown,
        Role::EquilibriumPose,
        Role::ImpedanceSetpoint,
        Role::Touches,
        Role::SearchRegion,
        Role::Feedback,
        Role::Result,
        Role::StiffnessAck,
        Role::TfStatic,
        Role::Markers,
    ];

    /// The outputs of the node (what replay compares).
    pub const OUTPUTS: [Role; 8] = [
        Role::EquilibriumPose,
        Role::ImpedanceSetpoint,
        Role::Touches,
        Role::SearchRegion,
        Role::Feedback,
        Role::Result,
        Role::TfStatic,
        Role::Markers,
    ];

    /// The ROS type of its messages.
    pub fn type_name(self) -> &'static str {
        match self {
            Role::Wrench => "geometry_msgs/msg/WrenchStamped",
            Role::JointStates => "sensor_msgs/msg/JointState",
            Role::CurrentPose => "geometry_msgs/msg/PoseStamped",
            Role::Goal => "touch_locator_msgs/action/LocateHole_Goal",
            Role::Tick | Role::Cancel | Role::Shutdown => "builtin_interfaces/msg/Time",
            Role::Params | Role::StiffnessAck => "std_msgs/msg/String",
            Role::EquilibriumPose => "geometry_msgs/msg/PoseStamped",
            Role::ImpedanceSetpoint => "touch_locator_msgs/msg/ImpedanceSetpoint",
            Role::Touches => "touch_locator_msgs/msg/Touch",
            Role::SearchRegion => "nav_msgs/msg/OccupancyGrid",
            Role::Feedback => "touch_locator_msgs/action/LocateHole_Feedback",
            Role::Result => "touch_locator_msgs/action/LocateHole_Result",
            Role::TfStatic => "tf2_msgs/msg/TFMessage",
            Role::Markers => "visualization_msgs/msg/MarkerArray",
        }
    }

    /// The key naming it in the `touch_locator` metadata's topic table.
    pub fn key(self) -> &'static str {
        match self {
            Role::Wrench => "wrench",
            Role::JointStates => "joint_states",
            Role::CurrentPose => "current_pose",
            Role::Goal => "goal",
            Role::Tick => "tick",
            Role::Params => "params",
            Role::Cancel => "cancel",
            Role::Shutdown => "shutdown",
            Role::EquilibriumPose => "equilibrium_pose",
            Role::ImpedanceSetpoint => "impedance_setpoint",
            Role::Touches => "touches",
            Role::SearchRegion => "search_region",
            Role::Feedback => "feedback",
            Role::Result => "result",
            Role::StiffnessAck => "stiffness_ack",
            Role::TfStatic => "tf_static",
            Role::Markers => "markers",
        }
    }

    pub fn from_key(key: &str) -> Option<Role> {
        Role::ALL.into_iter().find(|r| r.key() == key)
    }

    /// Whether the node publishes it transient local with depth 1, so that a late subscriber
    /// gets the last message (as tf2's static broadcaster does).
    pub fn latched(self) -> bool {
        matches!(self, Role::TfStatic | Role::Markers)
    }

    /// Whether the node subscribes to it with best-effort (sensor) QoS.
    pub fn best_effort(self) -> bool {
        matches!(self, Role::Wrench | Role::JointStates | Role::CurrentPose)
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
        .with_pose_source(params, &params.current_pose_topic)
        .with_controller(&params.controller_profile(""))
    }

    /// With the stiffness answers' channel when the controller takes stiffness by a call.
    pub fn with_controller(mut self, profile: &crate::params::controller::Profile) -> Topics {
        if !matches!(profile.stiffness, crate::params::controller::StiffnessCall::InSetpoint) {
            self.0.push((Role::StiffnessAck, STIFFNESS_ACK_TOPIC.into()));
        }
        self
    }

    /// With the current-pose input when `params.pose_source` asks for it (`topic`, resolved).
    pub fn with_pose_source(mut self, params: &NodeParams, topic: &str) -> Topics {
        if params.pose_from_current_pose() {
            self.0.insert(2, (Role::CurrentPose, topic.into()));
        }
        self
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
            (Role::Shutdown, SHUTDOWN_TOPIC.into()),
            (Role::EquilibriumPose, equilibrium.into()),
            (Role::ImpedanceSetpoint, setpoint.into()),
            (Role::Touches, touches.into()),
            (Role::SearchRegion, format!("{node}/search_region")),
            (Role::TfStatic, TF_STATIC_TOPIC.into()),
            (Role::Markers, format!("{node}/markers")),
            (Role::Feedback, format!("{action}/_action/feedback")),
            (Role::Result, format!("{action}/_action/result")),
        ])
    }

    pub fn name(&self, role: Role) -> Option<&str> {
        self.0.iter().find(|(r, _)| *r == role).map(|(_, n)| n.as_str())
    }
}

/// What a bag records about its goal at the start (the `touch_locator` metadata record and
/// the map's source files): everything replay needs besides the recorded messages.
#[derive(Debug, Clone)]
pub struct BagStart {
    pub goal: LocateHoleGoal,
    pub goal_id: String,
    pub seed: u64,
    pub params: NodeParams,
    /// The map in use, as its bytes: the YAML and any height image (a bag is self-contained).
    pub map: Arc<MapSources>,
    /// The robot model (URDF text) the node computed TCP poses with.
    pub urdf: String,
    pub epoch_ns: u64,
    pub topics: Topics,
    /// When the goal started (s since the node started).
    pub at: Duration,
}

/// One thing for the recorder to do.
#[derive(Debug, Clone)]
pub enum Record {
    /// Open the goal's bag (in `params.record_dir`).
    Start(Box<BagStart>),
    /// A message handled or sent `at` after the node started: its CDR payload (as on the
    /// wire) and header stamp (the publish time; the log time when it has none).
    Message { role: Role, at: Duration, stamp: Option<Time>, cdr: Vec<u8> },
    /// End the chunk being written (after each touch: a crash keeps every finished touch).
    Flush,
    /// Close the bag with the goal's result (`None`: the node stopped first);
    /// `interrupted`: the goal ended because the node is shutting down.
    Finish { result: Option<LocateHoleResult>, at: Duration, interrupted: bool },
}

impl Record {
    /// A message record; a message that cannot be encoded is recorded empty (replay then
    /// reports that message as undecodable rather than losing it silently).
    pub fn message<T: Serialize>(role: Role, at: Duration, stamp: Option<Time>, msg: &T) -> Record {
        Record::Message { role, at, stamp, cdr: to_cdr(msg).unwrap_or_default() }
    }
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

/// The header stamp of an output made `at` after the node started (wall clock at start plus
/// the monotonic time since).
pub fn stamp(epoch_ns: u64, at: Duration) -> Time {
    Time::from_nanos(i64::try_from(log_time_ns(epoch_ns, at)).unwrap_or(i64::MAX))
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
}
