//! Controller profiles: how each Cartesian impedance controller an FR3 user runs takes its
//! target pose and its stiffness, from the controllers' own sources (checked for this table):
//!
//! | profile | target (PoseStamped) | QoS | frame rule | stiffness |
//! |---|---|---|---|---|
//! | `generic` | `equilibrium_pose_topic` + `~/impedance_setpoint` | reliable, 10 | base | in every setpoint |
//! | `franka_example` | `<controller>/equilibrium_pose` | SystemDefaultsQoS: the rmw's defaults (Fast DDS: a best-effort reader, which the node's reliable writer, depth 10, matches) | not read (O_T_EE: base) | service `<controller>/set_cartesian_stiffness` (franka_msgs/srv/SetCartesianStiffness), low-pass filtered (0.005 per 1 kHz cycle: τ ≈ 0.2 s) |
//! | `crisp` | `target_pose`, in the controller's namespace | reliable, 1 (`rclcpp::QoS(1)`) | `base_frame`; ignored while the topic has more than one publisher | parameters `task.k_pos_{x,y,z}`, `task.k_rot_{x,y,z}`, read every cycle |
//! | `fzi_compliance` | `<controller>/target_frame` | reliable, 3 | `header.frame_id` must equal its `robot_base_link` | parameters `stiffness.trans_{x,y,z}`, `stiffness.rot_{x,y,z}`, read every cycle |
//!
//! Sources: frankarobotics/franka_ros2 (jazzy, v3.4.0)
//! `franka_example_controllers/src/fr3/cartesian_impedance_example_controller.cpp`;
//! utiasDSL/crisp_controllers `src/cartesian_controller.cpp` and its parameter YAML;
//! fzi-forschungszentrum-informatik/cartesian_controllers (ros2)
//! `cartesian_motion_controller.cpp`, `cartesian_compliance_controller.cpp`.
//!
//! The profile is pure data: the node makes the calls, the sim stands in for them, the
//! touch machine waits for their answers ([`crate::touch::StiffnessMode`]).

use crate::touch::StiffnessMode;

/// The profiles, as the `controller` parameter names them.
pub const NAMES: &[&str] = &["generic", "franka_example", "crisp", "fzi_compliance"];

/// Which controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Generic,
    FrankaExample,
    Crisp,
    FziCompliance,
}

/// How a profile sets stiffness.
#[derive(Debug, Clone, PartialEq)]
pub enum StiffnessCall {
    /// In every `~/impedance_setpoint` (nothing to call).
    InSetpoint,
    /// franka_msgs/srv/SetCartesianStiffness on this service: `float64[6]
    /// cartesian_stiffness` → `bool success, string error`.
    FrankaService { service: String },
    /// rcl_interfaces/srv/SetParameters on `node`'s parameter service, one double each,
    /// in the order x, y, z, rx, ry, rz.
    Parameters { node: String, names: [&'static str; 6] },
}

/// A controller's interface, resolved for one controller name.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    pub kind: Kind,
    /// Where the target pose goes.
    pub target_topic: String,
    /// Its history depth (reliable, volatile).
    pub target_depth: usize,
    /// The `header.frame_id` the target must carry.
    pub frame_id: String,
    pub stiffness: StiffnessCall,
    /// After the controller took a stiffness, how long until it is in force (its filter).
    pub settle_s: f64,
    /// How long a stiffness call may take before the touch trips.
    pub timeout_s: f64,
    /// The time constant the controller low-passes its target pose with (0: none).
    pub target_filter_s: f64,
    /// The controller ignores the target while another node publishes on its topic.
    pub single_publisher: bool,
}

/// crisp's stiffness parameters, x, y, z, rx, ry, rz (its controller's parameter YAML).
pub const CRISP_STIFFNESS_PARAMETERS: [&str; 6] =
    ["task.k_pos_x", "task.k_pos_y", "task.k_pos_z", "task.k_rot_x", "task.k_rot_y", "task.k_rot_z"];
/// FZI's compliance controller's stiffness parameters, in the same order.
pub const FZI_STIFFNESS_PARAMETERS: [&str; 6] = [
    "stiffness.trans_x",
    "stiffness.trans_y",
    "stiffness.trans_z",
    "stiffness.rot_x",
    "stiffness.rot_y",
    "stiffness.rot_z",
];

/// How long a stiffness call may take (a service round trip on a loaded PC is milliseconds).
pub const STIFFNESS_TIMEOUT_S: f64 = 2.0;
/// franka's example filters stiffness with 0.005 per 1 kHz cycle (τ = 0.2 s): after 1 s
/// 99.3 % of a step is in force.
pub const FRANKA_SETTLE_S: f64 = 1.0;
/// franka's example filters its target pose as its stiffness: x += 0.005 (target − x) each
/// 1 kHz cycle, a time constant of −1 ms / ln(0.995) = 0.1995 s.
pub const FRANKA_FILTER_S: f64 = 0.1995;
/// Controllers that read their parameters every cycle: a few cycles, and margin.
pub const PARAMETER_SETTLE_S: f64 = 0.02;

impl Kind {
    pub fn parse(name: &str) -> Option<Kind> {
        Some(match name {
            "generic" => Kind::Generic,
            "franka_example" => Kind::FrankaExample,
            "crisp" => Kind::Crisp,
            "fzi_compliance" => Kind::FziCompliance,
            _ => return None,
        })
    }

    /// The controller's node name when `controller_name` is empty: the name in the
    /// controller's own example configuration.
    pub fn default_controller_name(self) -> &'static str {
        match self {
            Kind::Generic => "",
            Kind::FrankaExample => "/cartesian_impedance_example_controller",
            Kind::Crisp => "/cartesian_impedance_controller",
            Kind::FziCompliance => "/cartesian_compliance_controller",
        }
    }
}

/// What the profile needs from the parameters.
#[derive(Debug, Clone, Copy)]
pub struct ProfileArgs<'a> {
    pub controller: &'a str,
    /// The controller's fully qualified node name ("" = the profile's default).
    pub controller_name: &'a str,
    /// `equilibrium_pose_topic` (the generic profile's target).
    pub equilibrium_pose_topic: &'a str,
    /// `stiffness_service` ("" = the franka controller's own).
    pub stiffness_service: &'a str,
    /// The robot's base frame, which every target pose is in.
    pub base_frame: &'a str,
}

/// The profile `args` name; `None` for an unknown profile name.
pub fn profile(args: ProfileArgs<'_>) -> Option<Profile> {
    Kind::parse(args.controller).map(|kind| profile_of(kind, args))
}

/// The profile of `kind` (`args.controller` not read).
pub fn profile_of(kind: Kind, args: ProfileArgs<'_>) -> Profile {
    let name = if args.controller_name.is_empty() { kind.default_controller_name() } else { args.controller_name };
    let name = name.trim_end_matches('/');
    let namespace = name.rfind('/').map_or("", |i| &name[..i]);
    let parameters = |names| StiffnessCall::Parameters { node: name.to_string(), names };
    // What the profiles share; each arm says how its controller differs.
    let common = Profile {
        kind,
        target_topic: String::new(),
        target_depth: 10,
        frame_id: args.base_frame.to_string(),
        stiffness: StiffnessCall::InSetpoint,
        settle_s: 0.0,
        timeout_s: STIFFNESS_TIMEOUT_S,
        target_filter_s: 0.0,
        single_publisher: false,
    };
    match kind {
        Kind::Generic => Profile { target_topic: args.equilibrium_pose_topic.to_string(), ..common },
        Kind::FrankaExample => Profile {
            target_topic: format!("{name}/equilibrium_pose"),
            stiffness: StiffnessCall::FrankaService {
                service: if args.stiffness_service.is_empty() {
                    format!("{name}/set_cartesian_stiffness")
                } else {
                    args.stiffness_service.to_string()
                },
            },
            settle_s: FRANKA_SETTLE_S,
            target_filter_s: FRANKA_FILTER_S,
            ..common
        },
        Kind::Crisp => Profile {
            target_topic: format!("{namespace}/target_pose"),
            target_depth: 1,
            stiffness: parameters(CRISP_STIFFNESS_PARAMETERS),
            settle_s: PARAMETER_SETTLE_S,
            single_publisher: true,
            ..common
        },
        Kind::FziCompliance => Profile {
            target_topic: format!("{name}/target_frame"),
            target_depth: 3,
            stiffness: parameters(FZI_STIFFNESS_PARAMETERS),
            settle_s: PARAMETER_SETTLE_S,
            ..common
        },
    }
}

impl Profile {
    /// How the touch machine waits for this controller's stiffness.
    pub fn stiffness_mode(&self) -> StiffnessMode {
        match self.stiffness {
            StiffnessCall::InSetpoint => StiffnessMode::InSetpoint,
            _ => StiffnessMode::Acknowledged { settle_s: self.settle_s, timeout_s: self.timeout_s },
        }
    }

    /// The stiffness call as messages name it ("" when there is none).
    pub fn call(&self) -> String {
        let profile = NAMES[self.kind as usize];
        match &self.stiffness {
            StiffnessCall::InSetpoint => String::new(),
            StiffnessCall::FrankaService { service } => format!("controller {profile}: service {service}"),
            StiffnessCall::Parameters { node, names } => {
                format!("controller {profile}: parameters {}..{} of {node}", names[0], names[5])
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(controller: &str, name: &str) -> ProfileArgs<'static> {
        ProfileArgs {
            controller: Box::leak(controller.to_string().into_boxed_str()),
            controller_name: Box::leak(name.to_string().into_boxed_str()),
            equilibrium_pose_topic: "/cartesian_impedance_example_controller/equilibrium_pose",
            stiffness_service: "",
            base_frame: "base",
        }
    }

    /// Every name and rule of the table, for the default controller names and a namespaced one.
    #[test]
    fn each_profile_names_its_controllers_topics_and_stiffness_call() {
        let f = profile(args("franka_example", "")).unwrap();
        assert_eq!(f.target_topic, "/cartesian_impedance_example_controller/equilibrium_pose");
        assert_eq!(
            f.stiffness,
            StiffnessCall::FrankaService {
                service: "/cartesian_impedance_example_controller/set_cartesian_stiffness".into()
            }
        );
        assert_eq!(f.stiffness_mode(), StiffnessMode::Acknowledged { settle_s: 1.0, timeout_s: 2.0 });

        let c = profile(args("crisp", "/fr3/cartesian_impedance_controller")).unwrap();
        assert_eq!((c.target_topic.as_str(), c.target_depth, c.single_publisher), ("/fr3/target_pose", 1, true));
        let StiffnessCall::Parameters { node, names } = &c.stiffness else { panic!("{c:?}") };
        assert_eq!(
            (node.as_str(), names[2], names[5]),
            ("/fr3/cartesian_impedance_controller", "task.k_pos_z", "task.k_rot_z")
        );
        assert_eq!(profile(args("crisp", "")).unwrap().target_topic, "/target_pose");

        let z = profile(args("fzi_compliance", "")).unwrap();
        assert_eq!((z.target_topic.as_str(), z.target_depth), ("/cartesian_compliance_controller/target_frame", 3));
        assert_eq!(z.frame_id, "base");
        assert!(
            z.call().contains("stiffness.trans_x..stiffness.rot_z of /cartesian_compliance_controller"),
            "{}",
            z.call()
        );

        let g = profile(args("generic", "")).unwrap();
        assert_eq!(g.stiffness_mode(), StiffnessMode::InSetpoint);
        assert_eq!(g.call(), "");
        assert!(profile(args("bogus", "")).is_none());
        assert_eq!(NAMES.len(), 4);
        assert!(NAMES.iter().all(|n| Kind::parse(n).is_some()));
    }
}
