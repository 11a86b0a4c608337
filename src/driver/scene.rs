//! The search as the ROS world sees it (pure): the located frames on `/tf_static` and the
//! live picture on `~/markers`.
//!
//! Frames: the object's map frame (origin at cell (0, 0)'s corner on the base plane, axes
//! R₀) where the registration believes the object is, from the first touch that gives an
//! estimate; and, once the goal succeeds, the hole frame (the located hole point with R₀).
//! Both are children of the robot base frame. Like tf2's static broadcaster, each message
//! holds every frame the goal has placed, so the last one is the whole state for a late
//! subscriber.
//!
//! Markers: every array is the whole picture, starting with a DELETEALL so that a viewer
//! joining late (the topic is latched) or a previous goal's leftovers never mix in:
//! - `faces`: the map's faces as a cube list of tiles at their heights, coloured by height,
//!   placed at the believed pose of the object (at most [`FACE_TILES`] per side);
//! - `goal`: the goal region's tiles, green, just above its face, placed the same way;
//! - `estimate`: the believed goal point p_e;
//! - `touches`: one sphere per touch at its contact (id = touch index), in its face's colour,
//!   grey when the probe found no contact.

use crate::map::{Map, RegionId};
use crate::msgs::{
    ColorRGBA, Header, Marker, MarkerArray, Point, Pose, Quaternion, TfMessage, Time, Transform, TransformStamped,
    Vector3 as RosVector3,
};
use crate::registration::Search;
use nalgebra::{Point3, Rotation3, UnitQuaternion};
use std::collections::BTreeSet;

/// Tiles per side of the `faces` marker, at most: 64² cubes (about 160 kB per array).
pub const FACE_TILES: usize = 64;
/// Tiles per side of the `goal` marker, at most.
pub const GOAL_TILES: usize = 32;
/// Thickness of a face tile (m): its top is the face.
const TILE_THICKNESS_M: f64 = 0.0005;
/// Diameter of a touch sphere (m).
const TOUCH_DIAMETER_M: f64 = 0.0015;
/// Diameter of the estimate sphere (m).
const ESTIMATE_DIAMETER_M: f64 = 0.002;

/// The names the frames are broadcast under.
#[derive(Debug, Clone, Copy)]
pub struct FrameNames<'a> {
    /// The parent: the robot base frame.
    pub base: &'a str,
    /// The object's map frame.
    pub object: &'a str,
    /// The located hole.
    pub hole: &'a str,
}

/// What a touch leaves on the picture.
#[derive(Debug, Clone, PartialEq)]
pub struct TouchMark {
    pub index: u32,
    /// Where the probe went down: the sphere's place when it found no contact.
    pub target: Point3<f64>,
    pub contact: Option<Point3<f64>>,
    pub region: Option<RegionId>,
}

/// The map frame's pose in the robot frame: its origin and R₀.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub origin: Point3<f64>,
    pub rotation: Rotation3<f64>,
}

impl Placement {
    /// The registration's belief now, `None` before it has one.
    pub fn believed(search: &Search) -> Option<Placement> {
        Some(Placement { origin: search.map_origin()?, rotation: search.map_rotation() })
    }

    fn pose(&self) -> Pose {
        Pose { position: self.origin.into(), orientation: quaternion(&self.rotation) }
    }
}

fn quaternion(r: &Rotation3<f64>) -> Quaternion {
    UnitQuaternion::from_rotation_matrix(r).into()
}

/// `/tf_static`: the object frame at `object`, and the hole frame at `hole` when given.
pub fn tf_msg(names: FrameNames<'_>, stamp: Time, object: &Placement, hole: Option<Point3<f64>>) -> TfMessage {
    let rotation = quaternion(&object.rotation);
    let frame = |child: &str, at: Point3<f64>| TransformStamped {
        header: Header::new(stamp, names.base),
        child_frame_id: child.to_string(),
        transform: Transform { translation: RosVector3 { x: at.x, y: at.y, z: at.z }, rotation },
    };
    let mut transforms = vec![frame(names.object, object.origin)];
    transforms.extend(hole.map(|h| frame(names.hole, h)));
    TfMessage { transforms }
}

/// The hole as a pose in the robot frame: the point with the map's orientation.
pub fn hole_pose(
    base_frame: &str,
    stamp: Time,
    hole: Point3<f64>,
    rotation: &Rotation3<f64>,
) -> crate::msgs::PoseStamped {
    crate::msgs::PoseStamped {
        header: Header::new(stamp, base_frame),
        pose: Pose { position: hole.into(), orientation: quaternion(rotation) },
    }
}

fn delete_all(stamp: Time, frame: &str) -> Marker {
    Marker { header: Header::new(stamp, frame), action: Marker::DELETEALL, ..Marker::default() }
}

/// The array sent when a goal starts: everything cleared.
pub fn cleared(stamp: Time, base_frame: &str) -> MarkerArray {
    MarkerArray { markers: vec![delete_all(stamp, base_frame)] }
}

/// A colour for a height between the map's lowest and highest face: dark blue to yellow.
fn height_colour(map: &Map, height_m: f64) -> ColorRGBA {
    let (lo, hi) = (map.bottom_height_m(), map.top_height_m());
    let t = if hi > lo { ((height_m - lo) / (hi - lo)).clamp(0.0, 1.0) } else { 0.5 } as f32;
    ColorRGBA { r: 0.15 + 0.8 * t, g: 0.2 + 0.7 * t, b: 0.55 - 0.45 * t, a: 1.0 }
}

const GOAL_COLOUR: ColorRGBA = ColorRGBA { r: 0.1, g: 0.85, b: 0.2, a: 0.9 };
const ESTIMATE_COLOUR: ColorRGBA = ColorRGBA { r: 0.9, g: 0.1, b: 0.8, a: 1.0 };
const NO_CONTACT_COLOUR: ColorRGBA = ColorRGBA { r: 0.5, g: 0.5, b: 0.5, a: 0.6 };

/// Tile edge (cells) so that `extent` cells make at most `tiles` tiles.
fn tile_cells(extent: usize, tiles: usize) -> usize {
    extent.div_ceil(tiles).max(1)
}

fn marker(stamp: Time, frame: &str, ns: &str, id: i32, kind: i32, pose: Pose, scale: [f64; 3]) -> Marker {
    Marker {
        header: Header::new(stamp, frame),
        ns: ns.into(),
        id,
        kind,
        action: Marker::ADD,
        pose,
        scale: RosVector3 { x: scale[0], y: scale[1], z: scale[2] },
        color: ColorRGBA { r: 1.0, g: 1.0, b: 1.0, a: 1.0 },
        ..Marker::default()
    }
}

/// The faces of the map as tiles, in the map frame: the face of each tile's centre cell.
fn faces(map: &Map, stamp: Time, frame: &str, at: &Placement) -> Marker {
    let k = tile_cells(map.width.max(map.height), FACE_TILES);
    let r = map.resolution_m;
    let side = k as f64 * r;
    let mut m = marker(stamp, frame, "faces", 0, Marker::CUBE_LIST, at.pose(), [side, side, TILE_THICKNESS_M]);
    for ty in (0..map.height).step_by(k) {
        for tx in (0..map.width).step_by(k) {
            let centre = ((tx + k / 2).min(map.width - 1) as i32, (ty + k / 2).min(map.height - 1) as i32);
            let height = map.regions[map.region_at(centre)].height_m;
            let c = map.cell_center(centre);
            m.points.push(Point { x: c.x, y: c.y, z: height - TILE_THICKNESS_M / 2.0 });
            m.colors.push(height_colour(map, height));
        }
    }
    m
}

/// The goal region's tiles, just above its face.
fn goal(map: &Map, stamp: Time, frame: &str, at: &Placement) -> Marker {
    let region = map.goal_region();
    let (mut lo, mut hi) = ((i32::MAX, i32::MAX), (i32::MIN, i32::MIN));
    for (x, y) in region.cells.iter() {
        lo = (lo.0.min(x), lo.1.min(y));
        hi = (hi.0.max(x), hi.1.max(y));
    }
    let extent = if hi.0 >= lo.0 { (hi.0 - lo.0).max(hi.1 - lo.1) as usize + 1 } else { 1 };
    let k = tile_cells(extent, GOAL_TILES) as i32;
    let r = map.resolution_m;
    let side = k as f64 * r;
    let mut m = marker(stamp, frame, "goal", 0, Marker::CUBE_LIST, at.pose(), [side, side, TILE_THICKNESS_M / 2.0]);
    m.color = GOAL_COLOUR;
    let tiles: BTreeSet<(i32, i32)> = region.cells.iter().map(|(x, y)| ((y - lo.1) / k, (x - lo.0) / k)).collect();
    let z = region.height_m + TILE_THICKNESS_M / 4.0;
    for (ty, tx) in tiles {
        let x = (lo.0 + tx * k) as f64 * r + side / 2.0;
        let y = (lo.1 + ty * k) as f64 * r + side / 2.0;
        m.points.push(Point { x, y, z });
        m.colors.push(GOAL_COLOUR);
    }
    m
}

fn sphere(stamp: Time, frame: &str, ns: &str, id: i32, at: Point3<f64>, diameter: f64, colour: ColorRGBA) -> Marker {
    let pose = Pose { position: at.into(), orientation: Quaternion::default() };
    let mut m = marker(stamp, frame, ns, id, Marker::SPHERE, pose, [diameter; 3]);
    m.color = colour;
    m
}

/// The whole picture of the search now.
pub fn markers_msg(search: &Search, touches: &[TouchMark], stamp: Time, base_frame: &str) -> MarkerArray {
    let map = search.map();
    let mut markers = vec![delete_all(stamp, base_frame)];
    if let Some(at) = Placement::believed(search) {
        markers.push(faces(map, stamp, base_frame, &at));
        markers.push(goal(map, stamp, base_frame, &at));
    }
    if let Some(e) = search.estimate() {
        markers.push(sphere(stamp, base_frame, "estimate", 0, e, ESTIMATE_DIAMETER_M, ESTIMATE_COLOUR));
    }
    for t in touches {
        let colour = match (t.contact, t.region) {
            (Some(_), Some(id)) => map.regions.get(id).map_or(NO_CONTACT_COLOUR, |r| height_colour(map, r.height_m)),
            _ => NO_CONTACT_COLOUR,
        };
        let at = t.contact.unwrap_or(t.target);
        markers.push(sphere(stamp, base_frame, "touches", t.index as i32, at, TOUCH_DIAMETER_M, colour));
    }
    MarkerArray { markers }
}
