//! `touch_locator plot FILE.mcap`: a recorded search as pictures, from the bag alone.
//!
//! Per recorded touch: the candidate region S_s(k) is the recorded `~/search_region` grid
//! (deterministic modes: the first-touch cells, shifted here by the touch's offset; the
//! probabilistic belief as recorded), and the touches are placed on the map where the
//! search ended believing them: the first touch at the goal cell minus the last touch's
//! offset when the search succeeded (the last touch was in the goal), else at the map centre.
//! A bag from a real robot knows no more than that.

use super::steps::{render_step, Step, StepPanel};
use crate::bag::read::Bag;
use crate::bag::Role;
use crate::map::{Cell, CellSet, Map};
use crate::msgs::{from_cdr, LocateHoleGoal, LocateHoleResult, OccupancyGrid, Point, PoseStamped, Touch};
use crate::registration::paper_point;
use anyhow::{anyhow, Context, Result};
use nalgebra::{Point3, Rotation3};
use std::path::{Path, PathBuf};

/// Renders every touch of `bag` into `dir`; returns the files written.
pub fn plot_bag(bag: &Bag, dir: &Path) -> Result<Vec<PathBuf>> {
    let m =
        bag.metadata("touch_locator").ok_or_else(|| anyhow!("no `touch_locator` metadata: not a touch_locator bag"))?;
    let field = |k: &str| m.get(k).map(String::as_str).ok_or_else(|| anyhow!("metadata `touch_locator` lacks `{k}`"));
    let map = Map::from_sources(&crate::bag::recorded_map(bag)?)?;
    let goal: LocateHoleGoal = serde_json::from_str(field("goal")?).context("recorded goal")?;
    let r0: Rotation3<f64> = goal.map_orientation.to_unit()?.to_rotation_matrix();
    let guess: Point3<f64> = goal.initial_guess.into();
    let roles = bag.roles()?;
    let (mut touches, mut grids, mut result) = (Vec::new(), Vec::new(), None);
    // The equilibrium's path (when, where): a sliding search's way over the map.
    let mut equilibria = Vec::new();
    for msg in &bag.messages {
        match roles.get(&msg.channel_id) {
            Some(Role::Touches) => touches.push((msg.log_ns, from_cdr::<Touch>(&msg.data)?)),
            Some(Role::EquilibriumPose) if goal_slides(&goal) => {
                equilibria.push((msg.log_ns, from_cdr::<PoseStamped>(&msg.data)?.pose.position))
            }
            Some(Role::SearchRegion) => grids.push(from_cdr::<OccupancyGrid>(&msg.data)?),
            Some(Role::Result) => result = Some(LocateHoleResult::from_cdr_any(&msg.data)?),
            _ => {}
        }
    }
    // Offset of a touch target from the first touch, map cells, as the robot believes it.
    let offset = |p: &Point| -> Cell {
        let v = r0.inverse() * (Point3::from(*p) - guess) / map.resolution_m;
        (v.x.round() as i32, v.y.round() as i32)
    };
    let succeeded = result.as_ref().is_some_and(|r| r.outcome == LocateHoleResult::SUCCEEDED);
    // A slide's record is where the probe was measured; a touch's, where it was sent.
    let at = |t: &Touch| if t.phase == "spiral" { t.contact } else { t.target };
    let p0 = match touches.last() {
        Some((_, t)) if succeeded => {
            let d = offset(&at(t));
            (map.goal_cell.0 - d.0, map.goal_cell.1 - d.1)
        }
        _ => ((map.width / 2) as i32, (map.height / 2) as i32),
    };
    let strategy = if goal.strategy.is_empty() { "default strategy".to_string() } else { goal.strategy.clone() };
    let title = format!("{} {strategy} (bag; contacts where the robot believed them)", map.name);
    let mut contacts = Vec::new();
    let mut files = Vec::new();
    let mut path = Vec::new();
    let mut eq = equilibria.iter().peekable();
    for ((when, t), grid) in touches.iter().zip(&grids) {
        while let Some((_, p)) = eq.next_if(|(ns, _)| ns <= when) {
            let d = offset(p);
            if path.last() != Some(&(p0.0 + d.0, p0.1 + d.1)) {
                path.push((p0.0 + d.0, p0.1 + d.1));
            }
        }
        let d = offset(&at(t));
        contacts.push((p0.0 + d.0, p0.1 + d.1));
        let (panel, pe) = panel(&map, grid, d);
        let candidate_cells = (t.candidate_area / map.cell_area_m2()).round() as usize;
        let record = goal_slides(&goal).then_some(files.len() + 1);
        let step =
            Step { k: t.index, contacts: contacts.clone(), panel, pe, candidate_cells, path: path.clone(), record };
        files.push(render_step(&map, &step, &title, dir)?);
    }
    Ok(files)
}

fn goal_slides(goal: &LocateHoleGoal) -> bool {
    matches!(goal.strategy.as_str(), "spiral" | "combined")
}

/// The right-hand panel from a recorded grid: first-touch cells shifted to the probe's
/// offset `d`, or the belief over the probe's current cell, placed as recorded.
fn panel(map: &Map, grid: &OccupancyGrid, d: Cell) -> (StepPanel, Option<Cell>) {
    let (w, h) = (grid.info.width as usize, grid.info.height as usize);
    let origin = (
        (grid.info.origin.position.x / map.resolution_m).round() as i32,
        (grid.info.origin.position.y / map.resolution_m).round() as i32,
    );
    let binary = grid.data.iter().all(|&v| v == 0 || v == 100);
    if w == map.width && h == map.height && origin == (0, 0) && binary {
        let at = |x: i32, y: i32| {
            x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h && grid.data[y as usize * w + x as usize] > 0
        };
        let shifted = CellSet::from_fn(map.width, map.height, false, |x, y| at(x as i32 - d.0, y as i32 - d.1));
        let pe = paper_point(&shifted);
        (StepPanel::Cells(shifted), pe)
    } else if w > 0 && h > 0 {
        let p: Vec<f32> = grid.data.iter().map(|&v| f32::from(v.max(0)) / 100.0).collect();
        let best = p
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, _)| (origin.0 + (i % w) as i32, origin.1 + (i / w) as i32));
        (StepPanel::Belief { origin, w, h, p }, best)
    } else {
        (StepPanel::Empty, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_committed_bag_becomes_one_picture_per_touch() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let bytes = std::fs::read(root.join("bags/audio_socket_known.mcap")).unwrap();
        let bag = crate::bag::read::read_bag(&bytes).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let files = plot_bag(&bag, dir.path()).unwrap();
        assert_eq!(files.len(), 9, "the bag holds a 9-touch search");
        let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&files[8]).unwrap()));
        let reader = decoder.read_info().unwrap();
        assert_eq!((reader.info().width, reader.info().height), (800, 400));
    }

    /// Pixels of the path's colour in a picture.
    fn path_pixels(file: &Path) -> usize {
        let mut reader =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(file).unwrap())).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        let px = info.color_type.samples();
        buf[..info.buffer_size()].chunks(px).filter(|c| c[..3] == [200, 30, 30]).count()
    }

    #[test]
    fn a_sliding_bag_becomes_one_picture_per_record_with_the_path_slid() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for name in ["taskboard_connector_spiral", "taskboard_connector_combined"] {
            let bytes = std::fs::read(root.join(format!("bags/{name}.mcap"))).unwrap();
            let bag = crate::bag::read::read_bag(&bytes).unwrap();
            let dir = tempfile::tempdir().unwrap();
            let files = plot_bag(&bag, dir.path()).unwrap();
            let records = bag.roles().unwrap().values().filter(|r| **r == Role::Touches).count();
            assert_eq!(records, 1, "{name}: one ~/touches channel");
            let names: std::collections::BTreeSet<_> = files.iter().collect();
            assert_eq!(names.len(), files.len(), "{name}: every record has a picture of its own");
            assert!(files.len() > 1, "{name}: {files:?}");
            let (first, last) = (path_pixels(&files[0]), path_pixels(files.last().unwrap()));
            assert!(last > first && last > 100, "{name}: path pixels first {first}, last {last}");
        }
    }
}
