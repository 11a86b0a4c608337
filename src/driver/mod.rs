//! The one driver of a `locate_hole` node (sans-IO, as quinn-proto's `Connection` is for quinn).
//!
//! Everything between the wire and the [`Session`] lives here: decoding wrench and
//! joint-state messages (forward kinematics included), goal admission (the map, validation,
//! waiting for the first pose), the parameters in force and their live retune, cancel, the
//! setpoint rate gate ([`gate`]) and what the goal's bag records ([`record`]). [`Driver::handle`]
//! takes one typed [`Input`] with `now` (time since the node started) and returns the
//! [`Output`]s to send, in order. No I/O and no clock: the ROS node pumps it from DDS
//! (`crate::ros::node`), replay from a bag (`crate::bag::replay`), the tests from a simulated
//! arm (`crate::sim::pair`).
//!
//! The retune rule: parameter changes apply from the next touch of the goal in progress, but
//! never override the goal's own fields (`strategy`, `max_touches`), which hold for that goal.

pub mod gate;
pub mod goal;
pub mod maps;
pub mod outputs;
pub mod pose;
pub mod record;
pub mod scene;
#[cfg(test)]
mod tests;

use crate::kinematics::Fr3Model;
use crate::msgs::{
    ImpedanceSetpoint, JointState, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, MarkerArray, OccupancyGrid,
    PoseStamped, StringMsg, TfMessage, Touch, WrenchStamped,
};
use crate::params::NodeParams;
use crate::registration::StrategyKind;
use crate::session::{GoalOutcome, GoalResult, GoalSpec, Session, SessionEvent};
use crate::touch::{PoseSample, WrenchSample};
use gate::OutputGate;
use goal::{goal_spec, GoalChoices, GoalError, PoseError, PoseSource};
use maps::{LoadedMap, MapSource};
use outputs::{feedback_msg, refusal, result_msg, search_region_msg, setpoint_msgs, touch_msg, BASE_FRAME};
use pose::{Decoded, PoseTracker};
use record::{stamp, BagStart, Record, Role, Topics};
use std::time::Duration;

/// How long a goal that arrives before the first joint state waits for one (s).
pub const FIRST_POSE_WAIT_S: f64 = 2.0;

/// What the driver is made with.
pub struct DriverConfig {
    pub kinematics: Fr3Model,
    /// The robot model's text (bags carry it).
    pub urdf: String,
    /// The node's resolved topic names (bags name their channels after them).
    pub topics: Topics,
    /// The node's start, wall clock, ns since the Unix epoch: header stamps and bag times.
    pub epoch_ns: u64,
    /// The seed of the first goal; goals are numbered from it.
    pub first_seed: u64,
    /// The parameters in force at the start.
    pub params: NodeParams,
}

/// One input, as it arrived.
// A goal is rare and each input is moved once into `handle`: boxing would buy nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Input {
    Wrench(WrenchStamped),
    JointState(JointState),
    /// The measured TCP pose, when `pose_source` is `current_pose`.
    CurrentPose(PoseStamped),
    /// The 1 ms tick: motion, timeouts.
    Tick,
    /// A new goal (`id` names it in logs and bags).
    Goal {
        goal: LocateHoleGoal,
        id: String,
    },
    /// Cancel the goal in progress.
    Cancel,
    /// The node is stopping (SIGINT, SIGTERM): retract the goal in progress to the safe height
    /// if the inputs allow, then end it; its bag is marked INTERRUPTED.
    Shutdown,
    /// The parameters in force changed (validated by [`NodeParams::set`]).
    Params(NodeParams),
    /// The controller's answer to the last [`Output::Stiffness`]: taken, or refused (its
    /// reason, or why the call failed).
    StiffnessAck(Result<(), String>),
    /// The nodes besides this one publishing on the target topic of a controller that
    /// ignores its target while it has more than one publisher (crisp), as the graph shows
    /// them when a goal arrives: the pump sends it just before that [`Input::Goal`], which
    /// is refused while any is there.
    TargetPublishers(Vec<String>),
}

/// What an operator wants to see in the log; the pump logs them.
#[derive(Debug, Clone, PartialEq)]
pub enum Notice {
    GoalStarted {
        map: String,
        strategy: StrategyKind,
        initial_guess: [f64; 3],
    },
    /// The goal ended before its first touch (invalid, no pose ...).
    GoalRefused {
        outcome: GoalOutcome,
        message: String,
    },
    GoalWaitingForPose {
        topic: String,
    },
    /// A fault the arm holds through (`pauses` so far in the goal).
    Paused {
        cause: String,
        pauses: u32,
    },
    /// Fresh inputs again after `paused_s`: the touch resumed from a safe state.
    Resumed {
        paused_s: f64,
    },
    /// A slide stopped short and the probe lifted; the search goes on.
    SlideStopped {
        why: String,
    },
    ContactDetected {
        normal_force_n: f64,
    },
    /// The pose input (joint states or current poses, `what`) gives no pose.
    PoseInputUnusable {
        what: &'static str,
        topic: String,
        why: String,
    },
    PoseInputUsable {
        what: &'static str,
        topic: String,
    },
}

/// One thing to send or do, in order.
#[derive(Debug, Clone)]
pub enum Output {
    /// The goal was accepted: the pump accepts it on the action server.
    Accepted,
    /// Set this stiffness on the controller, as its profile says, and answer with
    /// [`Input::StiffnessAck`].
    Stiffness(crate::touch::StiffnessRequest),
    /// The goal was rejected (another one runs).
    Rejected {
        reason: String,
    },
    /// The new equilibrium: on the equilibrium-pose and impedance-setpoint topics.
    /// `contact_stop`: the stop of a contact, sent from the wrench sample that crossed.
    Setpoint {
        pose: PoseStamped,
        setpoint: ImpedanceSetpoint,
        contact_stop: bool,
    },
    Touch(Touch),
    SearchRegion(OccupancyGrid),
    /// The located frames, on `/tf_static` (latched).
    Tf(TfMessage),
    /// The picture of the search, on `~/markers` (latched).
    Markers(MarkerArray),
    Feedback(LocateHoleFeedback),
    /// The goal's result: the goal is over.
    Result(LocateHoleResult),
    Record(Record),
    Notice(Notice),
}

/// A goal that waits for its first pose.
struct Waiting {
    spec: GoalSpec,
    /// The parameters the goal was admitted with (its bag starts with them).
    params: NodeParams,
    goal: LocateHoleGoal,
    id: String,
    map: LoadedMap,
    deadline_s: f64,
}

/// The goal in progress.
struct Running {
    session: Session,
    choices: GoalChoices,
    recording: bool,
    /// The goal ends because the node is stopping.
    shutting_down: bool,
    /// The touches so far, for the markers.
    marks: Vec<scene::TouchMark>,
}

enum State {
    Idle,
    Waiting(Box<Waiting>),
    Running(Box<Running>),
}

/// The driver: one per node.
pub struct Driver {
    config: DriverConfig,
    maps: Box<dyn MapSource>,
    pose: PoseTracker,
    state: State,
    gate: OutputGate,
    next_seed: u64,
    out: Vec<Output>,
    /// The pose comes from `current_pose` (the topic table says so, fixed at start-up)
    /// instead of the joint states.
    pose_from_current_pose: bool,
    /// The controller profile, fixed at start-up (the node's topics and calls are made for it).
    controller: crate::params::controller::Profile,
    /// [`Input::TargetPublishers`], for the next goal.
    target_publishers: Vec<String>,
}

impl Driver {
    pub fn new(config: DriverConfig, maps: Box<dyn MapSource>) -> Driver {
        let pose = PoseTracker::new(config.kinematics.clone());
        let next_seed = config.first_seed;
        let pose_from_current_pose = config.topics.name(Role::CurrentPose).is_some();
        let controller = config.params.controller_profile(BASE_FRAME);
        Driver {
            config,
            maps,
            pose,
            state: State::Idle,
            gate: OutputGate::default(),
            next_seed,
            out: Vec::new(),
            pose_from_current_pose,
            controller,
            target_publishers: Vec::new(),
        }
    }

    /// The touch parameters in force, with the start-up controller's stiffness mode.
    fn touch_params(&self) -> crate::touch::TouchParams {
        let mode = self.controller.stiffness_mode();
        crate::touch::TouchParams {
            stiffness_mode: mode,
            target_filter_s: self.controller.target_filter_s,
            ..self.config.params.touch_params()
        }
    }

    /// The controller profile the driver was made for.
    pub fn controller(&self) -> &crate::params::controller::Profile {
        &self.controller
    }

    /// The parameters in force.
    pub fn params(&self) -> &NodeParams {
        &self.config.params
    }

    /// Whether a goal is in progress (waiting for its pose, or touching).
    pub fn busy(&self) -> bool {
        !matches!(self.state, State::Idle)
    }

    /// The session of the goal in progress.
    pub fn session(&self) -> Option<&Session> {
        match &self.state {
            State::Running(r) => Some(&r.session),
            _ => None,
        }
    }

    /// Handles one input that arrived `now` after the node started.
    pub fn handle(&mut self, input: Input, now: Duration) -> Vec<Output> {
        match input {
            Input::Wrench(msg) => self.on_wrench(msg, now),
            Input::JointState(msg) => self.on_joint_state(msg, now),
            Input::CurrentPose(msg) => self.on_current_pose(msg, now),
            Input::Tick => self.on_tick(now),
            Input::Goal { goal, id } => self.on_goal(goal, id, now),
            Input::Cancel => self.on_cancel(now),
            Input::Shutdown => self.on_shutdown(now),
            Input::Params(p) => self.on_params(p, now),
            Input::TargetPublishers(others) => self.target_publishers = others,
            Input::StiffnessAck(answer) => {
                let data = match &answer {
                    Ok(()) => "ok".to_string(),
                    Err(why) => format!("refused: {why}"),
                };
                self.record(Role::StiffnessAck, now, &StringMsg { data }, None);
                if let State::Running(r) = &mut self.state {
                    let events = r.session.on_stiffness_ack(answer, now.as_secs_f64());
                    self.emit(events, now, false);
                }
            }
        }
        std::mem::take(&mut self.out)
    }

    /// The node stops now: a goal in progress ends CANCELED, saying the arm holds where it is;
    /// its bag is closed INTERRUPTED, without a result.
    pub fn shutdown(&mut self, now: Duration) -> Vec<Output> {
        let message = "the node stopped before the goal ended; the arm holds its last equilibrium";
        match std::mem::replace(&mut self.state, State::Idle) {
            State::Running(r) => {
                let mut result = refusal(GoalOutcome::Canceled, message.into());
                result.touches = r.session.search().touches();
                result.base_height_m = r.session.search().base_height();
                let msg = result_msg(&result);
                if r.recording {
                    self.out.push(Output::Record(Record::Finish { result: None, at: now, interrupted: true }));
                }
                self.out.push(Output::Result(msg));
            }
            State::Waiting(_) => {
                self.out.push(Output::Result(result_msg(&refusal(GoalOutcome::Canceled, message.into()))))
            }
            State::Idle => {}
        }
        std::mem::take(&mut self.out)
    }

    fn record<T: serde::Serialize>(
        &mut self,
        role: Role,
        at: Duration,
        msg: &T,
        with_stamp: Option<crate::msgs::Time>,
    ) {
        if matches!(&self.state, State::Running(r) if r.recording) {
            self.out.push(Output::Record(Record::message(role, at, with_stamp, msg)));
        }
    }

    /// Records an internal channel's message: the time of a tick, cancel or shutdown.
    fn record_time(&mut self, role: Role, now: Duration) {
        let at = stamp(self.config.epoch_ns, now);
        self.record(role, now, &at, None);
    }

    fn on_wrench(&mut self, msg: WrenchStamped, now: Duration) {
        self.record(Role::Wrench, now, &msg, Some(msg.header.stamp));
        let State::Running(r) = &mut self.state else { return };
        let t = now.as_secs_f64();
        let (force, torque) = msg.wrench.to_vectors();
        // Staleness is judged by arrival time: robot and host clocks may differ.
        let events = r.session.on_wrench(WrenchSample { stamp_s: t, force, torque }, t);
        self.emit(events, now, true);
    }

    fn on_joint_state(&mut self, msg: JointState, now: Duration) {
        self.record(Role::JointStates, now, &msg, Some(msg.header.stamp));
        if self.pose_from_current_pose {
            return;
        }
        let had_problem = self.pose.problem.take();
        let decoded = self.pose.on_joint_state(msg, now);
        self.on_decoded_pose(decoded, had_problem, now);
    }

    fn on_current_pose(&mut self, msg: PoseStamped, now: Duration) {
        if !self.pose_from_current_pose {
            return;
        }
        self.record(Role::CurrentPose, now, &msg, Some(msg.header.stamp));
        let had_problem = self.pose.problem.take();
        let decoded = self.pose.on_current_pose(msg, now);
        self.on_decoded_pose(decoded, had_problem, now);
    }

    /// A pose input decoded: fed to the session (or starting a waiting goal), or its problem
    /// noticed once.
    fn on_decoded_pose(&mut self, decoded: Decoded, had_problem: Option<String>, now: Duration) {
        match decoded {
            Decoded::Pose(sample) => {
                if had_problem.is_some() {
                    let PoseSource { what, topic, .. } = self.pose_source();
                    self.out.push(Output::Notice(Notice::PoseInputUsable { what, topic }));
                }
                match &mut self.state {
                    State::Running(r) => {
                        let events = r.session.on_pose(sample, now.as_secs_f64());
                        self.emit(events, now, false);
                    }
                    State::Waiting(_) => {
                        let State::Waiting(w) = std::mem::replace(&mut self.state, State::Idle) else { return };
                        self.start(*w, sample, now);
                    }
                    State::Idle => {}
                }
            }
            Decoded::Unusable(why) => {
                let PoseSource { what, topic, .. } = self.pose_source();
                if had_problem.as_deref() != Some(why.as_str()) {
                    self.out.push(Output::Notice(Notice::PoseInputUnusable { what, topic, why: why.clone() }));
                }
                if let State::Running(r) = &mut self.state {
                    r.session.on_pose_unusable(what, why);
                }
            }
        }
    }

    fn on_tick(&mut self, now: Duration) {
        let t = now.as_secs_f64();
        self.record_time(Role::Tick, now);
        match &mut self.state {
            State::Running(r) => {
                let events = r.session.tick(t);
                self.emit(events, now, false);
            }
            State::Waiting(w) if t >= w.deadline_s => {
                let source = self.pose_source();
                let error = match self.pose.problem.clone() {
                    Some(why) => PoseError::Unusable { input: source, why },
                    None => PoseError::Missing { input: source, wait_s: FIRST_POSE_WAIT_S },
                };
                self.state = State::Idle;
                self.refuse(GoalError::Pose(error));
            }
            _ => {}
        }
    }

    fn on_params(&mut self, params: NodeParams, now: Duration) {
        if params == self.config.params {
            return;
        }
        self.config.params = params;
        let touch = self.touch_params();
        if let State::Running(r) = &mut self.state {
            let search = r.choices.search_params(&self.config.params);
            r.session.retune(search, touch);
        }
        let yaml = StringMsg { data: self.config.params.to_yaml() };
        self.record(Role::Params, now, &yaml, None);
    }

    fn on_cancel(&mut self, now: Duration) {
        self.stop_goal(Role::Cancel, now, "canceled before the first touch");
    }

    fn on_shutdown(&mut self, now: Duration) {
        if let State::Running(r) = &mut self.state {
            r.shutting_down = true;
        }
        self.stop_goal(Role::Shutdown, now, "the node is shutting down");
    }

    /// Cancel and shutdown: a goal in progress retracts (recorded as `role`); one that waits
    /// for its first pose ends at once, CANCELED with `before_first_touch`.
    fn stop_goal(&mut self, role: Role, now: Duration, before_first_touch: &str) {
        self.record_time(role, now);
        match &mut self.state {
            State::Running(r) => {
                let events = r.session.cancel(now.as_secs_f64());
                self.emit(events, now, false);
            }
            State::Waiting(_) => {
                self.state = State::Idle;
                let r = refusal(GoalOutcome::Canceled, before_first_touch.into());
                self.out.push(Output::Result(result_msg(&r)));
            }
            State::Idle => {}
        }
    }

    /// Where the pose comes from, for messages.
    fn pose_source(&self) -> PoseSource {
        let p = &self.config.params;
        let (role, what, param, fallback) = if self.pose_from_current_pose {
            (Role::CurrentPose, "current poses", "current_pose_topic", &p.current_pose_topic)
        } else {
            (Role::JointStates, "joint states", "joint_states_topic", &p.joint_states_topic)
        };
        PoseSource { what, param, topic: self.config.topics.name(role).unwrap_or(fallback).to_string() }
    }

    /// A goal: rejected while another runs; else accepted, then refused (INVALID_GOAL,
    /// SENSOR_FAULT) or started, at once or when the first pose arrives.
    fn on_goal(&mut self, goal: LocateHoleGoal, id: String, now: Duration) {
        if self.busy() {
            self.out.push(Output::Rejected { reason: "one goal at a time: another goal is in progress".into() });
            return;
        }
        self.out.push(Output::Accepted);
        let seed = self.next_seed;
        self.next_seed += 1;
        let admitted = self.admit(&goal, seed);
        let (spec, map) = match admitted {
            Ok(v) => v,
            Err(e) => return self.refuse(e),
        };
        let params = self.config.params.clone();
        let waiting = Waiting { spec, params, goal, id, map, deadline_s: now.as_secs_f64() + FIRST_POSE_WAIT_S };
        match (&self.pose.problem, self.pose.last_pose) {
            // The newest joint state decides: an unusable one means the pose is not known now.
            (Some(why), _) => {
                let error = PoseError::Unusable { input: self.pose_source(), why: why.clone() };
                self.refuse(GoalError::Pose(error))
            }
            (None, Some(pose)) => self.start(waiting, pose, now),
            (None, None) => {
                self.out.push(Output::Notice(Notice::GoalWaitingForPose { topic: self.pose_source().topic }));
                self.state = State::Waiting(Box::new(waiting));
            }
        }
    }

    fn admit(&mut self, goal: &LocateHoleGoal, seed: u64) -> Result<(GoalSpec, LoadedMap), GoalError> {
        let others = std::mem::take(&mut self.target_publishers);
        if self.controller.single_publisher && !others.is_empty() {
            let controller = crate::params::controller::NAMES[self.controller.kind as usize].to_string();
            return Err(GoalError::TargetShared { controller, topic: self.controller.target_topic.clone(), others });
        }
        if goal.map.trim().is_empty() {
            return Err(GoalError::EmptyMap);
        }
        let map = self.maps.load(&goal.map, &self.config.params)?;
        let mut spec = goal_spec(goal, &self.config.params, map.map.clone(), seed)?;
        spec.touch.stiffness_mode = self.controller.stiffness_mode();
        spec.touch.target_filter_s = self.controller.target_filter_s;
        spec.stiffness_call = self.controller.call();
        Ok((spec, map))
    }

    fn refuse(&mut self, e: GoalError) {
        let r = refusal(e.outcome(), e.to_string());
        self.out.push(Output::Notice(Notice::GoalRefused { outcome: r.outcome, message: r.message.clone() }));
        self.out.push(Output::Result(result_msg(&r)));
    }

    fn start(&mut self, w: Waiting, pose: PoseSample, now: Duration) {
        let strategy = w.spec.search.strategy;
        let seed = w.spec.seed;
        let choices = GoalChoices::of(&w.goal).unwrap_or_default();
        let (session, events) = match Session::start(w.spec.clone(), pose, now.as_secs_f64()) {
            Ok(v) => v,
            Err(e) => return self.refuse(GoalError::Start(e)),
        };
        let g = &w.goal.initial_guess;
        let started = Notice::GoalStarted { map: w.goal.map.clone(), strategy, initial_guess: [g.x, g.y, g.z] };
        self.out.push(Output::Notice(started));
        let recording = !w.params.record_dir.is_empty();
        let running = Running { session, choices, recording, shutting_down: false, marks: Vec::new() };
        self.state = State::Running(Box::new(running));
        self.gate = OutputGate::default();
        if recording {
            self.start_bag(&w, seed, now);
        }
        let cleared = scene::cleared(stamp(self.config.epoch_ns, now), BASE_FRAME);
        self.record(Role::Markers, now, &cleared, None);
        self.out.push(Output::Markers(cleared));
        // Parameters set while the goal waited for its first pose apply from its next touch,
        // as a change during the goal does (and the bag records the change the same way).
        if self.config.params != w.params {
            let current = std::mem::replace(&mut self.config.params, w.params.clone());
            self.on_params(current, now);
        }
        self.emit(events, now, false);
    }

    fn start_bag(&mut self, w: &Waiting, seed: u64, now: Duration) {
        let start = BagStart {
            goal: w.goal.clone(),
            goal_id: w.id.clone(),
            seed,
            params: w.params.clone(),
            map: w.map.sources.clone(),
            urdf: self.config.urdf.clone(),
            epoch_ns: self.config.epoch_ns,
            topics: self.config.topics.clone(),
            at: now,
        };
        self.out.push(Output::Record(Record::Start(Box::new(start))));
        if self.pose_from_current_pose {
            if let Some((msg, when)) = &self.pose.last_current {
                let rec = Record::message(Role::CurrentPose, *when, Some(msg.header.stamp), msg);
                self.out.push(Output::Record(rec));
            }
        } else if let Some((msg, when)) = &self.pose.last_joints {
            let rec = Record::message(Role::JointStates, *when, Some(msg.header.stamp), msg);
            self.out.push(Output::Record(rec));
        }
        self.out.push(Output::Record(Record::message(Role::Goal, now, None, &w.goal)));
    }

    /// Sends a step's session events through the rate gate, as messages and records.
    fn emit(&mut self, events: Vec<SessionEvent>, now: Duration, from_wrench: bool) {
        let routed = self.gate.route(events, now.as_secs_f64(), from_wrench);
        let contact_stop = from_wrench
            && matches!(routed.first(), Some(SessionEvent::Setpoint(_)))
            && routed.iter().any(|e| matches!(e, SessionEvent::ContactDetected { .. }));
        let at = stamp(self.config.epoch_ns, now);
        for ev in routed {
            match ev {
                SessionEvent::Setpoint(sp) => {
                    let (pose, setpoint) = setpoint_msgs(&sp, at);
                    self.record(Role::EquilibriumPose, now, &pose, Some(at));
                    self.record(Role::ImpedanceSetpoint, now, &setpoint, Some(at));
                    self.out.push(Output::Setpoint { pose, setpoint, contact_stop });
                }
                SessionEvent::Touch(rec) => self.touched(&rec, now),
                SessionEvent::Feedback(p) => self.feedback(&p, now),
                SessionEvent::Paused { cause, pauses } => {
                    self.out.push(Output::Notice(Notice::Paused { cause, pauses }));
                    if let Some(p) = self.session().map(|s| s.search().progress()) {
                        self.feedback(&p, now);
                    }
                }
                SessionEvent::Resumed { paused_s } => self.out.push(Output::Notice(Notice::Resumed { paused_s })),
                SessionEvent::SlideStopped { why } => self.out.push(Output::Notice(Notice::SlideStopped { why })),
                SessionEvent::Stiffness(k) => self.out.push(Output::Stiffness(k)),
                SessionEvent::Finished(r) => self.finished(&r, now),
                SessionEvent::ContactDetected { normal_force_n, .. } => {
                    self.out.push(Output::Notice(Notice::ContactDetected { normal_force_n }))
                }
            }
        }
    }

    fn feedback(&mut self, p: &crate::registration::Progress, now: Duration) {
        let pauses = self.session().map_or(0, Session::sensor_pauses);
        let mut msg = feedback_msg(p, pauses);
        msg.path_length = self.session().map_or(0.0, Session::path_length_m);
        self.record(Role::Feedback, now, &msg, None);
        self.out.push(Output::Feedback(msg));
    }

    fn touched(&mut self, rec: &crate::session::TouchRecord, now: Duration) {
        let at = stamp(self.config.epoch_ns, now);
        let msg = touch_msg(rec, at, BASE_FRAME);
        let State::Running(run) = &mut self.state else { return };
        run.marks.push(scene::TouchMark {
            index: rec.index,
            target: rec.target,
            contact: rec.contact,
            region: rec.region,
        });
        let grid = search_region_msg(run.session.search(), at, &self.config.params.object_frame);
        self.record(Role::Touches, now, &msg, Some(at));
        self.record(Role::SearchRegion, now, &grid, Some(at));
        self.out.push(Output::Touch(msg));
        self.out.push(Output::SearchRegion(grid));
        self.scene(None, now);
        if matches!(&self.state, State::Running(r) if r.recording) {
            self.out.push(Output::Record(Record::Flush));
        }
    }

    /// The markers, and the frames once the registration places the object (`hole`: the
    /// located hole, when the goal succeeded).
    fn scene(&mut self, hole: Option<nalgebra::Point3<f64>>, now: Duration) {
        let at = stamp(self.config.epoch_ns, now);
        let State::Running(run) = &self.state else { return };
        let search = run.session.search();
        let markers = scene::markers_msg(search, &run.marks, at, BASE_FRAME);
        let p = &self.config.params;
        let names = scene::FrameNames { base: BASE_FRAME, object: &p.object_frame, hole: &p.hole_frame };
        let tf = scene::Placement::believed(search).map(|placed| scene::tf_msg(names, at, &placed, hole));
        self.record(Role::Markers, now, &markers, None);
        self.out.push(Output::Markers(markers));
        if let Some(tf) = tf {
            self.record(Role::TfStatic, now, &tf, None);
            self.out.push(Output::Tf(tf));
        }
    }

    fn finished(&mut self, r: &GoalResult, now: Duration) {
        let shutting_down = matches!(&self.state, State::Running(run) if run.shutting_down);
        let mut msg = result_msg(r);
        let hole = r.hole_centre.filter(|_| r.outcome == GoalOutcome::Succeeded);
        if let (Some(h), Some(session)) = (hole, self.session()) {
            let rotation = crate::registration::yaw::turned(&session.search().setup().base_from_map, r.map_yaw_rad);
            msg.hole_pose = scene::hole_pose(BASE_FRAME, stamp(self.config.epoch_ns, now), h, &rotation);
            self.scene(Some(h), now);
        }
        if shutting_down && r.outcome == GoalOutcome::Canceled {
            msg.message = "the node is shutting down; the probe was retracted to the safe height".into();
        }
        self.record(Role::Result, now, &msg, None);
        if matches!(&self.state, State::Running(run) if run.recording) {
            let finish = Record::Finish { result: Some(msg.clone()), at: now, interrupted: shutting_down };
            self.out.push(Output::Record(finish));
        }
        self.out.push(Output::Result(msg));
        self.state = State::Idle;
    }
}
