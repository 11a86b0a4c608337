//! Seeded fuzzing of every parser that takes untrusted input, sized for the test suite
//! (about 10^5 inputs in all, a few seconds): random and mutated inputs, from valid ones.
//! Nothing may panic, hang or allocate what a length field claims; errors are fine. The
//! bag reader's fuzzing is in tests/bags.rs (it needs the committed bags). A case that once
//! failed belongs in `regressions` below, kept for good.

mod common;

use std::path::{Path, PathBuf};
use touch_locator::msgs::{from_cdr, to_cdr, JointState, LocateHoleGoal, PoseStamped, StringMsg, WrenchStamped};
use touch_locator::rng::Rng;

/// A mutation of `seed`: bit flips, byte runs overwritten, a cut, a splice of itself.
fn mutate(rng: &mut Rng, seed: &[u8]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        if b.is_empty() {
            b.push(rng.below(256) as u8);
            continue;
        }
        let at = rng.below(b.len());
        match rng.below(5) {
            0 => b[at] ^= 1 << rng.below(8),
            1 => {
                let end = (at + 1 + rng.below(16)).min(b.len());
                for x in &mut b[at..end] {
                    *x = rng.below(256) as u8;
                }
            }
            2 => b.truncate(at),
            3 => {
                let from = rng.below(b.len());
                let piece: Vec<u8> = b[from..(from + rng.below(32)).min(b.len())].to_vec();
                b.splice(at..at, piece);
            }
            _ => b[at] = [0x00, 0xff, 0x7f, 0x80][rng.below(4)],
        }
    }
    b
}

fn random_bytes(rng: &mut Rng, max: usize) -> Vec<u8> {
    (0..rng.below(max + 1)).map(|_| rng.below(256) as u8).collect()
}

/// Every message type the node subscribes to or takes as a goal: mutated valid payloads and
/// random ones. (A sequence length field of 2^32-1 must be refused, not allocated.)
#[test]
fn cdr_decoding_of_every_subscribed_type() {
    let mut rng = Rng::new(1);
    let wrench = to_cdr(&WrenchStamped::default()).unwrap();
    let joints = to_cdr(&JointState {
        name: vec!["fr3_joint1".into(), "fr3_joint2".into()],
        position: vec![0.1, 0.2],
        velocity: vec![0.0, 0.0],
        ..Default::default()
    })
    .unwrap();
    let pose = to_cdr(&PoseStamped::default()).unwrap();
    let goal =
        to_cdr(&LocateHoleGoal { map: "audio_socket".into(), strategy: "informed".into(), ..Default::default() })
            .unwrap();
    let text = to_cdr(&StringMsg { data: "dropout@1:150".into() }).unwrap();
    let mut n = 0;
    for i in 0..40_000 {
        let (seed, which) = match i % 5 {
            0 => (&wrench, 0),
            1 => (&joints, 1),
            2 => (&pose, 2),
            3 => (&goal, 3),
            _ => (&text, 4),
        };
        let input = if i % 10 < 8 { mutate(&mut rng, seed) } else { random_bytes(&mut rng, 96) };
        match which {
            0 => drop(from_cdr::<WrenchStamped>(&input)),
            1 => drop(from_cdr::<JointState>(&input)),
            2 => drop(from_cdr::<PoseStamped>(&input)),
            3 => drop(from_cdr::<LocateHoleGoal>(&input)),
            _ => drop(from_cdr::<StringMsg>(&input)),
        }
        n += 1;
    }
    eprintln!("{n} CDR payloads decoded or refused");
}

/// `--ros-args` lists: tokens drawn from the valid vocabulary and from junk.
#[test]
fn ros_args_parsing() {
    let mut rng = Rng::new(2);
    let vocabulary = [
        "--ros-args",
        "-p",
        "--param",
        "-r",
        "--remap",
        "--params-file",
        "--log-level",
        "-e",
        "--",
        "n_d:=20",
        "sigma_d:=0.3",
        "x:=",
        ":=",
        "__ns:=/a",
        "__node:=b",
        "/a:=/b",
        "~/c:=d",
        "info",
        "bogus",
        "",
        "-",
        "--",
        "map_dirs:=[maps, /tmp]",
        "workspace_max:=[1,1,1]",
        "strategy:=paper",
        "a:=b:=c",
        "\u{0}",
        "é:=1",
    ];
    let mut n = 0;
    for _ in 0..40_000 {
        let len = rng.below(8);
        let args: Vec<String> = (0..len)
            .map(|_| {
                if rng.below(6) == 0 {
                    String::from_utf8_lossy(&random_bytes(&mut rng, 12)).into_owned()
                } else {
                    vocabulary[rng.below(vocabulary.len())].to_string()
                }
            })
            .collect();
        let _ = touch_locator::params::parse_ros_args(&args);
        n += 1;
    }
    eprintln!("{n} argument lists parsed or refused");
}

/// Params files: mutations of the bundled config, and deep or odd YAML.
#[test]
fn params_file_parsing() {
    let mut rng = Rng::new(3);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = std::fs::read(root.join("config/touch_locator.yaml")).unwrap();
    let mut n = 0;
    for _ in 0..10_000 {
        let text = String::from_utf8_lossy(&mutate(&mut rng, &config)).into_owned();
        let _ = touch_locator::params::params_from_text(&text, "fuzzed.yaml", "touch_locator");
        n += 1;
    }
    let deep = "a: ".repeat(2_000) + "1";
    let _ = touch_locator::params::params_from_text(&deep, "deep.yaml", "touch_locator");
    let nested = "[".repeat(2_000);
    let _ = touch_locator::params::params_from_text(&nested, "nested.yaml", "touch_locator");
    // Deep nesting is refused before the (quadratic) YAML parser runs: a bag's params too.
    let deep = format!("touch_locator:\n  ros__parameters:\n    sigma_d: {}", "[".repeat(200_000));
    let e = touch_locator::params::params_from_text(&deep, "deep.yaml", "touch_locator").unwrap_err().to_string();
    assert!(e.contains("deep.yaml") && e.contains("nested deeper than 64 levels at line 3"), "{e}");
    eprintln!("{n} params files read or refused");
}

/// Map YAML: mutations of every bundled map. A mutated map that still loads must be a map
/// the registration can use (at least one region, a goal region).
#[test]
fn map_yaml_parsing() {
    let mut rng = Rng::new(4);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    let maps: Vec<(PathBuf, Vec<u8>)> = ["audio_socket", "taskboard_probe", "taskboard_connector"]
        .iter()
        .map(|m| {
            let p = root.join(format!("{m}.yaml"));
            let b = std::fs::read(&p).unwrap();
            (p, b)
        })
        .collect();
    let (mut loaded, mut n) = (0, 0);
    for i in 0..8_000 {
        let (path, seed) = &maps[i % maps.len()];
        let text = String::from_utf8_lossy(&mutate(&mut rng, seed)).into_owned();
        if let Ok(map) = touch_locator::map::Map::from_yaml(&text, path) {
            assert!(!map.regions.is_empty() && map.goal < map.regions.len());
            loaded += 1;
        }
        n += 1;
    }
    eprintln!("{n} mutated maps: {loaded} still load");
}

/// Map height images: mutations of a valid 16-bit greyscale PNG (flips, cuts, splices, and
/// headers that claim sizes and depths the data does not have). A mutated image that still
/// loads must give a usable map.
#[test]
fn map_image_parsing() {
    let mut rng = Rng::new(5);
    let (w, h) = (40u32, 24u32);
    let grey: Vec<u16> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            if (x as i32 - 20).pow(2) + (y as i32 - 12).pow(2) < 30 {
                20
            } else if (8..32).contains(&x) {
                100
            } else {
                0
            }
        })
        .collect();
    let png = common::png16(w, h, &grey);
    let yaml = "name: img\nresolution: 0.001\nsize: [0.04, 0.024]\ngoal: hole\nbase_name: table\nheight_image: h.png\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.002}\n";
    let sources = |image: Vec<u8>| touch_locator::map::MapSources {
        path: "/fuzz/img.yaml".into(),
        yaml: yaml.into(),
        image: Some(image),
        book: None,
    };
    touch_locator::map::Map::from_sources(&sources(png.clone())).expect("the unmutated image loads");
    let (mut loaded, n) = (0, 5_000);
    for i in 0..n {
        let image = if i % 10 == 0 {
            // A header that lies about the size or the depth.
            let (cw, ch) = [(w, h), (65_535, 65_535), (22_000, 22_000), (w, h + 1), (0, h)][rng.below(5)];
            common::with_claimed_size(&png, cw, ch, [1, 2, 4, 8, 16, 32][rng.below(6)])
        } else {
            mutate(&mut rng, &png)
        };
        if let Ok(map) = touch_locator::map::Map::from_sources(&sources(image)) {
            assert!(!map.regions.is_empty() && map.goal < map.regions.len());
            loaded += 1;
        }
    }
    eprintln!("{n} mutated height images: {loaded} still load");
}

/// Inputs that once failed, kept as regression cases.
#[test]
fn regressions() {
    // A UTF-8 byte-order mark before a valid params file.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = std::fs::read_to_string(root.join("config/touch_locator.yaml")).unwrap();
    let _ = touch_locator::params::params_from_text(&format!("\u{feff}{config}"), "bom.yaml", "touch_locator");
    // A JointState whose name sequence claims 2^32-1 entries.
    let mut joints = to_cdr(&JointState::default()).unwrap();
    let at = joints.len() - 16;
    joints[at..at + 4].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(from_cdr::<JointState>(&joints).is_err());
}
