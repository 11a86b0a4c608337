//! The driver's outputs as the messages the node sends: result, feedback, touch, search
//! region, setpoint (pure; replay builds the same).

use crate::map::Cell;
use crate::msgs::{
    Header, ImpedanceSetpoint, LocateHoleFeedback, LocateHoleResult, MapMetaData, OccupancyGrid, Point, Pose,
    PoseStamped, Quaternion, Time, Touch,
};
use crate::registration::{Progress, Search};
use crate::session::{GoalOutcome, GoalResult, TouchRecord};
use crate::touch::Setpoint;
use nalgebra::Point3;

/// Frame of the setpoints: the FR3's base.
pub use crate::params::BASE_FRAME;

/// The equilibrium pose and impedance setpoint messages of a setpoint.
pub fn setpoint_msgs(sp: &Setpoint, stamp: Time) -> (PoseStamped, ImpedanceSetpoint) {
    let header = Header::new(stamp, BASE_FRAME);
    let pose = Pose { position: sp.position.into(), orientation: sp.orientation.into() };
    let setpoint =
        ImpedanceSetpoint { header: header.clone(), pose, stiffness: sp.stiffness, damping_ratio: sp.damping_ratio };
    (PoseStamped { header, pose }, setpoint)
}

/// The result of a goal that ended before its first touch.
pub fn refusal(outcome: GoalOutcome, message: String) -> GoalResult {
    GoalResult {
        outcome,
        message,
        hole_position: None,
        hole_centre: None,
        touches: 0,
        elapsed_s: 0.0,
        base_height_m: None,
        map_yaw_rad: 0.0,
        map_yaw_spread_rad: 0.0,
    }
}

fn point(p: Option<Point3<f64>>) -> Point {
    p.map_or_else(Point::default, Point::from)
}

pub fn result_msg(r: &GoalResult) -> LocateHoleResult {
    LocateHoleResult {
        outcome: r.outcome.code(),
        message: r.message.clone(),
        hole_position: point(r.hole_position),
        touches: r.touches,
        elapsed_s: r.elapsed_s,
        base_height: r.base_height_m.unwrap_or(f64::NAN),
        hole_pose: PoseStamped::default(),
        map_yaw: r.map_yaw_rad,
        map_yaw_spread: r.map_yaw_spread_rad,
    }
}

pub fn feedback_msg(p: &Progress, sensor_pauses: u32) -> LocateHoleFeedback {
    LocateHoleFeedback {
        touch: p.touches,
        phase: p.phase.as_str().to_string(),
        contact: point(p.last_contact),
        region: p.last_region.map_or(-1, |r| r as i32),
        candidate_area: p.candidate_area_m2,
        estimate: point(p.estimate),
        yaw_hypotheses: p.yaw_hypotheses,
        sensor_pauses,
        ..LocateHoleFeedback::default()
    }
}

pub fn touch_msg(t: &TouchRecord, stamp: Time, frame_id: &str) -> Touch {
    Touch {
        header: Header::new(stamp, frame_id),
        index: t.index,
        target: t.target.into(),
        contact: point(t.contact),
        contact_found: t.contact.is_some(),
        region: t.region.map_or(-1, |r| r as i32),
        region_name: t.region_name.clone(),
        force_n: t.force_n,
        candidate_area: t.candidate_area_m2,
        phase: t.phase.as_str().to_string(),
    }
}

/// The candidate region as an occupancy grid in the map frame: in the deterministic modes the
/// cells where the first touch may have landed (100), in `probabilistic` (and in `combined`
/// once its belief decides alone) the belief over the probe's cell (0..100, relative to its
/// maximum), on the belief's own grid (its
/// cells may be blocks of map cells on a fine map). Empty before the first touch.
/// `map_frame`: the object frame the node broadcasts on `/tf_static` (x, y in the map plane,
/// origin at its corner), where RViz places the grid.
pub fn search_region_msg(search: &Search, stamp: Time, map_frame: &str) -> OccupancyGrid {
    let map = search.map();
    let mut r = map.resolution_m;
    let (origin, w, h, data): (Cell, usize, usize, Vec<i8>) = match (search.belief(), search.candidates()) {
        (Some(b), _) => {
            let (origin, cell, w, h, cells) = b.grid();
            r *= cell as f64;
            let max = cells.iter().cloned().fold(0.0f32, f32::max);
            let scale = if max > 0.0 { 100.0 / max } else { 0.0 };
            (origin, w, h, cells.iter().map(|&v| (v * scale).round() as i8).collect())
        }
        (None, Some(hyps)) => {
            let (w, h) = (map.width, map.height);
            let inside = |i: usize| hyps.list.iter().any(|hy| hy.cells.contains(((i % w) as i32, (i / w) as i32)));
            ((0, 0), w, h, (0..w * h).map(|i| if inside(i) { 100 } else { 0 }).collect())
        }
        (None, None) => ((0, 0), 0, 0, Vec::new()),
    };
    let origin = Pose {
        position: Point { x: origin.0 as f64 * map.resolution_m, y: origin.1 as f64 * map.resolution_m, z: 0.0 },
        orientation: Quaternion::default(),
    };
    OccupancyGrid {
        header: Header::new(stamp, map_frame),
        info: MapMetaData { map_load_time: stamp, resolution: r as f32, width: w as u32, height: h as u32, origin },
        data,
    }
}
