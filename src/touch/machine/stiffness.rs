//! The stiffness gate of the touch machine, for controllers that take stiffness by an
//! acknowledged call ([`StiffnessMode::Acknowledged`]): a touch holds in `Phase::Stiffen`
//! before its rise (travel stiffness), before each descent (the soft normal stiffness, then
//! its settle time) and before the retract (travel stiffness), until the controller answers.

use super::*;

/// What a stiffness change is made for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum AfterStiffen {
    /// The rise that starts a touch (stiff).
    Rise,
    /// The compliant descent from the hold.
    Descend,
    /// The retract after a contact or no contact (stiff), ending in this result.
    Retract(TouchResult),
}

impl TouchMachine {
    /// Takes over the stiffness the controller acknowledged to `prev` (the machine of the
    /// touch before), unless the stiffness values differ: then the next change asks anew.
    pub fn keep_stiffness_of(&mut self, prev: &TouchMachine) {
        let (a, b) = (&self.params, &prev.params);
        let same = a.normal_stiffness_n_per_m == b.normal_stiffness_n_per_m
            && a.lateral_stiffness_n_per_m == b.lateral_stiffness_n_per_m
            && a.rotational_stiffness_nm_per_rad == b.rotational_stiffness_nm_per_rad
            && a.damping_ratio == b.damping_ratio;
        self.applied = if same { prev.applied } else { None };
    }

    /// The controller's answer to the last [`Output::stiffness`]: `ok` when it took it. The
    /// touch moves on `settle_s` later; a refusal trips. An answer nobody waits for (after a
    /// cancel, say) is ignored.
    pub fn on_stiffness_ack(&mut self, ok: bool, now_s: f64) -> Output {
        let mut out = Output::default();
        if let Phase::Stiffen { want, acked_s: acked @ None, .. } = &mut self.phase {
            let want = *want;
            if ok {
                *acked = Some(now_s);
                self.applied = Some(want);
            } else {
                self.applied = None;
                self.trip(Trip::StiffnessRefused { compliant: want == Compliance::Compliant }, now_s, &mut out);
            }
        }
        out
    }

    /// A hold at `hold` while the controller takes `want`, when it takes stiffness by an
    /// acknowledged call and does not have `want` already; `None`: go on at once.
    pub(super) fn stiffen(&self, hold: Pose, want: Compliance, next: AfterStiffen, now_s: f64) -> Option<Phase> {
        let StiffnessMode::Acknowledged { .. } = self.params.stiffness_mode else { return None };
        (self.applied != Some(want)).then_some(Phase::Stiffen { hold, want, next, t0_s: now_s, acked_s: None })
    }

    /// A tick in `Phase::Stiffen`: `Ok` with the phase to enter once the controller took the
    /// stiffness (and, for the soft one, it settled); `Err(changed)` while waiting (`false`)
    /// or after tripping on the timeout (`true`).
    pub(super) fn stiffen_step(&mut self, now_s: f64, out: &mut Output) -> Result<Phase, bool> {
        let Phase::Stiffen { hold, next, want, t0_s, acked_s } = self.phase else { return Err(false) };
        let (settle_s, timeout_s) = match self.params.stiffness_mode {
            StiffnessMode::Acknowledged { settle_s, timeout_s } => (settle_s, timeout_s),
            StiffnessMode::InSetpoint => (0.0, f64::INFINITY),
        };
        match acked_s {
            None if now_s >= t0_s + timeout_s => {
                let trip = Trip::StiffnessTimeout { compliant: want == Compliance::Compliant, waited_s: now_s - t0_s };
                self.trip(trip, now_s, out);
                Err(true)
            }
            None => Err(false),
            // Only the soft stiffness must be in force before the move (the descent presses
            // with it); a stiffer one filtering in while the probe rises does no harm.
            Some(acked_s) if want == Compliance::Compliant && now_s < acked_s + settle_s => Err(false),
            Some(_) => Ok(match next {
                AfterStiffen::Rise => self.rise(now_s),
                AfterStiffen::Descend => self.descend(hold, now_s),
                AfterStiffen::Retract(then) => self.retract(then, now_s),
            }),
        }
    }
}
