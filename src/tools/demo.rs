//! `touch_locator demo`: a whole simulated search on one machine.
//!
//! Starts the simulated FR3 (`touch_locator sim`) and the node (`touch_locator node`) as
//! child processes, then plays the task planner: calls `locate_hole` with the sim's initial
//! guess, prints every touch and the result, and judges it against the sim's ground truth.
//! DDS stays on this machine: the demo runs in a private network namespace (it makes one
//! itself when started as root outside one) and every participant is bound to loopback.

use super::client::{self, Children, ClientNode};
use crate::map::Map;
use crate::msgs::{LocateHoleResult, Point, PointStamped, Touch};
use crate::ros::context::{latched_qos, make_context, reliable_qos};
use crate::sim::node::base_from_map;
use anyhow::{bail, Context as _, Result};
use nalgebra::Point3;
use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

/// What the demo runs.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    pub map: String,
    pub maps_dir: PathBuf,
    pub strategy: String,
    pub seed: u64,
    pub unknown_height: bool,
    pub time_scale: f64,
    /// Extra arguments for the sim (faults, noise).
    pub sim_args: Vec<String>,
    /// Extra `-p name:=value` for the node.
    pub node_params: Vec<String>,
    pub max_touches: u32,
    /// The goal's `yaw_uncertainty` (rad).
    pub yaw_uncertainty_rad: f64,
    /// Folder the node records the goal's bag into (`None`: no bag).
    pub record_dir: Option<PathBuf>,
    /// Cancel the goal after this many touches.
    pub cancel_after: Option<u32>,
    /// Where the node's and the sim's logs go (`None`: the terminal).
    pub log_file: Option<PathBuf>,
}

/// How the demo went, for the caller to judge.
#[derive(Debug, Clone)]
pub struct DemoReport {
    pub result: LocateHoleResult,
    pub true_hole: Option<Point3<f64>>,
    /// Distance of `hole_position` from the true hole centre, in the map plane (m).
    pub error_m: Option<f64>,
    pub inside_true_hole: bool,
    /// Distance of the hole frame (`hole_pose`) from the true hole centre, in the map plane (m).
    pub frame_error_m: Option<f64>,
    pub wall_s: f64,
    /// The goal's bag, when recording.
    pub bag: Option<PathBuf>,
    /// The node's and the sim's log, when not on the terminal.
    pub log_file: Option<PathBuf>,
}

/// Whether this process sees only the loopback interface (a private network namespace).
/// `/proc/net/dev` follows the namespace; `/sys/class/net` does not unless sysfs is remounted.
pub fn in_private_netns() -> bool {
    std::fs::read_to_string("/proc/net/dev")
        .map(|s| s.lines().skip(2).filter_map(|l| l.split(':').next()).all(|name| name.trim() == "lo"))
        .unwrap_or(false)
}

/// Re-executes this command inside a fresh loopback-only network namespace (needs root).
pub fn reexec_in_private_netns() -> Result<std::process::ExitStatus> {
    let exe = std::env::current_exe().context("cannot find this executable")?;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let script = "ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec \"$@\"";
    // Marks the child so that a namespace check that goes wrong cannot recurse.
    if std::env::var_os("TOUCH_LOCATOR_NETNS").is_some() {
        anyhow::bail!("already re-executed in a private network namespace, yet other interfaces are visible");
    }
    let mut child = Command::new("unshare")
        .env("TOUCH_LOCATOR_NETNS", "1")
        .args(["-n", "sh", "-c", script, "touch_locator-netns"])
        .arg(exe)
        .args(args)
        .spawn()
        .context("unshare -n (a private network namespace needs root; or run the demo under netns-run)")?;
    // `sh -c 'exec ...'` keeps the pid: a signal to it reaches the re-executed command, which
    // stops its own children. Without this a SIGINT or SIGTERM to this process would end it
    // alone and leave the command, the node and the sim running in their namespace.
    let pid = child.id().to_string();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait());
    });
    let rt = tokio::runtime::Builder::new_current_thread().enable_all().build()?;
    rt.block_on(async {
        use tokio::signal::unix::{signal, SignalKind};
        let (mut int, mut term) = (signal(SignalKind::interrupt())?, signal(SignalKind::terminate())?);
        let forward = |sig: &str| {
            let _ = Command::new("kill").arg(sig).arg(&pid).status();
        };
        loop {
            tokio::select! {
                _ = int.recv() => forward("-INT"),
                _ = term.recv() => forward("-TERM"),
                _ = tokio::time::sleep(Duration::from_millis(50)) => {
                    if let Ok(status) = rx.try_recv() {
                        return status.context("waiting for the re-executed command");
                    }
                }
            }
        }
    })
}

/// Runs the demo; call it inside a private network namespace.
pub async fn run_demo(opts: DemoOptions) -> Result<DemoReport> {
    let map_path = Map::resolve(&opts.map, &opts.maps_dir);
    let map = Map::load(&map_path)?;
    let (mut goal, z0) = client::sim_goal(&map, &opts.map, !opts.unknown_height)?;
    goal.strategy = opts.strategy.clone();
    goal.max_touches = opts.max_touches;
    goal.yaw_uncertainty = opts.yaw_uncertainty_rad;
    if let Some(i) = opts.sim_args.iter().position(|a| a == "--fault") {
        let text = opts.sim_args.get(i + 1).map_or("", String::as_str);
        text.parse::<crate::sim::node::Fault>().map_err(|e| anyhow::anyhow!("--fault: {e}"))?;
    }
    let mut children = start_children(&opts, &map_path, z0)?;
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())?;
    // The search races the children and the signals: a child that dies ends the demo with
    // its status and its last log lines; SIGINT or SIGTERM stops the children (on drop) first.
    let report = tokio::select! {
        r = search(&opts, &map, goal, z0) => r?,
        (who, status) = watch(&mut children) => {
            bail!("the {who} exited during the demo ({status}){}", log_tail(opts.log_file.as_deref()))
        }
        _ = tokio::signal::ctrl_c() => bail!("interrupted (SIGINT): the node and the sim were stopped"),
        _ = term.recv() => bail!("terminated (SIGTERM): the node and the sim were stopped"),
    };
    if let (Some(dir), None) = (&opts.record_dir, &report.bag) {
        bail!(
            "no bag was written to {} (the node's log says why{})",
            dir.display(),
            log_tail(opts.log_file.as_deref())
        );
    }
    Ok(report)
}

/// The goal through the action, once the node and the sim are up.
async fn search(opts: &DemoOptions, map: &Map, goal: crate::msgs::LocateHoleGoal, z0: f64) -> Result<DemoReport> {
    let context = make_context(true)?;
    let mut node = ClientNode::new(&context, "touch_locator_demo")?;
    let truth_sub = node.subscribe::<PointStamped>("/touch_locator_sim/true_hole", latched_qos())?;
    let touches_sub = node.subscribe::<Touch>("/touch_locator/touches", reliable_qos(100))?;
    let action = node.locate_hole_client("/touch_locator/locate_hole")?;
    println!(
        "demo: map `{}`, strategy `{}`, seed {}, base height {}",
        map.name,
        if opts.strategy.is_empty() { "informed" } else { &opts.strategy },
        opts.seed,
        if opts.unknown_height { "unknown".to_string() } else { format!("{z0:.4} m") }
    );
    let g = &goal.initial_guess;
    println!("demo: calling locate_hole from ({:.4}, {:.4}, {:.4})", g.x, g.y, g.z);
    let started = Instant::now();
    // The node and the sim take a moment to start and be discovered: send_goal retries.
    let (goal_id, answer) = client::send_goal(&action, &goal, Duration::from_secs(60)).await?;
    if !answer.accepted {
        bail!("the node rejected the goal");
    }
    let run = client::follow_goal(&action, goal_id, Some(&touches_sub), Duration::from_secs(600), |t| {
        if opts.cancel_after.is_some_and(|n| t.index == n) {
            println!("demo: canceling the goal after touch {}", t.index);
            if let Err(e) = action.cancel_goal(goal_id) {
                eprintln!("demo: cancel not sent: {e:?}");
            }
        }
        print_touch(t);
    })
    .await?;
    // The truth is latched (and republished every second).
    let true_hole = client::next_message(&truth_sub, Duration::from_secs(5))
        .await
        .map(|p| Point3::new(p.point.x, p.point.y, p.point.z));
    let wall_s = started.elapsed().as_secs_f64();
    let (error_m, inside_true_hole) = judge(map, &run.result, true_hole);
    let frame_error_m = true_hole.map(|t| in_plane(map, t, run.result.hole_pose.pose.position.into()));
    let bag = opts.record_dir.as_deref().and_then(|d| newest_bag(d, started));
    let log_file = opts.log_file.clone();
    Ok(DemoReport { result: run.result, true_hole, error_m, inside_true_hole, frame_error_m, wall_s, bag, log_file })
}

/// The first child to exit, with its status.
async fn watch(children: &mut Children) -> (String, std::process::ExitStatus) {
    loop {
        if let Some(exited) = children.exited() {
            return exited;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// The last lines of the children's log, for an error message ("" without a log file).
fn log_tail(log: Option<&std::path::Path>) -> String {
    let Some(text) = log.and_then(|p| std::fs::read_to_string(p).ok()) else { return String::new() };
    let lines: Vec<&str> = text.lines().collect();
    let tail = lines[lines.len().saturating_sub(8)..].join("\n  ");
    format!("; the last lines of {}:\n  {tail}", log.map_or(String::new(), |p| p.display().to_string()))
}

/// Starts the simulated FR3 and the node, their logs into the demo's log file if it has one.
fn start_children(opts: &DemoOptions, map_path: &std::path::Path, z0: f64) -> Result<Children> {
    let exe = std::env::current_exe().context("cannot find this executable")?;
    let sim_args = client::sim_args(map_path, opts.seed, z0, opts.time_scale, &opts.sim_args);
    let mut node_params = opts.node_params.clone();
    // The node reads maps only under maps_dir and map_dirs: a map given by path is allowed there.
    if let Some(dir) = map_path.parent().and_then(|d| d.canonicalize().ok()) {
        node_params.insert(0, format!("map_dirs:=[{:?}]", dir.display().to_string()));
    }
    if let Some(dir) = &opts.record_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("bag folder {}", dir.display()))?;
        let dir = dir.canonicalize().unwrap_or_else(|_| dir.clone());
        node_params.insert(0, format!("record_dir:={}", dir.display()));
    }
    let node_args = client::node_args(&opts.maps_dir, &node_params);
    let log = match &opts.log_file {
        Some(path) => {
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).with_context(|| format!("log folder {}", dir.display()))?;
            }
            println!("demo: the node's and the sim's logs go to {} (-v shows them here)", path.display());
            Some(std::fs::File::create(path).with_context(|| format!("log file {}", path.display()))?)
        }
        None => None,
    };
    let mut children = Children::default();
    children.spawn_logged("simulated FR3", &exe, &sim_args, &[], log.as_ref())?;
    children.spawn_logged("node", &exe, &node_args, &[], log.as_ref())?;
    Ok(children)
}

fn print_touch(t: &Touch) {
    let c = &t.contact;
    println!(
        "  touch {:>2}: contact ({:.4}, {:.4}, {:.4}) on `{}`  [{}]  {:.1} N, {:.2} mm² left",
        t.index,
        c.x,
        c.y,
        c.z,
        t.region_name,
        t.phase,
        t.force_n,
        t.candidate_area * 1e6
    );
}

/// How far `hole_position` lies from the true hole centre in the map plane, and whether it
/// is inside the true hole.
fn judge(map: &Map, result: &LocateHoleResult, true_hole: Option<Point3<f64>>) -> (Option<f64>, bool) {
    let hole = Point3::new(result.hole_position.x, result.hole_position.y, result.hole_position.z);
    let error_m = true_hole.map(|t| in_plane(map, t, hole));
    let radius = (map.goal_region().area_cells() as f64 * map.cell_area_m2() / std::f64::consts::PI).sqrt();
    (error_m, result.outcome == LocateHoleResult::SUCCEEDED && error_m.is_some_and(|e| e <= radius))
}

/// The distance of `p` from `truth` in the map plane (m).
fn in_plane(map: &Map, truth: Point3<f64>, p: Point3<f64>) -> f64 {
    let n = base_from_map(map) * nalgebra::Vector3::z();
    let d = p - truth;
    (d - n * n.dot(&d)).norm()
}

/// The bag the node wrote in `dir` since `since` (it is closed before the result is sent).
fn newest_bag(dir: &std::path::Path, since: Instant) -> Option<PathBuf> {
    let cutoff = std::time::SystemTime::now() - since.elapsed() - Duration::from_secs(1);
    std::fs::read_dir(dir)
        .ok()?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "mcap"))
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .filter(|(m, _)| *m >= cutoff)
        .max()
        .map(|(_, p)| p)
}

/// Prints the report the way an operator reads it.
pub fn print_report(r: &DemoReport) {
    let outcome = crate::msgs::Outcome::from_code(r.result.outcome).map_or("?".to_string(), |o| format!("{o:?}"));
    println!("demo: result {} ({}): {}", outcome, r.result.outcome, r.result.message);
    let h: &Point = &r.result.hole_position;
    println!(
        "  hole_position ({:.4}, {:.4}, {:.4}), {} touches, {:.2} s in the node, {:.2} s wall",
        h.x, h.y, h.z, r.result.touches, r.result.elapsed_s, r.wall_s
    );
    if r.result.touches > 0 {
        println!("  {:.2} s per touch", r.result.elapsed_s / r.result.touches as f64);
    }
    match (r.true_hole, r.error_m) {
        (Some(t), Some(e)) => println!(
            "  true hole centre ({:.4}, {:.4}, {:.4}): {:.2} mm away in the map plane, {} the true hole",
            t.x,
            t.y,
            t.z,
            e * 1000.0,
            if r.inside_true_hole { "inside" } else { "NOT inside" }
        ),
        _ => println!("  (no ground truth received from the sim)"),
    }
    if r.result.map_yaw != 0.0 || r.result.map_yaw_spread != 0.0 {
        println!(
            "  map_yaw {:.2}° ± {:.2}° (map_yaw_spread)",
            r.result.map_yaw.to_degrees(),
            r.result.map_yaw_spread.to_degrees()
        );
    }
    let pose = &r.result.hole_pose.pose.position;
    if r.result.hole_pose.header.frame_id.is_empty() || (pose.x, pose.y, pose.z) == (h.x, h.y, h.z) {
        return print_files(r);
    }
    // With hole_tolerance the hole frame is the centred estimate, not the touch.
    println!("  hole frame / hole_pose ({:.4}, {:.4}, {:.4})", pose.x, pose.y, pose.z);
    if let Some(e) = r.frame_error_m {
        println!("  the hole frame is {:.2} mm from the true hole centre in the map plane", e * 1000.0);
    }
    print_files(r)
}

fn print_files(r: &DemoReport) {
    if let Some(b) = &r.bag {
        println!("demo: bag {}", b.display());
    }
    if let Some(l) = &r.log_file {
        println!("demo: log {}", l.display());
    }
}
