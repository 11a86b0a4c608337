//! The node's side of recording: one [`GoalBag`] per goal, called at each input and output
//! of the driver loop (see [`crate::bag`] for the layout).

use super::msgs::{JointState, LocateHoleGoal, LocateHoleResult, StringMsg, Time};
use super::params::NodeParams;
use crate::bag::record::Recorder;
use crate::bag::{log_time_ns, params_yaml, BagStart, Role, Topics};
use crate::map::Map;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Duration;
use tracing::{info, warn};

/// What a goal's bag needs from the node.
pub struct BagContext<'a> {
    pub epoch_ns: u64,
    pub urdf: &'a str,
    pub topics: &'a Topics,
    /// The joint state that gave the goal's start pose, and when it arrived.
    pub last_joints: Option<&'a (JointState, Duration)>,
}

/// The bag of the goal in progress; does nothing when recording is off.
pub struct GoalBag {
    recorder: Option<Recorder>,
    params: NodeParams,
    epoch_ns: u64,
}

impl GoalBag {
    pub fn off() -> GoalBag {
        GoalBag { recorder: None, params: NodeParams::default(), epoch_ns: 0 }
    }

    /// Starts recording into `params.record_dir` (off when it is empty): the start pose's joint
    /// state and the goal at `at`.
    pub fn start(
        ctx: &BagContext<'_>,
        goal: &LocateHoleGoal,
        goal_id: String,
        seed: u64,
        params: &NodeParams,
        map: &Map,
        at: Duration,
    ) -> GoalBag {
        let mut bag = GoalBag { recorder: None, params: params.clone(), epoch_ns: ctx.epoch_ns };
        if params.record_dir.is_empty() {
            return bag;
        }
        let map_yaml = match std::fs::read_to_string(&map.source) {
            Ok(text) => text,
            Err(e) => {
                warn!("not recording: map {} unreadable: {e}", map.source.display());
                return bag;
            }
        };
        let start = BagStart {
            goal: goal.clone(),
            goal_id,
            seed,
            params: params.clone(),
            map_path: map.source.display().to_string(),
            map_yaml,
            urdf: ctx.urdf.to_string(),
            epoch_ns: ctx.epoch_ns,
            topics: ctx.topics.clone(),
        };
        let now_ns = log_time_ns(ctx.epoch_ns, at);
        match Recorder::start(Path::new(&params.record_dir), &start, now_ns) {
            Ok(r) => {
                info!("recording this goal to {}", r.path().display());
                bag.recorder = Some(r);
            }
            Err(e) => warn!("not recording: {e}"),
        }
        if let Some((msg, when)) = ctx.last_joints {
            bag.record(Role::JointStates, *when, Some(msg.header.stamp), msg);
        }
        bag.record(Role::Goal, at, None, goal);
        bag
    }

    /// One message handled or sent `at` after the node started.
    pub fn record<T: Serialize>(&mut self, role: Role, at: Duration, stamp: Option<Time>, msg: &T) {
        if let Some(r) = &mut self.recorder {
            r.record(role, at, stamp, msg);
        }
    }

    fn record_time(&mut self, role: Role, at: Duration) {
        let t = Time::from_nanos(i64::try_from(log_time_ns(self.epoch_ns, at)).unwrap_or(i64::MAX));
        self.record(role, at, None, &t);
    }

    /// A tick with the parameters it retunes with (recorded when they changed).
    pub fn tick(&mut self, at: Duration, params: &NodeParams) {
        if self.recorder.is_none() {
            return;
        }
        if *params != self.params {
            self.params = params.clone();
            self.record(Role::Params, at, None, &StringMsg { data: params_yaml(params) });
        }
        self.record_time(Role::Tick, at);
    }

    pub fn cancel(&mut self, at: Duration) {
        self.record_time(Role::Cancel, at);
    }

    /// Ends the chunk being written (after each touch).
    pub fn flush(&mut self) {
        if let Some(r) = &mut self.recorder {
            r.flush();
        }
    }

    /// Records the result (none when the node stopped first) and closes the bag.
    pub fn finish(mut self, result: Option<&LocateHoleResult>, at: Duration) {
        let Some(mut r) = self.recorder.take() else { return };
        let mut meta = BTreeMap::new();
        match result {
            Some(res) => {
                r.record(Role::Result, at, None, res);
                let outcome = res.outcome().map_or_else(|| res.outcome.to_string(), |o| format!("{o:?}"));
                meta.insert("outcome".to_string(), outcome);
                meta.insert("result".to_string(), serde_json::to_string(res).unwrap_or_default());
            }
            None => {
                meta.insert("outcome".to_string(), "INTERRUPTED".to_string());
                meta.insert("result".to_string(), "the node stopped before the goal ended".to_string());
            }
        }
        match r.finish(meta) {
            Ok(path) => info!("bag written: {}", path.display()),
            Err(e) => warn!("bag not closed cleanly: {e}"),
        }
    }
}
