//! DDS participant, QoS profiles and name resolution shared by every node of ours.

use ros2_client::action::ActionServerQosPolicies;
use ros2_client::qos::{Durability, History, Reliability, WhenFull};
use ros2_client::{Context, Name, NodeName, QosProfile};
use std::net::{IpAddr, Ipv4Addr};

/// Why a ROS entity could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RosError {
    #[error("ROS_DOMAIN_ID `{0}`: must be an integer 0..=232")]
    DomainId(String),
    #[error("name `{name}`: {reason}")]
    Name { name: String, reason: String },
    #[error("DDS: {0}")]
    Dds(String),
}

/// The domain id from `ROS_DOMAIN_ID` (0 when unset).
pub fn domain_id() -> Result<u16, RosError> {
    match std::env::var("ROS_DOMAIN_ID") {
        Err(_) => Ok(0),
        Ok(s) if s.trim().is_empty() => Ok(0),
        Ok(s) => s.trim().parse::<u16>().ok().filter(|d| *d <= 232).ok_or(RosError::DomainId(s)),
    }
}

/// Whether discovery must stay on this host: `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`, or
/// `ROS_LOCALHOST_ONLY=1` (the older variable), or `force_loopback`.
pub fn localhost_only(force_loopback: bool) -> bool {
    force_loopback
        || std::env::var("ROS_AUTOMATIC_DISCOVERY_RANGE").is_ok_and(|v| v.eq_ignore_ascii_case("LOCALHOST"))
        || std::env::var("ROS_LOCALHOST_ONLY").is_ok_and(|v| v == "1")
}

/// A DDS context on the configured domain; restricted to the loopback interface when
/// [`localhost_only`] says so.
pub fn make_context(force_loopback: bool) -> Result<Context, RosError> {
    make_context_on(domain_id()?, force_loopback)
}

/// A DDS context on `domain` (whatever `ROS_DOMAIN_ID` says), else as [`make_context`].
pub fn make_context_on(domain: u16, force_loopback: bool) -> Result<Context, RosError> {
    let mut builder = rustdds::DomainParticipantBuilder::new(domain);
    if localhost_only(force_loopback) {
        builder = builder.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
    }
    let participant = builder.build().map_err(|e| RosError::Dds(format!("{e:?}")))?;
    Context::from_domain_participant(participant).map_err(|e| RosError::Dds(format!("{e:?}")))
}

/// A node name from a namespace (`/` or `/a/b`) and a base name.
pub fn node_name(namespace: &str, name: &str) -> Result<NodeName, RosError> {
    NodeName::new(namespace, name)
        .map_err(|e| RosError::Name { name: format!("{namespace}/{name}"), reason: format!("{e:?}") })
}

/// Resolves a topic or service name as rcl does: `~/x` is private to the node, `x` is
/// relative to its namespace, `/x` is absolute.
pub fn resolve(name: &str, namespace: &str, node: &str) -> Result<Name, RosError> {
    let ns = namespace.trim_end_matches('/');
    let full = if let Some(rest) = name.strip_prefix("~/") {
        format!("{ns}/{node}/{rest}")
    } else if name.starts_with('/') {
        name.to_string()
    } else {
        format!("{ns}/{name}")
    };
    Name::parse(&full).map_err(|e| RosError::Name { name: name.to_string(), reason: format!("{e:?}") })
}

/// Sensor streams as franka_ros2 publishes them: best effort, keep last 1.
pub fn sensor_qos() -> QosProfile {
    QosProfile::subscription_default()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 1 })
}

/// The ROS 2 default for topics: reliable, volatile, keep last `depth`.
pub fn reliable_qos(depth: usize) -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable { when_full: WhenFull::DEFAULT })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// Latched: reliable, transient local, keep last 1 (ground truth, status).
pub fn latched_qos() -> QosProfile {
    reliable_qos(1).durability(Durability::TransientLocal)
}

/// The action's services: reliable, volatile, keep last 10 (ROS 2 action services and
/// feedback are volatile; only the status topic is transient local).
pub fn action_service_qos() -> QosProfile {
    QosProfile::publisher_default().durability(Durability::Volatile).history(History::KeepLast { depth: 10 })
}

/// The `locate_hole` server's QoS, as rclpy's action server uses them.
pub fn action_qos() -> ActionServerQosPolicies {
    let service = action_service_qos();
    ActionServerQosPolicies {
        goal_service: service.clone(),
        result_service: service.clone(),
        cancel_service: service,
        feedback_publisher: reliable_qos(10),
        status_publisher: reliable_qos(1).durability(Durability::TransientLocal),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_resolve_like_rcl() {
        let n = |s: &str| resolve(s, "/arm", "touch_locator").unwrap().to_string();
        assert_eq!(n("~/touches"), "/arm/touch_locator/touches");
        assert_eq!(n("joint_states"), "/arm/joint_states");
        assert_eq!(n("/joint_states"), "/joint_states");
        assert_eq!(resolve("~/x", "/", "n").unwrap().to_string(), "/n/x");
        assert!(resolve("bad name", "/", "n").is_err());
    }
}
