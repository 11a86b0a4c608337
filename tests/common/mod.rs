//! What several test files share (cargo builds `tests/common/` into each that says
//! `mod common;`, and not as a test of its own).

use std::path::PathBuf;

/// What [`recording_pair`] gives: the pair, the sim's goal, its base height, the map and
/// the parameters.
pub type RecordingPair = (
    touch_locator::sim::pair::Pair,
    touch_locator::msgs::LocateHoleGoal,
    f64,
    touch_locator::map::Map,
    touch_locator::params::NodeParams,
);

/// A pair on audio_socket (sim seed `seed`) whose driver records into `dir`, with the
/// default parameters as `edit` changes them.
pub fn recording_pair(
    seed: u64,
    dir: &std::path::Path,
    edit: impl FnOnce(&mut touch_locator::params::NodeParams),
) -> RecordingPair {
    use touch_locator::sim::node::{sim_goal, SimOptions};
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let map_path = root.join("maps/audio_socket.yaml");
    let map = touch_locator::map::Map::load(&map_path).unwrap();
    let mut params = touch_locator::params::NodeParams {
        maps_dir: root.join("maps").display().to_string(),
        record_dir: dir.display().to_string(),
        ..touch_locator::params::NodeParams::default()
    };
    edit(&mut params);
    let sim = SimOptions { seed, ..SimOptions::for_map(&map_path).unwrap() };
    let pair = touch_locator::sim::pair::Pair::new(&sim, params.clone()).unwrap();
    let (goal, z0) = sim_goal(&map, "audio_socket", true).unwrap();
    (pair, goal, z0, map, params)
}
