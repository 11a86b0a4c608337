//! Inverse kinematics: damped least squares (Levenberg–Marquardt damping) on the 6-D pose
//! error with the analytic geometric Jacobian, joints clamped into their limits.
//!
//! Meant for the simulated arm, which turns a commanded TCP pose into joint states, seeded with
//! the current joints: it finds a solution near the seed, not a globally optimal one.

use super::{rotation, Fr3Model, KinematicsError, JOINT_NAMES};
use nalgebra::{Isometry3, Matrix6, SMatrix, SVector, Vector3, Vector6};

type Vector7 = SVector<f64, 7>;
/// 6 × 7 Jacobian: linear over angular velocity, one column per joint.
pub type Jacobian = SMatrix<f64, 6, 7>;

/// Converged when the probe point is this close to the target…
const POSITION_TOLERANCE_M: f64 = 1e-6;
/// …and the orientation this close.
const ORIENTATION_TOLERANCE_RAD: f64 = 1e-5;
/// Iteration budget; a reachable target near the seed converges in a few tens.
const MAX_ITERATIONS: usize = 300;
/// Damping λ of J·Jᵀ + λ²·I: starts here, halves after a good step, quadruples after a bad one.
const INITIAL_DAMPING: f64 = 1e-2;
const MIN_DAMPING: f64 = 1e-6;
/// Above this the steps are too small to matter: give up.
const MAX_DAMPING: f64 = 1e3;
/// No joint moves more than this in one step, so linearisation stays honest far from target.
const MAX_STEP_RAD: f64 = 0.3;

impl Fr3Model {
    /// Geometric Jacobian of the probe point in the base frame at `q`: rows 0–2 the linear
    /// velocity (m/s per rad/s), rows 3–5 the angular velocity.
    pub fn jacobian(&self, q: &[f64; 7]) -> Jacobian {
        let mut base_from_link = Isometry3::identity();
        let mut origins = [Vector3::zeros(); 7];
        let mut axes = [Vector3::zeros(); 7];
        for (i, (joint, &angle)) in self.joints.iter().zip(q).enumerate() {
            let base_from_joint = base_from_link * joint.prev_from_joint;
            origins[i] = base_from_joint.translation.vector;
            axes[i] = base_from_joint.rotation * joint.axis.into_inner();
            base_from_link = base_from_joint * rotation(joint, angle);
        }
        let probe = (base_from_link * self.link7_from_tcp * nalgebra::Translation3::from(self.tcp_from_probe))
            .translation
            .vector;
        let mut jacobian = Jacobian::zeros();
        for i in 0..7 {
            let linear = axes[i].cross(&(probe - origins[i]));
            jacobian.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
            jacobian.fixed_view_mut::<3, 1>(3, i).copy_from(&axes[i]);
        }
        jacobian
    }

    /// Joint positions within the limits that put the probe point at `target` (base frame),
    /// starting from `seed` (clamped into the limits first).
    pub fn inverse(&self, target: &Isometry3<f64>, seed: &[f64; 7]) -> Result<[f64; 7], KinematicsError> {
        check_finite(seed)?;
        let target_finite =
            target.translation.vector.iter().chain(target.rotation.coords.iter()).all(|v| v.is_finite());
        if !target_finite {
            return Err(KinematicsError::NonFiniteTarget);
        }
        let mut q = self.clamp_to_limits(seed);
        let mut error = pose_error(target, &self.forward(&q));
        let mut damping = INITIAL_DAMPING;
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS && !converged(&error) && damping <= MAX_DAMPING {
            iterations += 1;
            let Some(step) = self.limited_step(&q, &error, damping) else {
                damping *= 4.0;
                continue;
            };
            let candidate = self.clamp_to_limits(&std::array::from_fn(|i| q[i] + step[i]));
            let candidate_error = pose_error(target, &self.forward(&candidate));
            if candidate_error.norm() < error.norm() {
                q = candidate;
                error = candidate_error;
                damping = (damping * 0.5).max(MIN_DAMPING);
            } else {
                damping *= 4.0;
            }
        }
        if converged(&error) {
            return Ok(q);
        }
        Err(KinematicsError::NoConvergence {
            iterations,
            position_error_m: error.fixed_rows::<3>(0).norm(),
            orientation_error_rad: error.fixed_rows::<3>(3).norm(),
        })
    }

    /// One damped step; joints at a limit that the step would push further out are frozen
    /// (their Jacobian column removed) and the step recomputed. `None` if the solve fails.
    fn limited_step(&self, q: &[f64; 7], error: &Vector6<f64>, damping: f64) -> Option<Vector7> {
        let mut jacobian = self.jacobian(q);
        let limits = self.limits();
        let mut step = damped_step(&jacobian, error, damping)?;
        for _ in 0..7 {
            let mut frozen_any = false;
            for (i, &(lower, upper)) in limits.iter().enumerate() {
                let outward = (q[i] <= lower && step[i] < 0.0) || (q[i] >= upper && step[i] > 0.0);
                if outward {
                    jacobian.column_mut(i).fill(0.0);
                    frozen_any = true;
                }
            }
            if !frozen_any {
                break;
            }
            step = damped_step(&jacobian, error, damping)?;
        }
        let largest = step.amax();
        if largest > MAX_STEP_RAD {
            step *= MAX_STEP_RAD / largest;
        }
        Some(step)
    }
}

/// Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e.
fn damped_step(jacobian: &Jacobian, error: &Vector6<f64>, damping: f64) -> Option<Vector7> {
    let normal = jacobian * jacobian.transpose() + Matrix6::identity() * (damping * damping);
    let solved = normal.cholesky()?.solve(error);
    let step = jacobian.transpose() * solved;
    step.iter().all(|v| v.is_finite()).then_some(step)
}

/// Stacked error: position (target − current, metres) over the rotation vector taking the
/// current orientation to the target (radians), both in the base frame.
fn pose_error(target: &Isometry3<f64>, current: &Isometry3<f64>) -> Vector6<f64> {
    let position = target.translation.vector - current.translation.vector;
    let orientation = (target.rotation * current.rotation.inverse()).scaled_axis();
    Vector6::new(position.x, position.y, position.z, orientation.x, orientation.y, orientation.z)
}

fn converged(error: &Vector6<f64>) -> bool {
    error.fixed_rows::<3>(0).norm() < POSITION_TOLERANCE_M
        && error.fixed_rows::<3>(3).norm() < ORIENTATION_TOLERANCE_RAD
}

/// Rejects a non-finite joint vector, naming the first bad joint.
fn check_finite(q: &[f64; 7]) -> Result<(), KinematicsError> {
    match q.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(KinematicsError::NonFinite { joint: JOINT_NAMES[index].to_string(), value: q[index] }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::tests::{model, Lcg};
    use nalgebra::{Translation3, UnitQuaternion};

    fn assert_pose_near(reached: &Isometry3<f64>, target: &Isometry3<f64>, context: &str) {
        let position_m = (reached.translation.vector - target.translation.vector).norm();
        let orientation_rad = reached.rotation.angle_to(&target.rotation);
        assert!(position_m < 1e-6, "{context}: position off by {position_m:e} m");
        assert!(orientation_rad < 1e-5, "{context}: orientation off by {orientation_rad:e} rad");
    }

    fn within_limits(model: &Fr3Model, q: &[f64; 7]) -> bool {
        model.limits().iter().zip(q).all(|(&(lower, upper), &v)| lower <= v && v <= upper)
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let model = model().with_probe_offset(Vector3::new(0.0, 0.01, 0.03));
        let mut rng = Lcg(7);
        for _ in 0..20 {
            let q = rng.joints(&model.limits());
            let jacobian = model.jacobian(&q);
            let base = model.forward(&q);
            let h = 1e-7;
            for i in 0..7 {
                let mut moved = q;
                moved[i] += h;
                let column = pose_error(&model.forward(&moved), &base) / h;
                let difference = (column - jacobian.column(i)).amax();
                assert!(difference < 1e-5, "q = {q:?}, joint {i}: Jacobian off by {difference:e}");
            }
        }
    }

    #[test]
    fn round_trip_from_perturbed_seed() {
        for offset in [Vector3::zeros(), Vector3::new(0.0, 0.0, 0.05)] {
            let model = model().with_probe_offset(offset);
            let limits = model.limits();
            let mut rng = Lcg(0xdead_beef);
            for sample in 0..80 {
                let q = rng.joints(&limits);
                let target = model.forward(&q);
                let seed: [f64; 7] = std::array::from_fn(|i| q[i] + 0.2 * (rng.unit() - 0.5));
                let solution = match model.inverse(&target, &seed) {
                    Ok(solution) => solution,
                    Err(err) => panic!("sample {sample}, q = {q:?}, offset {offset:?}: {err}"),
                };
                assert!(within_limits(&model, &solution), "sample {sample}: {solution:?} outside limits");
                assert_pose_near(&model.forward(&solution), &target, &format!("sample {sample}"));
            }
        }
    }

    #[test]
    fn small_cartesian_moves_from_ready() {
        // What the simulator does: nudge the commanded TCP pose, seed with the current joints.
        let model = model();
        let mut q = Fr3Model::ready_pose();
        let start = model.forward(&q);
        for step in 1..=50 {
            let down_m = 0.002 * f64::from(step);
            let target = Translation3::new(0.0, 0.0, -down_m) * start;
            q = match model.inverse(&target, &q) {
                Ok(next) => next,
                Err(err) => panic!("step {step}: {err}"),
            };
            assert_pose_near(&model.forward(&q), &target, &format!("step {step}"));
        }
    }

    #[test]
    fn already_there_returns_the_seed() {
        let model = model();
        let q = Fr3Model::ready_pose();
        assert_eq!(model.inverse(&model.forward(&q), &q), Ok(q));
    }

    #[test]
    fn unreachable_target_does_not_converge() {
        let model = model();
        let far = Isometry3::from_parts(Translation3::new(2.0, 0.0, 0.5), UnitQuaternion::identity());
        let err = model.inverse(&far, &Fr3Model::ready_pose());
        assert!(
            matches!(err, Err(KinematicsError::NoConvergence { position_error_m, .. }) if position_error_m > 0.5),
            "{err:?}"
        );
    }

    #[test]
    fn non_finite_inputs_are_refused() {
        let model = model();
        let ready = Fr3Model::ready_pose();
        let target = model.forward(&ready);
        let mut seed = ready;
        seed[3] = f64::NAN;
        assert!(
            matches!(model.inverse(&target, &seed), Err(KinematicsError::NonFinite { ref joint, .. }) if joint == "fr3_joint4")
        );
        let bad = Isometry3::from_parts(Translation3::new(f64::NAN, 0.0, 0.0), UnitQuaternion::identity());
        assert_eq!(model.inverse(&bad, &ready), Err(KinematicsError::NonFiniteTarget));
    }
}
