//! Serde mirrors of the ROS 2 messages the node speaks, in field order.
//!
//! ros2-client sends any `Serialize + DeserializeOwned` type that implements its empty
//! [`ros2_client::Message`] trait, CDR-encoded by RustDDS (`CDRSerializerAdapter`, little
//! endian): so a mirror is correct when its fields have the order and the CDR types of the
//! `.msg` definition. Each mirror also carries its ROS type name and field list
//! ([`RosType`]); the tests compare those with the files in `msg/` so they cannot drift.
//!
//! Conversions to nalgebra live in [`convert`]; [`to_cdr`] / [`from_cdr`] give the exact
//! bytes a ros2-client publisher puts on the wire (encapsulation header included), which is
//! also what an MCAP `cdr` channel stores.

mod convert;
#[cfg(test)]
mod tests;

pub use convert::QuaternionError;
/// `builtin_interfaces/msg/Time`: ros2-client's own, serialized as `int32 sec, uint32 nanosec`.
pub use ros2_client::builtin_interfaces::Time;

use rustdds::no_key::SerializerAdapter;
use rustdds::serialization::{deserialize_from_cdr_with_rep_id, CDRSerializerAdapter};
use rustdds::RepresentationIdentifier;
use serde::{de::DeserializeOwned, Deserialize, Serialize};

/// A ROS interface type mirrored in Rust.
pub trait RosType {
    /// Full ROS type name, e.g. `geometry_msgs/msg/Point`, `touch_locator_msgs/action/LocateHole_Goal`.
    const TYPE_NAME: &'static str;
    /// `(ROS type, field name)` in definition order, as written in the `.msg` file.
    const FIELDS: &'static [(&'static str, &'static str)];
}

/// ros2-client's type name of a mirror: `pkg/msg/Type` → (`pkg`, `Type`).
pub fn message_type_name<T: RosType>() -> ros2_client::MessageTypeName {
    let mut parts = T::TYPE_NAME.split('/');
    let package = parts.next().unwrap_or_default();
    let name = parts.next_back().unwrap_or_default();
    ros2_client::MessageTypeName::new(package, name)
}

/// Declares a message struct with public fields, its [`RosType`] and the empty
/// [`ros2_client::Message`] impl, from one list of `"ros_type" name: RustType` fields.
macro_rules! ros_message {
    (
        $(#[$meta:meta])*
        pub struct $name:ident = $type_name:literal {
            $( $(#[$fmeta:meta])* $ros:literal $field:ident : $rty:ty ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        pub struct $name {
            $( $(#[$fmeta])* pub $field: $rty, )*
        }
        impl ros2_client::Message for $name {}
        impl RosType for $name {
            const TYPE_NAME: &'static str = $type_name;
            const FIELDS: &'static [(&'static str, &'static str)] = &[$(($ros, stringify!($field))),*];
        }
    };
}

impl RosType for Time {
    const TYPE_NAME: &'static str = "builtin_interfaces/msg/Time";
    const FIELDS: &'static [(&'static str, &'static str)] = &[("int32", "sec"), ("uint32", "nanosec")];
}

ros_message! {
    /// `std_msgs/msg/Header`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct Header = "std_msgs/msg/Header" {
        "builtin_interfaces/Time" stamp: Time,
        "string" frame_id: String,
    }
}

impl Default for Header {
    fn default() -> Self {
        Header { stamp: Time::ZERO, frame_id: String::new() }
    }
}

impl Header {
    /// A header with the given stamp and frame.
    pub fn new(stamp: Time, frame_id: impl Into<String>) -> Self {
        Header { stamp, frame_id: frame_id.into() }
    }
}

ros_message! {
    /// `geometry_msgs/msg/Point` (metres in this node).
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct Point = "geometry_msgs/msg/Point" {
        "float64" x: f64,
        "float64" y: f64,
        "float64" z: f64,
    }
}

ros_message! {
    /// `geometry_msgs/msg/PointStamped` (the simulator's ground truth).
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct PointStamped = "geometry_msgs/msg/PointStamped" {
        "std_msgs/Header" header: Header,
        "geometry_msgs/Point" point: Point,
    }
}

ros_message! {
    /// `geometry_msgs/msg/Quaternion`. `Default` is the identity (ROS's default `w = 1`);
    /// see [`Quaternion::to_unit`] for the goal's "all zeros = identity" rule.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    pub struct Quaternion = "geometry_msgs/msg/Quaternion" {
        "float64" x: f64,
        "float64" y: f64,
        "float64" z: f64,
        "float64" w: f64,
    }
}

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }
    }
}

ros_message! {
    /// `geometry_msgs/msg/Vector3`.
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct Vector3 = "geometry_msgs/msg/Vector3" {
        "float64" x: f64,
        "float64" y: f64,
        "float64" z: f64,
    }
}

ros_message! {
    /// `geometry_msgs/msg/Pose`.
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct Pose = "geometry_msgs/msg/Pose" {
        "geometry_msgs/Point" position: Point,
        "geometry_msgs/Quaternion" orientation: Quaternion,
    }
}

ros_message! {
    /// `geometry_msgs/msg/PoseStamped`: the equilibrium pose of the impedance controller.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct PoseStamped = "geometry_msgs/msg/PoseStamped" {
        "std_msgs/Header" header: Header,
        "geometry_msgs/Pose" pose: Pose,
    }
}

ros_message! {
    /// `geometry_msgs/msg/Wrench` (N, N·m).
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct Wrench = "geometry_msgs/msg/Wrench" {
        "geometry_msgs/Vector3" force: Vector3,
        "geometry_msgs/Vector3" torque: Vector3,
    }
}

ros_message! {
    /// `geometry_msgs/msg/WrenchStamped`: Franka's external wrench.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct WrenchStamped = "geometry_msgs/msg/WrenchStamped" {
        "std_msgs/Header" header: Header,
        "geometry_msgs/Wrench" wrench: Wrench,
    }
}

ros_message! {
    /// `sensor_msgs/msg/JointState`; arrays may be empty or shorter than `name`.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct JointState = "sensor_msgs/msg/JointState" {
        "std_msgs/Header" header: Header,
        "string[]" name: Vec<String>,
        "float64[]" position: Vec<f64>,
        "float64[]" velocity: Vec<f64>,
        "float64[]" effort: Vec<f64>,
    }
}

ros_message! {
    /// The goal of `touch_locator_msgs/action/LocateHole`.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct LocateHoleGoal = "touch_locator_msgs/action/LocateHole_Goal" {
        /// Bundled map name (file stem in maps/) or a path to a map YAML.
        "string" map: String,
        /// Robot frame: believed goal point, raised along the normal to a safe height.
        "geometry_msgs/Point" initial_guess: Point,
        /// Map frame orientation in the robot frame; all zeros = identity.
        "geometry_msgs/Quaternion" map_orientation: Quaternion,
        "bool" base_height_known: bool,
        /// Robot-frame height of the base plane along the normal (z0), metres.
        "float64" base_height: f64,
        /// "" = parameter `strategy`.
        "string" strategy: String,
        /// 0 = parameter `max_touches`.
        "uint32" max_touches: u32,
        /// m: the placement is believed Gaussian around initial_guess with this σ per axis
        /// (a camera's estimate); 0 = no prior. (Absent from goals recorded before it: 0.)
        #[serde(default)]
        "float64" initial_guess_sigma: f64,
        /// rad: half-range of the object's yaw about the map normal around
        /// `map_orientation`'s; 0 = known. (Absent from goals recorded before it: 0.)
        #[serde(default)]
        "float64" yaw_uncertainty: f64,
    }
}

/// `LocateHole_Goal` as bags recorded before `initial_guess_sigma` was added (no prior).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LocateHoleGoalV1 {
    pub map: String,
    pub initial_guess: Point,
    pub map_orientation: Quaternion,
    pub base_height_known: bool,
    pub base_height: f64,
    pub strategy: String,
    pub max_touches: u32,
}

/// `LocateHole_Goal` as bags recorded before `yaw_uncertainty` was added (yaw known): V1's
/// fields, then the prior (CDR lays a nested struct's fields out in line).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LocateHoleGoalV2 {
    pub v1: LocateHoleGoalV1,
    pub initial_guess_sigma: f64,
}

impl From<LocateHoleGoalV1> for LocateHoleGoal {
    fn from(g: LocateHoleGoalV1) -> Self {
        LocateHoleGoal {
            map: g.map,
            initial_guess: g.initial_guess,
            map_orientation: g.map_orientation,
            base_height_known: g.base_height_known,
            base_height: g.base_height,
            strategy: g.strategy,
            max_touches: g.max_touches,
            ..LocateHoleGoal::default()
        }
    }
}

impl LocateHoleGoal {
    /// Decodes a goal as any version of the node's interface wrote it (the newest first: an
    /// older payload is too short for it).
    pub fn from_cdr_any(payload: &[u8]) -> Result<LocateHoleGoal, CdrError> {
        from_cdr::<LocateHoleGoal>(payload)
            .or_else(|_| {
                from_cdr::<LocateHoleGoalV2>(payload)
                    .map(|g| LocateHoleGoal { initial_guess_sigma: g.initial_guess_sigma, ..g.v1.into() })
            })
            .or_else(|_| from_cdr::<LocateHoleGoalV1>(payload).map(Into::into))
    }
}

ros_message! {
    /// The result of `LocateHole`; `outcome` is one of the constants (see [`Outcome`]).
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct LocateHoleResult = "touch_locator_msgs/action/LocateHole_Result" {
        "uint8" outcome: u8,
        "string" message: String,
        /// Robot frame: the touch point inside the goal region.
        "geometry_msgs/Point" hole_position: Point,
        "uint32" touches: u32,
        "float64" elapsed_s: f64,
        /// The z0 used (estimated when it was unknown).
        "float64" base_height: f64,
        /// Robot frame: the hole as a pose, `hole_position` with the map's orientation.
        "geometry_msgs/PoseStamped" hole_pose: PoseStamped,
        /// rad: the object's yaw about the map normal against `map_orientation`'s, as the
        /// search estimated it (0 when the goal gave none to search).
        #[serde(default)]
        "float64" map_yaw: f64,
        /// rad: every yaw still consistent with the touches lies within `map_yaw` ± this.
        #[serde(default)]
        "float64" map_yaw_spread: f64,
    }
}

/// `LocateHole_Result` as bags recorded before `hole_pose` was added (read back with an
/// empty pose).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LocateHoleResultV1 {
    pub outcome: u8,
    pub message: String,
    pub hole_position: Point,
    pub touches: u32,
    pub elapsed_s: f64,
    pub base_height: f64,
}

/// `LocateHole_Result` as bags recorded before `map_yaw` was added (read back with yaw 0):
/// V1's fields, then `hole_pose`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LocateHoleResultV2 {
    pub v1: LocateHoleResultV1,
    pub hole_pose: PoseStamped,
}

impl LocateHoleResult {
    /// Decodes a result as any version of the node wrote it (before `hole_pose` and
    /// `map_yaw`, too; the newest first: an older payload is too short for it).
    pub fn from_cdr_any(payload: &[u8]) -> Result<LocateHoleResult, CdrError> {
        from_cdr::<LocateHoleResult>(payload)
            .or_else(|_| {
                from_cdr::<LocateHoleResultV2>(payload)
                    .map(|r| LocateHoleResult { hole_pose: r.hole_pose, ..r.v1.into() })
            })
            .or_else(|_| from_cdr::<LocateHoleResultV1>(payload).map(Into::into))
    }
}

impl From<LocateHoleResultV1> for LocateHoleResult {
    fn from(r: LocateHoleResultV1) -> Self {
        LocateHoleResult {
            outcome: r.outcome,
            message: r.message,
            hole_position: r.hole_position,
            touches: r.touches,
            elapsed_s: r.elapsed_s,
            base_height: r.base_height,
            ..LocateHoleResult::default()
        }
    }
}

impl LocateHoleResult {
    pub const SUCCEEDED: u8 = 0;
    pub const NOT_FOUND: u8 = 1;
    pub const INCONSISTENT: u8 = 2;
    pub const FORCE_LIMIT: u8 = 3;
    pub const SENSOR_FAULT: u8 = 4;
    pub const CANCELED: u8 = 5;
    pub const INVALID_GOAL: u8 = 6;
    /// `(ROS type, name, value)` of the constants, in definition order.
    pub const CONSTANTS: &'static [(&'static str, &'static str, u8)] = &[
        ("uint8", "SUCCEEDED", Self::SUCCEEDED),
        ("uint8", "NOT_FOUND", Self::NOT_FOUND),
        ("uint8", "INCONSISTENT", Self::INCONSISTENT),
        ("uint8", "FORCE_LIMIT", Self::FORCE_LIMIT),
        ("uint8", "SENSOR_FAULT", Self::SENSOR_FAULT),
        ("uint8", "CANCELED", Self::CANCELED),
        ("uint8", "INVALID_GOAL", Self::INVALID_GOAL),
    ];

    /// The typed outcome, `None` for a value no constant names.
    pub fn outcome(&self) -> Option<Outcome> {
        Outcome::from_code(self.outcome)
    }
}

/// The outcome constants of `LocateHole_Result` as an enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Outcome {
    Succeeded = LocateHoleResult::SUCCEEDED,
    /// Touch budget spent.
    NotFound = LocateHoleResult::NOT_FOUND,
    /// Every hypothesis eliminated (deterministic modes).
    Inconsistent = LocateHoleResult::INCONSISTENT,
    ForceLimit = LocateHoleResult::FORCE_LIMIT,
    /// Stale, missing or invalid wrench / joint states.
    SensorFault = LocateHoleResult::SENSOR_FAULT,
    Canceled = LocateHoleResult::CANCELED,
    /// Unknown map, bad quaternion, outside the workspace ...
    InvalidGoal = LocateHoleResult::INVALID_GOAL,
}

impl Outcome {
    pub const ALL: [Outcome; 7] = [
        Outcome::Succeeded,
        Outcome::NotFound,
        Outcome::Inconsistent,
        Outcome::ForceLimit,
        Outcome::SensorFault,
        Outcome::Canceled,
        Outcome::InvalidGoal,
    ];

    /// The wire value.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Outcome> {
        Outcome::ALL.into_iter().find(|o| o.code() == code)
    }
}

ros_message! {
    /// The feedback of `LocateHole`.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct LocateHoleFeedback = "touch_locator_msgs/action/LocateHole_Feedback" {
        /// Touches so far.
        "uint32" touch: u32,
        /// height_estimation | registration | spiral | moving.
        "string" phase: String,
        /// Last contact, robot frame.
        "geometry_msgs/Point" contact: Point,
        /// Region index of the last contact, -1 none.
        "int32" region: i32,
        /// m² of the current search region S_s.
        "float64" candidate_area: f64,
        /// Current estimate of the goal point, robot frame.
        "geometry_msgs/Point" estimate: Point,
        /// m slid in contact so far (0: the touch strategies do not slide).
        "float64" path_length: f64,
        /// Yaw hypotheses left (0: the yaw is known).
        "uint32" yaw_hypotheses: u32,
        /// Faults ridden through so far (stale or invalid input, a retract not followed).
        "uint32" sensor_pauses: u32,
    }
}

/// `LocateHole_Feedback` as bags recorded before `path_length`, `yaw_hypotheses` and
/// `sensor_pauses` were added (read back as zeros).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LocateHoleFeedbackV1 {
    pub touch: u32,
    pub phase: String,
    pub contact: Point,
    pub region: i32,
    pub candidate_area: f64,
    pub estimate: Point,
}

impl From<LocateHoleFeedbackV1> for LocateHoleFeedback {
    fn from(f: LocateHoleFeedbackV1) -> Self {
        LocateHoleFeedback {
            touch: f.touch,
            phase: f.phase,
            contact: f.contact,
            region: f.region,
            candidate_area: f.candidate_area,
            estimate: f.estimate,
            ..LocateHoleFeedback::default()
        }
    }
}

ros_message! {
    /// `touch_locator_msgs/msg/ImpedanceSetpoint`: pose and stiffness together.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct ImpedanceSetpoint = "touch_locator_msgs/msg/ImpedanceSetpoint" {
        "std_msgs/Header" header: Header,
        "geometry_msgs/Pose" pose: Pose,
        /// Translational x, y, z (N/m), then rotational x, y, z (N·m/rad).
        "float64[6]" stiffness: [f64; 6],
        /// Per axis, same order; 1.0 = critically damped.
        "float64[6]" damping_ratio: [f64; 6],
    }
}

ros_message! {
    /// `touch_locator_msgs/msg/Touch`: one completed touch (see msg/msg/Touch.msg).
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct Touch = "touch_locator_msgs/msg/Touch" {
        "std_msgs/Header" header: Header,
        "uint32" index: u32,
        "geometry_msgs/Point" target: Point,
        "geometry_msgs/Point" contact: Point,
        "bool" contact_found: bool,
        "int32" region: i32,
        "string" region_name: String,
        "float64" force_n: f64,
        "float64" candidate_area: f64,
        "string" phase: String,
    }
}

ros_message! {
    /// `nav_msgs/msg/MapMetaData`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct MapMetaData = "nav_msgs/msg/MapMetaData" {
        "builtin_interfaces/Time" map_load_time: Time,
        "float32" resolution: f32,
        "uint32" width: u32,
        "uint32" height: u32,
        "geometry_msgs/Pose" origin: Pose,
    }
}

ros_message! {
    /// `nav_msgs/msg/OccupancyGrid`: the live view of the search region (`~/search_region`).
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct OccupancyGrid = "nav_msgs/msg/OccupancyGrid" {
        "std_msgs/Header" header: Header,
        "nav_msgs/MapMetaData" info: MapMetaData,
        "int8[]" data: Vec<i8>,
    }
}

ros_message! {
    /// `std_msgs/msg/String`.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct StringMsg = "std_msgs/msg/String" {
        "string" data: String,
    }
}

ros_message! {
    /// `builtin_interfaces/msg/Duration`.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
    pub struct RosDuration = "builtin_interfaces/msg/Duration" {
        "int32" sec: i32,
        "uint32" nanosec: u32,
    }
}

ros_message! {
    /// `std_msgs/msg/ColorRGBA`, each channel in [0, 1].
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct ColorRGBA = "std_msgs/msg/ColorRGBA" {
        "float32" r: f32,
        "float32" g: f32,
        "float32" b: f32,
        "float32" a: f32,
    }
}

ros_message! {
    /// `geometry_msgs/msg/Transform`.
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct Transform = "geometry_msgs/msg/Transform" {
        "geometry_msgs/Vector3" translation: Vector3,
        "geometry_msgs/Quaternion" rotation: Quaternion,
    }
}

ros_message! {
    /// `geometry_msgs/msg/TransformStamped`: frame `child_frame_id` in `header.frame_id`.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct TransformStamped = "geometry_msgs/msg/TransformStamped" {
        "std_msgs/Header" header: Header,
        "string" child_frame_id: String,
        "geometry_msgs/Transform" transform: Transform,
    }
}

ros_message! {
    /// `tf2_msgs/msg/TFMessage`: what `/tf` and `/tf_static` carry.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct TfMessage = "tf2_msgs/msg/TFMessage" {
        "geometry_msgs/TransformStamped[]" transforms: Vec<TransformStamped>,
    }
}

ros_message! {
    /// `sensor_msgs/msg/CompressedImage` (a Marker's texture; the node leaves it empty).
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct CompressedImage = "sensor_msgs/msg/CompressedImage" {
        "std_msgs/Header" header: Header,
        "string" format: String,
        "uint8[]" data: Vec<u8>,
    }
}

ros_message! {
    /// `visualization_msgs/msg/UVCoordinate`.
    #[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
    pub struct UvCoordinate = "visualization_msgs/msg/UVCoordinate" {
        "float32" u: f32,
        "float32" v: f32,
    }
}

ros_message! {
    /// `visualization_msgs/msg/MeshFile` (a Marker's in-message mesh; the node leaves it empty).
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct MeshFile = "visualization_msgs/msg/MeshFile" {
        "string" filename: String,
        "uint8[]" data: Vec<u8>,
    }
}

ros_message! {
    /// `visualization_msgs/msg/Marker` as Humble, Jazzy and Kilted define it (texture and
    /// mesh-file fields included); the constants are on the impl. The field `type` is
    /// `kind` here (a Rust keyword); CDR carries no names.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct Marker = "visualization_msgs/msg/Marker" {
        "std_msgs/Header" header: Header,
        "string" ns: String,
        "int32" id: i32,
        "int32" kind: i32,
        "int32" action: i32,
        "geometry_msgs/Pose" pose: Pose,
        "geometry_msgs/Vector3" scale: Vector3,
        "std_msgs/ColorRGBA" color: ColorRGBA,
        "builtin_interfaces/Duration" lifetime: RosDuration,
        "bool" frame_locked: bool,
        "geometry_msgs/Point[]" points: Vec<Point>,
        "std_msgs/ColorRGBA[]" colors: Vec<ColorRGBA>,
        "string" texture_resource: String,
        "sensor_msgs/CompressedImage" texture: CompressedImage,
        "visualization_msgs/UVCoordinate[]" uv_coordinates: Vec<UvCoordinate>,
        "string" text: String,
        "string" mesh_resource: String,
        "visualization_msgs/MeshFile" mesh_file: MeshFile,
        "bool" mesh_use_embedded_materials: bool,
    }
}

impl Marker {
    pub const SPHERE: i32 = 2;
    pub const CUBE_LIST: i32 = 6;
    pub const ADD: i32 = 0;
    pub const DELETEALL: i32 = 3;
}

ros_message! {
    /// `visualization_msgs/msg/MarkerArray`.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct MarkerArray = "visualization_msgs/msg/MarkerArray" {
        "visualization_msgs/Marker[]" markers: Vec<Marker>,
    }
}

ros_message! {
    /// `franka_msgs/srv/SetCartesianStiffness` request (frankarobotics/franka_ros2, jazzy):
    /// "Cartesian stiffness represented as (x, y, z, roll, pitch, yaw)".
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct SetCartesianStiffnessRequest = "franka_msgs/srv/SetCartesianStiffness_Request" {
        "float64[6]" cartesian_stiffness: [f64; 6],
    }
}

ros_message! {
    /// `franka_msgs/srv/SetCartesianStiffness` response.
    #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
    pub struct SetCartesianStiffnessResponse = "franka_msgs/srv/SetCartesianStiffness_Response" {
        "bool" success: bool,
        "string" error: String,
    }
}

/// A CDR payload that could not be encoded or decoded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("CDR: {0}")]
pub struct CdrError(pub String);

/// The serialized payload exactly as a ros2-client publisher sends it: the 4-byte
/// encapsulation header (CDR little endian, options 0) and the CDR body.
pub fn to_cdr<T: Serialize>(message: &T) -> Result<Vec<u8>, CdrError> {
    let encoding = <CDRSerializerAdapter<T> as SerializerAdapter<T>>::output_encoding();
    let body =
        <CDRSerializerAdapter<T> as SerializerAdapter<T>>::to_bytes(message).map_err(|e| CdrError(e.to_string()))?;
    let mut out = Vec::with_capacity(4 + body.len());
    out.extend_from_slice(&encoding.to_bytes());
    out.extend_from_slice(&[0, 0]);
    out.extend_from_slice(&body);
    Ok(out)
}

/// Decodes a payload written by [`to_cdr`] or any ROS 2 publisher (CDR, either endianness).
pub fn from_cdr<T: DeserializeOwned>(payload: &[u8]) -> Result<T, CdrError> {
    if payload.len() < 4 {
        return Err(CdrError(format!("payload of {} bytes has no encapsulation header", payload.len())));
    }
    let encoding = RepresentationIdentifier::from_bytes(&payload[..2]).map_err(|e| CdrError(e.to_string()))?;
    if encoding != RepresentationIdentifier::CDR_LE && encoding != RepresentationIdentifier::CDR_BE {
        return Err(CdrError(format!("unsupported encapsulation {encoding:?}")));
    }
    deserialize_from_cdr_with_rep_id::<T>(&payload[4..], encoding).map(|(v, _)| v).map_err(|e| CdrError(e.to_string()))
}
