//! The session's part in sliding: slides asked for by the search, slides stopped by their
//! guard, the path slid, and the lift off the surface before a result that is not the hole.

use super::*;

impl Session {
    /// The slide the search asked for, from the surface; when the probe is not on it (a
    /// fault lifted it meanwhile), the search hears the slide was lifted and goes on.
    pub(super) fn slide_to(
        &mut self,
        to: Point3<f64>,
        now_s: f64,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), StartError> {
        let max_path_m = self.search.params().spiral.max_path_m;
        // The steps feeling a found hole's walls are not part of the search for it.
        if self.path_m > max_path_m && !self.search.centring() {
            let msg = format!("slid {:.1} mm without finding the goal, more than max_slide_path", self.path_m * 1e3);
            self.finish(GoalOutcome::NotFound, msg, now_s, events);
            return Ok(());
        }
        let req = SlideRequest { to, face_tolerance_m: self.search.map().height_tolerance_m };
        match self.touch.slide(req, now_s) {
            Ok(out) => {
                self.current = Some((to, Phase::Spiral));
                self.handle(out, now_s, events);
                Ok(())
            }
            Err(TouchError::NotPressing(_)) => {
                self.current = Some((to, Phase::Spiral));
                self.observed(Observation::Lifted, None, 0.0, now_s, events);
                Ok(())
            }
            Err(source) => Err(StartError::Touch { index: self.search.touches(), source }),
        }
    }

    /// Adds the way in the plane from where the probe last was on the surface to `to`.
    pub(super) fn slid_to(&mut self, to: Point3<f64>) {
        if let Some(from) = self.on_surface {
            let d = to - from;
            self.path_m += (d - self.normal.into_inner() * self.normal.dot(&d)).norm();
        }
    }

    /// A slide its guard stopped: the probe is at the safe height; the search goes on.
    pub(super) fn slide_stopped(&mut self, stop: SlideStop, now_s: f64, events: &mut Vec<SessionEvent>) {
        let obs = match stop {
            SlideStop::Lateral { at, .. } => Observation::Walled(at),
            _ => Observation::Lifted,
        };
        let why = match stop {
            SlideStop::Lateral { peak_n, limit_n, at } => {
                self.lateral_stops += 1;
                self.lateral_peak_n = self.lateral_peak_n.max(peak_n);
                format!(
                    "lateral force {peak_n:.2} N above slide_lateral_limit {limit_n:.2} N at [{:.4}, {:.4}, {:.4}]: a \
                     wall met sideways; lifted, touching down at the next point",
                    at.x, at.y, at.z
                )
            }
            SlideStop::ForceBand { normal_force_n, for_s } => format!(
                "normal force {normal_force_n:.2} N outside its band for {:.0} ms; lifted, touching down at the next point",
                for_s * 1e3
            ),
            SlideStop::SensorPause => {
                "an input paused mid-slide; lifted, touching down at the next point".to_string()
            }
        };
        events.push(SessionEvent::SlideStopped { why });
        // The lift went straight up along n: in the plane the probe left the surface where it
        // is now.
        self.slid_to(self.last_pose.position);
        self.on_surface = None;
        self.observed(obs, None, 0.0, now_s, events);
    }

    /// What the sliding did, for the result's message ("" for the touch strategies).
    pub(super) fn slide_summary(&self) -> String {
        if !self.search.params().strategy.slides() {
            return String::new();
        }
        let mut s = format!("; slid {:.1} mm", self.path_m * 1e3);
        if self.lateral_stops > 0 {
            s += &format!(
                ", {} slides stopped by the lateral guard (peak {:.2} N)",
                self.lateral_stops, self.lateral_peak_n
            );
        }
        s
    }

    /// Ends the goal with `r`. A sliding search that ends on the surface (in the hole or
    /// short of it) lifts the probe to the safe height first, as a touch retracts: nothing is
    /// left pressing on the object once the goal is over. The result follows the lift.
    pub(super) fn end(&mut self, mut r: GoalResult, now_s: f64, events: &mut Vec<SessionEvent>) {
        let pressing = self.touch.phase() == crate::touch::PhaseKind::Pressing;
        if pressing && self.lifting.is_none() {
            if let Ok(out) = self.touch.cancel(now_s) {
                r.message += "; the probe was lifted to the safe height";
                self.lifting = Some(r);
                self.handle(out, now_s, events);
                return;
            }
        }
        self.finished = Some(r.clone());
        events.push(SessionEvent::Finished(r));
    }
}
