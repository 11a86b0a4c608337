use super::*;
use nalgebra::{Point3, UnitQuaternion, Vector3 as NVector3};
use std::fmt::Debug;

/// One parsed `.msg` section: fields and constants, as `(type, name)` / `(type, name, value)`.
#[derive(Debug, Default)]
struct Section {
    fields: Vec<(String, String)>,
    constants: Vec<(String, String, String)>,
}

/// `pkg/msg/Type` and `pkg/Type` name the same type.
fn normalize_type(t: &str) -> String {
    match t.split('/').collect::<Vec<_>>()[..] {
        [pkg, "msg", name] => format!("{pkg}/{name}"),
        _ => t.to_string(),
    }
}

/// Parses a `.msg` / `.srv` / `.action` text into its `---`-separated sections.
fn parse_interface(text: &str) -> Vec<Section> {
    let mut sections = vec![Section::default()];
    for raw in text.lines() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if line == "---" {
            sections.push(Section::default());
            continue;
        }
        let (ty, rest) = line.split_once(char::is_whitespace).expect("a type and a name");
        let rest = rest.trim();
        let section = sections.last_mut().unwrap();
        if let Some((name, value)) = rest.split_once('=') {
            section.constants.push((ty.to_string(), name.trim().to_string(), value.trim().to_string()));
        } else {
            let name = rest.split_whitespace().next().expect("a field name");
            section.fields.push((normalize_type(ty), name.to_string()));
        }
    }
    sections
}

fn read_interface(relative: &str) -> Vec<Section> {
    let path = format!("{}/msg/{relative}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    parse_interface(&text)
}

fn fields_of<T: RosType>() -> Vec<(String, String)> {
    T::FIELDS.iter().map(|(t, n)| (normalize_type(t), n.to_string())).collect()
}

#[test]
fn action_sections_match_the_mirrors() {
    let sections = read_interface("action/LocateHole.action");
    assert_eq!(sections.len(), 3, "goal, result, feedback");
    assert_eq!(sections[0].fields, fields_of::<LocateHoleGoal>(), "LocateHole goal");
    assert_eq!(sections[1].fields, fields_of::<LocateHoleResult>(), "LocateHole result");
    assert_eq!(sections[2].fields, fields_of::<LocateHoleFeedback>(), "LocateHole feedback");
    let constants: Vec<_> =
        LocateHoleResult::CONSTANTS.iter().map(|(t, n, v)| (t.to_string(), n.to_string(), v.to_string())).collect();
    assert_eq!(sections[1].constants, constants);
    assert!(sections[0].constants.is_empty() && sections[2].constants.is_empty());
}

#[test]
fn msg_files_match_the_mirrors() {
    for (file, fields) in
        [("msg/ImpedanceSetpoint.msg", fields_of::<ImpedanceSetpoint>()), ("msg/Touch.msg", fields_of::<Touch>())]
    {
        let sections = read_interface(file);
        assert_eq!(sections.len(), 1, "{file}");
        assert_eq!(sections[0].fields, fields, "{file}");
        assert!(sections[0].constants.is_empty(), "{file}");
    }
}

#[test]
fn the_interface_parser_reads_what_it_should() {
    let s = parse_interface("# c\nuint8 A=3  # x\nfloat64 w 1.0\ngeometry_msgs/msg/Point p\n---\nstring s\n");
    assert_eq!(s.len(), 2);
    assert_eq!(s[0].constants, vec![("uint8".into(), "A".into(), "3".into())]);
    assert_eq!(s[0].fields, vec![("float64".into(), "w".into()), ("geometry_msgs/Point".into(), "p".into())]);
    assert_eq!(s[1].fields, vec![("string".into(), "s".into())]);
}

#[test]
fn type_names_are_fully_qualified() {
    for name in [
        Time::TYPE_NAME,
        Header::TYPE_NAME,
        Point::TYPE_NAME,
        PointStamped::TYPE_NAME,
        Quaternion::TYPE_NAME,
        Vector3::TYPE_NAME,
        Pose::TYPE_NAME,
        PoseStamped::TYPE_NAME,
        Wrench::TYPE_NAME,
        WrenchStamped::TYPE_NAME,
        JointState::TYPE_NAME,
        LocateHoleGoal::TYPE_NAME,
        LocateHoleResult::TYPE_NAME,
        LocateHoleFeedback::TYPE_NAME,
        ImpedanceSetpoint::TYPE_NAME,
        Touch::TYPE_NAME,
        TfMessage::TYPE_NAME,
        TransformStamped::TYPE_NAME,
        Marker::TYPE_NAME,
        MarkerArray::TYPE_NAME,
        ColorRGBA::TYPE_NAME,
        RosDuration::TYPE_NAME,
    ] {
        let parts: Vec<_> = name.split('/').collect();
        assert!(parts.len() == 3 && ["msg", "action"].contains(&parts[1]), "{name}");
    }
}

fn le(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

#[test]
fn point_is_an_encapsulation_header_and_three_doubles() {
    let bytes = to_cdr(&Point { x: 1.0, y: -2.5, z: 0.125 }).unwrap();
    let mut expected = vec![0x00, 0x01, 0x00, 0x00];
    expected.extend(le(&[1.0, -2.5, 0.125]));
    assert_eq!(bytes, expected);
}

#[test]
fn header_is_sec_nanosec_and_a_nul_terminated_string() {
    let bytes = to_cdr(&Header::new(Time::new(5, 7), "base")).unwrap();
    let mut expected = vec![0x00, 0x01, 0x00, 0x00];
    expected.extend(5i32.to_le_bytes());
    expected.extend(7u32.to_le_bytes());
    expected.extend(5u32.to_le_bytes()); // length including the NUL
    expected.extend(b"base\0");
    assert_eq!(bytes, expected);
}

#[test]
fn doubles_after_a_string_are_aligned_to_eight_from_the_body_start() {
    let pose = Pose { position: Point { x: 1.0, y: 2.0, z: 3.0 }, orientation: Quaternion::default() };
    let bytes = to_cdr(&PoseStamped { header: Header::new(Time::new(1, 2), "base"), pose }).unwrap();
    let mut expected = vec![0x00, 0x01, 0x00, 0x00];
    expected.extend(1i32.to_le_bytes());
    expected.extend(2u32.to_le_bytes());
    expected.extend(5u32.to_le_bytes());
    expected.extend(b"base\0");
    expected.extend([0u8; 7]); // body offset 17 -> 24
    expected.extend(le(&[1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0]));
    assert_eq!(bytes, expected);
}

#[test]
fn fixed_arrays_have_no_length_prefix_and_sequences_do() {
    let setpoint = ImpedanceSetpoint { stiffness: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0], ..Default::default() };
    let bytes = to_cdr(&setpoint).unwrap();
    // header: 8 (stamp) + 4 (length) + 1 (NUL) = 13, padded to 16; pose 56; two float64[6].
    assert_eq!(bytes.len(), 4 + 16 + 56 + 48 + 48);
    assert_eq!(&bytes[4 + 72..4 + 120], &le(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0])[..]);

    let joints = JointState { name: vec!["j".into()], position: vec![0.5], ..Default::default() };
    let bytes = to_cdr(&joints).unwrap();
    let mut expected = vec![0x00, 0x01, 0x00, 0x00];
    expected.extend([0u8; 8]); // stamp
    expected.extend(1u32.to_le_bytes()); // frame_id ""
    expected.push(0);
    expected.extend([0u8; 3]); // offset 13 -> 16
    expected.extend(1u32.to_le_bytes()); // name: 1 element
    expected.extend(2u32.to_le_bytes());
    expected.extend(b"j\0");
    expected.extend([0u8; 2]); // offset 26 -> 28
    expected.extend(1u32.to_le_bytes()); // position: 1 element, offset 32 is 8-aligned
    expected.extend(le(&[0.5]));
    expected.extend(0u32.to_le_bytes()); // velocity
    expected.extend(0u32.to_le_bytes()); // effort
    assert_eq!(bytes, expected);
}

fn round_trip<T: Serialize + DeserializeOwned + PartialEq + Debug>(value: T) {
    let bytes = to_cdr(&value).unwrap();
    let back: T = from_cdr(&bytes).unwrap();
    assert_eq!(back, value);
}

fn header() -> Header {
    Header::new(Time::new(1_700_000_000, 123_456_789), "fr3_link0")
}

#[test]
fn every_mirror_round_trips_through_cdr() {
    let p = Point { x: 0.5, y: -0.25, z: 0.125 };
    let q = Quaternion { x: 0.0, y: 0.0, z: std::f64::consts::FRAC_1_SQRT_2, w: std::f64::consts::FRAC_1_SQRT_2 };
    let v = Vector3 { x: 1.0, y: 2.0, z: -3.0 };
    let pose = Pose { position: p, orientation: q };
    let wrench = Wrench { force: v, torque: Vector3 { x: 0.1, y: 0.2, z: 0.3 } };
    round_trip(Time::new(-3, 999_999_999));
    round_trip(header());
    round_trip(p);
    round_trip(q);
    round_trip(v);
    round_trip(pose);
    round_trip(PoseStamped { header: header(), pose });
    round_trip(PointStamped { header: header(), point: p });
    round_trip(wrench);
    round_trip(WrenchStamped { header: header(), wrench });
    round_trip(JointState {
        header: header(),
        name: (1..=7).map(|i| format!("fr3_joint{i}")).collect(),
        position: vec![0.0, -0.78, 0.0, -2.36, 0.0, 1.57, 0.78],
        velocity: vec![0.1; 7],
        effort: vec![],
    });
    round_trip(LocateHoleGoal {
        map: "audio_socket".into(),
        initial_guess: p,
        map_orientation: q,
        base_height_known: true,
        base_height: 0.02,
        strategy: "informed".into(),
        max_touches: 60,
        initial_guess_sigma: 0.002,
        yaw_uncertainty: 0.17,
    });
    round_trip(LocateHoleResult {
        outcome: LocateHoleResult::NOT_FOUND,
        message: "touch budget spent".into(),
        hole_position: p,
        touches: 60,
        elapsed_s: 12.5,
        base_height: 0.019,
        hole_pose: PoseStamped { header: header(), pose },
        map_yaw: -0.05,
        map_yaw_spread: 0.002,
    });
    round_trip(TfMessage {
        transforms: vec![TransformStamped {
            header: header(),
            child_frame_id: "touch_locator/hole".into(),
            transform: Transform { translation: v, rotation: q },
        }],
    });
    round_trip(MarkerArray {
        markers: vec![Marker {
            header: header(),
            ns: "touches".into(),
            id: 3,
            kind: Marker::CUBE_LIST,
            pose,
            scale: v,
            color: ColorRGBA { r: 0.5, g: 0.25, b: 1.0, a: 1.0 },
            lifetime: RosDuration { sec: 1, nanosec: 5 },
            points: vec![p, p],
            colors: vec![ColorRGBA::default(); 2],
            texture: CompressedImage { header: header(), format: "png".into(), data: vec![1, 2, 3] },
            uv_coordinates: vec![UvCoordinate { u: 0.5, v: 0.25 }],
            mesh_file: MeshFile { filename: "a.stl".into(), data: vec![9] },
            ..Marker::default()
        }],
    });
    round_trip(LocateHoleFeedback {
        touch: 3,
        phase: "registration".into(),
        contact: p,
        region: -1,
        candidate_area: 1.5e-4,
        estimate: p,
        path_length: 0.25,
        yaw_hypotheses: 3,
        sensor_pauses: 2,
    });
    round_trip(ImpedanceSetpoint {
        header: header(),
        pose,
        stiffness: [200.0, 2000.0, 2000.0, 30.0, 30.0, 30.0],
        damping_ratio: [1.0; 6],
    });
    round_trip(Touch {
        header: header(),
        index: 4,
        target: p,
        contact: p,
        contact_found: true,
        region: 2,
        region_name: "hole".into(),
        force_n: 3.2,
        candidate_area: 2.0e-5,
        phase: "registration".into(),
    });
}

#[test]
fn point_stamped_is_geometry_msgs_point_stamped() {
    // geometry_msgs/msg/PointStamped.msg: `std_msgs/Header header`, `Point point`.
    let expected =
        vec![("std_msgs/Header".to_string(), "header".to_string()), ("geometry_msgs/Point".into(), "point".into())];
    assert_eq!(fields_of::<PointStamped>(), expected);
    let stamped = PointStamped { header: Header::new(Time::ZERO, "ab"), point: Point { x: 1.0, y: 2.0, z: 3.0 } };
    let bytes = to_cdr(&stamped).unwrap();
    // header: sec, nanosec, length 3, "ab\0", then padding to 8 from the body start (16).
    assert_eq!(bytes.len(), 4 + 16 + 24);
    assert_eq!(&bytes[4 + 16..], &le(&[1.0, 2.0, 3.0])[..]);
}

#[test]
fn big_endian_payloads_decode_too() {
    let mut payload = vec![0x00, 0x00, 0x00, 0x00];
    for v in [1.0f64, 2.0, 3.0] {
        payload.extend(v.to_be_bytes());
    }
    assert_eq!(from_cdr::<Point>(&payload).unwrap(), Point { x: 1.0, y: 2.0, z: 3.0 });
    assert!(from_cdr::<Point>(&payload[..2]).is_err());
    assert!(from_cdr::<Point>(&[0x00, 0x03, 0, 0]).is_err(), "PL_CDR is not a message encoding");
}

#[test]
fn outcome_codes_match_the_constants() {
    for (o, (_, _, code)) in Outcome::ALL.iter().zip(LocateHoleResult::CONSTANTS) {
        assert_eq!(o.code(), *code);
        assert_eq!(Outcome::from_code(*code), Some(*o));
    }
    assert_eq!(Outcome::from_code(7), None);
    let result = LocateHoleResult { outcome: 5, ..Default::default() };
    assert_eq!(result.outcome(), Some(Outcome::Canceled));
}

#[test]
#[allow(clippy::approx_constant)] // 0.7071 on purpose: a hand-typed value
fn quaternion_rules() {
    let zero = Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 };
    assert_eq!(zero.to_unit().unwrap(), UnitQuaternion::identity());
    assert_eq!(Quaternion::default().to_unit().unwrap(), UnitQuaternion::identity());
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let about_z = Quaternion { x: 0.0, y: 0.0, z: h, w: h }.to_unit().unwrap();
    assert!((about_z.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // Hand-typed 0.7071 is accepted and renormalized.
    let typed = Quaternion { x: 0.7071, y: 0.0, z: 0.0, w: 0.7071 }.to_unit().unwrap();
    assert!((typed.quaternion().norm() - 1.0).abs() < 1e-12);
    let scaled = Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 2.0 };
    assert!(matches!(scaled.to_unit(), Err(QuaternionError::NotUnit { norm, .. }) if norm == 2.0));
    let nan = Quaternion { x: f64::NAN, y: 0.0, z: 0.0, w: 1.0 };
    assert!(matches!(nan.to_unit(), Err(QuaternionError::NonFinite { .. })));
    let inf = Quaternion { x: 0.0, y: 0.0, z: 0.0, w: f64::INFINITY };
    assert!(inf.to_unit().is_err());
    assert!(nan.to_unit().unwrap_err().to_string().contains("non-finite"));
}

#[test]
fn nalgebra_conversions_round_trip() {
    let p = Point3::new(0.1, -0.2, 0.3);
    assert_eq!(Point3::from(Point::from(p)), p);
    let v = NVector3::new(1.0, 2.0, 3.0);
    assert_eq!(NVector3::from(Vector3::from(v)), v);
    let r = UnitQuaternion::from_euler_angles(0.1, -0.4, 2.0);
    let back = Quaternion::from(r).to_unit().unwrap();
    assert!(back.angle_to(&r) < 1e-12);
    let iso = nalgebra::Isometry3::from_parts(nalgebra::Translation3::new(0.4, 0.0, 0.5), r);
    let pose = Pose::from(iso);
    let again = pose.to_isometry().unwrap();
    assert!((again.translation.vector - iso.translation.vector).norm() < 1e-15);
    assert!(again.rotation.angle_to(&iso.rotation) < 1e-12);
    let bad = Pose { orientation: Quaternion { x: 1.0, y: 1.0, z: 0.0, w: 0.0 }, ..pose };
    assert!(bad.to_isometry().is_err());
    let wrench = Wrench { force: Vector3 { x: 0.0, y: 0.0, z: 5.0 }, torque: Vector3::default() };
    assert_eq!(wrench.to_vectors().0, NVector3::new(0.0, 0.0, 5.0));
}

/// Goals and results as every earlier version of the interface wrote them (bags keep them)
/// decode with the fields added since at 0, and the newest is read as itself.
#[test]
fn goals_and_results_of_every_version_decode() {
    let p = Point { x: 0.5, y: -0.25, z: 0.125 };
    let q = Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };
    let v1 = LocateHoleGoalV1 {
        map: "audio_socket".into(),
        initial_guess: p,
        map_orientation: q,
        base_height_known: true,
        base_height: 0.02,
        strategy: "robust".into(),
        max_touches: 60,
    };
    let v2 = LocateHoleGoalV2 { v1: v1.clone(), initial_guess_sigma: 0.003 };
    let newest = LocateHoleGoal { initial_guess_sigma: 0.003, yaw_uncertainty: 0.1, ..v1.clone().into() };
    let decoded = |bytes: Vec<u8>| LocateHoleGoal::from_cdr_any(&bytes).unwrap();
    assert_eq!(decoded(to_cdr(&v1).unwrap()), LocateHoleGoal { ..v1.clone().into() });
    assert_eq!(decoded(to_cdr(&v2).unwrap()), LocateHoleGoal { yaw_uncertainty: 0.0, ..newest.clone() });
    assert_eq!(decoded(to_cdr(&newest).unwrap()), newest);
    assert_eq!(decoded(to_cdr(&v1).unwrap()).initial_guess_sigma, 0.0);

    let r1 = LocateHoleResultV1 {
        outcome: LocateHoleResult::SUCCEEDED,
        message: "touched".into(),
        hole_position: p,
        touches: 7,
        elapsed_s: 3.5,
        base_height: 0.02,
    };
    let hole_pose = PoseStamped { header: header(), pose: Pose { position: p, orientation: q } };
    let r2 = LocateHoleResultV2 { v1: r1.clone(), hole_pose: hole_pose.clone() };
    let newest =
        LocateHoleResult { hole_pose: hole_pose.clone(), map_yaw: 0.07, map_yaw_spread: 0.01, ..r1.clone().into() };
    let decoded = |bytes: Vec<u8>| LocateHoleResult::from_cdr_any(&bytes).unwrap();
    assert_eq!(decoded(to_cdr(&r1).unwrap()), r1.clone().into());
    assert_eq!(decoded(to_cdr(&r2).unwrap()), LocateHoleResult { map_yaw: 0.0, map_yaw_spread: 0.0, ..newest.clone() });
    assert_eq!(decoded(to_cdr(&newest).unwrap()), newest);
}
