//! Sliding in contact, for the spiral and combined searches (paper Sec. 4.3).
//!
//! A touch with `stay_in_contact` ends in `Pressing`: the equilibrium held `threshold / k_n`
//! below the contact, compliant along n, so the probe presses with about the threshold. From
//! there [`TouchMachine::slide`] moves the equilibrium in the plane at `slide_speed`, keeping
//! that depth: over a flat face the normal force stays near the threshold without a force
//! loop. Each slide ends in `Pressing` again (with the contact where it ended), so slides
//! chain without a stop. What ends a slide early:
//! - the TCP drops below the face by more than the face tolerance (a hole, or off an edge):
//!   a compliant descent onto whatever is below, from the TCP's place in the plane, then
//!   `Pressing` with that contact;
//! - the TCP rises above the face by more than the tolerance: `Pressing` where it is;
//! - a force across the normal above `slide_lateral_limit` (a wall met sideways), or the
//!   normal force outside [`SLIDE_BAND`] for `slide_band_timeout`: lift to the safe height,
//!   then [`TouchResult::SlideStopped`];
//! - every guard of the touch: the force limit (back off, tripped), stale or invalid inputs
//!   (hold; once they clear, lift and [`SlideStop::SensorPause`]), a cancel (lift, canceled).

use super::*;

/// The band the force along the normal must stay in while sliding, × `force_threshold`.
pub const SLIDE_BAND: (f64, f64) = (0.25, 2.5);

impl TouchMachine {
    /// Slides from `Pressing` to above `req.to`; returns the first setpoint.
    pub fn slide(&mut self, req: SlideRequest, now_s: f64) -> Result<Output, TouchError> {
        let Phase::Pressing { hold, face_m, .. } = self.phase else {
            return Err(TouchError::NotPressing(self.phase.kind()));
        };
        if !now_s.is_finite() {
            return Err(TouchError::InvalidTime(now_s));
        }
        if !(all_finite(&req.to.coords) && req.face_tolerance_m.is_finite() && req.face_tolerance_m > 0.0) {
            return Err(TouchError::InvalidRequest("slide target and face tolerance must be finite, > 0".into()));
        }
        let Some(a) = self.active.as_mut() else { return Err(TouchError::NotPressing(PhaseKind::Idle)) };
        let n = a.req.normal;
        let to = Pose { position: at_height(&req.to, &n, height(&hold.position, &n)), ..hold };
        if !self.params.workspace.contains(&to.position) {
            let p = to.position;
            return Err(TouchError::OutsideWorkspace([p.x, p.y, p.z]));
        }
        a.sliding = true;
        let seg = self.segment(hold, to, now_s, self.params.slide_speed_mps);
        let mut out = Output::default();
        let next =
            Phase::Slide { seg, face_m, tolerance_m: req.face_tolerance_m, band_since_s: None, peak_lateral_n: 0.0 };
        self.enter(next, &mut out);
        self.emit(now_s, &mut out);
        Ok(out)
    }

    /// The equilibrium that presses on at `contact` with the threshold force.
    pub(super) fn pressing_at(&self, contact: &Contact) -> Pose {
        let n = self.active.map_or_else(Vector3::z_axis, |a| a.req.normal);
        let depth_m = self.params.force_threshold_n / self.params.normal_stiffness_n_per_m;
        let orientation = self.active.map_or(self.measured().orientation, |a| a.req.orientation);
        Pose { position: at_height(&contact.position, &n, contact.height_m - depth_m), orientation }
    }

    /// The contact where the TCP is now (its newest pose sample), while pressing or sliding.
    fn contact_here(&self, now_s: f64) -> Contact {
        let tcp = self.measured().position;
        let n = self.active.map_or_else(Vector3::z_axis, |a| a.req.normal);
        let equilibrium = self.active.map_or(tcp, |a| a.commanded.position);
        let sample =
            self.wrench.unwrap_or(WrenchSample { stamp_s: now_s, force: Vector3::zeros(), torque: Vector3::zeros() });
        Contact {
            position: tcp,
            equilibrium,
            height_m: height(&tcp, &n),
            sample,
            normal_force_n: self.normal_force_n,
            lateral_force_n: self.lateral_force_n,
            slid: true,
            detected_s: now_s,
            stop_emitted_s: now_s,
        }
    }

    /// A slide's transition due at `now_s` (the TCP left the face, the band timed out, the
    /// slide ended), if one is.
    pub(super) fn slide_step(&self, now_s: f64) -> Option<Phase> {
        let Phase::Slide { seg, face_m, tolerance_m, band_since_s, .. } = &self.phase else { return None };
        let a = self.active?;
        let n = a.req.normal;
        let tcp = self.measured();
        let tcp_m = height(&tcp.position, &n);
        if tcp_m < face_m - tolerance_m {
            // Off the face: down onto what is below, from where the TCP is in the plane and
            // the equilibrium's depth (no pull sideways against a hole's wall).
            let from = Pose { position: at_height(&tcp.position, &n, height(&a.commanded.position, &n)), ..tcp };
            debug!(height_m = tcp_m, face_m, "slide dropped off the face");
            return Some(self.descend(from, now_s));
        }
        if let Some(since_s) = band_since_s.filter(|&t| now_s - t >= self.params.slide_band_timeout_s) {
            let stop = SlideStop::ForceBand { normal_force_n: self.normal_force_n, for_s: now_s - since_s };
            return Some(self.lift(stop, now_s));
        }
        if tcp_m > face_m + tolerance_m {
            let contact = self.contact_here(now_s);
            debug!(height_m = tcp_m, face_m, "slide rose onto a higher face");
            return Some(Phase::Pressing { hold: self.pressing_at(&contact), contact, face_m: contact.height_m });
        }
        if seg.finished(now_s) {
            // A probe caught between faces (falling off an edge, pushed up a step) is not a
            // reading of either: hold the end until it rests on the face again (within half
            // the tolerance, pressing within the band) or leaves it. Out of the band that
            // ends in the band's lift (slide_band_timeout); in the band but off the face by
            // half the tolerance or more, it descends onto what is below after
            // arrival_timeout.
            let thr = self.params.force_threshold_n;
            let pressing = (SLIDE_BAND.0 * thr..=SLIDE_BAND.1 * thr).contains(&self.normal_force_n);
            if (tcp_m - face_m).abs() <= 0.5 * tolerance_m && pressing {
                let contact = self.contact_here(now_s);
                return Some(Phase::Pressing { hold: seg.to, contact, face_m: *face_m });
            }
            if now_s >= seg.end_s() + self.params.arrival_timeout_s {
                let from = Pose { position: at_height(&tcp.position, &n, height(&a.commanded.position, &n)), ..tcp };
                return Some(self.descend(from, now_s));
            }
        }
        None
    }

    /// The force guards of a slide, on every wrench sample (`force`: tared, signed).
    pub(super) fn slide_forces(&mut self, force: Vector3<f64>, now_s: f64, out: &mut Output) {
        let Some(a) = self.active else { return };
        let normal_force_n = self.normal_force_n;
        let threshold_n = self.params.force_threshold_n;
        let limit_n = self.params.slide_lateral_limit_n;
        let Phase::Slide { band_since_s, peak_lateral_n, .. } = &mut self.phase else { return };
        let n = a.req.normal.into_inner();
        let lateral_n = (force - n * force.dot(&n)).norm();
        *peak_lateral_n = peak_lateral_n.max(lateral_n);
        let band = SLIDE_BAND.0 * threshold_n..=SLIDE_BAND.1 * threshold_n;
        *band_since_s = if band.contains(&normal_force_n) { None } else { Some(band_since_s.unwrap_or(now_s)) };
        if lateral_n > limit_n {
            let stop = SlideStop::Lateral { peak_n: *peak_lateral_n, limit_n, at: self.measured().position };
            debug!(lateral_n, limit_n, "slide met a wall sideways");
            let next = self.lift(stop, now_s);
            self.enter(next, out);
            self.emit(now_s, out);
        }
    }

    /// Ends a slide early: the stiff stiffness if the controller needs asking, then the lift to
    /// the safe height from where the TCP is (a pressing or pushing equilibrium let go at once).
    fn lift(&self, stop: SlideStop, now_s: f64) -> Phase {
        let then = TouchResult::SlideStopped(stop);
        self.stiffen(self.measured(), Compliance::Stiff, AfterStiffen::Retract(then), now_s)
            .unwrap_or_else(|| self.retract(then, now_s))
    }
}
