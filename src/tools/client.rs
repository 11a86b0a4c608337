//! The other side of the node: child processes (`touch_locator sim`, `touch_locator node`)
//! and a `locate_hole` action client. Shared by `touch_locator demo`, the end-to-end tests
//! and `touch_locator bench-latency`. Everything here that opens DDS belongs inside a
//! private network namespace.

use crate::msgs::{message_type_name, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, RosType, Touch};
use crate::ros::context::{reliable_qos, resolve};
use anyhow::{anyhow, bail, Context as _, Result};
use futures::StreamExt;
use ros2_client::action::{ActionClient, ActionClientQosPolicies, GoalId, SendGoalResponse};
use ros2_client::action_msgs::GoalStatusEnum;
use ros2_client::qos::Durability;
use ros2_client::{ActionTypeName, Context, Node, NodeOptions, Publisher, QosProfile, ServiceMapping, Subscription};
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How long a child gets to stop after SIGINT before it is killed.
const STOP_GRACE: Duration = Duration::from_secs(3);

/// Child processes, stopped (SIGINT, then kill) when dropped.
#[derive(Default)]
pub struct Children(Vec<(String, Child)>);

impl Children {
    /// Starts `exe args…` with `env` added to this process's environment.
    pub fn spawn(&mut self, name: &str, exe: &Path, args: &[String], env: &[(&str, String)]) -> Result<()> {
        self.spawn_logged(name, exe, args, env, None)
    }

    /// [`Children::spawn`] with the child's stdout and stderr appended to `log` (the terminal
    /// when `None`).
    pub fn spawn_logged(
        &mut self,
        name: &str,
        exe: &Path,
        args: &[String],
        env: &[(&str, String)],
        log: Option<&std::fs::File>,
    ) -> Result<()> {
        let mut cmd = Command::new(exe);
        cmd.args(args).stdin(Stdio::null());
        if let Some(f) = log {
            cmd.stdout(f.try_clone().context("log file")?).stderr(f.try_clone().context("log file")?);
        }
        for (k, v) in env {
            cmd.env(k, v);
        }
        let child = cmd.spawn().with_context(|| format!("starting the {name} ({})", exe.display()))?;
        self.0.push((name.to_string(), child));
        Ok(())
    }

    /// The process id of the child called `name`.
    pub fn pid(&self, name: &str) -> Option<u32> {
        self.0.iter().find(|(n, _)| n == name).map(|(_, c)| c.id())
    }

    /// Sends SIGINT to the child called `name`.
    pub fn interrupt(&mut self, name: &str) {
        for (_, child) in self.0.iter().filter(|(n, _)| n == name) {
            sigint(child);
        }
    }

    /// Waits up to `timeout` for the child called `name` to exit; how it exited.
    pub fn wait_exit(&mut self, name: &str, timeout: Duration) -> Option<ExitStatus> {
        let deadline = Instant::now() + timeout;
        let (_, child) = self.0.iter_mut().find(|(n, _)| n == name)?;
        loop {
            if let Ok(Some(status)) = child.try_wait() {
                return Some(status);
            }
            if Instant::now() >= deadline {
                return None;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    /// The first child that has already exited, and how.
    pub fn exited(&mut self) -> Option<(String, ExitStatus)> {
        self.0.iter_mut().find_map(|(name, c)| c.try_wait().ok().flatten().map(|s| (name.clone(), s)))
    }

    /// Stops every child: SIGINT first so they shut down DDS cleanly, then kill.
    pub fn stop(&mut self) {
        for (_, child) in &mut self.0 {
            if let Ok(None) = child.try_wait() {
                sigint(child);
            }
        }
        let deadline = Instant::now() + STOP_GRACE;
        for (name, child) in &mut self.0 {
            while Instant::now() < deadline && matches!(child.try_wait(), Ok(None)) {
                std::thread::sleep(Duration::from_millis(20));
            }
            if let Ok(None) = child.try_wait() {
                eprintln!("{name} did not stop on SIGINT, killing it");
                let _ = child.kill();
            }
            let _ = child.wait();
        }
        self.0.clear();
    }
}

/// SIGINT, so the child shuts DDS down cleanly.
fn sigint(child: &Child) {
    let _ = Command::new("kill").arg("-INT").arg(child.id().to_string()).status();
}

impl Drop for Children {
    fn drop(&mut self) {
        self.stop();
    }
}

/// `touch_locator sim` arguments for a map, seed and true base height, plus `extra`.
pub fn sim_args(map: &Path, seed: u64, base_height_m: f64, time_scale: f64, extra: &[String]) -> Vec<String> {
    let mut args = vec![
        "sim".to_string(),
        "--map".into(),
        map.display().to_string(),
        "--seed".into(),
        seed.to_string(),
        "--base-height".into(),
        base_height_m.to_string(),
        "--time-scale".into(),
        time_scale.to_string(),
    ];
    args.extend(extra.iter().cloned());
    args
}

/// `touch_locator node --loopback` arguments with the maps folder and `name:=value` params.
pub fn node_args(maps_dir: &Path, params: &[String]) -> Vec<String> {
    let mut args = vec!["node".to_string(), "--loopback".into(), "--ros-args".into(), "-p".into()];
    args.push(format!("maps_dir:={}", maps_dir.display()));
    // The simulated arm shares the host's cores with the node and is not real time: a 250 ms
    // staleness guard on both inputs (50 ms wrench, 100 ms pose are the defaults, for a real
    // FR3). `params` win.
    args.push("-p".into());
    args.push("wrench_timeout:=0.25".into());
    args.push("-p".into());
    args.push("pose_timeout:=0.25".into());
    for p in params {
        args.push("-p".into());
        args.push(p.clone());
    }
    args
}

pub use crate::sim::node::sim_goal;

/// The `locate_hole` action client.
pub type LocateHoleClient = ActionClient<LocateHoleGoal, LocateHoleResult, LocateHoleFeedback>;

/// The node's action QoS, seen from a client: volatile services and feedback, latched status.
pub fn action_client_qos() -> ActionClientQosPolicies {
    let service = crate::ros::context::action_service_qos();
    ActionClientQosPolicies {
        goal_service: service.clone(),
        result_service: service.clone(),
        cancel_service: service,
        feedback_subscription: reliable_qos(10),
        status_subscription: reliable_qos(1).durability(Durability::TransientLocal),
    }
}

fn dds<E: std::fmt::Debug>(what: &str) -> impl FnOnce(E) -> anyhow::Error + '_ {
    move |e| anyhow!("{what}: {e:?}")
}

/// A node of ours in the root namespace, its spinner running on the current tokio runtime.
pub struct ClientNode {
    pub node: Node,
}

impl ClientNode {
    pub fn new(context: &Context, name: &str) -> Result<ClientNode> {
        let mut node = context
            .new_node(crate::ros::context::node_name("/", name)?, NodeOptions::new().enable_rosout(true))
            .map_err(dds("node"))?;
        let spinner = node.spinner().map_err(dds("spinner"))?;
        tokio::spawn(async move {
            if let Err(e) = spinner.spin().await {
                eprintln!("spinner stopped: {e:?}");
            }
        });
        Ok(ClientNode { node })
    }

    /// Subscribes to an absolute topic name.
    pub fn subscribe<T: RosType + 'static>(&mut self, topic: &str, qos: QosProfile) -> Result<Subscription<T>> {
        let name = resolve(topic, "/", "_")?;
        let t = self.node.create_topic(&name, message_type_name::<T>(), &qos).map_err(dds(topic))?;
        self.node.create_subscription(&t, Some(qos)).map_err(dds(topic))
    }

    /// Advertises an absolute topic name.
    pub fn advertise<T: RosType + serde::Serialize>(&mut self, topic: &str, qos: QosProfile) -> Result<Publisher<T>> {
        let name = resolve(topic, "/", "_")?;
        let t = self.node.create_topic(&name, message_type_name::<T>(), &qos).map_err(dds(topic))?;
        self.node.create_publisher(&t, Some(qos)).map_err(dds(topic))
    }

    /// A client of the action `name` (absolute, e.g. `/touch_locator/locate_hole`).
    pub fn locate_hole_client(&mut self, name: &str) -> Result<LocateHoleClient> {
        self.node
            .create_action_client::<LocateHoleGoal, LocateHoleResult, LocateHoleFeedback>(
                ServiceMapping::Enhanced,
                &resolve(name, "/", "_")?,
                &ActionTypeName::new("touch_locator_msgs", "LocateHole"),
                action_client_qos(),
            )
            .map_err(dds(name))
    }

    /// Waits until the action's goal, result and cancel services are matched.
    pub async fn wait_for_action(&self, client: &LocateHoleClient, timeout: Duration) -> Result<()> {
        let all = || async {
            client.goal_client().wait_for_service(&self.node).await;
            client.result_client().wait_for_service(&self.node).await;
            client.cancel_client().wait_for_service(&self.node).await;
        };
        rearmed_wait(timeout, all).await.map_err(|_| anyhow!("no action server within {timeout:?}"))
    }
}

/// Runs a ros2-client match wait (`wait_for_service` and the like), made anew every 500 ms
/// until `timeout`. Such a wait checks the match state once when it is made, then only when
/// a graph event reaches it, through a channel of 8 that drops events when full: in the
/// burst of events at start-up the one it needs can be dropped, and it then waits for good
/// with the match already recorded (e2e t07 in CI: "no action server within 60 s"). Each new
/// wait checks the recorded state first.
pub async fn rearmed_wait<F, Fut>(
    timeout: Duration,
    make_wait: F,
) -> std::result::Result<(), tokio::time::error::Elapsed>
where
    F: Fn() -> Fut,
    Fut: std::future::Future<Output = ()>,
{
    tokio::time::timeout(timeout, async {
        while tokio::time::timeout(Duration::from_millis(500), make_wait()).await.is_err() {}
    })
    .await
}

/// Sends a goal, retrying while the server does not answer, for up to `patience`. The
/// answer is returned whether the goal was accepted or not.
pub async fn send_goal(
    client: &LocateHoleClient,
    goal: &LocateHoleGoal,
    patience: Duration,
) -> Result<(GoalId, SendGoalResponse)> {
    let started = Instant::now();
    loop {
        match tokio::time::timeout(Duration::from_secs(3), client.async_send_goal(goal.clone())).await {
            Ok(Ok(answer)) => return Ok(answer),
            Ok(Err(e)) => eprintln!("goal not sent yet ({e:?}); retrying"),
            Err(_) => eprintln!("no answer from the action server yet; retrying"),
        }
        if started.elapsed() > patience {
            bail!("no action server answered within {patience:?}");
        }
    }
}

/// What a client saw of one goal.
#[derive(Debug, Clone)]
pub struct GoalRun {
    pub status: GoalStatusEnum,
    pub result: LocateHoleResult,
    pub feedback: Vec<LocateHoleFeedback>,
    /// `~/touches` messages received while the goal ran (when a subscription was given).
    pub touches: Vec<Touch>,
}

/// Follows an accepted goal to its result, collecting its feedback and the touches;
/// `on_touch` sees each touch as it arrives.
pub async fn follow_goal(
    client: &LocateHoleClient,
    goal_id: GoalId,
    touches: Option<&Subscription<Touch>>,
    timeout: Duration,
    mut on_touch: impl FnMut(&Touch),
) -> Result<GoalRun> {
    let result_fut = client.async_request_result(goal_id);
    let feedback = client.feedback_stream(goal_id);
    let touch_stream = futures::stream::iter(touches).flat_map(|s| s.async_stream());
    let deadline = tokio::time::sleep(timeout);
    tokio::pin!(result_fut, feedback, touch_stream, deadline);
    let (mut fb, mut seen) = (Vec::new(), Vec::new());
    let (status, result) = loop {
        tokio::select! {
            r = &mut result_fut => break r.map_err(dds("result"))?,
            Some(Ok((t, _))) = touch_stream.next() => { on_touch(&t); seen.push(t); }
            Some(Ok(f)) = feedback.next() => fb.push(f),
            _ = &mut deadline => bail!("no result within {timeout:?}"),
        }
    };
    // Feedback and touches published just before the result may still be in flight.
    let drain = tokio::time::sleep(Duration::from_millis(300));
    tokio::pin!(drain);
    loop {
        tokio::select! {
            Some(Ok((t, _))) = touch_stream.next() => { on_touch(&t); seen.push(t); }
            Some(Ok(f)) = feedback.next() => fb.push(f),
            _ = &mut drain => break,
        }
    }
    Ok(GoalRun { status, result, feedback: fb, touches: seen })
}

/// The next message on `sub` within `timeout` (a latched one is delivered on matching).
pub async fn next_message<T: serde::de::DeserializeOwned + 'static>(
    sub: &Subscription<T>,
    timeout: Duration,
) -> Option<T> {
    let stream = sub.async_stream();
    tokio::pin!(stream);
    match tokio::time::timeout(timeout, stream.next()).await {
        Ok(Some(Ok((msg, _)))) => Some(msg),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicU32, Ordering};

    /// A wait that missed its event stays pending for good; the re-armed one returns once a
    /// newly made wait sees the match. Paused clock: no real time passes.
    #[tokio::test(start_paused = true)]
    async fn a_wait_that_missed_its_event_is_made_anew_until_it_sees_the_match() {
        let made = AtomicU32::new(0);
        let make = || {
            let n = made.fetch_add(1, Ordering::SeqCst);
            async move {
                if n < 3 {
                    std::future::pending::<()>().await // the event was dropped
                }
            }
        };
        assert!(rearmed_wait(Duration::from_secs(10), make).await.is_ok());
        assert_eq!(made.load(Ordering::SeqCst), 4);
        // Never matched: it gives up at the timeout.
        let never = || std::future::pending::<()>();
        assert!(rearmed_wait(Duration::from_secs(3), never).await.is_err());
    }
}
