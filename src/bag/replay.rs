//! Replay: feeds a bag's recorded inputs to the node's own [`Driver`] on the recorded clock
//! and compares every output with the recorded one. The driver is made from the bag alone
//! (its parameters, map bytes, robot model, seed and clock).

use super::compare::{self, Fields};
use super::read::Bag;
use super::{now_s, recorded_map, BagError, Role, Topics};
use crate::driver::maps::{FixedMap, LoadedMap};
use crate::driver::{Driver, DriverConfig, Input, Output};
use crate::kinematics::Fr3Model;
use crate::msgs::{
    from_cdr, ImpedanceSetpoint, JointState, LocateHoleFeedback, LocateHoleFeedbackV1, LocateHoleGoal,
    LocateHoleResult, MarkerArray, OccupancyGrid, PoseStamped, StringMsg, TfMessage, Touch, WrenchStamped,
};
use crate::params::NodeParams;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;
use std::time::Duration;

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

/// The recorded input of a message, `None` for outputs.
fn input(role: Role, data: &[u8]) -> Result<Option<Input>, BagError> {
    Ok(Some(match role {
        Role::Wrench => Input::Wrench(decode::<WrenchStamped>(role, data)?),
        Role::JointStates => Input::JointState(decode::<JointState>(role, data)?),
        Role::CurrentPose => Input::CurrentPose(decode::<PoseStamped>(role, data)?),
        Role::Tick => Input::Tick,
        Role::Cancel => Input::Cancel,
        Role::Shutdown => Input::Shutdown,
        Role::Goal => Input::Goal {
            goal: LocateHoleGoal::from_cdr_any(data).map_err(|e| BagError::Format(format!("{role:?}: {e}")))?,
            id: "replayed".into(),
        },
        Role::Params => {
            let msg: StringMsg = decode(role, data)?;
            Input::Params(recorded_params(&msg.data)?)
        }
        Role::StiffnessAck => {
            let msg: StringMsg = decode(role, data)?;
            Input::StiffnessAck(match msg.data.strip_prefix("refused: ") {
                Some(why) => Err(why.to_string()),
                None if msg.data == "ok" => Ok(()),
                None => {
                    return Err(BagError::Format("a stiffness answer that is neither `ok` nor `refused: …`".into()))
                }
            })
        }
        _ => return Ok(None),
    }))
}

/// The parameters a bag recorded. A bag from before a parameter existed ran with the
/// behaviour it had then: `sensor_grace` 0 (every fault final at once) and `pose_timeout`
/// equal to `wrench_timeout` (one staleness limit for both inputs).
fn recorded_params(yaml: &str) -> Result<NodeParams, BagError> {
    let mut p = NodeParams::from_yaml(yaml).map_err(|e| BagError::Format(e.to_string()))?;
    let has = |key: &str| yaml.lines().any(|l| l.starts_with(key));
    if !has("sensor_grace:") {
        p.sensor_grace_s = 0.0;
    }
    if !has("pose_timeout:") {
        p.pose_timeout_s = p.wrench_timeout_s;
    }
    Ok(p)
}

/// Keeps the driver's outputs that a bag records, as fields.
/// `scene`: the bag records `/tf_static`, `~/markers` and the result's `hole_pose` (bags
/// recorded before those existed do not).
fn collect(outputs: Vec<Output>, t: f64, scene: bool, produced: &mut Produced, result: &mut Option<LocateHoleResult>) {
    let mut push = |role: Role, f: Fields| produced.entry(role).or_default().push((t, f));
    for out in outputs {
        match out {
            Output::Setpoint { pose, setpoint, .. } => {
                push(Role::EquilibriumPose, compare::pose_stamped(&pose));
                push(Role::ImpedanceSetpoint, compare::impedance_setpoint(&setpoint));
            }
            Output::Touch(msg) => push(Role::Touches, compare::touch(&msg)),
            // The request is not recorded; the answer is (an input) and steers the touch.
            Output::Stiffness(_) => {}
            Output::SearchRegion(grid) => push(Role::SearchRegion, compare::grid(&grid)),
            Output::Feedback(msg) => push(Role::Feedback, compare::feedback(&msg)),
            Output::Result(msg) => {
                push(Role::Result, compare::result(&msg, scene));
                *result = Some(msg);
            }
            Output::Tf(tf) if scene => push(Role::TfStatic, compare::tf(&tf)),
            Output::Markers(m) if scene => push(Role::Markers, compare::markers(&m)),
            Output::Tf(_) | Output::Markers(_) => {}
            Output::Accepted | Output::Rejected { .. } | Output::Record(_) | Output::Notice(_) => {}
        }
    }
}

/// The driver the bag's node ran, from the bag's metadata.
fn driver_of(bag: &Bag) -> Result<(Driver, u64), BagError> {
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
    let map = LoadedMap::parse(recorded_map(bag)?).map_err(|e| BagError::Format(format!("recorded map: {e}")))?;
    let urdf = meta(m, "urdf")?.to_string();
    let kinematics = Fr3Model::from_urdf_str(&urdf).map_err(|e| BagError::Format(format!("recorded URDF: {e}")))?;
    let params = recorded_params(meta(m, "params")?)?;
    let table: BTreeMap<String, String> =
        serde_json::from_str(meta(m, "topics")?).map_err(|e| BagError::Format(format!("topic table: {e}")))?;
    let topics = Topics(Role::ALL.iter().filter_map(|r| Some((*r, table.get(r.key())?.clone()))).collect());
    let first_seed = meta(m, "seed")?.parse().map_err(|e| BagError::Format(format!("seed: {e}")))?;
    let config = DriverConfig { kinematics, urdf, topics, epoch_ns, first_seed, params };
    Ok((Driver::new(config, Box::new(FixedMap(map))), epoch_ns))
}

/// Recorded outputs as fields.
/// Whether a message recorded on `role`'s channel decodes as that role's type (as replay
/// would decode it).
pub fn decodes(role: Role, data: &[u8]) -> bool {
    if Role::OUTPUTS.contains(&role) {
        recorded(role, data).is_ok()
    } else {
        input(role, data).is_ok()
    }
}

fn recorded(role: Role, data: &[u8]) -> Result<Fields, BagError> {
    recorded_as(role, data, true)
}

fn recorded_as(role: Role, data: &[u8], scene: bool) -> Result<Fields, BagError> {
    Ok(match role {
        Role::EquilibriumPose => compare::pose_stamped(&decode::<PoseStamped>(role, data)?),
        Role::ImpedanceSetpoint => compare::impedance_setpoint(&decode::<ImpedanceSetpoint>(role, data)?),
        Role::Touches => compare::touch(&decode::<Touch>(role, data)?),
        Role::SearchRegion => compare::grid(&decode::<OccupancyGrid>(role, data)?),
        // Bags recorded before the feedback had its last three fields hold the first six.
        Role::Feedback => compare::feedback(&match decode::<LocateHoleFeedback>(role, data) {
            Ok(f) => f,
            Err(_) => decode::<LocateHoleFeedbackV1>(role, data)?.into(),
        }),
        Role::TfStatic => compare::tf(&decode::<TfMessage>(role, data)?),
        Role::Markers => compare::markers(&decode::<MarkerArray>(role, data)?),
        // Bags recorded before the result had `hole_pose` hold the first six fields.
        _ => compare::result(
            &LocateHoleResult::from_cdr_any(data).map_err(|e| BagError::Format(format!("{role:?}: {e}")))?,
            scene,
        ),
    })
}

/// Replays a bag read by [`super::read::read_bag`].
pub fn replay(bag: &Bag) -> Result<ReplayReport, BagError> {
    let (mut driver, epoch_ns) = driver_of(bag)?;
    let roles = bag.roles()?;
    let scene = roles.values().any(|r| *r == Role::TfStatic);
    let (mut expected, mut produced) = (Produced::new(), Produced::new());
    let mut result = None;
    let mut inputs = 0;
    for msg in &bag.messages {
        let Some(&role) = roles.get(&msg.channel_id) else { continue };
        let t = now_s(epoch_ns, msg.log_ns);
        if Role::OUTPUTS.contains(&role) {
            expected.entry(role).or_default().push((t, recorded_as(role, &msg.data, scene)?));
        } else if let Some(input) = input(role, &msg.data)? {
            inputs += 1;
            let now = Duration::from_nanos(msg.log_ns.saturating_sub(epoch_ns));
            collect(driver.handle(input, now), t, scene, &mut produced, &mut result);
        }
    }
    // By role, not by type: the current pose and the equilibrium are both PoseStamped.
    let topic = |role: Role| {
        roles.iter().find(|(_, r)| **r == role).and_then(|(id, _)| bag.channels.get(id)).map(|c| c.topic.clone())
    };
    let mut compared = BTreeMap::new();
    let mut first: Option<Mismatch> = None;
    for role in Role::OUTPUTS {
        let (exp, got) = (expected.remove(&role).unwrap_or_default(), produced.remove(&role).unwrap_or_default());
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
    Ok(ReplayReport { inputs, compared, mismatch: first, truncated: bag.truncated.clone(), result })
}
