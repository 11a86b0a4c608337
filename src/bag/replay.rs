//! Replay: drives a [`Session`] from a bag's recorded inputs on the recorded clock, through
//! the node's own [`OutputGate`], and compares every output with the recorded one.

use super::compare::{self, Fields};
use super::read::Bag;
use super::{now_s, params_from_yaml, BagError, Role};
use crate::kinematics::Fr3Model;
use crate::map::Map;
use crate::ros::goal::{feedback_msg, goal_spec_for, result_msg, search_region_msg, touch_msg, touch_params};
use crate::ros::msgs::{
    from_cdr, ImpedanceSetpoint, JointState, LocateHoleFeedback, LocateHoleGoal, LocateHoleResult, OccupancyGrid,
    PoseStamped, StringMsg, Time, Touch, WrenchStamped,
};
use crate::ros::params::NodeParams;
use crate::ros::route::{setpoint_msgs, OutputGate, BASE_FRAME};
use crate::session::{Session, SessionEvent};
use crate::touch::{PoseSample, WrenchSample};
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

/// The outputs the replay compares.
const OUTPUTS: [Role; 6] =
    [Role::EquilibriumPose, Role::ImpedanceSetpoint, Role::Touches, Role::SearchRegion, Role::Feedback, Role::Result];

/// The first output that differs.
#[derive(Debug, Clone, PartialEq)]
pub struct Mismatch {
    pub topic: String,
    pub role: Role,
    /// Index among that topic's messages, 0 first.
    pub index: usize,
    /// Node time of the recorded message (s since the node started).
    pub time_s: f64,
    pub field: String,
    pub expected: String,
    pub got: String,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} #{} at t={:.6} s: {} expected {} got {}",
            self.topic, self.index, self.time_s, self.field, self.expected, self.got
        )
    }
}

/// How a replay went.
#[derive(Debug, Clone)]
pub struct ReplayReport {
    pub inputs: usize,
    /// Outputs compared per role.
    pub compared: BTreeMap<Role, usize>,
    pub mismatch: Option<Mismatch>,
    /// Set when the bag is truncated: only its complete part was replayed.
    pub truncated: Option<String>,
    /// The replayed result, if the goal ended within the bag.
    pub result: Option<LocateHoleResult>,
}

impl ReplayReport {
    pub fn matched(&self) -> bool {
        self.mismatch.is_none()
    }

    /// One line for the operator.
    pub fn summary(&self) -> String {
        let n: usize = self.compared.values().sum();
        let outcome = self.result.as_ref().map_or("no result in the bag".to_string(), |r| {
            let name = r.outcome().map_or_else(|| r.outcome.to_string(), |o| format!("{o:?}"));
            format!("{name} after {} touches", r.touches)
        });
        let state = match (&self.mismatch, &self.truncated) {
            (Some(m), _) => format!("MISMATCH: {m}"),
            (None, Some(why)) => format!("truncated bag ({why}): its complete part reproduces"),
            (None, None) => "reproduces".into(),
        };
        format!("replay: {} inputs, {n} outputs compared, {outcome}: {state}", self.inputs)
    }
}

/// What the replay produced, per output role: `(now_s, fields)`.
type Produced = BTreeMap<Role, Vec<(f64, Fields)>>;

fn decode<T: DeserializeOwned>(role: Role, data: &[u8]) -> Result<T, BagError> {
    from_cdr(data).map_err(|e| BagError::Format(format!("{role:?}: {e}")))
}

fn meta<'a>(m: &'a BTreeMap<String, String>, key: &str) -> Result<&'a str, BagError> {
    m.get(key).map(String::as_str).ok_or_else(|| BagError::Format(format!("metadata `touch_locator` lacks `{key}`")))
}

/// The goal's replay state.
struct Replayer {
    map: Arc<Map>,
    kin: Fr3Model,
    seed: u64,
    params: NodeParams,
    last_pose: Option<PoseSample>,
    session: Option<Session>,
    gate: OutputGate,
    produced: Produced,
    result: Option<LocateHoleResult>,
}

impl Replayer {
    fn step(&mut self, role: Role, data: &[u8], t: f64) -> Result<(), BagError> {
        let (events, from_wrench) = match role {
            Role::Wrench => {
                let msg: WrenchStamped = decode(role, data)?;
                let (force, torque) = msg.wrench.to_vectors();
                let sample = WrenchSample { stamp_s: t, force, torque };
                (self.session.as_mut().map(|s| s.on_wrench(sample, t)), true)
            }
            Role::JointStates => {
                let msg: JointState = decode(role, data)?;
                let q = match self.kin.joints_from_state(&msg.name, &msg.position) {
                    Ok(q) => q,
                    Err(e) => {
                        if let Some(s) = self.session.as_mut() {
                            s.on_pose_unusable(e.to_string());
                        }
                        return Ok(());
                    }
                };
                let tcp = self.kin.forward(&q);
                let sample =
                    PoseSample { stamp_s: t, position: tcp.translation.vector.into(), orientation: tcp.rotation };
                self.last_pose = Some(sample);
                (self.session.as_mut().map(|s| s.on_pose(sample, t)), false)
            }
            Role::Tick => {
                let (search, touch) = (self.params.search_params(), touch_params(&self.params));
                (
                    self.session.as_mut().map(|s| {
                        s.retune(search, touch);
                        s.tick(t)
                    }),
                    false,
                )
            }
            Role::Params => {
                let msg: StringMsg = decode(role, data)?;
                self.params = params_from_yaml(&msg.data)?;
                return Ok(());
            }
            Role::Cancel => (self.session.as_mut().map(|s| s.cancel(t)), false),
            Role::Goal => {
                let goal: LocateHoleGoal = decode(role, data)?;
                let spec = goal_spec_for(&goal, &self.params, self.map.clone(), self.seed).map_err(BagError::Format)?;
                let pose = self.last_pose.ok_or_else(|| BagError::Format("goal before any joint state".into()))?;
                let (session, events) =
                    Session::start(spec, pose, t).map_err(|e| BagError::Format(format!("goal: {e}")))?;
                self.session = Some(session);
                (Some(events), false)
            }
            _ => return Ok(()),
        };
        if let Some(events) = events {
            let routed = self.gate.route(events, t, from_wrench);
            self.emit(routed, t);
        }
        Ok(())
    }

    fn emit(&mut self, events: Vec<SessionEvent>, t: f64) {
        let mut push = |role: Role, f: Fields| self.produced.entry(role).or_default().push((t, f));
        let mut finished = false;
        for ev in events {
            match ev {
                SessionEvent::Setpoint(sp) => {
                    let (pose, setpoint) = setpoint_msgs(&sp, Time::ZERO);
                    push(Role::EquilibriumPose, compare::pose_stamped(&pose));
                    push(Role::ImpedanceSetpoint, compare::impedance_setpoint(&setpoint));
                }
                SessionEvent::Touch(rec) => {
                    push(Role::Touches, compare::touch(&touch_msg(&rec, Time::ZERO, BASE_FRAME)));
                    if let Some(s) = &self.session {
                        push(Role::SearchRegion, compare::grid(&search_region_msg(s.search(), Time::ZERO)));
                    }
                }
                SessionEvent::Feedback(p) => push(Role::Feedback, compare::feedback(&feedback_msg(&p))),
                SessionEvent::Finished(r) => {
                    let msg = result_msg(&r);
                    push(Role::Result, compare::result(&msg));
                    self.result = Some(msg);
                    finished = true;
                }
                SessionEvent::ContactDetected { .. } => {}
            }
        }
        if finished {
            self.session = None;
        }
    }
}

/// Recorded outputs as fields.
fn recorded(role: Role, data: &[u8]) -> Result<Fields, BagError> {
    Ok(match role {
        Role::EquilibriumPose => compare::pose_stamped(&decode::<PoseStamped>(role, data)?),
        Role::ImpedanceSetpoint => compare::impedance_setpoint(&decode::<ImpedanceSetpoint>(role, data)?),
        Role::Touches => compare::touch(&decode::<Touch>(role, data)?),
        Role::SearchRegion => compare::grid(&decode::<OccupancyGrid>(role, data)?),
        Role::Feedback => compare::feedback(&decode::<LocateHoleFeedback>(role, data)?),
        _ => compare::result(&decode::<LocateHoleResult>(role, data)?),
    })
}

/// Replays a bag read by [`super::read::read_bag`].
pub fn replay(bag: &Bag) -> Result<ReplayReport, BagError> {
    let m = bag.metadata("touch_locator").ok_or_else(|| match &bag.truncated {
        Some(why) => {
            BagError::Format(format!("truncated before its `touch_locator` metadata ({why}): nothing to replay"))
        }
        None => BagError::Format("no `touch_locator` metadata: not a touch_locator bag".into()),
    })?;
    if let Some(d) = bag.metadata("touch_locator_result").and_then(|r| r.get("dropped_messages")) {
        if d != "0" {
            return Err(BagError::Format(format!("the recorder dropped {d} messages: this bag cannot replay exactly")));
        }
    }
    let epoch_ns: u64 = meta(m, "epoch_ns")?.parse().map_err(|e| BagError::Format(format!("epoch_ns: {e}")))?;
    let map = Map::from_yaml(meta(m, "map_yaml")?, Path::new(meta(m, "map_path")?))
        .map_err(|e| BagError::Format(format!("recorded map: {e}")))?;
    let kin = Fr3Model::from_urdf_str(meta(m, "urdf")?).map_err(|e| BagError::Format(format!("recorded URDF: {e}")))?;
    let mut r = Replayer {
        map: Arc::new(map),
        kin,
        seed: meta(m, "seed")?.parse().map_err(|e| BagError::Format(format!("seed: {e}")))?,
        params: params_from_yaml(meta(m, "params")?)?,
        last_pose: None,
        session: None,
        gate: OutputGate::default(),
        produced: Produced::new(),
        result: None,
    };
    let roles = bag.roles()?;
    let mut expected = Produced::new();
    let mut inputs = 0;
    for msg in &bag.messages {
        let Some(&role) = roles.get(&msg.channel_id) else { continue };
        let t = now_s(epoch_ns, msg.log_ns);
        if OUTPUTS.contains(&role) {
            expected.entry(role).or_default().push((t, recorded(role, &msg.data)?));
        } else {
            inputs += 1;
            r.step(role, &msg.data, t)?;
        }
    }
    let topic = |role: Role| bag.channels.values().find(|c| c.type_name == role.type_name()).map(|c| c.topic.clone());
    let mut compared = BTreeMap::new();
    let mut first: Option<Mismatch> = None;
    for role in OUTPUTS {
        let (exp, got) = (expected.remove(&role).unwrap_or_default(), r.produced.remove(&role).unwrap_or_default());
        let mut found = None;
        for (index, ((te, e), (tg, g))) in exp.iter().zip(&got).enumerate() {
            let d = if te.to_bits() != tg.to_bits() {
                Some(("time".to_string(), format!("{te:?}"), format!("{tg:?}")))
            } else {
                compare::diff(e, g)
            };
            if let Some((field, expected, got)) = d {
                found = Some((index, *te, field, expected, got));
                break;
            }
        }
        if found.is_none() && bag.truncated.is_none() && exp.len() != got.len() {
            let index = exp.len().min(got.len());
            let time_s = exp.get(index).or(got.get(index)).map_or(0.0, |(t, _)| *t);
            found = Some((index, time_s, "count".into(), exp.len().to_string(), got.len().to_string()));
        }
        compared.insert(role, exp.len().min(got.len()));
        if let Some((index, time_s, field, expected, got)) = found {
            if first.as_ref().is_none_or(|f| time_s < f.time_s) {
                let topic = topic(role).unwrap_or_else(|| role.key().to_string());
                first = Some(Mismatch { topic, role, index, time_s, field, expected, got });
            }
        }
    }
    Ok(ReplayReport { inputs, compared, mismatch: first, truncated: bag.truncated.clone(), result: r.result })
}
