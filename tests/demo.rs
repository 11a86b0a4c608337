//! The demo supervises its children: a bad fault is refused before anything starts, a child
//! that dies ends the demo at once with its status and its log's last lines, and SIGINT stops
//! the node and the sim before the demo exits non-zero. Opens DDS participants: run only in a
//! private network namespace (tests/run.sh, or /work/shared/bin/netns-run).

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const EXE: &str = env!("CARGO_BIN_EXE_touch_locator");

/// The demo on a ROS domain of the test's own.
fn demo(domain: u16, args: &[&str]) -> Command {
    let mut c = Command::new(EXE);
    c.arg("demo")
        .arg("--maps-dir")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/maps"))
        .args(args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .stdin(Stdio::null());
    c
}

/// Processes other than a demo whose command line holds `needle` (the sim carries the demo's
/// seed).
fn processes_with(needle: &str) -> Vec<u32> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(pid) = e.file_name().to_string_lossy().parse::<u32>() else { continue };
        let Ok(cmd) = std::fs::read(e.path().join("cmdline")) else { continue };
        let cmd = String::from_utf8_lossy(&cmd).replace('\0', " ");
        if cmd.contains(needle) && cmd.contains("touch_locator") && !cmd.contains(" demo ") && pid != std::process::id()
        {
            out.push(pid);
        }
    }
    out
}

/// The demo opens DDS participants: outside a private network namespace a test says so and
/// does nothing.
fn outside_private_netns() -> bool {
    let outside = !touch_locator::tools::demo::in_private_netns();
    if outside {
        eprintln!("skipped: not in a private network namespace");
    }
    outside
}

#[test]
fn demo_refuses_a_bad_fault_before_starting_anything() {
    if outside_private_netns() {
        return;
    }
    let out = demo(61, &["--fault", "bogus", "--no-record", "--seed", "4101"]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--fault") && err.contains("bogus"), "{err}");
    assert!(processes_with("--seed 4101").is_empty(), "children were started");
}

#[test]
fn demo_ends_when_its_node_dies_with_the_status_and_log() {
    if outside_private_netns() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    // n_d = 0 is out of range: the node refuses to start.
    let out = demo(62, &["--param", "n_d:=0", "--seed", "4102", "--record-dir", dir.path().to_str().unwrap()])
        .output()
        .unwrap();
    let took = started.elapsed();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("the node exited during the demo"), "{err}");
    assert!(err.contains("n_d"), "the log's last lines name the parameter: {err}");
    assert!(took < Duration::from_secs(30), "took {took:?}");
    assert!(processes_with("--seed 4102").is_empty(), "the sim is still running");
    assert!(processes_with("n_d:=0").is_empty(), "the node is still running");
}

#[test]
fn demo_stops_its_children_on_sigint() {
    if outside_private_netns() {
        return;
    }
    // The clearance marks the node's command line, the seed the sim's.
    let args = ["--no-record", "--seed", "4103", "--param", "clearance:=0.0051"];
    let mut child = demo(63, &args).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(30);
    let up = || !processes_with("--seed 4103 ").is_empty() && !processes_with("clearance:=0.0051").is_empty();
    while !up() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(100));
    }
    std::thread::sleep(Duration::from_secs(2));
    let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
    let status = child.wait().unwrap();
    assert!(!status.success(), "an interrupted demo exits non-zero");
    let mut err = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert!(err.contains("interrupted"), "{err}");
    assert!(processes_with("--seed 4103 ").is_empty(), "the sim left running");
    assert!(processes_with("clearance:=0.0051").is_empty(), "the node left running");
}

/// A recording that leaves no bag is an error, naming the folder: the demo records into a
/// folder it can see but the node cannot write (a read-only bind mount, in a mount namespace
/// of the test's own; skipped where `unshare -m` is not allowed). `--verbose` logs to the
/// terminal: otherwise the demo's own log file, in the same folder, is refused first (a clear
/// error of its own, "log file …: Read-only file system").
#[test]
fn demo_says_so_when_no_bag_was_written() {
    if outside_private_netns() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let probe = Command::new("unshare").args(["-m", "true"]).status();
    if !probe.is_ok_and(|s| s.success()) {
        eprintln!("skipped: no mount namespace here (unshare -m)");
        return;
    }
    let inner = demo(64, &["--verbose", "--seed", "4104", "--max-touches", "1", "--record-dir", d]);
    let mut c = Command::new("unshare");
    c.args([
        "-m",
        "sh",
        "-c",
        r#"mount --bind "$1" "$1" && mount -o remount,bind,ro "$1" "$1" && shift && exec "$@""#,
        "sh",
        d,
    ])
    .arg(inner.get_program())
    .args(inner.get_args())
    .envs(inner.get_envs().filter_map(|(k, v)| Some((k, v?))))
    .stdin(Stdio::null());
    let out = c.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "the demo exited 0 without a bag: {err}");
    assert!(err.contains(&format!("no bag was written to {d}")), "{err}");
    assert!(std::fs::read_dir(d).unwrap().next().is_none(), "the folder stayed empty");
    assert!(processes_with("--seed 4104").is_empty(), "the sim is still running");
}
