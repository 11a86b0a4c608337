//! Which of a session's events the node sends, and when (pure: a replay sends the same).
//!
//! The motion streams at up to 250 Hz; a setpoint that comes first among a wrench sample's
//! events (a contact stop or a guard's hold) goes out at once, and the wrench branch sends
//! no other setpoint.

use super::msgs::{Header, ImpedanceSetpoint, Pose, PoseStamped, Time};
use crate::session::SessionEvent;
use crate::touch::Setpoint;

/// Period of the streamed setpoints (s).
pub const STREAM_PERIOD_S: f64 = 0.004;

/// The setpoint rate limiter of the driver loop.
#[derive(Debug, Clone)]
pub struct OutputGate {
    last_published_s: f64,
}

impl Default for OutputGate {
    fn default() -> Self {
        OutputGate { last_published_s: f64::NEG_INFINITY }
    }
}

impl OutputGate {
    /// The events to send, in order, of `events` produced at `now_s` (from a wrench sample
    /// when `from_wrench`); setpoints not streamed are left out.
    pub fn route(&mut self, events: Vec<SessionEvent>, now_s: f64, from_wrench: bool) -> Vec<SessionEvent> {
        let mut out = Vec::with_capacity(events.len());
        for (i, ev) in events.into_iter().enumerate() {
            match ev {
                SessionEvent::Setpoint(sp) => {
                    let send = if from_wrench { i == 0 } else { now_s - self.last_published_s >= STREAM_PERIOD_S };
                    if send {
                        self.last_published_s = now_s;
                        out.push(SessionEvent::Setpoint(sp));
                    }
                }
                other => out.push(other),
            }
        }
        out
    }
}

/// Frame of the setpoints: the FR3's base.
pub const BASE_FRAME: &str = "fr3_link0";

/// The equilibrium pose and impedance setpoint messages of a setpoint.
pub fn setpoint_msgs(sp: &Setpoint, stamp: Time) -> (PoseStamped, ImpedanceSetpoint) {
    let header = Header::new(stamp, BASE_FRAME);
    let pose = Pose { position: sp.position.into(), orientation: sp.orientation.into() };
    let setpoint =
        ImpedanceSetpoint { header: header.clone(), pose, stiffness: sp.stiffness, damping_ratio: sp.damping_ratio };
    (PoseStamped { header, pose }, setpoint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, UnitQuaternion};

    fn sp() -> SessionEvent {
        SessionEvent::Setpoint(Setpoint {
            position: Point3::origin(),
            orientation: UnitQuaternion::identity(),
            stiffness: [0.0; 6],
            damping_ratio: [1.0; 6],
            clamped: false,
        })
    }

    #[test]
    fn streamed_setpoints_are_limited_and_a_wrench_stop_goes_out_at_once() {
        let mut g = OutputGate::default();
        assert_eq!(g.route(vec![sp()], 1.0, false).len(), 1);
        assert_eq!(g.route(vec![sp()], 1.002, false).len(), 0);
        assert_eq!(g.route(vec![sp(), sp()], 1.003, true).len(), 1);
        assert_eq!(g.route(vec![sp()], 1.005, false).len(), 0);
        assert_eq!(g.route(vec![sp()], 1.007, false).len(), 1);
        let fb = SessionEvent::ContactDetected { normal_force_n: 1.0, detected_s: 1.0 };
        assert_eq!(g.route(vec![fb, sp()], 2.0, true).len(), 1);
    }
}
