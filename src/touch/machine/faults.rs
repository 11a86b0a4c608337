//! The touch machine's ride-through of transient faults: a stale or invalid input, or a
//! retract the arm does not follow, holds the arm (`Phase::Paused`) for up to
//! `sensor_grace_s` and resumes once fresh samples return; else the touch trips.

use super::*;

impl TouchMachine {
    /// Holds `hold` and waits up to `sensor_grace_s` for the cause to clear; with no grace
    /// (0 s) the trip is final at once. Returns true (a transition happened).
    pub(super) fn pause_or_trip(
        &mut self,
        cause: Trip,
        hold: Pose,
        resume: Resume,
        now_s: f64,
        out: &mut Output,
    ) -> bool {
        if self.params.sensor_grace_s > 0.0 {
            debug!(?cause, "touch paused");
            out.events.push(Event::Paused(cause));
            self.enter(Phase::Paused { cause, hold, since_s: now_s, resume }, out);
        } else {
            self.enter(Phase::Tripped { trip: cause, hold }, out);
        }
        true
    }

    /// A paused touch: resumes once the cause cleared, trips when the grace is over.
    pub(super) fn paused(&mut self, now_s: f64, out: &mut Output) {
        let Phase::Paused { cause, hold, since_s, resume } = self.phase else { return };
        let Some(a) = self.active else { return };
        let cleared = match resume {
            Resume::Arrive(_) => {
                let tcp_m = height(&self.measured().position, &a.req.normal);
                self.fresh(since_s, now_s)
                    && height(&hold.position, &a.req.normal) - tcp_m <= self.params.arrival_tolerance_m
            }
            _ => self.fresh(since_s, now_s),
        };
        if cleared {
            out.events.push(Event::Resumed { paused_s: now_s - since_s });
            debug!(paused_s = now_s - since_s, "touch resumed");
            let next = match resume {
                Resume::Restart => self.restart(now_s),
                Resume::Retract(then) => self.retract(then, now_s),
                Resume::Arrive(then) => Phase::Done { result: then, hold },
            };
            self.enter(next, out);
        } else if now_s - since_s > self.params.sensor_grace_s {
            let trip = match cause {
                Trip::Stale { what, .. } => Trip::Stale { what, age_s: self.age(what, now_s) },
                Trip::RetractShort { .. } => {
                    let tcp_m = height(&self.measured().position, &a.req.normal);
                    Trip::RetractShort { height_m: tcp_m, short_m: height(&hold.position, &a.req.normal) - tcp_m }
                }
                other => other,
            };
            self.enter(Phase::Tripped { trip, hold }, out);
        }
    }

    /// Whether a valid wrench and pose sample each arrived after `since_s` and neither is stale.
    pub(super) fn fresh(&self, since_s: f64, now_s: f64) -> bool {
        let newer = |stamp_s: Option<f64>| stamp_s.is_some_and(|t| t > since_s);
        newer(self.wrench.map(|w| w.stamp_s))
            && newer(self.pose.map(|p| p.stamp_s))
            && self.age(Signal::Wrench, now_s) <= self.timeout(Signal::Wrench)
            && self.age(Signal::Pose, now_s) <= self.timeout(Signal::Pose)
    }

    /// Age of the newest sample of `what` (from the touch's start when none arrived).
    pub(super) fn age(&self, what: Signal, now_s: f64) -> f64 {
        let started_s = self.active.map_or(now_s, |a| a.started_s);
        match what {
            Signal::Wrench => now_s - self.wrench.map_or(started_s, |w| w.stamp_s),
            Signal::Pose => now_s - self.pose.map_or(started_s, |p| p.stamp_s),
            Signal::Clock => 0.0,
        }
    }

    /// The interrupted touch from the start: rise from the measured pose to the safe height,
    /// travel, tare anew, descend.
    pub(super) fn restart(&mut self, now_s: f64) -> Phase {
        let Some(a) = self.active else { return Phase::Idle };
        let from = self.measured();
        let to = Pose { position: at_height(&from.position, &a.req.normal, a.req.safe_height_m), ..from };
        let filtered = a.filtered_at(now_s, self.params.target_filter_s);
        self.active = Some(Active { bias: Vector3::zeros(), commanded: from, filtered, filtered_s: now_s, ..a });
        self.normal_force_n = 0.0;
        Phase::Rise { seg: self.segment(from, to, now_s, self.params.travel_speed_mps) }
    }

    /// A non-finite sample: dropped, and a trip when a touch is running.
    pub(super) fn reject(&mut self, what: Signal, now_s: f64, out: &mut Output) {
        if matches!(self.phase, Phase::Paused { .. }) {
            debug!(?what, "non-finite sample dropped while paused");
        } else if self.phase.guarded() {
            self.trip(Trip::Invalid { what }, now_s, out);
        } else {
            debug!(?what, "non-finite sample dropped while idle");
        }
    }

    /// The first signal whose newest sample is too old (a missing one counts from the start).
    pub(super) fn stale(&self, now_s: f64) -> Option<Trip> {
        self.active?;
        let (what, age_s) = [Signal::Wrench, Signal::Pose]
            .into_iter()
            .map(|what| (what, self.age(what, now_s)))
            .find(|(what, age_s)| *age_s > self.timeout(*what))?;
        Some(Trip::Stale { what, age_s })
    }

    /// The staleness limit of an input's stream.
    pub(super) fn timeout(&self, what: Signal) -> f64 {
        match what {
            Signal::Pose => self.params.pose_timeout_s,
            Signal::Wrench | Signal::Clock => self.params.wrench_timeout_s,
        }
    }
}
