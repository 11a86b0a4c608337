//! The committed bags replay exactly (pure: no DDS), a truncated copy replays its complete
//! part, and a bag whose recorded tuning was altered is caught.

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
fn with_metadata(bag: &Bag, key: &str, edit: impl Fn(&str) -> String) -> Vec<u8> {
    let mut out = mcap::WriteOptions::new().profile("ros2").create(std::io::Cursor::new(Vec::new())).unwrap();
    let mut ids = BTreeMap::new();
    for (id, ch) in &bag.channels {
        let schema = bag.schemas.values().find(|(n, _, _)| *n == ch.type_name).unwrap();
        let sid = out.add_schema(&schema.0, &schema.1, &schema.2).unwrap();
        ids.insert(*id, out.add_channel(sid, &ch.topic, &ch.message_encoding, &ch.metadata).unwrap());
    }
    for (name, meta) in &bag.metadata {
        let mut meta = meta.clone();
        if name == "touch_locator" {
            let v = edit(&meta[key]);
            meta.insert(key.into(), v);
        }
        out.write_metadata(&mcap::records::Metadata { name: name.clone(), metadata: meta }).unwrap();
    }
    for (seq, m) in bag.messages.iter().enumerate() {
        let header = mcap::records::MessageHeader {
            channel_id: ids[&m.channel_id],
            sequence: seq as u32,
            log_time: m.log_ns,
            publish_time: m.publish_ns,
        };
        out.write_to_known_channel(&header, &m.data).unwrap();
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
