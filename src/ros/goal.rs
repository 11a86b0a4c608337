//! Between the action's messages and the core: goal validation, result and feedback.

use super::msgs::{
    Header, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, MapMetaData, OccupancyGrid, Point, Pose, Quaternion,
    Time, Touch,
};
use super::params::NodeParams;
use crate::map::{Cell, Map};
use crate::registration::{Progress, Search, Setup, StrategyKind};
use crate::session::{GoalResult, GoalSpec, TouchRecord};
use crate::touch::{TouchParams, Workspace};
use nalgebra::{Point3, Rotation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

/// Maps loaded so far, by resolved path (a map is parsed once per node).
#[derive(Default)]
pub struct MapCache {
    maps: HashMap<PathBuf, Arc<Map>>,
}

impl MapCache {
    /// The goal's `map`: a bundled name (file stem in `maps_dir`) or a path.
    pub fn get(&mut self, name: &str, maps_dir: &str) -> Result<Arc<Map>, String> {
        if name.trim().is_empty() {
            return Err("goal field `map` is empty: give a bundled map name or a path to a map YAML".into());
        }
        let path = Map::resolve(name, std::path::Path::new(maps_dir));
        if let Some(m) = self.maps.get(&path) {
            return Ok(m.clone());
        }
        let map = Arc::new(Map::load(&path).map_err(|e| format!("goal field `map`: {e}"))?);
        self.maps.insert(path, map.clone());
        Ok(map)
    }
}

/// The touch tuning the parameters set.
pub fn touch_params(p: &NodeParams) -> TouchParams {
    TouchParams {
        force_threshold_n: p.force_threshold_n,
        max_force_n: p.max_force_n,
        approach_speed_mps: p.approach_speed_mps,
        travel_speed_mps: p.travel_speed_mps,
        normal_stiffness_n_per_m: p.normal_stiffness_npm,
        lateral_stiffness_n_per_m: p.lateral_stiffness_npm,
        wrench_timeout_s: p.wrench_timeout_s,
        workspace: Workspace { min: Point3::from(p.workspace_min_m), max: Point3::from(p.workspace_max_m) },
        force_sign: p.force_sign,
        ..TouchParams::default()
    }
}

/// Validates a goal against the parameters in force; the error text goes to the client
/// with INVALID_GOAL.
pub fn goal_spec(goal: &LocateHoleGoal, p: &NodeParams, maps: &mut MapCache, seed: u64) -> Result<GoalSpec, String> {
    goal_spec_for(goal, p, maps.get(&goal.map, &p.maps_dir)?, seed)
}

/// [`goal_spec`] with the goal's map already loaded (a bag replay has it from the bag).
pub fn goal_spec_for(goal: &LocateHoleGoal, p: &NodeParams, map: Arc<Map>, seed: u64) -> Result<GoalSpec, String> {
    let q = goal.map_orientation;
    let orientation = goal.map_orientation.to_unit().map_err(|e| format!("goal field `map_orientation` {q:?}: {e}"))?;
    let base_from_map: Rotation3<f64> = orientation.to_rotation_matrix();
    let guess: Point3<f64> = goal.initial_guess.into();
    if !guess.coords.iter().all(|v| v.is_finite()) {
        return Err(format!("goal field `initial_guess` {:?} is not finite", goal.initial_guess));
    }
    let ws = Workspace { min: Point3::from(p.workspace_min_m), max: Point3::from(p.workspace_max_m) };
    if !ws.contains(&guess) {
        return Err(format!(
            "goal field `initial_guess` ({:.3}, {:.3}, {:.3}) is outside the workspace {:?}..{:?}",
            guess.x, guess.y, guess.z, p.workspace_min_m, p.workspace_max_m
        ));
    }
    if goal.base_height_known && !goal.base_height.is_finite() {
        return Err(format!("goal field `base_height` {} is not finite", goal.base_height));
    }
    let mut search = p.search_params();
    if !goal.strategy.is_empty() {
        search.strategy = goal.strategy.parse::<StrategyKind>().map_err(|e| format!("goal field `strategy`: {e}"))?;
    }
    if goal.max_touches > 0 {
        search.max_touches = goal.max_touches;
    }
    search.validate().map_err(|e| e.to_string())?;
    let normal = base_from_map * Vector3::z();
    if goal.base_height_known {
        let top = goal.base_height + map.top_height_m();
        if normal.dot(&guess.coords) < top {
            return Err(format!(
                "goal field `initial_guess` lies {:.4} m below the top face of `{}` (base height {} + {} m): raise it along the normal",
                top - normal.dot(&guess.coords),
                map.name,
                goal.base_height,
                map.top_height_m()
            ));
        }
    }
    // The probe points along −n: the TCP frame is the map frame turned half a turn about x.
    let tcp = UnitQuaternion::from_rotation_matrix(&base_from_map)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    Ok(GoalSpec {
        map,
        setup: Setup {
            base_from_map,
            initial_guess: guess,
            base_height_m: goal.base_height_known.then_some(goal.base_height),
        },
        search,
        touch: touch_params(p),
        orientation: tcp,
        clearance_m: p.clearance_m,
        seed,
    })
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
    }
}

pub fn feedback_msg(p: &Progress) -> LocateHoleFeedback {
    LocateHoleFeedback {
        touch: p.touches,
        phase: p.phase.as_str().to_string(),
        contact: point(p.last_contact),
        region: p.last_region.map_or(-1, |r| r as i32),
        candidate_area: p.candidate_area_m2,
        estimate: point(p.estimate),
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

/// Frame of `~/search_region`: the map frame (x, y in the map plane, origin at its corner).
pub const SEARCH_REGION_FRAME: &str = "touch_locator_map";

/// The candidate region as an occupancy grid in the map frame: in the deterministic modes the
/// cells where the first touch may have landed (100), in `probabilistic` the belief over the
/// probe's current cell (0..100, relative to its maximum). Empty before the first touch.
pub fn search_region_msg(search: &Search, stamp: Time) -> OccupancyGrid {
    let map = search.map();
    let r = map.resolution_m;
    let (origin, w, h, data): (Cell, usize, usize, Vec<i8>) = match (search.belief(), search.candidates()) {
        (Some(b), _) => {
            let ((x0, y0), w, h) = b.window();
            let cells: Vec<f32> = (0..h * w).map(|i| b.prob((x0 + (i % w) as i32, y0 + (i / w) as i32))).collect();
            let max = cells.iter().cloned().fold(0.0f32, f32::max);
            let scale = if max > 0.0 { 100.0 / max } else { 0.0 };
            ((x0, y0), w, h, cells.iter().map(|&v| (v * scale).round() as i8).collect())
        }
        (None, Some(hyps)) => {
            let (w, h) = (map.width, map.height);
            let inside = |i: usize| hyps.list.iter().any(|hy| hy.cells.contains(((i % w) as i32, (i / w) as i32)));
            ((0, 0), w, h, (0..w * h).map(|i| if inside(i) { 100 } else { 0 }).collect())
        }
        (None, None) => ((0, 0), 0, 0, Vec::new()),
    };
    let origin = Pose {
        position: Point { x: origin.0 as f64 * r, y: origin.1 as f64 * r, z: 0.0 },
        orientation: Quaternion::default(),
    };
    OccupancyGrid {
        header: Header::new(stamp, SEARCH_REGION_FRAME),
        info: MapMetaData { map_load_time: stamp, resolution: r as f32, width: w as u32, height: h as u32, origin },
        data,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn goal() -> LocateHoleGoal {
        LocateHoleGoal {
            map: "audio_socket".into(),
            initial_guess: Point { x: 0.45, y: 0.0, z: 0.1 },
            map_orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 },
            base_height_known: true,
            base_height: 0.05,
            strategy: String::new(),
            max_touches: 0,
        }
    }

    fn params() -> NodeParams {
        NodeParams { maps_dir: concat!(env!("CARGO_MANIFEST_DIR"), "/maps").into(), ..NodeParams::default() }
    }

    #[test]
    fn a_good_goal_becomes_a_spec_with_the_parameters_in_force() {
        let spec = goal_spec(&goal(), &params(), &mut MapCache::default(), 1).unwrap();
        assert_eq!(spec.search.strategy, StrategyKind::Informed);
        assert_eq!(spec.setup.base_height_m, Some(0.05));
        // Identity orientation: the probe points down.
        let down = spec.orientation * Vector3::z();
        assert!((down + Vector3::z()).norm() < 1e-12);
    }

    #[test]
    fn invalid_goals_are_refused_with_the_field_named() {
        let p = params();
        let mut maps = MapCache::default();
        let mut check = |g: LocateHoleGoal, field: &str| {
            let e = goal_spec(&g, &p, &mut maps, 1).err().unwrap_or_default();
            assert!(e.contains(field), "expected `{field}` in: {e}");
        };
        check(LocateHoleGoal { map: "no_such_map".into(), ..goal() }, "no_such_map");
        check(LocateHoleGoal { map: String::new(), ..goal() }, "`map`");
        check(
            LocateHoleGoal { map_orientation: Quaternion { x: 1.0, y: 1.0, z: 0.0, w: 0.0 }, ..goal() },
            "map_orientation",
        );
        check(
            LocateHoleGoal { map_orientation: Quaternion { x: f64::NAN, y: 0.0, z: 0.0, w: 1.0 }, ..goal() },
            "map_orientation",
        );
        check(LocateHoleGoal { initial_guess: Point { x: 3.0, y: 0.0, z: 0.1 }, ..goal() }, "workspace");
        check(LocateHoleGoal { initial_guess: Point { x: f64::NAN, y: 0.0, z: 0.1 }, ..goal() }, "initial_guess");
        check(LocateHoleGoal { strategy: "psychic".into(), ..goal() }, "strategy");
        check(LocateHoleGoal { base_height: 0.095, ..goal() }, "below the top face");
        check(LocateHoleGoal { base_height: f64::INFINITY, ..goal() }, "base_height");
    }
}
