//! `touch_locator soak`: one node, many consecutive goals through the action against the
//! simulated FR3, with faults injected at random times (wrench and joint-state gaps and joint
//! states missing a joint, 20–400 ms, now and then one past the grace; force spikes), cancels at random touches and
//! second goals while one runs, optionally with a CPU hog on the other core. It reports goals
//! by outcome, explains every fault-ending goal by a fault it injected, the node's RSS at
//! start and end, and replays every bag the node wrote.

use super::client::{self, Children, ClientNode};
use crate::bag::read::read_bag;
use crate::bag::replay::replay;
use crate::map::Map;
use crate::msgs::{LocateHoleResult, Outcome, StringMsg, Touch};
use crate::rng::Rng;
use crate::ros::context::{make_context, reliable_qos};
use anyhow::{bail, Context as _, Result};
use ros2_client::rcl_interfaces::{SetParametersRequest, SetParametersResponse};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// What the soak runs.
#[derive(Debug, Clone)]
pub struct SoakOptions {
    pub goals: u32,
    pub seed: u64,
    pub maps_dir: PathBuf,
    /// Where the node's bags and the children's log go.
    pub out_dir: PathBuf,
    /// A busy loop on the other core for the whole run.
    pub hog: bool,
}

/// What one goal had done to it.
#[derive(Debug, Clone, Default)]
struct Plan {
    /// A gap (the fault's text up to its duration, its duration in ms) injected after this
    /// delay (ms) from the goal's start.
    gap: Option<(String, u64, u64)>,
    /// A force spike (N) after this delay (ms).
    spike: Option<(f64, u64)>,
    /// Cancel after this touch.
    cancel_after: Option<u32>,
    /// Send a second goal while this one runs (it must be rejected).
    second_goal: bool,
    /// Set `approach_speed` (m/s) through the parameter service after this touch.
    retune: Option<(f64, u32)>,
}

impl Plan {
    fn draw(rng: &mut Rng) -> Plan {
        let mut p = Plan::default();
        let pick = rng.uniform();
        if pick < 0.45 {
            let kind = match rng.uniform() {
                u if u < 0.4 => "dropout@1".to_string(),
                u if u < 0.8 => "jointgap@1".to_string(),
                _ => format!("nojoint@1:{}", 1 + (rng.uniform() * 7.0).min(6.0) as u32),
            };
            // One gap in eight outlasts the node's grace (staleness 0.25 s + sensor_grace 0.5 s).
            let ms = if rng.uniform() < 0.125 { 1_500 } else { 20 + (rng.uniform() * 380.0) as u64 };
            p.gap = Some((kind, ms, 300 + (rng.uniform() * 4_000.0) as u64));
        } else if pick < 0.55 {
            p.spike = Some((40.0, 300 + (rng.uniform() * 4_000.0) as u64));
        }
        if rng.uniform() < 0.1 {
            p.cancel_after = Some(1 + (rng.uniform() * 4.0) as u32);
        }
        p.second_goal = rng.uniform() < 0.1;
        if rng.uniform() < 0.15 {
            p.retune = Some((0.02 + rng.uniform() * 0.01, 1 + (rng.uniform() * 3.0) as u32));
        }
        p
    }

    /// Whether the plan explains `outcome`.
    fn explains(&self, outcome: u8, touches: u32) -> bool {
        match Outcome::from_code(outcome) {
            Some(Outcome::Succeeded) => true,
            Some(Outcome::Canceled) => self.cancel_after.is_some_and(|n| touches >= n.saturating_sub(1)),
            Some(Outcome::ForceLimit) => self.spike.is_some(),
            Some(Outcome::SensorFault) => self.gap.as_ref().is_some_and(|(_, ms, _)| *ms >= 750),
            _ => false,
        }
    }
}

/// How the soak went.
#[derive(Debug, Clone, Default)]
pub struct SoakReport {
    pub outcomes: BTreeMap<String, u32>,
    /// Goals whose outcome no injected fault explains: (goal, plan, outcome, message).
    pub unexplained: Vec<String>,
    pub second_goals_rejected: u32,
    pub second_goals_accepted: u32,
    pub rss_start_kb: u64,
    /// After the first goal: the node's caches and DDS buffers are warm.
    pub rss_after_first_kb: u64,
    pub rss_end_kb: u64,
    /// (goals done, node RSS kB) after every tenth of the run: the trend, not only the ends.
    pub rss_trend_kb: Vec<(u32, u64)>,
    pub bags: usize,
    pub bags_reproduced: usize,
    pub bag_failures: Vec<String>,
    pub wall_s: f64,
}

impl SoakReport {
    pub fn ok(&self, goals: u32) -> bool {
        self.unexplained.is_empty()
            && self.second_goals_accepted == 0
            && self.bags == goals as usize
            && self.bags_reproduced == self.bags
    }
}

fn rss_kb(pid: u32) -> u64 {
    std::fs::read_to_string(format!("/proc/{pid}/status"))
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("VmRSS:")).and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

/// Runs the soak; call it inside a private network namespace.
pub async fn run_soak(opts: SoakOptions) -> Result<SoakReport> {
    let started = Instant::now();
    let map_path = Map::resolve("audio_socket", &opts.maps_dir);
    let map = Map::load(&map_path)?;
    let (goal, z0) = client::sim_goal(&map, "audio_socket", true)?;
    let bags = opts.out_dir.join("bags");
    let _ = std::fs::remove_dir_all(&bags); // a soak's bags are its own
    std::fs::create_dir_all(&bags).with_context(|| format!("bag folder {}", bags.display()))?;
    let bags = bags.canonicalize()?;
    let log = std::fs::File::create(opts.out_dir.join("soak.log")).context("soak log")?;
    let exe = std::env::current_exe().context("cannot find this executable")?;
    let mut children = Children::default();
    let sim_args = client::sim_args(&map_path, opts.seed, z0, 1.0, &[]);
    children.spawn_logged("simulated FR3", &exe, &sim_args, &[], Some(&log))?;
    let node_params = [format!("record_dir:={}", bags.display())];
    children.spawn_logged("node", &exe, &client::node_args(&opts.maps_dir, &node_params), &[], Some(&log))?;
    let hog = Arc::new(AtomicBool::new(opts.hog));
    let hog_thread = opts.hog.then(|| {
        let on = hog.clone();
        std::thread::spawn(move || {
            let mut x = 0u64;
            while on.load(Ordering::Relaxed) {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
                std::hint::black_box(x);
            }
        })
    });
    let context = make_context(true)?;
    let mut node = ClientNode::new(&context, "touch_locator_soak")?;
    let touches = node.subscribe::<Touch>("/touch_locator/touches", reliable_qos(100))?;
    let inject = Arc::new(node.advertise::<StringMsg>("/touch_locator_sim/inject", reliable_qos(10))?);
    let action = node.locate_hole_client("/touch_locator/locate_hole")?;
    node.wait_for_action(&action, Duration::from_secs(60)).await?;
    let qos = ros2_client::QosProfile::publisher_default().history(ros2_client::qos::History::KeepLast { depth: 1 });
    let set_params = node
        .node
        .create_client::<SetParametersRequest, SetParametersResponse>(
            ros2_client::ServiceMapping::Enhanced,
            &ros2_client::Name::new("/touch_locator", "set_parameters").map_err(|e| anyhow::anyhow!("{e:?}"))?,
            &ros2_client::ServiceTypeName::new("rcl_interfaces", "SetParameters"),
            qos.clone(),
            qos,
        )
        .map_err(|e| anyhow::anyhow!("set_parameters client: {e:?}"))?;
    client::rearmed_wait(Duration::from_secs(30), || set_params.wait_for_service(&node.node))
        .await
        .map_err(|_| anyhow::anyhow!("no set_parameters service within 30 s"))?;
    let mut report = SoakReport { rss_start_kb: children.pid("node").map_or(0, rss_kb), ..SoakReport::default() };
    let mut rng = Rng::new(opts.seed);
    for k in 1..=opts.goals {
        let plan = Plan::draw(&mut rng);
        let sent = tokio::time::Instant::now();
        let r = one_goal(&action, &goal, &touches, &inject, &set_params, &plan, &mut report).await?;
        let name = Outcome::from_code(r.outcome).map_or_else(|| r.outcome.to_string(), |o| format!("{o:?}"));
        *report.outcomes.entry(name.clone()).or_default() += 1;
        if !plan.explains(r.outcome, r.touches) {
            report.unexplained.push(format!("goal {k}: {plan:?} ended {name}: {}", r.message));
        }
        println!("soak: goal {k:>3}/{}: {name:<12} {:>2} touches  {}", opts.goals, r.touches, describe(&plan));
        if k == 1 {
            report.rss_after_first_kb = children.pid("node").map_or(0, rss_kb);
        }
        if k % opts.goals.div_ceil(10) == 0 || k == opts.goals {
            report.rss_trend_kb.push((k, children.pid("node").map_or(0, rss_kb)));
        }
        if let Some((who, status)) = children.exited() {
            bail!("the {who} exited during the soak: {status}");
        }
        // Every injected fault is over before the next goal starts.
        let quiet_ms =
            plan.gap.as_ref().map_or(0, |(_, ms, at)| at + ms).max(plan.spike.map_or(0, |(_, at)| at + 50)) + 300;
        tokio::time::sleep_until(sent + Duration::from_millis(quiet_ms)).await;
    }
    report.rss_end_kb = children.pid("node").map_or(0, rss_kb);
    hog.store(false, Ordering::Relaxed);
    if let Some(t) = hog_thread {
        let _ = t.join();
    }
    drop(children); // SIGINT: the node closes its last bag
    check_bags(&bags, &mut report)?;
    report.wall_s = started.elapsed().as_secs_f64();
    Ok(report)
}

fn describe(plan: &Plan) -> String {
    let mut parts = Vec::new();
    if let Some((kind, ms, at)) = &plan.gap {
        parts.push(format!("{kind} {ms} ms at +{at} ms"));
    }
    if let Some((n, at)) = plan.spike {
        parts.push(format!("spike {n} N at +{at} ms"));
    }
    if let Some(n) = plan.cancel_after {
        parts.push(format!("cancel after touch {n}"));
    }
    if plan.second_goal {
        parts.push("a second goal".into());
    }
    if let Some((v, n)) = plan.retune {
        parts.push(format!("approach_speed {v:.4} after touch {n}"));
    }
    parts.join(", ")
}

/// One goal with its plan carried out; its result.
async fn one_goal(
    action: &client::LocateHoleClient,
    goal: &crate::msgs::LocateHoleGoal,
    touches: &ros2_client::Subscription<Touch>,
    inject: &Arc<ros2_client::Publisher<StringMsg>>,
    set_params: &ros2_client::Client<SetParametersRequest, SetParametersResponse>,
    plan: &Plan,
    report: &mut SoakReport,
) -> Result<LocateHoleResult> {
    let (goal_id, answer) = client::send_goal(action, goal, Duration::from_secs(60)).await?;
    if !answer.accepted {
        bail!("the node rejected a goal while idle");
    }
    let mut injections = Vec::new();
    if let Some((kind, ms, at)) = &plan.gap {
        injections.push((*at, format!("{kind}:{ms}")));
    }
    if let Some((n, at)) = plan.spike {
        injections.push((at, format!("spike@1:{n}")));
    }
    for (at, fault) in injections {
        let publisher = inject.clone();
        tokio::spawn(async move {
            tokio::time::sleep(Duration::from_millis(at)).await;
            let _ = publisher.publish(StringMsg { data: fault });
        });
    }
    if plan.second_goal {
        match client::send_goal(action, goal, Duration::from_secs(10)).await {
            Ok((_, a)) if a.accepted => report.second_goals_accepted += 1,
            _ => report.second_goals_rejected += 1,
        }
    }
    let run = client::follow_goal(action, goal_id, Some(touches), Duration::from_secs(300), |t| {
        if plan.cancel_after.is_some_and(|n| t.index == n) {
            let _ = action.cancel_goal(goal_id);
        }
        if let Some((v, _)) = plan.retune.filter(|(_, n)| t.index == *n) {
            let value = ros2_client::ParameterValue::Double(v);
            let parameter = ros2_client::Parameter { name: "approach_speed".into(), value }.into();
            let _ = set_params.send_request(SetParametersRequest { parameter: vec![parameter] });
        }
    })
    .await?;
    Ok(run.result)
}

/// Every bag the node wrote replays.
fn check_bags(dir: &std::path::Path, report: &mut SoakReport) -> Result<()> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    paths.sort();
    report.bags = paths.len();
    for p in paths {
        let verdict = std::fs::read(&p)
            .map_err(anyhow::Error::from)
            .and_then(|bytes| Ok(read_bag(&bytes)?))
            .and_then(|bag| Ok(replay(&bag)?));
        match verdict {
            Ok(r) if r.matched() && r.truncated.is_none() => report.bags_reproduced += 1,
            Ok(r) => report.bag_failures.push(format!("{}: {}", p.display(), r.summary())),
            Err(e) => report.bag_failures.push(format!("{}: {e}", p.display())),
        }
    }
    Ok(())
}

/// Prints the report the way an operator reads it.
pub fn print_report(r: &SoakReport, goals: u32) {
    println!("soak: {goals} goals in {:.0} s", r.wall_s);
    for (outcome, n) in &r.outcomes {
        println!("  {outcome:<12} {n}");
    }
    println!(
        "  second goals while one ran: {} rejected, {} accepted",
        r.second_goals_rejected, r.second_goals_accepted
    );
    println!(
        "  node RSS {} kB at start, {} kB after the first goal, {} kB at the end ({:+} kB since the first goal)",
        r.rss_start_kb,
        r.rss_after_first_kb,
        r.rss_end_kb,
        r.rss_end_kb as i64 - r.rss_after_first_kb as i64
    );
    let trend: Vec<String> = r.rss_trend_kb.iter().map(|(k, kb)| format!("{k}: {kb}")).collect();
    println!("  node RSS after goal (kB): {}", trend.join(", "));
    println!("  bags: {} written, {} reproduce", r.bags, r.bags_reproduced);
    for f in &r.bag_failures {
        println!("  bag FAILED {f}");
    }
    for u in &r.unexplained {
        println!("  UNEXPLAINED {u}");
    }
    println!("soak: {}", if r.ok(goals) { "ok" } else { "FAILED" });
}
