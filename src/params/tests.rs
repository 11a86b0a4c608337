use super::*;
use ros2_client::ParameterValue::{Boolean, Double, DoubleArray, Integer, IntegerArray, StringArray};
use std::io::Write;

fn s(text: &str) -> ParameterValue {
    ParameterValue::String(text.into())
}

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|a| a.to_string()).collect()
}

fn yaml_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".yaml").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    f
}

#[test]
fn defaults_are_the_specs() {
    let p = NodeParams::default();
    assert_eq!(p.search_params().sigma_d, 0.2);
    assert_eq!(p.search_params().n_d, 20);
    let decl = declarations();
    assert_eq!(decl.len(), SPECS.len());
    assert_eq!(decl.len(), 41);
    let get = |n: &str| decl.iter().find(|d| d.0 == n).map(|d| d.1.clone()).unwrap();
    assert_eq!(get("yaw_tolerance"), Double(0.0));
    assert_eq!(get("sigma_d"), Double(0.2));
    assert_eq!(get("n_d"), Integer(20));
    assert_eq!(get("strategy"), s("informed"));
    assert_eq!(get("controller"), s("generic"));
    assert_eq!(get("controller_name"), s(""));
    assert_eq!(get("workspace_min"), DoubleArray(vec![0.2, -0.6, 0.0]));
    assert_eq!(get("stiffness_service"), s(""));
    assert_eq!(get("wrench_topic"), s("/franka_robot_state_broadcaster/external_wrench_in_base_frame"));
    for (name, value, description) in &decl {
        assert!(!description.trim().is_empty() && description.contains("Range:"), "{name}");
        assert_eq!(p.check(name, value), Ok(()), "the default of {name} passes its own check");
    }
    assert!(spec("max_force").unwrap().describe().contains("(0, 100]"));
}

#[test]
fn values_in_range_are_taken() {
    let mut p = NodeParams::default();
    let table: &[(&str, ParameterValue)] = &[
        ("sigma_d", Double(0.0)),
        ("sigma_d", Double(1.0)),
        ("n_d", Integer(1)),
        ("n_d", Integer(200)),
        ("strategy", s("probabilistic")),
        ("max_touches", Integer(10_000)),
        ("max_force", Double(100.0)),
        ("clearance", Double(0.002)),
        ("normal_stiffness", Integer(300)), // an integer for a double is its value
        ("wrench_timeout", Double(1.0)),
        ("workspace_max", IntegerArray(vec![1, 1, 1])),
        ("gamma", Double(0.49)),
        ("force_sign", Double(1.0)),
        ("record_dir", s("/tmp/bags")),
        ("touches_topic", s("touches")),
        ("stiffness_service", s("/cartesian_impedance_example_controller/set_cartesian_stiffness")),
    ];
    for (name, value) in table {
        assert_eq!(p.set(name, value), Ok(()), "{name} = {value:?}");
        let expected = match value {
            Integer(i) if !matches!(*name, "n_d" | "max_touches") => Double(*i as f64),
            IntegerArray(a) => DoubleArray(a.iter().map(|&i| i as f64).collect()),
            v => v.clone(),
        };
        assert_eq!(p.get(name), Some(expected), "{name}");
    }
    assert_eq!(p.strategy, StrategyKind::Probabilistic);
    assert_eq!(p.normal_stiffness_npm, 300.0);
}

#[test]
fn refusals_give_a_reason_and_keep_the_old_value() {
    let table: &[(&str, ParameterValue, &str)] = &[
        ("sigma_d", s("0.3"), "expects a double"),
        ("sigma_d", Double(1.5), "out of range [0, 1]"),
        ("sigma_d", Double(f64::NAN), "out of range"),
        ("n_d", Integer(0), "out of range integer 1..=200"),
        ("n_d", Double(20.0), "expects an integer"),
        ("n_d", Integer(-1), "out of range"),
        ("max_touches", Integer(1 << 40), "out of range"),
        ("strategy", s("greedy"), "unknown strategy `greedy`"),
        ("strategy", Integer(1), "expects a strategy name"),
        ("force_threshold", Double(0.0), "out of range (0, 50]"),
        ("force_threshold", Double(20.0), "max_force (15 N) must exceed force_threshold (20 N)"),
        ("max_force", Double(3.0), "must exceed force_threshold"),
        ("max_force", Double(150.0), "out of range"),
        ("approach_speed", Double(0.1), "out of range"),
        ("travel_speed", Double(0.0), "out of range"),
        ("clearance", Double(0.001), "out of range"),
        ("normal_stiffness", Double(5000.0), "out of range"),
        ("lateral_stiffness", Double(9.0), "out of range"),
        ("wrench_timeout", Double(0.001), "out of range"),
        ("workspace_min", DoubleArray(vec![0.9, 0.0, 0.0]), "must be below workspace_max"),
        ("workspace_min", DoubleArray(vec![0.0, 0.0]), "is not 3 reals"),
        ("workspace_max", Double(0.8), "expects a double array"),
        ("workspace_max", DoubleArray(vec![0.0, 0.0, 9.0]), "is not 3 reals within ±1.5"),
        ("delta_r", Double(-1e-5), "out of range"),
        ("gamma", Double(0.5), "out of range (0, 0.5)"),
        ("delta_min", Double(0.0), "out of range"),
        ("maps_dir", s(""), "is not a path"),
        ("record_dir", Boolean(true), "expects a string"),
        ("force_sign", Double(0.5), "1.0 or -1.0"),
        ("wrench_topic", s(""), "is not a ROS name"),
        ("joint_states_topic", s("/joint states"), "is not a ROS name"),
        ("setpoint_topic", s("~/1x"), "is not a ROS name"),
        ("touches_topic", s("a//b"), "is not a ROS name"),
        ("stiffness_service", s("set stiffness"), "is not a ROS name"),
        ("hole_tolerance", Double(-0.001), "out of range"),
        ("hole_tolerance", Double(0.02), "out of range"),
        ("yaw_tolerance", Double(-0.01), "out of range"),
        ("yaw_tolerance", Double(0.6), "out of range"),
        ("object_frame", s("/touch_locator/object"), "is not a tf2 frame id"),
        ("hole_frame", s(""), "is not a tf2 frame id"),
        ("hole_frame", s("touch_locator/object"), "must differ"),
        ("object_frame", s("fr3_link0"), "is the robot base frame"),
        ("no_such", Double(1.0), "no such parameter"),
    ];
    for (name, value, reason) in table {
        let mut p = NodeParams::default();
        let err = p.set(name, value).unwrap_err().to_string();
        assert!(err.contains(&format!("`{name}`")) && err.contains(reason), "{name} = {value:?}: {err}");
        assert_eq!(p, NodeParams::default(), "{name}: old value kept");
        assert_eq!(NodeParams::default().check(name, value).map_err(|e| e.to_string()), Err(err));
    }
}

#[test]
fn apply_checks_relations_after_all_overrides() {
    let mut p = NodeParams::default();
    let raise = [("force_threshold".to_string(), Double(20.0)), ("max_force".to_string(), Double(40.0))];
    assert_eq!(p.apply("cli", &raise), Ok(vec![]));
    assert_eq!((p.force_threshold_n, p.max_force_n), (20.0, 40.0));

    let mut q = NodeParams::default();
    let bad = [("sigma_d".to_string(), Double(0.5)), ("max_force".to_string(), Double(2.0))];
    let err = q.apply("f.yaml", &bad).unwrap_err().to_string();
    assert!(err.starts_with("f.yaml: ") && err.contains("must exceed"), "{err}");
    assert_eq!(q, NodeParams::default(), "nothing applied");
    let err = q.apply("cli", &[("sigmad".to_string(), Double(0.5))]).unwrap_err().to_string();
    assert!(err.contains("cli: parameter `sigmad`"), "{err}");

    let builtin = [("use_sim_time".to_string(), Boolean(true))];
    assert_eq!(q.apply("cli", &builtin), Ok(builtin.to_vec()));
    let declared = q.values();
    assert_eq!(declared.len(), SPECS.len());
    assert_eq!(declared[0], ("sigma_d", Double(0.2)));
}

#[test]
fn yaml_typed_values() {
    assert_eq!(parse_param_value("0.3"), Ok(Double(0.3)));
    assert_eq!(parse_param_value("3e-5"), Ok(Double(3e-5)));
    assert_eq!(parse_param_value("20"), Ok(Integer(20)));
    assert_eq!(parse_param_value("-4"), Ok(Integer(-4)));
    assert_eq!(parse_param_value("true"), Ok(Boolean(true)));
    assert_eq!(parse_param_value("[1,2]"), Ok(IntegerArray(vec![1, 2])));
    assert_eq!(parse_param_value("[0.2, -0.6, 0]"), Ok(DoubleArray(vec![0.2, -0.6, 0.0])));
    assert_eq!(parse_param_value("[a, b]"), Ok(StringArray(vec!["a".into(), "b".into()])));
    assert_eq!(parse_param_value("[true, false]"), Ok(ParameterValue::BooleanArray(vec![true, false])));
    assert_eq!(parse_param_value("informed"), Ok(s("informed")));
    assert_eq!(parse_param_value("'20'"), Ok(s("20")));
    assert_eq!(parse_param_value("/joint_states"), Ok(s("/joint_states")));
    assert_eq!(parse_param_value("~/touches"), Ok(s("~/touches")));
    assert_eq!(parse_param_value(""), Ok(s("")));
    assert!(parse_param_value("[1, a]").unwrap_err().contains("array elements"));
    assert!(parse_param_value("[]").is_err());
    assert!(parse_param_value("{a: 1}").is_err());
    assert!(parse_param_value("~").is_err());
}

#[test]
fn ros_args_sections_params_and_remaps() {
    let parsed = parse_ros_args(&args(&[
        "run",
        "--verbose",
        "--ros-args",
        "-p",
        "sigma_d:=0.3",
        "--param",
        "strategy:=paper",
        "-p",
        "touch_locator:n_d:=30",
        "-p",
        "other:n_d:=5",
        "--params-file",
        "config/touch_locator.yaml",
        "-r",
        "/joint_states:=/franka/joint_states",
        "-r",
        "__ns:=/robot",
        "--remap",
        "touch_locator:__node:=locator",
        "--log-level",
        "debug",
        "--disable-rosout-logs",
        "--",
        "--map",
        "x",
    ]))
    .unwrap();
    assert_eq!(parsed.user_args, args(&["run", "--verbose", "--map", "x"]));
    assert_eq!(
        parsed.param_overrides("touch_locator"),
        vec![("sigma_d".into(), Double(0.3)), ("strategy".into(), s("paper")), ("n_d".into(), Integer(30))]
    );
    assert_eq!(parsed.params_files, vec![std::path::PathBuf::from("config/touch_locator.yaml")]);
    assert_eq!(parsed.remap_name("touch_locator", "/joint_states"), "/franka/joint_states");
    assert_eq!(parsed.remap_name("touch_locator", "/other"), "/other");
    assert_eq!(parsed.namespace("touch_locator"), "/robot");
    assert_eq!(parsed.node_name("touch_locator"), "locator");
    assert_eq!(parsed.node_name("someone_else"), "someone_else");
    assert_eq!(parsed.log_levels, args(&["debug"]));
}

#[test]
fn ros_args_without_ros_section_and_legacy_forms() {
    let parsed = parse_ros_args(&args(&["-p", "x:=1", "__ns:=/a", "__node:=b"])).unwrap();
    assert_eq!(parsed.user_args, args(&["-p", "x:=1"]), "-p outside --ros-args is the program's");
    assert_eq!((parsed.namespace("n"), parsed.node_name("n")), ("/a", "b"));
    // Two sections, the second unterminated.
    let parsed = parse_ros_args(&args(&["--ros-args", "-p", "a:=1", "--", "u", "--ros-args", "-p", "b:=x"])).unwrap();
    assert_eq!(parsed.user_args, args(&["u"]));
    assert_eq!(parsed.param_overrides("n"), vec![("a".into(), Integer(1)), ("b".into(), s("x"))]);
    assert_eq!(parse_ros_args(&[]).unwrap(), RosArgs::default());
}

#[test]
fn ros_args_errors() {
    for (list, reason) in [
        (&["--ros-args", "-p"][..], "`-p` needs a value"),
        (&["--ros-args", "-p", "sigma_d=0.3"], "expected [node:]name:=value"),
        (&["--ros-args", "-p", ":=1"], "expected"),
        (&["--ros-args", "-p", "a:=[1, x]"], "parameter `a`"),
        (&["--ros-args", "-r", "__ns:=robot"], "not a valid value for `__ns`"),
        (&["--ros-args", "-r", "__node:=a/b"], "not a valid value for `__node`"),
        (&["--ros-args", "--params-file"], "needs a value"),
        (&["--ros-args", "--frobnicate"], "unknown ROS argument `--frobnicate`"),
    ] {
        let err = parse_ros_args(&args(list)).unwrap_err().to_string();
        assert!(err.contains(reason), "{list:?}: {err}");
    }
}

#[test]
fn the_bundled_config_holds_every_default() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/touch_locator.yaml");
    let loaded = load_params_file(path, "touch_locator").unwrap();
    let names: Vec<_> = loaded.iter().map(|(n, _)| n.as_str()).collect();
    let spec_names: Vec<_> = SPECS.iter().map(|s| s.name).collect();
    assert_eq!(names, spec_names, "every parameter, in declaration order");
    let mut p = NodeParams::default();
    p.apply(path, &loaded).unwrap();
    assert_eq!(p, NodeParams::default());
    for (name, value) in &loaded {
        assert_eq!(Some(value), NodeParams::default().get(name).as_ref(), "{name} as declared");
    }
    assert_eq!(load_params_file(path, "/robot/touch_locator").unwrap(), vec![], "not in the root namespace");
}

#[test]
fn params_file_namespaces_and_wildcards() {
    let f = yaml_file(
        "/**:\n  ros__parameters:\n    use_sim_time: true\n    n_d: 10\n\
         other_node:\n  ros__parameters:\n    anything: 1\n\
         robot:\n  touch_locator:\n    ros__parameters:\n      n_d: 30\n\
         /robot/*:\n  ros__parameters:\n    sigma_d: 0.4\n\
         /**/touch_locator:\n  ros__parameters:\n    strategy: random\n",
    );
    let got = load_params_file(f.path(), "/robot/touch_locator").unwrap();
    assert_eq!(
        got,
        vec![
            ("use_sim_time".into(), Boolean(true)),
            ("n_d".into(), Integer(10)),
            ("n_d".into(), Integer(30)),
            ("sigma_d".into(), Double(0.4)),
            ("strategy".into(), s("random")),
        ]
    );
    let mut p = NodeParams::default();
    assert_eq!(p.apply("f", &got), Ok(vec![("use_sim_time".into(), Boolean(true))]));
    assert_eq!((p.n_d, p.sigma_d, p.strategy), (30, 0.4, StrategyKind::Random));
    let root = load_params_file(f.path(), "touch_locator").unwrap();
    assert_eq!(root.len(), 3, "/** and /**/touch_locator only: {root:?}");
}

#[test]
fn params_file_errors_name_the_file_and_the_parameter() {
    let f = yaml_file("touch_locator:\n  ros__parameters:\n    sigma_d: 0.2\n    sigmad: 0.3\n");
    let file = f.path().display().to_string();
    let err = load_params_file(f.path(), "touch_locator").unwrap_err().to_string();
    assert_eq!(err, format!("{file}: parameter `sigmad`: not a parameter of node /touch_locator"));
    assert!(load_params_file(f.path(), "elsewhere").unwrap().is_empty(), "other nodes' sections are skipped");

    for (text, reason) in [
        ("touch_locator:\n  ros__parameters:\n    record_dir:\n", "parameter `record_dir`: has no value"),
        ("touch_locator:\n  ros__parameters:\n    n_d: []\n", "parameter `n_d`: an empty array"),
        ("touch_locator:\n  ros__parameters:\n    a: {b: 1}\n", "parameter `a.b`: not a parameter"),
        ("touch_locator:\n  ros__parameters: 3\n", "must be a mapping"),
        ("touch_locator:\n  sigma_d: 0.2\n", "`/touch_locator/sigma_d` is not a node or namespace"),
        ("- a\n- b\n", "expected a mapping of node names"),
        ("a: [\n", "not YAML"),
    ] {
        let f = yaml_file(text);
        let err = load_params_file(f.path(), "touch_locator").unwrap_err().to_string();
        assert!(err.starts_with(&f.path().display().to_string()) && err.contains(reason), "{text:?}: {err}");
    }
    let err = load_params_file("/nonexistent/p.yaml", "touch_locator").unwrap_err().to_string();
    assert!(err.starts_with("/nonexistent/p.yaml: "), "{err}");
    // A device or a FIFO is refused before it is read (/dev/zero never ends; a FIFO blocks).
    let err = load_params_file("/dev/zero", "touch_locator").unwrap_err().to_string();
    assert_eq!(err, "/dev/zero: not a regular file");

    // Values are checked when applied, naming the file.
    let f = yaml_file("touch_locator:\n  ros__parameters:\n    sigma_d: high\n");
    let loaded = load_params_file(f.path(), "touch_locator").unwrap();
    let err = NodeParams::default().apply(&f.path().display().to_string(), &loaded).unwrap_err().to_string();
    assert!(err.contains("parameter `sigma_d`: expects a double, got string \"high\""), "{err}");
}

#[test]
fn ros_names() {
    for ok in ["/joint_states", "joint_states", "~/touches", "/a/b_c/d1", "_x"] {
        assert!(is_ros_name(ok), "{ok}");
    }
    for bad in ["", "/", "~", "a//b", "a/", "1a", "/a b", "~x", "a-b"] {
        assert!(!is_ros_name(bad), "{bad}");
    }
}

/// `config/touch_locator.yaml` is the table's own rendering: a default, range or description
/// changed in the core without regenerating it (`touch_locator params > config/touch_locator.yaml`)
/// fails here.
#[test]
fn the_bundled_config_is_the_table_rendered() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/touch_locator.yaml");
    let committed = std::fs::read_to_string(path).unwrap();
    assert_eq!(
        committed,
        params_file_text(),
        "{path} drifted from the parameter table: regenerate it with `touch_locator params`"
    );
    // And it loads back to exactly the defaults.
    let values = load_params_file(path, "touch_locator").unwrap();
    let mut p = NodeParams { sigma_d: 0.9, ..NodeParams::default() };
    p.apply(path, &values).unwrap();
    assert_eq!(p, NodeParams::default());
}

#[test]
fn bag_params_round_trip_through_yaml() {
    let p = NodeParams { sigma_d: 0.1 + 0.2, max_touches: 17, record_dir: "/tmp/x".into(), ..NodeParams::default() };
    assert_eq!(NodeParams::from_yaml(&p.to_yaml()).unwrap(), p);
}

/// Every strategy can be the default now that the node slides; an unknown one and a bogus
/// `--log-level` are refused.
#[test]
fn a_default_strategy_is_any_known_one() {
    for strategy in ["spiral", "combined", "paper"] {
        assert!(NodeParams::default().set("strategy", &s(strategy)).is_ok(), "{strategy}");
    }
    let err = NodeParams::default().set("strategy", &s("psychic")).unwrap_err().to_string();
    assert!(err.contains("psychic"), "{err}");
    let err = parse_ros_args(&args(&["--ros-args", "--log-level", "bogus"])).unwrap_err().to_string();
    assert!(err.contains("not a level"), "{err}");
    assert!(parse_ros_args(&args(&["--ros-args", "--log-level", "rcl:=DEBUG"])).is_ok());
}

/// The ready params file of every controller profile loads, names its profile, and leaves
/// every other parameter at its default.
#[test]
fn each_controller_profile_has_a_ready_params_file() {
    for name in crate::params::controller::NAMES.iter().filter(|n| **n != "generic") {
        let path = format!("{}/config/controller_{name}.yaml", env!("CARGO_MANIFEST_DIR"));
        let loaded = load_params_file(&path, "touch_locator").unwrap_or_else(|e| panic!("{path}: {e}"));
        let mut p = NodeParams::default();
        p.apply(&path, &loaded).unwrap();
        assert_eq!(p.controller, *name);
        assert_eq!(NodeParams { controller: "generic".into(), ..p.clone() }, NodeParams::default(), "{path}");
        assert_eq!(crate::params::controller::NAMES[p.controller_profile("fr3_link0").kind as usize], *name);
    }
}
