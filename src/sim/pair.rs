//! The simulated pair (quinn's `Pair`): the node's [`Driver`] against the simulated arm
//! ([`SimArm`]: plant physics, inverse kinematics to joint states, fault injection) on a fake
//! clock, stepped 1 ms at a time, no DDS. The messages between them are the ones the node and
//! the sim exchange over DDS: wrench and joint states in, equilibrium poses and impedance
//! setpoints out. The pair, fault, cancel and recording tests all drive this one harness.

use super::node::{simulated_arm, SimArm, SimError, SimOptions, TICK_S};
use crate::driver::maps::{FileMaps, MapSource};
use crate::driver::record::{Record, Topics};
use crate::driver::{Driver, DriverConfig, Input, Output};
use crate::kinematics::Fr3Model;
use crate::msgs::{LocateHoleResult, Time};
use crate::params::NodeParams;
use std::time::Duration;

/// A node epoch for the pair's stamps (2026-01-01 UTC): fixed, so runs are reproducible.
pub const PAIR_EPOCH_NS: u64 = 1_767_225_600_000_000_000;

/// The driver and the arm on one fake clock.
pub struct Pair {
    pub driver: Driver,
    pub arm: SimArm,
    /// Time since the node started.
    pub now: Duration,
    /// Joint states are sent every this many ticks (1: 1 kHz; 33: franka's 30 Hz merge).
    pub joint_state_every: u32,
    /// While false the controller ignores setpoints (switched off, or the probe caught).
    pub controller_follows: bool,
    /// No wrench samples reach the driver while `now` is in this window (a DDS gap).
    pub wrench_gap: Option<(Duration, Duration)>,
    /// No joint states reach the driver while `now` is in this window.
    pub joint_gap: Option<(Duration, Duration)>,
    /// Every n-th joint state is lost on the way (0: none).
    pub lose_every_nth_joint_state: u32,
    /// Every output the driver produced, with its time.
    pub outputs: Vec<(Duration, Output)>,
    /// The result, once the goal ended.
    pub result: Option<LocateHoleResult>,
    /// A controller that takes stiffness by a call (the driver's profile says so) answers
    /// each call this long after it, and only then has the stiffness; `None`: never answers.
    pub stiffness_answer_after: Option<Duration>,
    /// Every stiffness call the driver made, when.
    pub stiffness_calls: Vec<(Duration, crate::touch::StiffnessRequest)>,
    /// The arm's stiffness along z at each contact the driver detected.
    pub stiffness_at_contacts: Vec<f64>,
    stiffness_by_call: bool,
    pending_call: Option<(Duration, crate::touch::StiffnessRequest)>,
    ticks: u64,
    joint_states_sent: u64,
}

impl Pair {
    /// The sim of `sim` and a driver with `params` (maps from files, no bag unless
    /// `params.record_dir` is set: then the records are kept in [`Pair::outputs`]).
    pub fn new(sim: &SimOptions, params: NodeParams) -> Result<Pair, SimError> {
        Pair::with_maps(sim, params, Box::new(FileMaps::default()))
    }

    pub fn with_maps(sim: &SimOptions, params: NodeParams, maps: Box<dyn MapSource>) -> Result<Pair, SimError> {
        let mut arm = simulated_arm(sim)?;
        let urdf_path = sim.urdf.clone().unwrap_or_else(super::node::default_urdf_path);
        let urdf = std::fs::read_to_string(&urdf_path)
            .map_err(|e| SimError::Option { field: "urdf", reason: format!("{}: {e}", urdf_path.display()) })?;
        let kinematics = Fr3Model::from_urdf_str(&urdf)?;
        let topics = Topics::defaults(&params);
        let config = DriverConfig { kinematics, urdf, topics, epoch_ns: PAIR_EPOCH_NS, first_seed: 1, params };
        let driver = Driver::new(config, maps);
        let stiffness_by_call =
            !matches!(driver.controller().stiffness, crate::params::controller::StiffnessCall::InSetpoint);
        // The simulated controller is the one the driver drives (its filter, if it has one).
        let profile = crate::params::controller::NAMES[driver.controller().kind as usize];
        if sim.controller == "generic" {
            arm.set_target_filter_s(super::node::target_filter_of(profile));
        }
        Ok(Pair {
            driver,
            arm,
            now: Duration::ZERO,
            joint_state_every: 1,
            controller_follows: true,
            wrench_gap: None,
            joint_gap: None,
            lose_every_nth_joint_state: 0,
            outputs: Vec::new(),
            result: None,
            stiffness_answer_after: Some(Duration::from_millis(5)),
            stiffness_calls: Vec::new(),
            stiffness_at_contacts: Vec::new(),
            stiffness_by_call,
            pending_call: None,
            ticks: 0,
            joint_states_sent: 0,
        })
    }

    /// Hands `input` to the driver now and applies what comes out to the arm.
    pub fn send(&mut self, input: Input) -> Vec<Output> {
        let out = self.driver.handle(input, self.now);
        for o in &out {
            match o {
                Output::Setpoint { pose, setpoint, .. } if self.controller_follows => {
                    if let Ok(iso) = pose.pose.to_isometry() {
                        // As the sim node: the stiffness topic first, then the equilibrium. A
                        // controller that takes stiffness by a call ignores the setpoint's.
                        if !self.stiffness_by_call {
                            let _ = self.arm.set_stiffness(setpoint.stiffness);
                        }
                        let _ = self.arm.set_equilibrium_pose(iso);
                    }
                }
                Output::Stiffness(k) => {
                    self.stiffness_calls.push((self.now, *k));
                    self.pending_call = Some((self.now, *k));
                }
                Output::Notice(crate::driver::Notice::ContactDetected { .. }) => {
                    self.stiffness_at_contacts.push(self.arm.plant().stiffness()[2])
                }
                Output::Result(r) => self.result = Some(r.clone()),
                _ => {}
            }
        }
        self.outputs.extend(out.iter().cloned().map(|o| (self.now, o)));
        out
    }

    /// One 1 ms step: the arm moves, its wrench and (every `joint_state_every` ticks) its
    /// joint states and current pose go to the driver, then the driver's tick.
    pub fn step(&mut self) {
        self.arm.tick();
        self.ticks += 1;
        self.now = Duration::from_nanos(self.ticks * (TICK_S * 1e9).round() as u64);
        let stamp = Time::from_nanos((PAIR_EPOCH_NS + self.now.as_nanos() as u64) as i64);
        let in_gap = |gap: Option<(Duration, Duration)>, now: Duration| gap.is_some_and(|(a, b)| now >= a && now < b);
        if let Some(w) = self.arm.wrench_message(stamp) {
            if !in_gap(self.wrench_gap, self.now) {
                self.send(Input::Wrench(w));
            }
        }
        if self.ticks.is_multiple_of(u64::from(self.joint_state_every.max(1)))
            && !in_gap(self.joint_gap, self.now)
            && !self.arm.joint_states_paused()
        {
            let _ = self.arm.update_joints();
            let js = self.arm.joint_state_message(stamp);
            self.joint_states_sent += 1;
            let n = u64::from(self.lose_every_nth_joint_state);
            if n == 0 || !self.joint_states_sent.is_multiple_of(n) {
                self.send(Input::JointState(js));
                // As franka's broadcaster does, with the joint states; the driver uses the
                // one its `pose_source` names.
                self.send(Input::CurrentPose(self.arm.current_pose_message(stamp)));
            }
        }
        if let (Some((asked, k)), Some(after)) = (self.pending_call, self.stiffness_answer_after) {
            if self.now >= asked + after {
                self.pending_call = None;
                let _ = self.arm.set_stiffness(k.stiffness);
                self.send(Input::StiffnessAck(Ok(())));
            }
        }
        self.send(Input::Tick);
    }

    /// Steps until the goal ends or `limit_s` of simulated time passed since now.
    pub fn run_until_result(&mut self, limit_s: f64) -> Option<LocateHoleResult> {
        let until = self.now + Duration::from_secs_f64(limit_s);
        while self.result.is_none() && self.now < until {
            self.step();
        }
        self.result.clone()
    }

    /// Steps for `s` of simulated time, whatever happens meanwhile.
    pub fn run_for(&mut self, s: f64) {
        let until = self.now + Duration::from_secs_f64(s);
        while self.now < until {
            self.step();
        }
    }

    /// The records the driver produced (for a bag), in order.
    pub fn records(&self) -> impl Iterator<Item = &Record> {
        self.outputs.iter().filter_map(|(_, o)| if let Output::Record(r) = o { Some(r) } else { None })
    }

    /// The phase of the touch in flight.
    pub fn touch_phase(&self) -> Option<crate::touch::PhaseKind> {
        self.driver.session().map(|s| s.touch_phase())
    }

    /// Steps until `done` holds (true) or `limit_s` of simulated time passed (false).
    pub fn run_until(&mut self, limit_s: f64, mut done: impl FnMut(&Pair) -> bool) -> bool {
        let until = self.now + Duration::from_secs_f64(limit_s);
        while self.now < until && self.result.is_none() {
            if done(self) {
                return true;
            }
            self.step();
        }
        done(self)
    }

    /// How many touches the driver reported so far.
    pub fn touches(&self) -> usize {
        self.outputs.iter().filter(|(_, o)| matches!(o, Output::Touch(_))).count()
    }
}
