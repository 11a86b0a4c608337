//! Joint states → TCP pose (forward kinematics), or a measured TCP pose (franka's
//! `current_pose`) → probe pose, and what the driver knows of the newest one.

use crate::kinematics::Fr3Model;
use crate::msgs::{JointState, PoseStamped};
use crate::touch::PoseSample;
use nalgebra::{Quaternion, Translation3, UnitQuaternion};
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
    /// The current-pose message that gave it, and when it arrived (likewise).
    pub last_current: Option<(PoseStamped, Duration)>,
    /// Why the newest joint state gave no pose (cleared by the next usable one).
    pub problem: Option<String>,
}

impl PoseTracker {
    pub fn new(model: Fr3Model) -> PoseTracker {
        PoseTracker { model, last_pose: None, last_joints: None, last_current: None, problem: None }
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
            Err(e) => self.unusable(e.to_string()),
        }
    }

    /// Decodes a measured TCP pose (base frame) that arrived at `at`: the probe offset is
    /// added in the TCP frame. A non-finite value, or an orientation that is not a unit
    /// quaternion (norm off by more than 1 %), gives no pose.
    pub fn on_current_pose(&mut self, msg: PoseStamped, at: Duration) -> Decoded {
        let (p, o) = (msg.pose.position, msg.pose.orientation);
        let q = Quaternion::new(o.w, o.x, o.y, o.z);
        if ![p.x, p.y, p.z, o.x, o.y, o.z, o.w].iter().all(|v| v.is_finite()) {
            return self.unusable("the current pose has NaN or infinite values".into());
        }
        if (q.norm() - 1.0).abs() > 0.01 {
            return self
                .unusable(format!("the current pose's orientation is not a unit quaternion (norm {:.3})", q.norm()));
        }
        let rotation = UnitQuaternion::from_quaternion(q);
        let tcp = nalgebra::Isometry3::from_parts(Translation3::new(p.x, p.y, p.z), rotation);
        let probe = tcp * Translation3::from(self.model.probe_offset());
        let sample =
            PoseSample { stamp_s: at.as_secs_f64(), position: probe.translation.vector.into(), orientation: rotation };
        self.last_pose = Some(sample);
        self.last_current = Some((msg, at));
        self.problem = None;
        Decoded::Pose(sample)
    }

    fn unusable(&mut self, why: String) -> Decoded {
        self.problem = Some(why.clone());
        Decoded::Unusable(why)
    }
}
