//! `touch_locator demo`: a whole simulated search on one machine.
//!
//! Starts the simulated FR3 (`touch_locator sim`) and the node (`touch_locator node`) as
//! child processes, then plays the task planner: calls `locate_hole` with the sim's initial
//! guess, prints every touch and the result, and judges it against the sim's ground truth.
//! DDS stays on this machine: the demo runs in a private network namespace (it makes one
//! itself when started as root outside one) and every participant is bound to loopback.

use super::context::{latched_qos, make_context, node_name, reliable_qos, resolve};
use super::msgs::{LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, Point, PointStamped, Quaternion, Touch};
use crate::kinematics::Fr3Model;
use crate::map::Map;
use crate::sim::node::{base_from_map, default_base_height_m, default_initial_guess, default_urdf_path};
use anyhow::{bail, Context as _, Result};
use futures::StreamExt;
use nalgebra::{Point3, UnitQuaternion};
use ros2_client::action::ActionClientQosPolicies;
use ros2_client::qos::{Durability, History};
use ros2_client::{ActionTypeName, MessageTypeName, NodeOptions, QosProfile, ServiceMapping};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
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
    /// Folder the node records the goal's bag into (`None`: no bag).
    pub record_dir: Option<PathBuf>,
    /// Cancel the goal after this many touches.
    pub cancel_after: Option<u32>,
}

/// How the demo went, for the caller to judge.
#[derive(Debug, Clone)]
pub struct DemoReport {
    pub result: LocateHoleResult,
    pub true_hole: Option<Point3<f64>>,
    /// Distance of `hole_position` from the true hole centre, in the map plane (m).
    pub error_m: Option<f64>,
    pub inside_true_hole: bool,
    pub wall_s: f64,
    /// The goal's bag, when recording.
    pub bag: Option<PathBuf>,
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
    Command::new("unshare")
        .env("TOUCH_LOCATOR_NETNS", "1")
        .args(["-n", "sh", "-c", script, "touch_locator-netns"])
        .arg(exe)
        .args(args)
        .status()
        .context("unshare -n (a private network namespace needs root; or run the demo under netns-run)")
}

struct Children(Vec<(String, Child)>);

impl Drop for Children {
    fn drop(&mut self) {
        for (name, child) in &mut self.0 {
            // SIGINT first so they shut down DDS cleanly.
            let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
            let deadline = Instant::now() + Duration::from_secs(3);
            while Instant::now() < deadline {
                if let Ok(Some(_)) = child.try_wait() {
                    break;
                }
                std::thread::sleep(Duration::from_millis(50));
            }
            if let Ok(None) = child.try_wait() {
                eprintln!("demo: {name} did not stop, killing it");
                let _ = child.kill();
                let _ = child.wait();
            }
        }
    }
}

fn spawn(name: &str, args: &[String]) -> Result<(String, Child)> {
    let exe = std::env::current_exe()?;
    let child =
        Command::new(exe).args(args).stdin(Stdio::null()).spawn().with_context(|| format!("starting the {name}"))?;
    Ok((name.to_string(), child))
}

/// The goal the demo sends for a map: the sim's own initial guess, the map's orientation.
pub fn demo_goal(map: &Map, opts: &DemoOptions) -> Result<(LocateHoleGoal, f64)> {
    let model = Fr3Model::load(default_urdf_path())?;
    let z0 = default_base_height_m(map, &model);
    let guess = default_initial_guess(map, &model, z0);
    let r0 = base_from_map(map);
    let q = if r0 == nalgebra::Rotation3::identity() {
        Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }
    } else {
        UnitQuaternion::from_rotation_matrix(&r0).into()
    };
    let goal = LocateHoleGoal {
        map: opts.map.clone(),
        initial_guess: guess.into(),
        map_orientation: q,
        base_height_known: !opts.unknown_height,
        base_height: if opts.unknown_height { 0.0 } else { z0 },
        strategy: opts.strategy.clone(),
        max_touches: opts.max_touches,
    };
    Ok((goal, z0))
}

/// Runs the demo; call it inside a private network namespace.
pub async fn run_demo(opts: DemoOptions) -> Result<DemoReport> {
    let map_path = Map::resolve(&opts.map, &opts.maps_dir);
    let map = Map::load(&map_path)?;
    let (goal, z0) = demo_goal(&map, &opts)?;
    let mut sim_args = vec![
        "sim".to_string(),
        "--map".into(),
        map_path.display().to_string(),
        "--seed".into(),
        opts.seed.to_string(),
        "--base-height".into(),
        z0.to_string(),
        "--time-scale".into(),
        opts.time_scale.to_string(),
    ];
    sim_args.extend(opts.sim_args.iter().cloned());
    let mut node_args = vec!["node".to_string(), "--loopback".into(), "--ros-args".into(), "-p".into()];
    node_args.push(format!("maps_dir:={}", opts.maps_dir.display()));
    if let Some(dir) = &opts.record_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("bag folder {}", dir.display()))?;
        let dir = dir.canonicalize().unwrap_or_else(|_| dir.clone());
        node_args.extend(["-p".into(), format!("record_dir:={}", dir.display())]);
    }
    for p in &opts.node_params {
        node_args.push("-p".into());
        node_args.push(p.clone());
    }
    let _children = Children(vec![spawn("simulated FR3", &sim_args)?, spawn("node", &node_args)?]);

    let context = make_context(true)?;
    let mut node = context
        .new_node(node_name("/", "touch_locator_demo")?, NodeOptions::new().enable_rosout(true))
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let spinner = node.spinner().map_err(|e| anyhow::anyhow!("{e:?}"))?;
    tokio::spawn(spinner.spin());
    let truth_topic = node
        .create_topic(
            &resolve("/touch_locator_sim/true_hole", "/", "d")?,
            MessageTypeName::new("geometry_msgs", "PointStamped"),
            &latched_qos(),
        )
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let truth_sub = node
        .create_subscription::<PointStamped>(&truth_topic, Some(latched_qos()))
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let touches_topic = node
        .create_topic(
            &resolve("/touch_locator/touches", "/", "d")?,
            MessageTypeName::new("touch_locator_msgs", "Touch"),
            &reliable_qos(100),
        )
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let touches_sub = node
        .create_subscription::<Touch>(&touches_topic, Some(reliable_qos(100)))
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let service =
        QosProfile::publisher_default().durability(Durability::Volatile).history(History::KeepLast { depth: 10 });
    let qos = ActionClientQosPolicies {
        goal_service: service.clone(),
        result_service: service.clone(),
        cancel_service: service,
        feedback_subscription: reliable_qos(10),
        status_subscription: reliable_qos(1).durability(Durability::TransientLocal),
    };
    let client = node
        .create_action_client::<LocateHoleGoal, LocateHoleResult, LocateHoleFeedback>(
            ServiceMapping::Enhanced,
            &resolve("/touch_locator/locate_hole", "/", "d")?,
            &ActionTypeName::new("touch_locator_msgs", "LocateHole"),
            qos,
        )
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;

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
    // The node and the sim take a moment to start and be discovered: retry the goal.
    let goal_id = loop {
        match tokio::time::timeout(Duration::from_secs(3), client.async_send_goal(goal.clone())).await {
            Ok(Ok((id, resp))) if resp.accepted => break id,
            Ok(Ok(_)) => bail!("the node rejected the goal"),
            Ok(Err(e)) => eprintln!("demo: goal not sent yet ({e:?}); retrying"),
            Err(_) => eprintln!("demo: no answer from the action server yet; retrying"),
        }
        if started.elapsed() > Duration::from_secs(60) {
            bail!("no action server answered within 60 s");
        }
    };
    let result_fut = client.async_request_result(goal_id);
    tokio::pin!(result_fut);
    let feedback = client.feedback_stream(goal_id);
    tokio::pin!(feedback);
    let touches = touches_sub.async_stream();
    tokio::pin!(touches);
    let truth = truth_sub.async_stream();
    tokio::pin!(truth);
    let mut true_hole: Option<Point3<f64>> = None;
    let deadline = tokio::time::sleep(Duration::from_secs(600));
    tokio::pin!(deadline);
    let result = loop {
        tokio::select! {
            r = &mut result_fut => break r.map_err(|e| anyhow::anyhow!("result: {e:?}"))?.1,
            Some(Ok((t, _))) = touches.next() => {
                let t: Touch = t;
                let c = &t.contact;
                if opts.cancel_after.is_some_and(|n| t.index >= n) {
                    println!("demo: canceling the goal after touch {}", t.index);
                    if let Err(e) = client.cancel_goal(goal_id) { eprintln!("demo: cancel not sent: {e:?}"); }
                }
                println!("  touch {:>2}: contact ({:.4}, {:.4}, {:.4}) on `{}`  [{}]  {:.1} N, {:.2} mm² left",
                    t.index, c.x, c.y, c.z, t.region_name, t.phase, t.force_n, t.candidate_area * 1e6);
            }
            Some(_) = feedback.next() => {}
            Some(Ok((p, _))) = truth.next() => {
                let p: PointStamped = p;
                true_hole = Some(Point3::new(p.point.x, p.point.y, p.point.z));
            }
            _ = &mut deadline => bail!("no result within 600 s"),
        }
    };
    // The truth is latched; make sure we have it.
    if true_hole.is_none() {
        if let Ok(Some(Ok((p, _)))) = tokio::time::timeout(Duration::from_secs(5), truth.next()).await {
            true_hole = Some(Point3::new(p.point.x, p.point.y, p.point.z));
        }
    }
    let wall_s = started.elapsed().as_secs_f64();
    let n = base_from_map(&map) * nalgebra::Vector3::z();
    let hole = Point3::new(result.hole_position.x, result.hole_position.y, result.hole_position.z);
    let error_m = true_hole.map(|t| {
        let d = hole - t;
        (d - n * n.dot(&d)).norm()
    });
    let radius = (map.goal_region().area_cells() as f64 * map.cell_area_m2() / std::f64::consts::PI).sqrt();
    let inside = result.outcome == LocateHoleResult::SUCCEEDED && error_m.is_some_and(|e| e <= radius);
    let bag = opts.record_dir.as_deref().and_then(|d| newest_bag(d, started));
    Ok(DemoReport { result, true_hole, error_m, inside_true_hole: inside, wall_s, bag })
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
    let outcome = super::msgs::Outcome::from_code(r.result.outcome).map_or("?".to_string(), |o| format!("{o:?}"));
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
    if let Some(b) = &r.bag {
        println!("demo: bag {}", b.display());
    }
}
