//! Simulated time against wall time: how many 1 ms ticks are due, and the header stamps.

use crate::msgs::Time;

/// The plant's integration step and the publishing period, simulated time (s).
pub const TICK_S: f64 = 0.001;
/// At most this many ticks are run per wake-up; when the wall clock jumps further (a
/// stalled machine), the simulation falls behind instead of bursting.
pub const MAX_TICKS_PER_WAKE: u64 = 250;

/// Simulated time driven by wall time: `time_scale` simulated seconds per wall second, in
/// whole ticks, sub-stepped when a wake-up comes late.
///
/// Stamps: `epoch + sim_time` where `epoch` is the wall clock when the simulation started.
/// With `time_scale == 1` the wall time the simulation gave up after stalls is added too, so
/// stamps stay on the wall clock (within a tick) and mean something to other ROS tools; with
/// any other scale they are the simulated clock since `epoch`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimClock {
    time_scale: f64,
    epoch: Time,
    ticks: u64,
    /// Wall seconds given up (not simulated) after stalls.
    skipped_wall_s: f64,
}

/// A time scale that is not a positive finite number.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("time scale {0}: must be positive and finite")]
pub struct TimeScaleError(pub f64);

impl SimClock {
    /// A clock at simulated time 0; `epoch` is the stamp of that instant.
    pub fn new(time_scale: f64, epoch: Time) -> Result<Self, TimeScaleError> {
        if !(time_scale > 0.0 && time_scale.is_finite()) {
            return Err(TimeScaleError(time_scale));
        }
        Ok(SimClock { time_scale, epoch, ticks: 0, skipped_wall_s: 0.0 })
    }

    /// The ticks to run now, `wall_elapsed_s` after the start; counts them as run.
    pub fn due(&mut self, wall_elapsed_s: f64) -> u64 {
        let target_s = (wall_elapsed_s - self.skipped_wall_s).max(0.0) * self.time_scale;
        // A hair of slack so that exactly 1 ms of wall time is one tick despite rounding.
        let target_ticks = (target_s / TICK_S + 1e-6).floor() as u64;
        let due = target_ticks.saturating_sub(self.ticks);
        let run = due.min(MAX_TICKS_PER_WAKE);
        self.skipped_wall_s += (due - run) as f64 * TICK_S / self.time_scale;
        self.ticks += run;
        run
    }

    /// Simulated seconds since the start (whole ticks).
    pub fn sim_time_s(&self) -> f64 {
        self.ticks as f64 * TICK_S
    }

    /// Ticks run so far.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// The header stamp of the current simulated instant (see the type's docs).
    pub fn stamp(&self) -> Time {
        let offset_s = if self.time_scale == 1.0 { self.skipped_wall_s } else { 0.0 };
        let nanos = ((self.sim_time_s() + offset_s) * 1e9).round() as i64;
        Time::from_nanos(self.epoch.to_nanos().saturating_add(nanos))
    }

    /// Wall seconds until the next tick is due, from `wall_elapsed_s` after the start.
    pub fn wall_until_next_tick_s(&self, wall_elapsed_s: f64) -> f64 {
        let next_wall_s = (self.ticks + 1) as f64 * TICK_S / self.time_scale + self.skipped_wall_s;
        (next_wall_s - wall_elapsed_s).max(0.0)
    }
}
