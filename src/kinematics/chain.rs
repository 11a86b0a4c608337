//! Reading the FR3 chain out of a parsed URDF: the joints from the root link to the TCP link,
//! with every fixed joint folded into the transform before the next revolute joint.

use super::{KinematicsError, JOINT_NAMES, TCP_LINK};
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;

/// One revolute joint of the chain.
#[derive(Debug, Clone)]
pub(super) struct Revolute {
    /// From the previous joint's rotated frame (the root link for joint 1) to this joint's
    /// frame at q = 0, fixed joints in between included.
    pub prev_from_joint: Isometry3<f64>,
    /// Rotation axis in this joint's frame, unit length.
    pub axis: Unit<Vector3<f64>>,
    pub lower_rad: f64,
    pub upper_rad: f64,
    pub velocity_rps: f64,
    pub effort_nm: f64,
}

/// The chain root link → TCP link, with exactly the seven FR3 joints movable.
#[derive(Debug, Clone)]
pub(super) struct Chain {
    pub root_link: String,
    pub joints: [Revolute; 7],
    /// From joint 7's rotated frame (fr3_link7) to the TCP link.
    pub link7_from_tcp: Isometry3<f64>,
}

/// Walks `robot` from the TCP link up to its root, then checks the joints root → TCP.
pub(super) fn chain_from_robot(robot: &urdf_rs::Robot) -> Result<Chain, KinematicsError> {
    let (root_link, path) = path_to_tcp(robot)?;
    let mut joints: Vec<Revolute> = Vec::with_capacity(JOINT_NAMES.len());
    let mut pending = Isometry3::identity();
    for joint in path {
        let origin = isometry_from_pose(joint)?;
        match JOINT_NAMES.iter().position(|name| *name == joint.name) {
            Some(index) => {
                let expected = joints.len();
                if index > expected {
                    return Err(KinematicsError::JointMissing { joint: JOINT_NAMES[expected].to_string(), root_link });
                }
                if index < expected {
                    return Err(KinematicsError::JointOrder { joint: joint.name.clone() });
                }
                joints.push(revolute(joint, pending * origin)?);
                pending = Isometry3::identity();
            }
            None if matches!(joint.joint_type, urdf_rs::JointType::Fixed) => pending *= origin,
            None => {
                return Err(KinematicsError::UnexpectedJoint {
                    joint: joint.name.clone(),
                    joint_type: joint_type_name(&joint.joint_type),
                })
            }
        }
    }
    let found = joints.len();
    let joints: [Revolute; 7] = joints.try_into().map_err(|_| KinematicsError::JointMissing {
        joint: JOINT_NAMES[found].to_string(),
        root_link: root_link.clone(),
    })?;
    Ok(Chain { root_link, joints, link7_from_tcp: pending })
}

/// The root link's name and the joints from it to the TCP link, in order.
fn path_to_tcp(robot: &urdf_rs::Robot) -> Result<(String, Vec<&urdf_rs::Joint>), KinematicsError> {
    let known_link = robot.links.iter().any(|link| link.name == TCP_LINK);
    let parent_joint: HashMap<&str, &urdf_rs::Joint> =
        robot.joints.iter().map(|joint| (joint.child.link.as_str(), joint)).collect();
    if !known_link && !parent_joint.contains_key(TCP_LINK) {
        return Err(KinematicsError::LinkMissing { link: TCP_LINK.to_string() });
    }
    let mut path = Vec::new();
    let mut link = TCP_LINK;
    while let Some(joint) = parent_joint.get(link) {
        if path.len() > robot.joints.len() {
            return Err(KinematicsError::ChainCycle { link: link.to_string() });
        }
        path.push(*joint);
        link = joint.parent.link.as_str();
    }
    path.reverse();
    Ok((link.to_string(), path))
}

fn revolute(joint: &urdf_rs::Joint, prev_from_joint: Isometry3<f64>) -> Result<Revolute, KinematicsError> {
    if !matches!(joint.joint_type, urdf_rs::JointType::Revolute) {
        return Err(KinematicsError::JointNotRevolute {
            joint: joint.name.clone(),
            joint_type: joint_type_name(&joint.joint_type),
        });
    }
    let axis = Vector3::from(joint.axis.xyz.0);
    let axis = Unit::try_new(axis, 1e-9)
        .filter(|unit| unit.iter().all(|c| c.is_finite()))
        .ok_or_else(|| KinematicsError::BadAxis { joint: joint.name.clone(), axis: joint.axis.xyz.0 })?;
    let limit = &joint.limit;
    let finite = [limit.lower, limit.upper, limit.velocity, limit.effort].iter().all(|v| v.is_finite());
    if !finite || limit.lower >= limit.upper || limit.velocity <= 0.0 {
        return Err(KinematicsError::BadLimits {
            joint: joint.name.clone(),
            lower: limit.lower,
            upper: limit.upper,
            velocity: limit.velocity,
        });
    }
    Ok(Revolute {
        prev_from_joint,
        axis,
        lower_rad: limit.lower,
        upper_rad: limit.upper,
        velocity_rps: limit.velocity,
        effort_nm: limit.effort,
    })
}

/// URDF origin: translate by xyz, then rotate by fixed-axis roll, pitch, yaw (Rz·Ry·Rx).
fn isometry_from_pose(joint: &urdf_rs::Joint) -> Result<Isometry3<f64>, KinematicsError> {
    let [x, y, z] = joint.origin.xyz.0;
    let [roll, pitch, yaw] = joint.origin.rpy.0;
    if ![x, y, z, roll, pitch, yaw].iter().all(|v| v.is_finite()) {
        return Err(KinematicsError::BadOrigin { joint: joint.name.clone() });
    }
    Ok(Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(roll, pitch, yaw)))
}

fn joint_type_name(joint_type: &urdf_rs::JointType) -> String {
    format!("{joint_type:?}").to_lowercase()
}
