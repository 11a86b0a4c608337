//! Joint states → TCP pose (forward kinematics), and what the driver knows of the newest one.

use crate::kinematics::Fr3Model;
use crate::msgs::JointState;
use crate::touch::PoseSample;
use std::time::Duration;

/// What a joint state gave.
#[derive(Debug, Clone, PartialEq)]
pub enum Decoded {
    Pose(PoseSample),
    /// No pose: a joint missing, lengths that differ, a NaN ... (the reason).
    Unusable(String),
}

/// The newest joint states, decoded.
pub struct PoseTracker {
    model: Fr3Model,
    /// The newest usable pose.
    pub last_pose: Option<PoseSample>,
    /// The joint state that gave it, and when it arrived (a bag starts with it).
    pub last_joints: Option<(JointState, Duration)>,
    /// Why the newest joint state gave no pose (cleared by the next usable one).
    pub problem: Option<String>,
}

impl PoseTracker {
    pub fn new(model: Fr3Model) -> PoseTracker {
        PoseTracker { model, last_pose: None, last_joints: None, problem: None }
    }

    /// Decodes a joint state that arrived at `at`, and keeps it when usable.
    pub fn on_joint_state(&mut self, msg: JointState, at: Duration) -> Decoded {
        match self.model.joints_from_state(&msg.name, &msg.position) {
            Ok(q) => {
                let tcp = self.model.forward(&q);
                let sample = PoseSample {
                    stamp_s: at.as_secs_f64(),
                    position: tcp.translation.vector.into(),
                    orientation: tcp.rotation,
                };
                self.last_pose = Some(sample);
                self.last_joints = Some((msg, at));
                self.problem = None;
                Decoded::Pose(sample)
            }
            Err(e) => {
                let why = e.to_string();
                self.problem = Some(why.clone());
                Decoded::Unusable(why)
            }
        }
    }
}
