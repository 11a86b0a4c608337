//! What several test files share (cargo builds `tests/common/` into each that says
//! `mod common;`, and not as a test of its own). Not every such file uses every helper.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The source tree.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A bundled map's file.
pub fn map_path(name: &str) -> PathBuf {
    root().join("maps").join(format!("{name}.yaml"))
}

/// The node's default parameters, the maps read from the source tree.
pub fn params() -> touch_locator::params::NodeParams {
    touch_locator::params::NodeParams {
        maps_dir: root().join("maps").display().to_string(),
        ..touch_locator::params::NodeParams::default()
    }
}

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

/// A 16-bit greyscale PNG of `w` × `h` pixels (`grey` row by row), as a map's height image.
pub fn png16(w: u32, h: u32, grey: &[u16]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Sixteen);
    let mut wr = enc.write_header().expect("header");
    let bytes: Vec<u8> = grey.iter().flat_map(|g| g.to_be_bytes()).collect();
    wr.write_image_data(&bytes).expect("data");
    wr.finish().expect("end");
    out
}

/// `png` with its header's size replaced (and the header's CRC made right again), the rest
/// of the file as it was: an image that claims to be larger than its data.
pub fn with_claimed_size(png: &[u8], w: u32, h: u32, bit_depth: u8) -> Vec<u8> {
    let mut b = png.to_vec();
    // Signature (8), IHDR length (4), "IHDR" (4), width, height, depth, ...; CRC over type+data.
    b[16..20].copy_from_slice(&w.to_be_bytes());
    b[20..24].copy_from_slice(&h.to_be_bytes());
    b[24] = bit_depth;
    let crc = crc32fast::hash(&b[12..29]);
    b[29..33].copy_from_slice(&crc.to_be_bytes());
    b
}
