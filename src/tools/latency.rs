//! `touch_locator bench-latency`: contact-stop latency of the node, measured over DDS
//! loopback from another process.
//!
//! Starts `touch_locator node` as a child process and plays a minimal plant itself: joint
//! states that follow the commanded equilibrium rigidly (inverse kinematics from the ready
//! pose) and a wrench at 1 kHz. It calls `locate_hole` on `audio_socket` with a known base
//! height and treats the base plane (the table) as the only surface: when a descending
//! equilibrium reaches it, the plant publishes a force above the threshold along the normal
//! and measures from publishing that first crossing sample to receiving the first
//! equilibrium pose that no longer moves down. The force then drops, the node retracts and
//! the search goes on; goals are sent again until enough contacts are measured.

use super::client::{self, Children, ClientNode};
use crate::kinematics::{Fr3Model, JOINT_NAMES};
use crate::map::Map;
use crate::msgs::{Header, JointState, PoseStamped, Time, Vector3 as MsgVector3, Wrench, WrenchStamped};
use crate::ros::context::{make_context, reliable_qos, sensor_qos};
use crate::sim::node::{base_from_map, default_urdf_path, EQUILIBRIUM_TOPIC, JOINT_STATES_TOPIC, WRENCH_TOPIC};
use anyhow::{bail, Context as _, Result};
use futures::StreamExt;
use nalgebra::{Isometry3, Vector3};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// What the benchmark runs.
#[derive(Debug, Clone)]
pub struct LatencyOptions {
    /// Contacts to measure.
    pub contacts: usize,
    /// Force pressed onto the probe at contact (N), above the node's `force_threshold`.
    pub force_n: f64,
    pub maps_dir: PathBuf,
    /// Extra `-p name:=value` for the node (faster speeds shorten the run).
    pub node_params: Vec<String>,
    /// Bound of the whole run.
    pub timeout: Duration,
}

/// The measured latencies (s), in the order of the contacts.
#[derive(Debug, Clone, Default)]
pub struct LatencyReport {
    pub latencies_s: Vec<f64>,
    pub goals: usize,
}

impl LatencyReport {
    /// The `q` quantile (0..=1, nearest rank) in µs.
    pub fn quantile_us(&self, q: f64) -> Option<f64> {
        let mut v = self.latencies_s.clone();
        v.sort_by(f64::total_cmp);
        let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len().max(1)) - 1;
        v.get(rank).map(|s| s * 1e6)
    }
}

/// Where the plant's surface interaction stands.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Contact {
    /// No force; waiting for a descent to reach the table.
    Free,
    /// The crossing force is on since `since`; waiting for the stop.
    Pressing { since: Instant },
    /// The stop came; no force, waiting for the probe to leave the table.
    Released,
}

/// The fake plant: rigid tracking and a table at `table_m` along `normal`.
struct Plant {
    model: Fr3Model,
    q: [f64; 7],
    normal: Vector3<f64>,
    table_m: f64,
    force_n: f64,
    contact: Contact,
    last_height_m: Option<f64>,
}

/// A commanded height counts as "not moving down" within this (m): far below one streamed
/// step of the descent (approach speed × 4 ms), far above the IK error.
const STILL_M: f64 = 2e-6;
/// The probe has left the table once this far above it (m).
const LEFT_M: f64 = 0.001;

impl Plant {
    /// A new equilibrium pose: follow it, and the latency when it is the stop.
    fn on_equilibrium(&mut self, pose: &Isometry3<f64>, received: Instant) -> (Option<f64>, bool) {
        if let Ok(q) = self.model.inverse(pose, &self.q) {
            self.q = q;
        }
        let h = self.normal.dot(&pose.translation.vector);
        let descending = self.last_height_m.is_some_and(|prev| h < prev - STILL_M);
        let still_or_up = self.last_height_m.is_some_and(|prev| h >= prev - STILL_M);
        self.last_height_m = Some(h);
        match self.contact {
            Contact::Free if descending && h <= self.table_m => {
                self.contact = Contact::Pressing { since: Instant::now() };
                (None, true)
            }
            Contact::Pressing { since } if still_or_up => {
                self.contact = Contact::Released;
                (Some((received - since).as_secs_f64()), false)
            }
            Contact::Released if h > self.table_m + LEFT_M => {
                self.contact = Contact::Free;
                (None, false)
            }
            _ => (None, false),
        }
    }

    fn wrench(&self) -> WrenchStamped {
        let f = match self.contact {
            // franka's sign: the force the robot applies to the environment.
            Contact::Pressing { .. } => -self.normal * self.force_n,
            _ => Vector3::zeros(),
        };
        let zero = MsgVector3 { x: 0.0, y: 0.0, z: 0.0 };
        WrenchStamped {
            header: Header::new(Time::now(), "fr3_link0"),
            wrench: Wrench { force: MsgVector3 { x: f.x, y: f.y, z: f.z }, torque: zero },
        }
    }

    fn joint_state(&self) -> JointState {
        JointState {
            header: Header::new(Time::now(), "fr3_link0"),
            name: JOINT_NAMES.iter().map(|n| n.to_string()).collect(),
            position: self.q.to_vec(),
            velocity: Vec::new(),
            effort: Vec::new(),
        }
    }
}

/// Runs the benchmark; call it inside a private network namespace.
pub async fn run_latency(opts: LatencyOptions) -> Result<LatencyReport> {
    let map = Map::load(Map::resolve("audio_socket", &opts.maps_dir))?;
    let (goal, z0) = client::sim_goal(&map, "audio_socket", true)?;
    let model = Fr3Model::load(default_urdf_path())?;
    let mut plant = Plant {
        model,
        q: Fr3Model::ready_pose(),
        normal: base_from_map(&map) * Vector3::z(),
        table_m: z0,
        force_n: opts.force_n,
        contact: Contact::Free,
        last_height_m: None,
    };
    let exe = std::env::current_exe().context("cannot find this executable")?;
    let mut children = Children::default();
    children.spawn("node", &exe, &client::node_args(&opts.maps_dir, &opts.node_params), &[])?;

    let context = make_context(true)?;
    let mut node = ClientNode::new(&context, "touch_locator_latency")?;
    let wrench_pub = node.advertise::<WrenchStamped>(WRENCH_TOPIC, sensor_qos())?;
    let joints_pub = node.advertise::<JointState>(JOINT_STATES_TOPIC, reliable_qos(10))?;
    let eq_sub = node.subscribe::<PoseStamped>(EQUILIBRIUM_TOPIC, reliable_qos(100))?;
    let action = node.locate_hole_client("/touch_locator/locate_hole")?;

    let started = Instant::now();
    let mut report = LatencyReport::default();
    let mut tick = tokio::time::interval(Duration::from_millis(1));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let equilibria = eq_sub.async_stream();
    tokio::pin!(equilibria);
    // The action server must be up before the first goal; the plant streams meanwhile.
    let ready = node.wait_for_action(&action, Duration::from_secs(60));
    tokio::pin!(ready);
    loop {
        tokio::select! {
            r = &mut ready => { r?; break; }
            _ = tick.tick() => publish(&plant, &wrench_pub, &joints_pub),
        }
    }
    // Let the node receive joint states before the goal.
    let warmup = Instant::now() + Duration::from_secs(1);
    while Instant::now() < warmup {
        tick.tick().await;
        publish(&plant, &wrench_pub, &joints_pub);
    }
    while report.latencies_s.len() < opts.contacts {
        if started.elapsed() > opts.timeout {
            bail!("only {} contacts within {:?}", report.latencies_s.len(), opts.timeout);
        }
        let (goal_id, answer) = client::send_goal(&action, &goal, Duration::from_secs(30)).await?;
        if !answer.accepted {
            bail!("the node rejected the goal");
        }
        report.goals += 1;
        let result = action.async_request_result(goal_id);
        tokio::pin!(result);
        loop {
            tokio::select! {
                r = &mut result => {
                    let (_, r) = r.map_err(|e| anyhow::anyhow!("result: {e:?}"))?;
                    eprintln!("bench-latency: goal {} ended {} after {} touches: {}", report.goals, r.outcome, r.touches, r.message);
                    break;
                }
                Some(m) = equilibria.next() => {
                    let received = Instant::now();
                    let Ok((msg, _)) = m else { continue };
                    let Ok(pose) = msg.pose.to_isometry() else { continue };
                    let (latency, crossing) = plant.on_equilibrium(&pose, received);
                    if crossing {
                        // The first crossing sample goes out at once, not at the next tick.
                        publish(&plant, &wrench_pub, &joints_pub);
                    }
                    if let Some(s) = latency {
                        report.latencies_s.push(s);
                        eprintln!("bench-latency: contact {}: {:.0} µs", report.latencies_s.len(), s * 1e6);
                        if report.latencies_s.len() >= opts.contacts { break; }
                    }
                }
                _ = tick.tick() => publish(&plant, &wrench_pub, &joints_pub),
            }
        }
        // A goal still running when enough contacts are in is canceled.
        let _ = tokio::time::timeout(
            Duration::from_secs(5),
            action.async_cancel_goal(goal_id, ros2_client::builtin_interfaces::Time::now()),
        )
        .await;
    }
    drop(children);
    Ok(report)
}

fn publish(plant: &Plant, wrench: &ros2_client::Publisher<WrenchStamped>, joints: &ros2_client::Publisher<JointState>) {
    // A sample lost on loopback is what the node must tolerate anyway; nothing to do here.
    let _ = wrench.publish(plant.wrench());
    let _ = joints.publish(plant.joint_state());
}

/// Prints the figures.
pub fn print_report(r: &LatencyReport) {
    let q = |p: f64| r.quantile_us(p).map_or("-".into(), |v| format!("{v:.0}"));
    println!(
        "bench-latency: {} contacts over {} goals; crossing wrench published → stopping equilibrium received: p50 {} µs, p99 {} µs, max {} µs",
        r.latencies_s.len(),
        r.goals,
        q(0.5),
        q(0.99),
        q(1.0)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant() -> Plant {
        Plant {
            model: Fr3Model::load(default_urdf_path()).unwrap(),
            q: Fr3Model::ready_pose(),
            normal: Vector3::z(),
            table_m: 0.40,
            force_n: 10.0,
            contact: Contact::Free,
            last_height_m: None,
        }
    }

    fn at(model: &Fr3Model, z: f64) -> Isometry3<f64> {
        let mut p = model.forward(&Fr3Model::ready_pose());
        p.translation.vector.z = z;
        p
    }

    #[test]
    fn a_descent_to_the_table_presses_and_the_first_still_pose_is_the_stop() {
        let mut p = plant();
        let m = p.model.clone();
        let t = Instant::now();
        assert_eq!(p.on_equilibrium(&at(&m, 0.41), t), (None, false));
        assert_eq!(p.on_equilibrium(&at(&m, 0.405), t), (None, false));
        assert_eq!(p.on_equilibrium(&at(&m, 0.3999), t), (None, true));
        assert!(p.wrench().wrench.force.z < -9.0);
        // Still descending: in-flight streaming, not the stop.
        assert_eq!(p.on_equilibrium(&at(&m, 0.3998), t).0, None);
        let (latency, _) = p.on_equilibrium(&at(&m, 0.3998), Instant::now());
        assert!(latency.is_some());
        assert_eq!(p.wrench().wrench.force.z, 0.0);
        // Leaving the table re-arms the next contact.
        p.on_equilibrium(&at(&m, 0.402), t);
        assert_eq!(p.contact, Contact::Free);
    }

    #[test]
    fn quantiles_are_nearest_rank() {
        let r = LatencyReport { latencies_s: (1..=100).map(|i| i as f64 * 1e-6).collect(), goals: 1 };
        assert_eq!(r.quantile_us(0.5).map(f64::round), Some(50.0));
        assert_eq!(r.quantile_us(0.99).map(f64::round), Some(99.0));
        assert_eq!(r.quantile_us(1.0).map(f64::round), Some(100.0));
    }
}
