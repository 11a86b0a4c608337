//! The driver on its own: goal admission and each error class → its outcome, by type.

use super::*;
use crate::kinematics::JOINT_NAMES;
use crate::msgs::{Header, Outcome, Time};
use crate::session::StartError;
use crate::touch::TouchError;
use maps::FileMaps;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn driver() -> Driver {
    driver_for("generic")
}

fn driver_for(controller: &str) -> Driver {
    let urdf = std::fs::read_to_string(format!("{ROOT}/config/fr3.urdf")).unwrap();
    let params =
        NodeParams { maps_dir: format!("{ROOT}/maps"), controller: controller.into(), ..NodeParams::default() };
    let config = DriverConfig {
        kinematics: Fr3Model::from_urdf_str(&urdf).unwrap(),
        urdf,
        topics: Topics::defaults(&params),
        epoch_ns: 0,
        first_seed: 1,
        params,
    };
    Driver::new(config, Box::new(FileMaps::default()))
}

fn joints(names: &[&str]) -> JointState {
    let q = Fr3Model::ready_pose();
    let keep: Vec<usize> = (0..7).filter(|&i| names.contains(&JOINT_NAMES[i])).collect();
    JointState {
        header: Header::new(Time::ZERO, "fr3_link0"),
        name: keep.iter().map(|&i| JOINT_NAMES[i].to_string()).collect(),
        position: keep.iter().map(|&i| q[i]).collect(),
        velocity: Vec::new(),
        effort: Vec::new(),
    }
}

/// A valid goal for the ready pose: audio_socket below the TCP.
fn goal(d: &Driver) -> LocateHoleGoal {
    let tcp = d.pose.last_pose.map_or([0.307, 0.0, 0.487], |p| [p.position.x, p.position.y, p.position.z]);
    LocateHoleGoal {
        map: "audio_socket".into(),
        initial_guess: crate::msgs::Point { x: tcp[0], y: tcp[1], z: tcp[2] - 0.02 },
        base_height_known: true,
        base_height: tcp[2] - 0.08,
        ..LocateHoleGoal::default()
    }
}

fn ms(n: u64) -> Duration {
    Duration::from_millis(n)
}

fn result_of(out: &[Output]) -> Option<&LocateHoleResult> {
    out.iter().find_map(|o| if let Output::Result(r) = o { Some(r) } else { None })
}

/// Sends `g` after one usable joint state; the result it ends with at once, if any.
fn refused(edit: impl Fn(&mut LocateHoleGoal)) -> (u8, String) {
    let mut d = driver();
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    let mut g = goal(&d);
    edit(&mut g);
    let out = d.handle(Input::Goal { goal: g, id: "t".into() }, ms(2));
    assert!(matches!(out.first(), Some(Output::Accepted)), "{out:?}");
    let r = result_of(&out).expect("ended at once");
    assert!(!d.busy());
    (r.outcome, r.message.clone())
}

#[test]
fn a_valid_goal_starts_with_a_setpoint() {
    let mut d = driver();
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    let out = d.handle(Input::Goal { goal: goal(&d), id: "t".into() }, ms(2));
    assert!(result_of(&out).is_none(), "{out:?}");
    assert!(out.iter().any(|o| matches!(o, Output::Setpoint { .. })));
    assert!(d.busy());
    // One goal at a time.
    let again = d.handle(Input::Goal { goal: goal(&d), id: "u".into() }, ms(3));
    assert!(matches!(again.as_slice(), [Output::Rejected { .. }]), "{again:?}");
}

#[test]
fn each_goal_error_class_ends_with_its_outcome() {
    let invalid = Outcome::InvalidGoal.code();
    type Edit = Box<dyn Fn(&mut LocateHoleGoal)>;
    let cases: Vec<(&str, Edit, u8, &str)> = vec![
        ("empty map", Box::new(|g| g.map.clear()), invalid, "`map` is empty"),
        ("unknown map", Box::new(|g| g.map = "no_such_map".into()), invalid, "no_such_map"),
        ("bad field", Box::new(|g| g.initial_guess.x = f64::NAN), invalid, "`initial_guess`"),
        ("bad budget", Box::new(|g| g.max_touches = 1_000_000), invalid, "max_touches"),
        ("bad strategy", Box::new(|g| g.strategy = "psychic".into()), invalid, "strategy"),
    ];
    for (what, edit, outcome, text) in cases {
        let (code, message) = refused(edit);
        assert_eq!(code, outcome, "{what}: {message}");
        assert!(message.contains(text), "{what}: {message}");
    }
}

/// crisp ignores its target while its topic has a second publisher: a goal sent while the
/// graph shows one ends INVALID_GOAL naming it and the topic; once it is gone the next goal
/// starts. Profiles without the rule do not look.
#[test]
fn a_second_publisher_on_crisps_target_topic_refuses_the_goal() {
    let mut d = driver_for("crisp");
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    d.handle(Input::TargetPublishers(vec!["/teleop_node".into()]), ms(2));
    let out = d.handle(Input::Goal { goal: goal(&d), id: "t".into() }, ms(2));
    let r = result_of(&out).expect("refused");
    assert_eq!(r.outcome, Outcome::InvalidGoal.code(), "{}", r.message);
    assert!(
        r.message.contains("controller crisp")
            && r.message.contains("/target_pose")
            && r.message.contains("/teleop_node"),
        "{}",
        r.message
    );
    d.handle(Input::TargetPublishers(Vec::new()), ms(3));
    let out = d.handle(Input::Goal { goal: goal(&d), id: "u".into() }, ms(3));
    assert!(result_of(&out).is_none() && d.busy(), "{out:?}");
    // The list is for one goal: a stale one does not refuse a later goal.
    let mut d = driver_for("crisp");
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    d.handle(Input::TargetPublishers(vec!["/teleop_node".into()]), ms(2));
    d.handle(Input::Goal { goal: LocateHoleGoal::default(), id: "empty".into() }, ms(2));
    let out = d.handle(Input::Goal { goal: goal(&d), id: "v".into() }, ms(3));
    assert!(result_of(&out).is_none() && d.busy(), "{out:?}");
    let mut d = driver_for("fzi_compliance");
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    d.handle(Input::TargetPublishers(vec!["/teleop_node".into()]), ms(2));
    let out = d.handle(Input::Goal { goal: goal(&d), id: "w".into() }, ms(2));
    assert!(result_of(&out).is_none() && d.busy(), "{out:?}");
}

#[test]
fn unusable_or_missing_joint_states_end_a_goal_sensor_fault() {
    // The newest joint state lacks a joint: refused at once, naming the joint and the topic.
    let mut d = driver();
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    let g = goal(&d);
    let out = d.handle(Input::JointState(joints(&JOINT_NAMES[..6])), ms(2));
    assert!(out.iter().any(|o| matches!(o, Output::Notice(Notice::PoseInputUnusable { .. }))));
    let out = d.handle(Input::Goal { goal: g.clone(), id: "t".into() }, ms(3));
    let r = result_of(&out).expect("refused");
    assert_eq!(r.outcome, Outcome::SensorFault.code());
    assert!(r.message.contains("fr3_joint7") && r.message.contains("/joint_states"), "{}", r.message);
    // No joint state at all: the goal waits, then ends SENSOR_FAULT after the wait.
    let mut d = driver();
    let out = d.handle(Input::Goal { goal: g.clone(), id: "t".into() }, ms(0));
    assert!(result_of(&out).is_none() && d.busy());
    assert!(result_of(&d.handle(Input::Tick, ms(1999))).is_none());
    let out = d.handle(Input::Tick, ms(2000));
    let r = result_of(&out).expect("gave up waiting");
    assert_eq!(r.outcome, Outcome::SensorFault.code(), "{}", r.message);
    assert!(r.message.contains("no joint states on /joint_states within 2 s"), "{}", r.message);
    // A joint state within the wait starts it; a cancel while waiting ends it CANCELED.
    let mut d = driver();
    d.handle(Input::Goal { goal: g.clone(), id: "t".into() }, ms(0));
    let out = d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(500));
    assert!(out.iter().any(|o| matches!(o, Output::Setpoint { .. })), "{out:?}");
    let mut d = driver();
    d.handle(Input::Goal { goal: g, id: "t".into() }, ms(0));
    let r = result_of(&d.handle(Input::Cancel, ms(10))).cloned().expect("canceled");
    assert_eq!(r.outcome, Outcome::Canceled.code());
}

#[test]
fn start_errors_take_their_outcome_from_the_touch_error_type() {
    let touch = |source| StartError::Touch { index: 1, source };
    assert_eq!(touch(TouchError::NoPose).outcome(), GoalOutcome::SensorFault);
    assert_eq!(touch(TouchError::StalePose { age_s: 1.0 }).outcome(), GoalOutcome::SensorFault);
    assert_eq!(touch(TouchError::OutsideWorkspace([0.0; 3])).outcome(), GoalOutcome::InvalidGoal);
    let source = PoseSource { what: "joint states", topic: "/j".into(), param: "joint_states_topic" };
    let pose = GoalError::Pose(PoseError::Missing { input: source, wait_s: 2.0 });
    assert_eq!(pose.outcome(), GoalOutcome::SensorFault);
}

#[test]
fn a_goal_outside_the_workspace_is_the_goals_fault() {
    let (code, message) = refused(|g| g.initial_guess.x = 3.0);
    assert_eq!(code, Outcome::InvalidGoal.code(), "{message}");
    assert!(message.contains("workspace"), "{message}");
}

/// A goal whose `map` names `path`, with `map_dirs` = `dirs` (and the bundled maps).
fn goal_on(path: &std::path::Path, dirs: &[&std::path::Path]) -> (u8, String) {
    let mut d = driver();
    let mut p = d.params().clone();
    p.map_dirs = dirs.iter().map(|d| d.display().to_string()).collect();
    if p.map_dirs.is_empty() {
        p.map_dirs = vec![p.maps_dir.clone()];
    }
    d.handle(Input::Params(p), ms(0));
    d.handle(Input::JointState(joints(&JOINT_NAMES)), ms(1));
    let g = LocateHoleGoal { map: path.display().to_string(), ..goal(&d) };
    let out = d.handle(Input::Goal { goal: g, id: "t".into() }, ms(2));
    let r = result_of(&out).expect("refused at once");
    (r.outcome, r.message.clone())
}

/// Any DDS peer can send a goal: its `map` must not make the node read a file outside the
/// map directories, block on a FIFO, swallow `/dev/zero`, or quote a file's text back.
#[test]
fn a_goals_map_reads_only_map_files_in_the_map_directories_and_never_quotes_them() {
    let invalid = Outcome::InvalidGoal.code();
    let outside = tempfile::tempdir().unwrap();
    let secret = outside.path().join("secret.yaml");
    std::fs::write(&secret, "password: hunter2-SECRET\nline two SECRET\n").unwrap();
    let (code, message) = goal_on(&secret, &[]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("no such map file under the map directories") && !message.contains("SECRET"), "{message}");
    // Allowed, but not a map: the YAML error says where, not what.
    let (code, message) = goal_on(&secret, &[outside.path()]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("not a valid map file") && message.contains("line"), "{message}");
    assert!(!message.contains("SECRET") && !message.contains("hunter2"), "{message}");
    for text in ["resolution: SECRET\n", "- SECRET\n- more\n", "name: [SECRET\n", "{\"SECRET\": 1}\n"] {
        std::fs::write(&secret, text).unwrap();
        let (code, message) = goal_on(&secret, &[outside.path()]);
        assert_eq!(code, invalid, "{message}");
        assert!(!message.contains("SECRET"), "{text:?}: {message}");
    }
    // A missing file and one outside get the same answer (no probing which paths exist).
    let (_, missing) = goal_on(&outside.path().join("nothing.yaml"), &[]);
    let (_, present) = goal_on(&secret, &[]);
    let strip = |m: &str, p: &std::path::Path| m.replace(&p.display().to_string(), "PATH");
    assert_eq!(strip(&missing, &outside.path().join("nothing.yaml")), strip(&present, &secret));
    // A height image outside the map's folder is refused (a map file cannot reach elsewhere).
    std::fs::write(
        &secret,
        "name: x\nresolution: 0.001\nsize: [0.004, 0.003]\ngoal: hole\nbase_name: table\n\
         height_image: /etc/hostname\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.002}\n",
    )
    .unwrap();
    let (code, message) = goal_on(&secret, &[outside.path()]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("height_image") && message.contains("map's folder"), "{message}");
    // A symlink inside the map directory to a file outside it is outside.
    let maps = tempfile::tempdir().unwrap();
    let link = maps.path().join("zero.yaml");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    let (code, message) = goal_on(&link, &[maps.path()]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("no such map file under the map directories"), "{message}");
    // A FIFO in the map directory: refused without opening it (opening would block).
    let fifo = maps.path().join("fifo.yaml");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let (code, message) = goal_on(&fifo, &[maps.path()]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("not a regular file"), "{message}");
    // Too large to be a map.
    let big = maps.path().join("big.yaml");
    std::fs::write(&big, vec![b'#'; (crate::map::MAX_YAML_BYTES + 1) as usize]).unwrap();
    let (code, message) = goal_on(&big, &[maps.path()]);
    assert_eq!(code, invalid, "{message}");
    assert!(message.contains("bytes"), "{message}");
}

/// A PNG whose header says 22000×22000 is refused from its header, before any pixel buffer.
#[test]
fn a_height_image_of_the_wrong_size_is_refused_from_its_header() {
    let dir = tempfile::tempdir().unwrap();
    let png_bytes = png_header_only(22000, 22000);
    std::fs::write(dir.path().join("h.png"), &png_bytes).unwrap();
    let yaml = "name: img\nresolution: 0.001\nsize: [0.004, 0.003]\ngoal: hole\nbase_name: table\n\
                height_image: h.png\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.002}\n";
    let path = dir.path().join("img.yaml");
    std::fs::write(&path, yaml).unwrap();
    let e = crate::map::Map::load(&path).unwrap_err().to_string();
    assert!(e.contains("22000x22000") && e.contains("4x3"), "{e}");
    // A byte-order mark before the YAML is not a missing field.
    std::fs::write(&path, format!("\u{feff}{yaml}")).unwrap();
    let e = crate::map::Map::load(&path).unwrap_err().to_string();
    assert!(!e.contains("missing field"), "{e}");
}

/// A PNG (16-bit grey) whose header says `w`×`h` with one tiny IDAT chunk: what a decoder
/// sees before it would allocate the pixels.
fn png_header_only(w: u32, h: u32) -> Vec<u8> {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = 0xffff_ffffu32;
        for &b in bytes {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    }
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[16, 0, 0, 0, 0]); // 16-bit greyscale, deflate, no filter/interlace
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01]);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// With a probe offset, a current pose (the TCP) gives the same probe point as the forward
/// kinematics of the joint states; a current pose with a NaN gives none.
#[test]
fn a_current_pose_gets_the_probe_offset_as_forward_kinematics_do() {
    use crate::kinematics::Fr3Model;
    use nalgebra::Vector3;
    let urdf = crate::sim::node::default_urdf_path();
    let bare = Fr3Model::load(&urdf).unwrap();
    let probe = Vector3::new(0.01, -0.02, 0.05);
    let mut fk = pose::PoseTracker::new(bare.clone().with_probe_offset(probe));
    let mut measured = pose::PoseTracker::new(bare.clone().with_probe_offset(probe));
    let q = Fr3Model::ready_pose();
    let js = JointState {
        name: JOINT_NAMES.iter().map(|n| n.to_string()).collect(),
        position: q.to_vec(),
        ..Default::default()
    };
    let tcp = PoseStamped { header: Header::default(), pose: bare.forward(&q).into() };
    let at = std::time::Duration::from_millis(5);
    let (pose::Decoded::Pose(a), pose::Decoded::Pose(b)) =
        (fk.on_joint_state(js, at), measured.on_current_pose(tcp.clone(), at))
    else {
        panic!("both give a pose")
    };
    assert!((a.position - b.position).norm() < 1e-9, "{:?} vs {:?}", a.position, b.position);
    assert!(a.orientation.angle_to(&b.orientation) < 1e-9);
    let mut nan = tcp;
    nan.pose.position.x = f64::NAN;
    assert!(matches!(measured.on_current_pose(nan, at), pose::Decoded::Unusable(why) if why.contains("NaN")));
}
