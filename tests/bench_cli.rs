//! `touch_locator bench --map`: a user's own map file, beside the bundled names; its rows
//! name the file, and a broken file's error names the file and the field.

use std::process::Command;

const EXE: &str = env!("CARGO_BIN_EXE_touch_locator");

fn bench(args: &[&str]) -> std::process::Output {
    Command::new(EXE)
        .arg("bench")
        .arg("--maps-dir")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/maps"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn a_map_file_outside_maps_is_benched_and_named_by_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/audio_socket.yaml")).unwrap();
    let mine = dir.path().join("my_socket.yaml");
    std::fs::write(&mine, text.replace("name: audio_socket", "name: my_socket")).unwrap();
    let maps = format!("{},taskboard_probe", mine.display());
    let out = bench(&["--map", &maps, "--trials", "3", "--strategy", "informed", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    let named: Vec<(String, String)> = rows
        .iter()
        .map(|r| (r["scenario"].as_str().unwrap().to_string(), r["map"].as_str().unwrap().to_string()))
        .collect();
    let file = mine.display().to_string();
    // known, unknown, the noise models and the vision-prior ones apply to any map; the
    // bundled map keeps its own scenarios.
    let any =
        ["known", "unknown", "noisy", "noisy_085", "noisy_position", "noisy_scale", "yaw_5", "yaw_20", "prior_2mm"];
    for sc in any.into_iter().chain(["prior_2mm_unused", "prior_5mm", "prior_5mm_unused"]) {
        assert!(named.contains(&(sc.to_string(), file.clone())), "{sc}: {named:?}");
    }
    assert!(named.contains(&("known".into(), "taskboard_probe".into())), "{named:?}");
    assert!(!named.iter().any(|(sc, m)| sc.starts_with("sliding") && *m == file), "{named:?}");
    for r in rows {
        // `informed` is exact: the noise models may break it (that is `robust`'s job), and so
        // may a yaw it is not told of.
        let sc = r["scenario"].as_str().unwrap();
        if !sc.starts_with("noisy") && sc != "yaw_5_unknown" {
            assert_eq!(r["success_rate"].as_f64(), Some(1.0), "{r}");
        }
        let (p99, max) = (r["decision_p99_us"].as_f64().unwrap(), r["decision_max_us"].as_f64().unwrap());
        assert!(p99 > 0.0 && p99 <= max, "{r}");
    }
}

#[test]
fn a_broken_map_file_or_an_unknown_name_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/audio_socket.yaml")).unwrap();
    let broken = dir.path().join("broken.yaml");
    std::fs::write(&broken, text.replace("resolution: 0.0001 ", "resolution: -0.0001 ")).unwrap();
    let out = bench(&["--map", broken.to_str().unwrap(), "--trials", "1"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(broken.to_str().unwrap()) && err.contains("`resolution`"), "{err}");

    let out = bench(&["--map", "no_such_map", "--trials", "1"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--map no_such_map: not a bundled map"), "{err}");
}

/// `bench | head -1`: the reader closes the pipe after a line; the bench ends with status 0
/// and says nothing of a broken pipe (no "Error:", no backtrace).
#[test]
fn a_reader_that_leaves_early_is_not_an_error() {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(EXE)
        .arg("bench")
        .arg("--maps-dir")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/maps"))
        .args(["--trials", "2", "--strategy", "informed", "--scenario", "known,unknown"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read nothing and close: every line the bench then writes meets a closed pipe.
    drop(child.stdout.take());
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    let status = child.wait().unwrap();
    assert!(status.success(), "status {status}: {err}");
    assert!(!err.contains("Error") && !err.contains("panicked") && !err.contains("Broken pipe"), "{err}");
}

/// `touch_locator book`: builds a map's book beside it, `--check` confirms its figures, an
/// edit of the map makes the map's load fail naming the rebuild, and the rebuild itself runs
/// over the stale book.
#[test]
fn a_book_is_built_checked_and_rebuilt_after_the_map_changes() {
    let book = |args: &[&str]| Command::new(EXE).arg("book").args(args).output().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("part.yaml");
    let yaml = "name: part\nresolution: 0.001\nsize: [0.03, 0.03]\ngoal: hole\nbase_name: table\nregions:\n  \
                - {name: boss, height: 0.004, shape: {circle: {center: [0.015, 0.015], radius: 0.008}}}\n  \
                - {name: hole, height: 0.002, shape: {circle: {center: [0.015, 0.015], radius: 0.0015}}}\n";
    std::fs::write(&map, yaml).unwrap();
    let m = map.display().to_string();
    let out = book(&["--check", &m]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("no opening book"));
    let out = book(&[&m, "--candidates", "8"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let said = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(said.contains("part.book.yaml") && said.contains("->"), "{said}");
    assert!(dir.path().join("part.book.yaml").is_file());
    let out = book(&["--check", &m]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("with"), "{}", String::from_utf8_lossy(&out.stdout));
    // A deep book (the rollout of the rollout at sets of 50 cells or more) says so, and checks.
    let out = book(&[&m, "--candidates", "8", "--deep-cells", "50", "--deep-candidates", "4", "--deep-inner", "2"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(dir.path().join("part.book.yaml")).unwrap();
    assert!(text.contains("deep:\n    cells: 50\n    candidates: 4\n    inner: 2"), "{text}");
    assert!(book(&["--check", &m]).status.success());
    let out = book(&[&m, "--deep-cells", "50", "--deep-inner", "0"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--deep-inner"));
    // The deep pass's own settings without the pass: refused, not ignored.
    let out = book(&[&m, "--deep-inner", "4"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--deep-cells"));
    // The map edited: loading it fails naming the rebuild (the deep book's with its flags);
    // the rebuild runs.
    std::fs::write(&map, yaml.replace("0.0015", "0.002")).unwrap();
    let out = bench(&["--map", &m, "--trials", "1", "--strategy", "informed", "--scenario", "known"]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let flags = "--candidates 8 --min-cells 1 --deep-cells 50 --deep-candidates 4 --deep-inner 2";
    assert!(
        !out.status.success() && err.contains(&format!("rebuild it with `touch_locator book {m} {flags}`")),
        "{err}"
    );
    let out = book(&[&m, "--candidates", "8"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::write(&map, yaml).unwrap();
    let out = bench(&["--map", &m, "--trials", "1", "--strategy", "informed", "--scenario", "known"]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success() && err.contains(&format!("rebuild it with `touch_locator book {m}`")), "{err}");
    let out = book(&[&m, "--candidates", "8"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = bench(&["--map", &m, "--trials", "3", "--strategy", "informed", "--scenario", "known"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}
