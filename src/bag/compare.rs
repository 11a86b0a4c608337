//! Recorded and replayed outputs as flat field lists, compared with a tolerance.

use crate::msgs::{
    to_cdr, ImpedanceSetpoint, LocateHoleFeedback, LocateHoleResult, MarkerArray, OccupancyGrid, Point, Pose,
    PoseStamped, TfMessage, Time, Touch,
};

/// Tolerance of a replayed number (m, rad, N, s): exact replays match bit for bit.
pub const TOLERANCE: f64 = 1e-9;

/// One field's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Num(f64),
    Text(String),
}

/// A message as `(field, value)` pairs, headers left out (their stamps are wall clock).
pub type Fields = Vec<(&'static str, Value)>;

fn num(v: impl Into<f64>) -> Value {
    Value::Num(v.into())
}

fn point(out: &mut Fields, names: [&'static str; 3], p: &Point) {
    out.extend([(names[0], num(p.x)), (names[1], num(p.y)), (names[2], num(p.z))]);
}

fn pose(out: &mut Fields, p: &Pose) {
    point(out, ["x", "y", "z"], &p.position);
    let q = &p.orientation;
    out.extend([("qx", num(q.x)), ("qy", num(q.y)), ("qz", num(q.z)), ("qw", num(q.w))]);
}

pub fn pose_stamped(m: &PoseStamped) -> Fields {
    let mut f = Vec::new();
    pose(&mut f, &m.pose);
    f
}

pub fn impedance_setpoint(m: &ImpedanceSetpoint) -> Fields {
    let mut f = Vec::new();
    pose(&mut f, &m.pose);
    const K: [&str; 6] = ["kx", "ky", "kz", "krx", "kry", "krz"];
    const D: [&str; 6] = ["dx", "dy", "dz", "drx", "dry", "drz"];
    f.extend(K.iter().zip(m.stiffness).map(|(n, v)| (*n, num(v))));
    f.extend(D.iter().zip(m.damping_ratio).map(|(n, v)| (*n, num(v))));
    f
}

pub fn touch(m: &Touch) -> Fields {
    let mut f = vec![("index", num(m.index))];
    point(&mut f, ["target.x", "target.y", "target.z"], &m.target);
    point(&mut f, ["contact.x", "contact.y", "contact.z"], &m.contact);
    f.extend([
        ("contact_found", num(u8::from(m.contact_found))),
        ("region", num(m.region)),
        ("region_name", Value::Text(m.region_name.clone())),
        ("force_n", num(m.force_n)),
        ("candidate_area", num(m.candidate_area)),
        ("phase", Value::Text(m.phase.clone())),
    ]);
    f
}

pub fn feedback(m: &LocateHoleFeedback) -> Fields {
    let mut f = vec![("touch", num(m.touch)), ("phase", Value::Text(m.phase.clone()))];
    point(&mut f, ["contact.x", "contact.y", "contact.z"], &m.contact);
    f.extend([("region", num(m.region)), ("candidate_area", num(m.candidate_area))]);
    point(&mut f, ["estimate.x", "estimate.y", "estimate.z"], &m.estimate);
    f.extend([
        ("path_length", num(m.path_length)),
        ("yaw_hypotheses", num(m.yaw_hypotheses)),
        ("sensor_pauses", num(m.sensor_pauses)),
    ]);
    f
}

/// `with_pose`: compare `hole_pose` too (bags recorded before it existed lack it).
pub fn result(m: &LocateHoleResult, with_pose: bool) -> Fields {
    let mut f = vec![("outcome", num(m.outcome)), ("touches", num(m.touches))];
    point(&mut f, ["hole_position.x", "hole_position.y", "hole_position.z"], &m.hole_position);
    f.extend([("elapsed_s", num(m.elapsed_s)), ("message", Value::Text(m.message.clone()))]);
    // 0 in bags recorded before they were added, as a replay without a yaw to search gives.
    f.extend([("map_yaw", num(m.map_yaw)), ("map_yaw_spread", num(m.map_yaw_spread))]);
    if with_pose {
        f.push(("hole_pose.frame_id", Value::Text(m.hole_pose.header.frame_id.clone())));
        pose(&mut f, &m.hole_pose.pose);
    }
    f
}

pub fn tf(m: &TfMessage) -> Fields {
    let mut f = vec![("transforms", num(m.transforms.len() as f64))];
    for t in &m.transforms {
        f.push(("parent", Value::Text(t.header.frame_id.clone())));
        f.push(("child", Value::Text(t.child_frame_id.clone())));
        let (v, q) = (&t.transform.translation, &t.transform.rotation);
        f.extend([("translation.x", num(v.x)), ("translation.y", num(v.y)), ("translation.z", num(v.z))]);
        f.extend([
            ("rotation.x", num(q.x)),
            ("rotation.y", num(q.y)),
            ("rotation.z", num(q.z)),
            ("rotation.w", num(q.w)),
        ]);
    }
    f
}

/// The markers by count, then by the bytes of the whole array with its stamps zeroed.
pub fn markers(m: &MarkerArray) -> Fields {
    let mut unstamped = m.clone();
    for marker in &mut unstamped.markers {
        marker.header.stamp = Time::new(0, 0);
    }
    let touches = m.markers.iter().filter(|k| k.ns == "touches").count();
    let bytes = to_cdr(&unstamped).unwrap_or_default();
    vec![
        ("markers", num(m.markers.len() as f64)),
        ("touches", num(touches as f64)),
        ("data", Value::Text(format!("{:016x}", fnv(bytes.iter().copied())))),
    ]
}

pub fn grid(m: &OccupancyGrid) -> Fields {
    let mut f =
        vec![("width", num(m.info.width)), ("height", num(m.info.height)), ("resolution", num(m.info.resolution))];
    point(&mut f, ["origin.x", "origin.y", "origin.z"], &m.info.origin.position);
    let occupied = m.data.iter().filter(|&&v| v > 0).count() as f64;
    f.push(("occupied_cells", num(occupied)));
    f.push(("data", Value::Text(format!("{:016x}", fnv(m.data.iter().map(|&b| b as u8))))));
    f
}

/// FNV-1a of the bytes: equal data have equal text, and a mismatch prints short.
fn fnv(data: impl Iterator<Item = u8>) -> u64 {
    data.fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3))
}

/// The first field that differs: `(field, expected, got)`.
pub fn diff(expected: &Fields, got: &Fields) -> Option<(String, String, String)> {
    for ((name, e), (_, g)) in expected.iter().zip(got) {
        let same = match (e, g) {
            // NaN = NaN here: an unknown base height is NaN in both.
            (Value::Num(a), Value::Num(b)) => (a - b).abs() <= TOLERANCE || (a.is_nan() && b.is_nan()) || a == b,
            (a, b) => a == b,
        };
        if !same {
            return Some((name.to_string(), show(e), show(g)));
        }
    }
    (expected.len() != got.len()).then(|| ("fields".into(), expected.len().to_string(), got.len().to_string()))
}

fn show(v: &Value) -> String {
    match v {
        Value::Num(x) => format!("{x:?}"),
        Value::Text(s) => format!("{s:?}"),
    }
}
