//! FR3 kinematics from the URDF: forward kinematics base → TCP (→ probe), joint positions from
//! a `JointState`, and a damped-least-squares inverse for the simulated arm.
//!
//! Pure: no ROS, no clock. The model is read from `config/fr3.urdf` (written from Franka's
//! modified-DH table) with `urdf-rs`; the chain runs from the URDF's root link (the robot base
//! frame, `fr3_link0`) through `fr3_joint1` … `fr3_joint7` to [`TCP_LINK`]. A probe offset,
//! expressed in the TCP frame, can be added on top ([`Fr3Model::with_probe_offset`]).

mod chain;
mod ik;

pub use ik::Jacobian;

use chain::{Chain, Revolute};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::path::Path;

/// The FR3's revolute joints, in chain order, as named in the URDF and in `/joint_states`.
pub const JOINT_NAMES: [&str; 7] =
    ["fr3_joint1", "fr3_joint2", "fr3_joint3", "fr3_joint4", "fr3_joint5", "fr3_joint6", "fr3_joint7"];

/// The link the chain ends at: the Franka Hand TCP.
pub const TCP_LINK: &str = "fr3_hand_tcp";

/// Why a model did not load, a joint state was refused or an inverse failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    #[error("{file}: cannot read URDF: {reason}")]
    Read { file: String, reason: String },
    #[error("{file}: invalid URDF: {reason}")]
    Urdf { file: String, reason: String },
    #[error("URDF: link `{link}` not found")]
    LinkMissing { link: String },
    #[error("URDF: the chain from `{link}` to the TCP has a cycle")]
    ChainCycle { link: String },
    #[error("URDF: joint `{joint}` is missing from the chain {root_link} -> fr3_hand_tcp")]
    JointMissing { joint: String, root_link: String },
    #[error("URDF: joint `{joint}` is out of order (or repeated) on the chain")]
    JointOrder { joint: String },
    #[error("URDF: joint `{joint}` is {joint_type}, not revolute")]
    JointNotRevolute { joint: String, joint_type: String },
    #[error("URDF: joint `{joint}` ({joint_type}) moves but is not one of fr3_joint1..7")]
    UnexpectedJoint { joint: String, joint_type: String },
    #[error("URDF: joint `{joint}` has an unusable axis {axis:?}")]
    BadAxis { joint: String, axis: [f64; 3] },
    #[error("URDF: joint `{joint}` has a non-finite origin")]
    BadOrigin { joint: String },
    #[error("URDF: joint `{joint}` has unusable limits: lower {lower}, upper {upper}, velocity {velocity}")]
    BadLimits { joint: String, lower: f64, upper: f64, velocity: f64 },
    #[error("joint state has {names_len} names but {positions_len} positions (first name without a position: {first_unmatched:?})")]
    StateLength { names_len: usize, positions_len: usize, first_unmatched: Option<String> },
    #[error("joint state lacks joint `{joint}`")]
    StateJointMissing { joint: String },
    #[error("joint state names joint `{joint}` twice")]
    StateJointRepeated { joint: String },
    #[error("joint `{joint}` has a non-finite position {value}")]
    NonFinite { joint: String, value: f64 },
    #[error("inverse kinematics: target pose is not finite")]
    NonFiniteTarget,
    #[error("inverse kinematics did not converge in {iterations} iterations: position error {position_error_m:.3e} m, orientation error {orientation_error_rad:.3e} rad")]
    NoConvergence { iterations: usize, position_error_m: f64, orientation_error_rad: f64 },
}

/// The FR3 chain base → TCP, plus an optional probe offset in the TCP frame.
#[derive(Debug, Clone)]
pub struct Fr3Model {
    root_link: String,
    joints: [Revolute; 7],
    link7_from_tcp: Isometry3<f64>,
    tcp_from_probe: Vector3<f64>,
}

impl Fr3Model {
    /// Reads a URDF file (such as `config/fr3.urdf`).
    pub fn load(path: impl AsRef<Path>) -> Result<Fr3Model, KinematicsError> {
        let file = path.as_ref().display().to_string();
        let text = std::fs::read_to_string(path.as_ref())
            .map_err(|err| KinematicsError::Read { file: file.clone(), reason: err.to_string() })?;
        Self::parse(&text, file)
    }

    /// Parses URDF text.
    pub fn from_urdf_str(text: &str) -> Result<Fr3Model, KinematicsError> {
        Self::parse(text, "<string>".to_string())
    }

    fn parse(text: &str, file: String) -> Result<Fr3Model, KinematicsError> {
        let robot =
            urdf_rs::read_from_string(text).map_err(|err| KinematicsError::Urdf { file, reason: err.to_string() })?;
        let Chain { root_link, joints, link7_from_tcp } = chain::chain_from_robot(&robot)?;
        Ok(Fr3Model { root_link, joints, link7_from_tcp, tcp_from_probe: Vector3::zeros() })
    }

    /// The same model with the probe point at `tcp_from_probe` (metres, TCP frame); then
    /// [`forward`](Self::forward) and [`inverse`](Self::inverse) are about the probe point.
    pub fn with_probe_offset(mut self, tcp_from_probe: Vector3<f64>) -> Fr3Model {
        self.tcp_from_probe = tcp_from_probe;
        self
    }

    /// The probe offset in the TCP frame (zero unless set).
    pub fn probe_offset(&self) -> Vector3<f64> {
        self.tcp_from_probe
    }

    /// The URDF's root link, i.e. the base frame of [`forward`](Self::forward).
    pub fn root_link(&self) -> &str {
        &self.root_link
    }

    /// Position limits `(lower, upper)` in radians, joint 1 first.
    pub fn limits(&self) -> [(f64, f64); 7] {
        self.joints.each_ref().map(|joint| (joint.lower_rad, joint.upper_rad))
    }

    /// Velocity limits in rad/s, joint 1 first.
    pub fn velocity_limits(&self) -> [f64; 7] {
        self.joints.each_ref().map(|joint| joint.velocity_rps)
    }

    /// Effort limits in N·m, joint 1 first.
    pub fn effort_limits(&self) -> [f64; 7] {
        self.joints.each_ref().map(|joint| joint.effort_nm)
    }

    /// `q` clamped into the position limits.
    pub fn clamp_to_limits(&self, q: &[f64; 7]) -> [f64; 7] {
        std::array::from_fn(|i| q[i].clamp(self.joints[i].lower_rad, self.joints[i].upper_rad))
    }

    /// The pose of the probe point (the TCP when no offset is set) in the base frame.
    /// Limits are not applied here; non-finite `q` gives a non-finite pose.
    pub fn forward(&self, q: &[f64; 7]) -> Isometry3<f64> {
        let mut base_from_link = Isometry3::identity();
        for (joint, &angle) in self.joints.iter().zip(q) {
            base_from_link = base_from_link * joint.prev_from_joint * rotation(joint, angle);
        }
        base_from_link * self.link7_from_tcp * Translation3::from(self.tcp_from_probe)
    }

    /// Picks `fr3_joint1` … `fr3_joint7` from a `JointState` (`name`, `position`), in any
    /// order; other joints (fingers, say) are ignored.
    pub fn joints_from_state(&self, names: &[String], positions: &[f64]) -> Result<[f64; 7], KinematicsError> {
        if names.len() != positions.len() {
            return Err(KinematicsError::StateLength {
                names_len: names.len(),
                positions_len: positions.len(),
                first_unmatched: names.get(positions.len()).cloned(),
            });
        }
        let mut q = [0.0; 7];
        let mut seen = [false; 7];
        for (name, &value) in names.iter().zip(positions) {
            let Some(index) = JOINT_NAMES.iter().position(|known| known == name) else { continue };
            if seen[index] {
                return Err(KinematicsError::StateJointRepeated { joint: name.clone() });
            }
            if !value.is_finite() {
                return Err(KinematicsError::NonFinite { joint: name.clone(), value });
            }
            q[index] = value;
            seen[index] = true;
        }
        match seen.iter().position(|&found| !found) {
            Some(index) => Err(KinematicsError::StateJointMissing { joint: JOINT_NAMES[index].to_string() }),
            None => Ok(q),
        }
    }

    /// Franka's "ready" configuration: TCP above the table in front of the robot, pointing down.
    pub fn ready_pose() -> [f64; 7] {
        use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
        [0.0, -FRAC_PI_4, 0.0, -3.0 * FRAC_PI_4, 0.0, FRAC_PI_2, FRAC_PI_4]
    }
}

fn rotation(joint: &Revolute, angle: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&joint.axis, angle)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    /// The bundled URDF, for tests that edit it.
    pub(super) const FR3_URDF: &str = include_str!("../../config/fr3.urdf");

    pub(super) fn model() -> Fr3Model {
        match Fr3Model::from_urdf_str(FR3_URDF) {
            Ok(model) => model,
            Err(err) => panic!("bundled URDF does not load: {err}"),
        }
    }

    /// Tiny LCG (Knuth's MMIX constants): deterministic joint vectors without a dependency.
    pub(super) struct Lcg(pub u64);

    impl Lcg {
        pub fn unit(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }

        /// A joint vector uniformly inside `limits`.
        pub fn joints(&mut self, limits: &[(f64, f64); 7]) -> [f64; 7] {
            std::array::from_fn(|i| limits[i].0 + (limits[i].1 - limits[i].0) * self.unit())
        }
    }

    /// Craig's modified-DH link transform Rot_x(alpha)·Trans_x(a)·Rot_z(theta)·Trans_z(d).
    fn dh(a: f64, d: f64, alpha: f64, theta: f64) -> Matrix4<f64> {
        let (st, ct) = theta.sin_cos();
        let (sa, ca) = alpha.sin_cos();
        #[rustfmt::skip]
        let m = Matrix4::new(
            ct,      -st,      0.0,  a,
            st * ca, ct * ca, -sa,  -d * sa,
            st * sa, ct * sa,  ca,   d * ca,
            0.0,     0.0,      0.0,  1.0,
        );
        m
    }

    /// Base → hand TCP straight from Franka's DH table, independent of the URDF.
    pub(super) fn dh_forward(q: &[f64; 7]) -> Matrix4<f64> {
        const TABLE: [(f64, f64, f64); 7] = [
            (0.0, 0.333, 0.0),
            (0.0, 0.0, -FRAC_PI_2),
            (0.0, 0.316, FRAC_PI_2),
            (0.0825, 0.0, FRAC_PI_2),
            (-0.0825, 0.384, -FRAC_PI_2),
            (0.0, 0.0, FRAC_PI_2),
            (0.088, 0.0, FRAC_PI_2),
        ];
        let arm = TABLE
            .iter()
            .zip(q)
            .fold(Matrix4::<f64>::identity(), |t, (&(a, d, alpha), &theta)| t * dh(a, d, alpha, theta));
        let flange = dh(0.0, 0.107, 0.0, 0.0);
        let hand = dh(0.0, 0.1034, 0.0, -FRAC_PI_4);
        arm * flange * hand
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|name| name.to_string()).collect()
    }

    #[test]
    fn fk_matches_dh_product() {
        let model = model();
        let limits = model.limits();
        let mut rng = Lcg(0x5eed_f00d);
        for _ in 0..250 {
            let q = rng.joints(&limits);
            let fk = model.forward(&q).to_homogeneous();
            let reference = dh_forward(&q);
            let difference = (fk - reference).amax();
            assert!(difference < 1e-9, "q = {q:?}: FK differs from the DH product by {difference:e}");
        }
    }

    #[test]
    fn ready_pose_tcp_is_in_front_pointing_down() {
        let q = Fr3Model::ready_pose();
        assert_eq!(q, [0.0, -FRAC_PI_4, 0.0, -3.0 * FRAC_PI_4, 0.0, FRAC_PI_2, FRAC_PI_4]);
        let reference = dh_forward(&q);
        // What the DH product gives (flange + Franka Hand TCP): x 0.3069, y 0, z 0.4869.
        let position = reference.fixed_view::<3, 1>(0, 3).into_owned();
        assert!(
            (position - Vector3::new(0.306_890_567, 0.0, 0.486_882_052)).amax() < 1e-8,
            "DH ready TCP {position:?}"
        );
        // Hand pointing down, TCP x along base x.
        let rotation = reference.fixed_view::<3, 3>(0, 0).into_owned();
        let down = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
        assert!((rotation - down).amax() < 1e-9, "DH ready TCP rotation {rotation}");
        let fk = model().forward(&q).to_homogeneous();
        assert!((fk - reference).amax() < 1e-12);
    }

    #[test]
    fn probe_offset_is_in_the_tcp_frame() {
        let offset = Vector3::new(0.01, -0.02, 0.05);
        let plain = model();
        let probed = model().with_probe_offset(offset);
        assert_eq!(probed.probe_offset(), offset);
        let q = Fr3Model::ready_pose();
        let tcp = plain.forward(&q);
        let probe = probed.forward(&q);
        assert!((probe.translation.vector - (tcp * nalgebra::Point3::from(offset)).coords).amax() < 1e-12);
        assert!(probe.rotation.angle_to(&tcp.rotation) < 1e-12);
        // At the ready pose the TCP points down with x along base x: z offset goes down.
        assert!((probe.translation.vector - tcp.translation.vector - Vector3::new(0.01, 0.02, -0.05)).amax() < 1e-9);
    }

    #[test]
    fn loads_the_bundled_file() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/fr3.urdf");
        let model = match Fr3Model::load(path) {
            Ok(model) => model,
            Err(err) => panic!("{err}"),
        };
        assert_eq!(model.root_link(), "fr3_link0");
        let expected = [
            (-2.7437, 2.7437),
            (-1.7837, 1.7837),
            (-2.9007, 2.9007),
            (-3.0421, -0.1518),
            (-2.8065, 2.8065),
            (0.5445, 4.5169),
            (-3.0159, 3.0159),
        ];
        assert_eq!(model.limits(), expected);
        assert!(model.velocity_limits().iter().all(|&v| v > 0.0));
        assert!(model.effort_limits().iter().all(|&e| e > 0.0));
        let q = Fr3Model::ready_pose();
        assert!((model.forward(&q).to_homogeneous() - dh_forward(&q)).amax() < 1e-12);
    }

    #[test]
    fn missing_file_names_it() {
        let err = Fr3Model::load("/nonexistent/fr3.urdf").err();
        assert!(matches!(err, Some(KinematicsError::Read { ref file, .. }) if file == "/nonexistent/fr3.urdf"));
    }

    #[test]
    fn broken_urdfs_name_the_culprit() {
        let cases: [(&str, &str, KinematicsError); 6] = [
            (
                r#"name="fr3_joint4" type="revolute""#,
                r#"name="fr3_joint4" type="fixed""#,
                KinematicsError::JointNotRevolute { joint: "fr3_joint4".into(), joint_type: "fixed".into() },
            ),
            (
                r#"name="fr3_joint2" type="revolute""#,
                r#"name="fr3_joint2" type="continuous""#,
                KinematicsError::JointNotRevolute { joint: "fr3_joint2".into(), joint_type: "continuous".into() },
            ),
            (
                r#"name="fr3_joint6" type="revolute""#,
                r#"name="wrist_6" type="fixed""#,
                KinematicsError::JointMissing { joint: "fr3_joint6".into(), root_link: "fr3_link0".into() },
            ),
            (
                r#"name="fr3_joint3" type="revolute""#,
                r#"name="elbow" type="revolute""#,
                KinematicsError::UnexpectedJoint { joint: "elbow".into(), joint_type: "revolute".into() },
            ),
            (r#""fr3_hand_tcp""#, r#""tool""#, KinematicsError::LinkMissing { link: "fr3_hand_tcp".into() }),
            (
                r#"lower="-1.7837" upper="1.7837""#,
                r#"lower="1.7837" upper="-1.7837""#,
                KinematicsError::BadLimits {
                    joint: "fr3_joint2".into(),
                    lower: 1.7837,
                    upper: -1.7837,
                    velocity: 2.62,
                },
            ),
        ];
        for (from, to, expected) in cases {
            assert!(FR3_URDF.contains(from), "test edit `{from}` does not apply");
            let edited = FR3_URDF.replace(from, to);
            assert_eq!(Fr3Model::from_urdf_str(&edited).err(), Some(expected), "after editing `{from}` -> `{to}`");
        }
    }

    #[test]
    fn malformed_xml_is_an_urdf_error() {
        let err = Fr3Model::from_urdf_str("<robot name=\"fr3\"><link name=").err();
        assert!(matches!(err, Some(KinematicsError::Urdf { ref file, .. }) if file == "<string>"), "{err:?}");
    }

    #[test]
    fn joints_from_state_any_order_ignores_extras() {
        let model = model();
        let order = ["fr3_finger_joint1", "fr3_joint7", "fr3_joint3", "fr3_joint1", "fr3_joint5", "fr3_joint2"];
        let mut list = order.to_vec();
        list.extend(["fr3_joint6", "fr3_joint4", "fr3_finger_joint2"]);
        // Position of fr3_jointN is N / 10; fingers get 0.04.
        let positions: Vec<f64> = list
            .iter()
            .map(|name| name.strip_prefix("fr3_joint").and_then(|n| n.parse::<f64>().ok()).map_or(0.04, |n| n / 10.0))
            .collect();
        let q = model.joints_from_state(&names(&list), &positions);
        assert_eq!(q, Ok([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]));
    }

    #[test]
    fn joints_from_state_refusals_name_the_joint() {
        let model = model();
        let all = names(&JOINT_NAMES);
        let ok = vec![0.0; 7];

        let without_5: Vec<String> = all.iter().filter(|n| *n != "fr3_joint5").cloned().collect();
        assert_eq!(
            model.joints_from_state(&without_5, &ok[..6]),
            Err(KinematicsError::StateJointMissing { joint: "fr3_joint5".into() })
        );

        let mut nan = ok.clone();
        nan[2] = f64::NAN;
        let err = model.joints_from_state(&all, &nan);
        assert!(
            matches!(err, Err(KinematicsError::NonFinite { ref joint, value }) if joint == "fr3_joint3" && value.is_nan())
        );

        let mut inf = ok.clone();
        inf[6] = f64::NEG_INFINITY;
        assert_eq!(
            model.joints_from_state(&all, &inf),
            Err(KinematicsError::NonFinite { joint: "fr3_joint7".into(), value: f64::NEG_INFINITY })
        );

        assert_eq!(
            model.joints_from_state(&all, &ok[..5]),
            Err(KinematicsError::StateLength {
                names_len: 7,
                positions_len: 5,
                first_unmatched: Some("fr3_joint6".into())
            })
        );

        let mut repeated = all.clone();
        repeated.push("fr3_joint2".into());
        assert_eq!(
            model.joints_from_state(&repeated, &[0.0; 8]),
            Err(KinematicsError::StateJointRepeated { joint: "fr3_joint2".into() })
        );
    }
}
