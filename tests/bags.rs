//! The committed bags replay exactly (pure: no DDS), a truncated copy replays its complete
//! part, and a bag whose recorded tuning was altered is caught.

mod common;

use common::recording_pair;
use std::collections::BTreeMap;
use std::path::PathBuf;
use touch_locator::bag::read::{read_bag, Bag};
use touch_locator::bag::replay::replay;

fn bags() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("bags");
    let mut out: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| {
            d.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "mcap")).collect()
        })
        .unwrap_or_default();
    out.sort();
    out
}

fn load(path: &PathBuf) -> (Vec<u8>, Bag) {
    let bytes = std::fs::read(path).unwrap();
    let bag = read_bag(&bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (bytes, bag)
}

#[test]
fn every_committed_bag_reproduces_its_outputs_and_result() {
    let all = bags();
    assert!(all.len() >= 5, "expected the committed bags in bags/, found {all:?}");
    for path in &all {
        let (_, bag) = load(path);
        assert_eq!(bag.profile, "ros2");
        assert!(bag.truncated.is_none(), "{}: {:?}", path.display(), bag.truncated);
        let report = replay(&bag).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(report.matched(), "{}: {}", path.display(), report.summary());
        assert!(report.result.is_some(), "{}: no result replayed", path.display());
        let compared: usize = report.compared.values().sum();
        assert!(compared > 100, "{}: only {compared} outputs compared", path.display());
    }
}

#[test]
fn committed_bags_record_the_frames_and_markers_and_replay_compares_them() {
    use touch_locator::driver::record::Role;
    for path in bags() {
        let (_, bag) = load(&path);
        let report = replay(&bag).unwrap();
        let markers = report.compared.get(&Role::Markers).copied().unwrap_or(0);
        assert!(markers >= 2, "{}: {markers} marker arrays compared", path.display());
        let succeeded = report.result.as_ref().is_some_and(|r| r.outcome == 0);
        if succeeded {
            let tf = report.compared.get(&Role::TfStatic).copied().unwrap_or(0);
            assert!(tf >= 2, "{}: {tf} /tf_static messages compared", path.display());
            let r = report.result.as_ref().unwrap();
            assert_eq!(r.hole_pose.header.frame_id, "fr3_link0", "{}", path.display());
        }
    }
    // Replay really compares them: a marker array or a frame altered in the bag is caught.
    let path = bags().into_iter().find(|p| p.to_string_lossy().contains("audio_socket_known")).expect("bag");
    let (_, bag) = load(&path);
    let roles = bag.roles().unwrap();
    use touch_locator::msgs::{from_cdr, to_cdr, MarkerArray, TfMessage};
    let alter_markers = |d: &[u8]| {
        let mut m: MarkerArray = from_cdr(d).unwrap();
        let last = m.markers.last_mut().unwrap();
        last.pose.position.x += 1e-6;
        to_cdr(&m).unwrap()
    };
    let alter_tf = |d: &[u8]| {
        let mut m: TfMessage = from_cdr(d).unwrap();
        m.transforms[0].transform.translation.y -= 1e-6;
        to_cdr(&m).unwrap()
    };
    type Alter<'a> = &'a dyn Fn(&[u8]) -> Vec<u8>;
    let alters: [(Role, &str, Alter); 2] =
        [(Role::Markers, "markers", &alter_markers), (Role::TfStatic, "tf_static", &alter_tf)];
    for (role, topic, alter) in alters {
        let channel = roles.iter().find(|(_, r)| **r == role).map(|(id, _)| *id).unwrap();
        let target = bag.messages.iter().enumerate().filter(|(_, m)| m.channel_id == channel).nth(1).unwrap().0;
        let damaged = rewrite(&bag, |_, _| {}, |i, data| if i == target { alter(data) } else { data.to_vec() });
        let report = replay(&read_bag(&damaged).unwrap()).unwrap();
        let m = report.mismatch.unwrap_or_else(|| panic!("an altered {topic} message replayed as a match"));
        assert!(m.topic.contains(topic), "{m}");
    }
}

#[test]
fn a_bag_recorded_before_the_frames_and_markers_still_replays() {
    // Recorded before /tf_static, ~/markers and the result's hole_pose existed (the result
    // has six fields): replay compares what it holds and leaves the new outputs out.
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/audio_socket_known_before_scene.mcap");
    let (_, bag) = load(&path);
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
    let r = report.result.expect("a result");
    assert_eq!((r.outcome, r.touches), (0, 9));
    use touch_locator::driver::record::Role;
    assert!(!report.compared.contains_key(&Role::Markers) || report.compared[&Role::Markers] == 0);
    assert!(report.compared.values().sum::<usize>() > 100);
}

#[test]
fn a_truncated_bag_replays_its_complete_part_and_says_so() {
    let path = bags().into_iter().next().expect("a committed bag");
    let (bytes, full) = load(&path);
    let full_report = replay(&full).unwrap();
    let cut = read_bag(&bytes[..bytes.len() * 6 / 10]).unwrap();
    assert!(cut.truncated.is_some());
    assert!(!cut.messages.is_empty() && cut.messages.len() < full.messages.len());
    let report = replay(&cut).unwrap();
    assert!(report.matched(), "{}", report.summary());
    assert!(report.summary().contains("truncated"), "{}", report.summary());
    let (n, total): (usize, usize) = (report.compared.values().sum(), full_report.compared.values().sum());
    assert!(n > 0 && n < total, "{n} of {total} outputs compared");
    // Too short to hold anything: a clear error, not a panic.
    let err = read_bag(&bytes[..6]).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(!err.is_empty());
}

/// A copy of the bag with one key of the `touch_locator` metadata replaced.
fn with_metadata(bag: &Bag, key: &str, mut edit: impl FnMut(&str) -> String) -> Vec<u8> {
    rewrite(
        bag,
        |name, meta| {
            if name == "touch_locator" {
                let v = edit(&meta[key]);
                meta.insert(key.into(), v);
            }
        },
        |_, data| data.to_vec(),
    )
}

/// A copy of the bag, each metadata record and each message (by its index) passed through
/// an edit.
fn rewrite(
    bag: &Bag,
    mut meta_edit: impl FnMut(&str, &mut BTreeMap<String, String>),
    mut msg_edit: impl FnMut(usize, &[u8]) -> Vec<u8>,
) -> Vec<u8> {
    let mut out = mcap::WriteOptions::new().profile("ros2").create(std::io::Cursor::new(Vec::new())).unwrap();
    let mut ids = BTreeMap::new();
    for (id, ch) in &bag.channels {
        let schema = bag.schemas.values().find(|(n, _, _)| *n == ch.type_name).unwrap();
        let sid = out.add_schema(&schema.0, &schema.1, &schema.2).unwrap();
        ids.insert(*id, out.add_channel(sid, &ch.topic, &ch.message_encoding, &ch.metadata).unwrap());
    }
    for (name, meta) in &bag.metadata {
        let mut meta = meta.clone();
        meta_edit(name, &mut meta);
        out.write_metadata(&mcap::records::Metadata { name: name.clone(), metadata: meta }).unwrap();
    }
    for (seq, m) in bag.messages.iter().enumerate() {
        let header = mcap::records::MessageHeader {
            channel_id: ids[&m.channel_id],
            sequence: seq as u32,
            log_time: m.log_ns,
            publish_time: m.publish_ns,
        };
        out.write_to_known_channel(&header, &msg_edit(seq, &m.data)).unwrap();
    }
    out.finish().unwrap();
    out.into_inner().into_inner()
}

#[test]
fn a_bag_replayed_with_other_tuning_reports_the_first_mismatch() {
    let path = bags().into_iter().next().expect("a committed bag");
    let (_, bag) = load(&path);
    // The copy itself still reproduces: the rewrite is faithful.
    let same = read_bag(&with_metadata(&bag, "seed", |s| s.to_string())).unwrap();
    assert!(replay(&same).unwrap().matched());
    let stiffer = with_metadata(&bag, "params", |p| p.replace("normal_stiffness: 1500.0", "normal_stiffness: 1400.0"));
    let report = replay(&read_bag(&stiffer).unwrap()).unwrap();
    let m = report.mismatch.expect("a different stiffness must not reproduce");
    assert!(m.topic.contains("equilibrium_pose") || m.topic.contains("impedance_setpoint"), "{m}");
}

/// A goal on a scanned map (a 16-bit height image) recorded by the node's driver against the
/// simulated arm: the bag carries the map's YAML and image, so it replays exactly and plots
/// after the map files were edited and then deleted (the bag holds the map that was in use).
#[test]
fn a_recorded_bag_is_self_contained_and_replays_without_the_map_files() {
    use touch_locator::driver::Input;
    use touch_locator::params::NodeParams;
    use touch_locator::sim::node::{sim_goal, SimOptions};
    use touch_locator::sim::pair::Pair;
    let dir = tempfile::tempdir().unwrap();
    let maps = dir.path().join("maps");
    std::fs::create_dir_all(&maps).unwrap();
    // 40 × 40 mm at 0.1 mm: a Ø20 mm housing 10 mm high with a Ø3.5 mm hole 5 mm deep.
    let grey: Vec<u16> = (0..400 * 400)
        .map(|i| {
            let (x, y) = ((i % 400) as f64 * 1e-4 + 5e-5 - 0.02, (i / 400) as f64 * 1e-4 + 5e-5 - 0.02);
            let r = (x * x + y * y).sqrt();
            if r <= 0.00175 {
                500
            } else if r <= 0.01 {
                1000
            } else {
                0
            }
        })
        .collect();
    std::fs::write(maps.join("socket.png"), common::png16(400, 400, &grey)).unwrap();
    let yaml = "name: scanned_socket\nresolution: 0.0001\nsize: [0.04, 0.04]\ngoal: hole\nbase_name: table\n\
                height_image: socket.png\nheight_scale: 1.0e-5\nregions:\n  - {name: hole, height: 0.005}\n  - {name: housing, height: 0.01}\n";
    let yaml_path = maps.join("scanned_socket.yaml");
    std::fs::write(&yaml_path, yaml).unwrap();
    let map = touch_locator::map::Map::load(&yaml_path).unwrap();
    // An opening book beside it (the large sets only, two moves tried each: built in seconds).
    let params = touch_locator::registration::InformedParams::default();
    let book = touch_locator::registration::book::build(&map, &params, 2, 20_000, &mut |_| {});
    assert!(!book.is_empty());
    std::fs::write(maps.join("scanned_socket.book.yaml"), book.to_yaml(&map).unwrap()).unwrap();
    let map = touch_locator::map::Map::load(&yaml_path).unwrap();
    assert!(map.book.is_some());
    let sim = SimOptions { seed: 2, ..SimOptions::for_map(&yaml_path).unwrap() };
    let bags = dir.path().join("bags");
    let params = NodeParams {
        maps_dir: maps.display().to_string(),
        record_dir: bags.display().to_string(),
        ..NodeParams::default()
    };
    let mut pair = Pair::new(&sim, params).unwrap();
    let (goal, _) = sim_goal(&map, "scanned_socket", true).unwrap();
    pair.step();
    pair.send(Input::Goal { goal, id: "scanned".into() });
    pair.run_for(0.05);
    // Edited while the goal runs: the bag keeps the map in use, not the file's new text.
    std::fs::write(maps.join("socket.png"), b"not an image any more").unwrap();
    std::fs::write(&yaml_path, "name: edited\n").unwrap();
    let result = pair.run_until_result(300.0).expect("a result");
    assert_eq!(result.outcome, 0, "{}", result.message);
    let path = write_bag(&pair);
    std::fs::remove_dir_all(&maps).unwrap();
    let bag = read_bag(&std::fs::read(&path).unwrap()).unwrap();
    assert!(bag.truncated.is_none(), "{:?}", bag.truncated);
    assert_eq!(bag.attachments.len(), 1, "the height image is attached");
    let meta = bag.metadata("touch_locator").unwrap();
    assert!(meta.get("map_book").is_some_and(|b| b.contains("touch_locator book 1")), "the book is recorded");
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
    assert!(report.compared.values().sum::<usize>() > 100, "{}", report.summary());
    assert_eq!(report.result.map(|r| r.touches), Some(result.touches));
    std::fs::create_dir_all(dir.path().join("plots")).unwrap();
    let pictures = touch_locator::plot::bag::plot_bag(&bag, &dir.path().join("plots")).unwrap();
    assert_eq!(pictures.iter().filter(|p| p.extension().is_some_and(|x| x == "png")).count(), result.touches as usize);
}

/// A node stopped mid-search (SIGINT, SIGTERM) retracts to the safe height and ends the goal:
/// the result says so, the bag is marked INTERRUPTED, and it replays (the shutdown is one of
/// its recorded inputs).
#[test]
fn a_shutdown_mid_search_retracts_and_its_bag_replays() {
    use touch_locator::driver::{Input, Output};
    let dir = tempfile::tempdir().unwrap();
    let (mut pair, goal, z0, map, _) = recording_pair(3, dir.path(), |_| ());
    let safe_m = z0 + map.top_height_m() + touch_locator::session::DEFAULT_CLEARANCE_M;
    pair.step();
    pair.send(Input::Goal { goal, id: "shutdown".into() });
    assert!(
        pair.run_until(60.0, |p| p.touches() >= 2 && p.touch_phase() == Some(touch_locator::touch::PhaseKind::Descend))
    );
    pair.run_for(0.05);
    pair.send(Input::Shutdown);
    let r = pair.run_until_result(5.0).expect("the goal ended");
    assert_eq!(r.outcome, 5, "{}", r.message);
    assert!(r.message.contains("shutting down"), "{}", r.message);
    let last_z = pair
        .outputs
        .iter()
        .rev()
        .find_map(|(_, o)| if let Output::Setpoint { pose, .. } = o { Some(pose.pose.position.z) } else { None })
        .unwrap();
    assert!(last_z >= safe_m - 1e-9, "last setpoint {last_z:.5} m below the safe height {safe_m:.5} m");
    let bag = read_bag(&std::fs::read(write_bag(&pair)).unwrap()).unwrap();
    assert_eq!(bag.metadata("touch_locator_result").map(|m| m["outcome"].as_str()), Some("INTERRUPTED"));
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
    assert_eq!(report.result.map(|r| r.message), Some(r.message));
}

/// Parameters changed while a goal waits for its first joint state apply from its next touch
/// (as a change during the goal does), and its bag records that so it replays.
#[test]
fn a_parameter_change_while_a_goal_waits_for_its_pose_is_recorded_and_replays() {
    use std::time::Duration;
    use touch_locator::driver::Input;
    use touch_locator::params::NodeParams;
    let dir = tempfile::tempdir().unwrap();
    let (mut pair, goal, _, _, params) = recording_pair(4, dir.path(), |_| ());
    pair.joint_gap = Some((Duration::ZERO, Duration::from_millis(400)));
    pair.send(Input::Goal { goal, id: "waits".into() });
    pair.run_for(0.1);
    assert!(pair.driver.busy() && pair.driver.session().is_none(), "the goal waits for a pose");
    pair.send(Input::Params(NodeParams { approach_speed_mps: 0.02, ..params }));
    let r = pair.run_until_result(300.0).expect("a result");
    assert_eq!(r.outcome, 0, "{}", r.message);
    let bag = read_bag(&std::fs::read(write_bag(&pair)).unwrap()).unwrap();
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
}

/// A goal whose pose came from `current_pose` (not the joint states): its bag records that
/// channel, and replays bit for bit.
#[test]
fn a_bag_recorded_with_the_pose_from_current_pose_replays() {
    use touch_locator::driver::Input;
    let dir = tempfile::tempdir().unwrap();
    let (mut pair, goal, ..) = recording_pair(6, dir.path(), |p| p.pose_source = "current_pose".into());
    pair.step();
    pair.send(Input::Goal { goal, id: "current_pose".into() });
    let r = pair.run_until_result(300.0).expect("a result");
    assert_eq!(r.outcome, 0, "{}", r.message);
    let bag = read_bag(&std::fs::read(write_bag(&pair)).unwrap()).unwrap();
    let poses = bag.messages.iter().filter(|m| bag.channels[&m.channel_id].topic.ends_with("current_pose")).count();
    assert!(poses > 100, "{poses} current poses recorded");
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
}

/// A goal against a controller that takes stiffness by a call (franka's example): the bag
/// records the controller's answers, and replays bit for bit; with the answers taken out,
/// the replay cannot reproduce the search (the touch waits for them).
#[test]
fn a_bag_with_stiffness_calls_records_the_answers_and_replays() {
    use touch_locator::driver::Input;
    let dir = tempfile::tempdir().unwrap();
    let (mut pair, goal, ..) = recording_pair(7, dir.path(), |p| p.controller = "franka_example".into());
    pair.step();
    pair.send(Input::Goal { goal, id: "franka".into() });
    let r = pair.run_until_result(300.0).expect("a result");
    assert_eq!(r.outcome, 0, "{}", r.message);
    let bytes = std::fs::read(write_bag(&pair)).unwrap();
    let bag = read_bag(&bytes).unwrap();
    let answers = bag.messages.iter().filter(|m| bag.channels[&m.channel_id].topic.ends_with("stiffness_ack")).count();
    assert_eq!(answers, pair.stiffness_calls.len(), "one recorded answer per call");
    let report = replay(&bag).unwrap();
    assert!(report.matched(), "{}", report.summary());
    // The same bag without its answers.
    let ack_channel = bag.channels.iter().find(|(_, c)| c.topic.ends_with("stiffness_ack")).map(|(id, _)| *id).unwrap();
    let mut silent = bag.clone();
    silent.messages.retain(|m| m.channel_id != ack_channel);
    assert!(!replay(&silent).unwrap().matched(), "a replay without the answers reproduced the search");
}

/// Writes the bag the pair's driver recorded (its `Record`s through the node's recorder).
fn write_bag(pair: &touch_locator::sim::pair::Pair) -> PathBuf {
    use touch_locator::bag::record::{BagEvent, BagSink};
    // All at once: the writer must not drop what a faster-than-real-time pair feeds it.
    let mut sink = BagSink::lossless();
    let mut written = None;
    for rec in pair.records().cloned().collect::<Vec<_>>() {
        if let Some(BagEvent::Written(path)) = sink.apply(rec) {
            written = Some(path);
        }
    }
    written.expect("the bag was written")
}

/// The committed bag the damage tests use, and its bytes.
fn damage_subject() -> (PathBuf, Vec<u8>) {
    let path = bags().into_iter().next().expect("a committed bag");
    let bytes = std::fs::read(&path).unwrap();
    (path, bytes)
}

/// The offset of the first record with `opcode` after the magic.
fn first_record(bytes: &[u8], opcode: u8) -> usize {
    let mut pos = 8;
    while pos + 9 <= bytes.len() {
        if bytes[pos] == opcode {
            return pos;
        }
        pos += 9 + u64::from_le_bytes(bytes[pos + 1..pos + 9].try_into().unwrap()) as usize;
    }
    panic!("no record {opcode:#04x}");
}

/// Damage inside a whole bag is corrupt, named by offset and record, never truncated, never a
/// panic: a zeroed 4 KiB block, a chunk that says it holds 2^64-1 bytes (refused before any
/// allocation), a record length of all ones, a flipped bit in a chunk's compressed records.
#[test]
fn damage_inside_a_bag_is_corrupt_with_its_offset_and_record() {
    use touch_locator::bag::BagError;
    let (_, bytes) = damage_subject();
    let corrupt = |b: &[u8]| match read_bag(b) {
        Err(BagError::Corrupt { offset, record, what }) => format!("{offset} {record}: {what}"),
        other => panic!("not called corrupt: {:?}", other.map(|bag| bag.truncated)),
    };
    let mut zeroed = bytes.clone();
    let mid = bytes.len() / 2;
    zeroed[mid..mid + 4096].fill(0);
    eprintln!("zeroed block: {}", corrupt(&zeroed));
    let chunk = first_record(&bytes, 0x06);
    let mut bomb = bytes.clone();
    bomb[chunk + 9 + 16..chunk + 9 + 24].copy_from_slice(&u64::MAX.to_le_bytes());
    let why = corrupt(&bomb);
    assert!(why.starts_with(&format!("{chunk} Chunk")) && why.contains("uncompressed"), "{why}");
    let mut long = bytes.clone();
    long[chunk + 1..chunk + 9].copy_from_slice(&u64::MAX.to_le_bytes());
    let why = corrupt(&long);
    assert!(why.starts_with(&format!("{chunk} Chunk")) && why.contains("runs past the end"), "{why}");
    let mut flipped = bytes.clone();
    flipped[chunk + 200] ^= 0x40;
    eprintln!("flipped bit in the first chunk: {}", corrupt(&flipped));
}

/// Seeded random bit flips and byte runs anywhere in a committed bag: the reader and replay
/// never panic, hang or allocate what a field claims; almost every flip is caught as corrupt
/// (the rest land in fields no CRC covers, such as a chunk's time bounds or the indexes).
#[test]
fn fuzzed_bags_never_panic_and_damage_is_caught() {
    use touch_locator::bag::BagError;
    let (_, bytes) = damage_subject();
    let mut rng = touch_locator::rng::Rng::new(2026);
    let (mut corrupt, mut other, mut plotted) = (0, 0, 0);
    let trials = 2000;
    let plots = std::env::temp_dir().join(format!("touch_locator_fuzz_plots_{}", std::process::id()));
    for i in 0..trials {
        let mut b = bytes.clone();
        let at = (rng.uniform() * b.len() as f64) as usize % b.len();
        if i % 3 == 0 {
            let end = (at + 1 + (rng.uniform() * 64.0) as usize).min(b.len());
            for x in &mut b[at..end] {
                *x = (rng.uniform() * 256.0) as u8;
            }
        } else {
            b[at] ^= 1 << ((rng.uniform() * 8.0) as u32 % 8);
        }
        match read_bag(&b) {
            Err(BagError::Corrupt { .. }) => corrupt += 1,
            Err(_) => other += 1,
            Ok(bag) => {
                other += 1;
                // Neither may panic, whatever they say.
                let _ = touch_locator::bag::info::describe(&bag, b.len());
                let _ = replay(&bag);
                // Drawing is the slow part: a dozen of them (each up to nine pictures).
                if plotted < 12 {
                    let _ = touch_locator::plot::bag::plot_bag(&bag, &plots);
                    plotted += 1;
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&plots);
    eprintln!("{trials} damaged bags: {corrupt} corrupt, {other} read or refused otherwise ({plotted} plotted)");
    assert!(corrupt * 10 >= trials * 9, "only {corrupt} of {trials} damaged bags were called corrupt");
}

/// `replay`'s exit codes: 0 for a complete bag that matches, 1 for a truncated one (0 with
/// --allow-truncated), 2 for a corrupt one, naming the offset and the record.
#[test]
fn replay_exit_codes_tell_complete_truncated_and_corrupt() {
    let (path, bytes) = damage_subject();
    let dir = tempfile::tempdir().unwrap();
    let run = |file: &std::path::Path, extra: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_touch_locator"))
            .arg("replay")
            .arg(file)
            .args(extra)
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr))
    };
    assert_eq!(run(&path, &[]).0, Some(0));
    let cut = dir.path().join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 6 / 10]).unwrap();
    let (code, text) = run(&cut, &[]);
    assert_eq!(code, Some(1), "{text}");
    assert!(text.contains("truncated"), "{text}");
    assert_eq!(run(&cut, &["--allow-truncated"]).0, Some(0));
    let broken = dir.path().join("broken.mcap");
    let mut b = bytes.clone();
    let mid = b.len() / 2;
    b[mid..mid + 4096].fill(0);
    std::fs::write(&broken, &b).unwrap();
    let (code, text) = run(&broken, &[]);
    assert_eq!(code, Some(2), "{text}");
    assert!(text.contains("corrupt at offset") && text.contains("record"), "{text}");
}

/// `bag info` counts the messages that do not decode as their channel's type, per channel
/// and in all, and shows how many the recorder dropped.
#[test]
fn bag_info_counts_undecodable_and_dropped_messages() {
    let (path, bytes) = damage_subject();
    let (_, mut bag) = load(&path);
    let text = touch_locator::bag::info::describe(&bag, bytes.len());
    assert!(text.contains("(0 undecodable)") && text.contains("dropped:   0"), "{text}");
    let roles = bag.roles().unwrap();
    let wrench = roles.iter().find(|(_, r)| **r == touch_locator::bag::Role::Wrench).map(|(id, _)| *id).unwrap();
    for m in bag.messages.iter_mut().filter(|m| m.channel_id == wrench).take(3) {
        m.data.truncate(6);
    }
    let text = touch_locator::bag::info::describe(&bag, bytes.len());
    assert!(text.contains("(3 undecodable)") && text.contains("3 UNDECODABLE"), "{text}");
}

/// Bags whose CRCs are right but whose recorded map or parameters are garbled (a bag is a
/// file from anywhere): replay, `bag info` and `plot` refuse them or cope, never panic.
#[test]
fn bags_with_garbled_metadata_never_panic_replay_info_or_plot() {
    let path = bags().into_iter().find(|p| p.to_string_lossy().contains("audio_socket_known")).expect("bag");
    let (_, bag) = load(&path);
    let mut rng = touch_locator::rng::Rng::new(99);
    let plots = std::env::temp_dir().join(format!("touch_locator_meta_plots_{}", std::process::id()));
    let (mut refused, n) = (0, 40);
    for i in 0..n {
        let key = ["map_yaml", "params", "goal"][i % 3];
        let bytes = with_metadata(&bag, key, |text| {
            let mut b = text.as_bytes().to_vec();
            for _ in 0..1 + rng.below(3) {
                let at = rng.below(b.len().max(1));
                match rng.below(3) {
                    0 => b.truncate(at),
                    1 => b.insert(at, b"[{-:9e999,.nan'\n"[rng.below(16)]),
                    _ => {
                        if at < b.len() {
                            b[at] = b"0123456789-.e"[rng.below(13)];
                        }
                    }
                }
            }
            String::from_utf8_lossy(&b).into_owned()
        });
        let bag = read_bag(&bytes).expect("the rewrite is a whole, valid MCAP");
        let _ = touch_locator::bag::info::describe(&bag, bytes.len());
        if replay(&bag).is_err() {
            refused += 1;
        }
        let _ = touch_locator::plot::bag::plot_bag(&bag, &plots);
    }
    let _ = std::fs::remove_dir_all(&plots);
    eprintln!("{n} bags with garbled metadata: replay refused {refused}");
}

/// A bag's recorded map is untrusted like a map file: a book, YAML or height image over the
/// caps a map's files are read with is refused before it is parsed, a garbled book fails the
/// replay naming the book's file and field, and no error quotes them.
#[test]
fn a_bags_bad_opening_book_is_refused_without_quoting_it() {
    let path = bags().into_iter().find(|p| p.to_string_lossy().contains("audio_socket_known")).expect("bag");
    let (_, bag) = load(&path);
    let huge = |cap: u64| "# SECRET\n".repeat((cap / 9 + 1) as usize);
    let garbled = "format: touch_locator book 1\nmap: x\nmap_fingerprint: x\nbuilt: SECRET\nmoves: []\n";
    let stranger = "format: touch_locator book 1\nmap: x\nmap_fingerprint: SECRET\nbuilt: {informed_touches: 1, book_touches: 1, candidates: 1, min_cells: 1}\nmoves: []\n";
    let cases = [
        ("map_book", huge(touch_locator::map::MAX_BOOK_BYTES), &["opening book", "over the"][..]),
        ("map_book", garbled.to_string(), &["book.yaml", "built"][..]),
        ("map_book", stranger.to_string(), &["book.yaml", "map_fingerprint"][..]),
        ("map_yaml", huge(touch_locator::map::MAX_YAML_BYTES), &["YAML", "over the"][..]),
    ];
    for (key, value, says) in cases {
        let bytes = rewrite(
            &bag,
            |name, meta| {
                if name == "touch_locator" {
                    meta.insert(key.into(), value.clone());
                }
            },
            |_, data| data.to_vec(),
        );
        let bag = read_bag(&bytes).expect("a whole MCAP");
        let e = replay(&bag).expect_err("a bad recorded map is refused").to_string();
        assert!(says.iter().all(|w| e.contains(w)) && !e.contains("SECRET"), "{key}: {e}");
    }
}
