//! `ros2msg` schema texts as rosbag2 writes them: the type's definition, then every
//! dependency (transitively) after a line of 80 `=` and `MSG: pkg/Type`.
//!
//! The standard definitions (builtin_interfaces, std_msgs, geometry_msgs, sensor_msgs,
//! nav_msgs, tf2_msgs, visualization_msgs) are embedded without their comments; the
//! touch_locator_msgs ones are the files in `msg/`.

const ACTION: &str = include_str!("../../msg/action/LocateHole.action");

/// visualization_msgs/Marker (Humble to Kilted), constants kept, comments dropped.
const MARKER: &str = "int32 ARROW=0
int32 CUBE=1
int32 SPHERE=2
int32 CYLINDER=3
int32 LINE_STRIP=4
int32 LINE_LIST=5
int32 CUBE_LIST=6
int32 SPHERE_LIST=7
int32 POINTS=8
int32 TEXT_VIEW_FACING=9
int32 MESH_RESOURCE=10
int32 TRIANGLE_LIST=11
int32 ARROW_STRIP=12
int32 ADD=0
int32 MODIFY=0
int32 DELETE=2
int32 DELETEALL=3
std_msgs/Header header
string ns
int32 id
int32 type
int32 action
geometry_msgs/Pose pose
geometry_msgs/Vector3 scale
std_msgs/ColorRGBA color
builtin_interfaces/Duration lifetime
bool frame_locked
geometry_msgs/Point[] points
std_msgs/ColorRGBA[] colors
string texture_resource
sensor_msgs/CompressedImage texture
visualization_msgs/UVCoordinate[] uv_coordinates
string text
string mesh_resource
visualization_msgs/MeshFile mesh_file
bool mesh_use_embedded_materials
";

const STANDARD: &[(&str, &str)] = &[
    ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"),
    ("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"),
    ("std_msgs/String", "string data\n"),
    ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"),
    ("geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"),
    ("geometry_msgs/PoseStamped", "std_msgs/Header header\ngeometry_msgs/Pose pose\n"),
    ("geometry_msgs/Wrench", "geometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n"),
    ("geometry_msgs/WrenchStamped", "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n"),
    (
        "sensor_msgs/JointState",
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n",
    ),
    (
        "nav_msgs/MapMetaData",
        "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\ngeometry_msgs/Pose origin\n",
    ),
    ("nav_msgs/OccupancyGrid", "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n"),
    ("builtin_interfaces/Duration", "int32 sec\nuint32 nanosec\n"),
    ("std_msgs/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"),
    ("geometry_msgs/Transform", "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n"),
    (
        "geometry_msgs/TransformStamped",
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
    ),
    ("tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"),
    ("sensor_msgs/CompressedImage", "std_msgs/Header header\nstring format\nuint8[] data\n"),
    ("visualization_msgs/UVCoordinate", "float32 u\nfloat32 v\n"),
    ("visualization_msgs/MeshFile", "string filename\nuint8[] data\n"),
    ("visualization_msgs/Marker", MARKER),
    ("visualization_msgs/MarkerArray", "visualization_msgs/Marker[] markers\n"),
    ("touch_locator_msgs/ImpedanceSetpoint", include_str!("../../msg/msg/ImpedanceSetpoint.msg")),
    ("touch_locator_msgs/Touch", include_str!("../../msg/msg/Touch.msg")),
];

/// The `.msg` text of a type given as `pkg/Type`, `pkg/msg/Type` or `pkg/action/Action_Part`.
pub fn definition(type_name: &str) -> Option<&'static str> {
    let mut parts = type_name.split('/');
    let (pkg, kind, name) = match (parts.next(), parts.next(), parts.next()) {
        (Some(p), Some(n), None) => (p, "msg", n),
        (Some(p), Some(k), Some(n)) => (p, k, n),
        _ => return None,
    };
    if kind == "action" {
        let part = match name.strip_prefix("LocateHole_")? {
            "Goal" => 0,
            "Result" => 1,
            "Feedback" => 2,
            _ => return None,
        };
        if pkg != "touch_locator_msgs" {
            return None;
        }
        return action_part(part);
    }
    let short = format!("{pkg}/{name}");
    STANDARD.iter().find(|(n, _)| *n == short).map(|(_, text)| *text)
}

/// Section `index` (goal, result, feedback) of `LocateHole.action`.
fn action_part(index: usize) -> Option<&'static str> {
    let mut start = 0;
    let mut sections = Vec::new();
    for (offset, line) in line_offsets(ACTION) {
        if line.trim_end() == "---" {
            sections.push(&ACTION[start..offset]);
            start = offset + line.len();
        }
    }
    sections.push(&ACTION[start..]);
    sections.get(index).copied()
}

fn line_offsets(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.split_inclusive('\n').scan(0, |pos, line| {
        let at = *pos;
        *pos += line.len();
        Some((at, line))
    })
}

/// The complex field types a definition uses, as `pkg/Type`, in order of first use.
fn dependencies(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or_default().trim();
        let Some(ty) = line.split_whitespace().next() else { continue };
        if line.contains('=') && !ty.contains('/') {
            continue;
        }
        let base = ty.split('[').next().unwrap_or(ty);
        let full = match base {
            "Header" => "std_msgs/Header".to_string(),
            b if b.contains('/') => b.to_string(),
            _ => continue,
        };
        if !out.contains(&full) {
            out.push(full);
        }
    }
    out
}

/// Why a schema cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("no definition of `{0}` is embedded")]
pub struct UnknownType(pub String);

/// The MCAP schema data of `type_name` (`pkg/msg/Type`) with its dependencies.
pub fn schema_text(type_name: &str) -> Result<String, UnknownType> {
    let root = definition(type_name).ok_or_else(|| UnknownType(type_name.into()))?;
    let mut text = root.to_string();
    let mut seen: Vec<String> = Vec::new();
    let mut queue = dependencies(root);
    while let Some(dep) = queue.first().cloned() {
        queue.remove(0);
        if seen.contains(&dep) {
            continue;
        }
        let def = definition(&dep).ok_or_else(|| UnknownType(dep.clone()))?;
        if !text.ends_with('\n') {
            text.push('\n');
        }
        text.push_str(&"=".repeat(80));
        text.push_str(&format!("\nMSG: {dep}\n{def}"));
        queue.extend(dependencies(def));
        seen.push(dep);
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bag_schema_of_a_stamped_wrench_lists_every_dependency_once() {
        let s = schema_text("geometry_msgs/msg/WrenchStamped").unwrap();
        for dep in ["std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Wrench", "geometry_msgs/Vector3"] {
            assert_eq!(s.matches(&format!("MSG: {dep}\n")).count(), 1, "{dep} in\n{s}");
        }
        assert_eq!(s.matches(&"=".repeat(80)).count(), 4);
    }

    #[test]
    fn bag_schema_of_the_action_parts_come_from_the_action_file() {
        let goal = schema_text("touch_locator_msgs/action/LocateHole_Goal").unwrap();
        assert!(goal.starts_with("# goal\nstring map"));
        assert!(goal.contains("MSG: geometry_msgs/Quaternion"));
        let result = definition("touch_locator_msgs/action/LocateHole_Result").unwrap();
        assert!(result.contains("uint8 SUCCEEDED=0") && !result.contains("---"));
        let feedback = definition("touch_locator_msgs/action/LocateHole_Feedback").unwrap();
        assert!(feedback.contains("float64 candidate_area"));
        assert!(schema_text("touch_locator_msgs/msg/Touch").unwrap().contains("MSG: geometry_msgs/Point"));
        assert!(schema_text("nav_msgs/msg/OccupancyGrid").unwrap().contains("MSG: nav_msgs/MapMetaData"));
        assert!(schema_text("no_msgs/msg/Nope").is_err());
    }
}
