//! Which of a session's events the node sends, and when (pure: a replay sends the same).
//!
//! The motion streams at up to 250 Hz; a setpoint that comes first among a wrench sample's
//! events (a contact stop or a guard's hold) goes out at once, and the wrench branch sends
//! no other setpoint. The last setpoint of a goal always goes out: when the goal finishes, a
//! setpoint held back by the rate limit is sent before the result, so the controller is
//! never left holding an equilibrium short of the final one (a retract that ends within one
//! stream period of the previous setpoint would otherwise leave the probe below the safe
//! height while the result says it was retracted).

use crate::session::SessionEvent;
use crate::touch::Setpoint;

/// Period of the streamed setpoints (s).
pub const STREAM_PERIOD_S: f64 = 0.004;

/// The setpoint rate limiter of the driver loop.
#[derive(Debug, Clone)]
pub struct OutputGate {
    last_published_s: f64,
    /// The newest setpoint the rate limit held back, until a later one is sent.
    held_back: Option<Setpoint>,
}

impl Default for OutputGate {
    fn default() -> Self {
        OutputGate { last_published_s: f64::NEG_INFINITY, held_back: None }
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
                        self.held_back = None;
                        out.push(SessionEvent::Setpoint(sp));
                    } else {
                        self.held_back = Some(sp);
                    }
                }
                SessionEvent::Finished(result) => {
                    if let Some(sp) = self.held_back.take() {
                        self.last_published_s = now_s;
                        out.push(SessionEvent::Setpoint(sp));
                    }
                    out.push(SessionEvent::Finished(result));
                }
                other => out.push(other),
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::{GoalOutcome, GoalResult};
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

    fn sp_at(z: f64) -> SessionEvent {
        let SessionEvent::Setpoint(mut s) = sp() else { unreachable!() };
        s.position.z = z;
        SessionEvent::Setpoint(s)
    }

    fn finished() -> SessionEvent {
        SessionEvent::Finished(GoalResult {
            outcome: GoalOutcome::Canceled,
            message: String::new(),
            hole_position: None,
            hole_centre: None,
            touches: 0,
            elapsed_s: 0.0,
            base_height_m: None,
            map_yaw_rad: 0.0,
            map_yaw_spread_rad: 0.0,
        })
    }

    fn heights(events: &[SessionEvent]) -> Vec<f64> {
        events
            .iter()
            .filter_map(|e| if let SessionEvent::Setpoint(s) = e { Some(s.position.z) } else { None })
            .collect()
    }

    /// A retract shorter than one stream period: its setpoints are held back, and the final
    /// one (the safe height) still goes out, before the result.
    #[test]
    fn the_last_setpoint_of_a_goal_goes_out_before_its_result() {
        let mut g = OutputGate::default();
        assert_eq!(heights(&g.route(vec![sp_at(0.4398)], 1.0, false)), [0.4398]);
        assert!(heights(&g.route(vec![sp_at(0.4410)], 1.001, false)).is_empty());
        assert!(heights(&g.route(vec![sp_at(0.4415)], 1.002, false)).is_empty());
        let out = g.route(vec![sp_at(0.4419), finished()], 1.003, false);
        assert_eq!(heights(&out), [0.4419]);
        assert!(matches!(out.last(), Some(SessionEvent::Finished(_))), "the result comes after the setpoint");
        // Finished after a tick whose setpoint was held back: that one is sent.
        let mut g = OutputGate::default();
        g.route(vec![sp_at(0.40)], 1.0, false);
        g.route(vec![sp_at(0.42)], 1.001, false);
        assert_eq!(heights(&g.route(vec![finished()], 1.002, false)), [0.42]);
        // Nothing held back: nothing repeated.
        let mut g = OutputGate::default();
        g.route(vec![sp_at(0.40)], 1.0, false);
        assert!(heights(&g.route(vec![finished()], 1.001, false)).is_empty());
    }
}
