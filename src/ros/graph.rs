//! Who else publishes on a topic: the DDS writers discovered on it, named by the ROS node
//! that owns each (from the participants' `ros_discovery_info`, rmw's map of nodes to
//! readers and writers). crisp's controller ignores its target while its topic has more than
//! one publisher; the node looks before each goal and names the other one.

use ros2_client::{Gid, Node, NodeEvent};
use serde::Deserialize;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// The writers' owners, as the participants announced them, kept current by a task.
#[derive(Clone, Default)]
pub struct WriterOwners(Arc<Mutex<HashMap<Gid, String>>>);

/// `rmw_dds_common/msg/NodeEntitiesInfo` as its serde form gives it (ros2-client keeps the
/// writer list private; its serde form is the message's fields).
#[derive(Deserialize)]
struct NodeWriters {
    node_namespace: String,
    node_name: String,
    writer_gid_seq: Vec<Gid>,
}

impl WriterOwners {
    /// Follows `node`'s discovery events from now on (needs the node's spinner running).
    pub fn watch(node: &Node) -> WriterOwners {
        let owners = WriterOwners::default();
        if let Some(events) = node.status_receiver() {
            let table = owners.clone();
            tokio::spawn(async move {
                while let Ok(event) = events.recv().await {
                    if let NodeEvent::ParticipantEntities(info) = event {
                        table.note(info.nodes().iter().filter_map(|n| serde_yaml::to_value(n).ok()));
                    }
                }
            });
        }
        owners
    }

    /// Records the nodes of one participant's announcement.
    fn note(&self, nodes: impl Iterator<Item = serde_yaml::Value>) {
        let mut table = self.0.lock().unwrap_or_else(|p| p.into_inner());
        for node in nodes.filter_map(|v| serde_yaml::from_value::<NodeWriters>(v).ok()) {
            let name = qualified(&node.node_namespace, &node.node_name);
            for gid in node.writer_gid_seq {
                table.insert(gid, name.clone());
            }
        }
    }

    /// The owner of `writer`, if announced.
    pub fn owner(&self, writer: Gid) -> Option<String> {
        self.0.lock().unwrap_or_else(|p| p.into_inner()).get(&writer).cloned()
    }
}

fn qualified(namespace: &str, name: &str) -> String {
    match namespace.trim_end_matches('/') {
        "" => format!("/{name}"),
        ns => format!("{ns}/{name}"),
    }
}

/// The writers discovered on `topic` (a fully qualified ROS name).
pub fn publishers(context: &ros2_client::Context, topic: &str) -> Vec<Gid> {
    let dds_name = format!("rt/{}", topic.trim_start_matches('/'));
    context
        .domain_participant()
        .discovered_writers()
        .iter()
        .filter(|w| w.publication_topic_data.topic_name == dds_name)
        .map(|w| Gid::from(w.writer_proxy.remote_writer_guid))
        .collect()
}

/// The publishers on `topic` other than `own`, each named by its node, else by its writer id.
pub fn other_publishers(context: &ros2_client::Context, owners: &WriterOwners, topic: &str, own: Gid) -> Vec<String> {
    let mut others: Vec<String> = publishers(context, topic)
        .into_iter()
        .filter(|gid| *gid != own)
        .map(|gid| owners.owner(gid).unwrap_or_else(|| format!("an unnamed writer {gid:?}")))
        .collect();
    others.sort();
    others.dedup();
    others
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Through the serde form of ros2-client's own NodeEntitiesInfo, as the task reads it.
    #[test]
    fn announced_writers_are_named_by_their_node() {
        let owners = WriterOwners::default();
        let gid = Gid::from([7u8; 16]);
        let mut info =
            ros2_client::entities_info::NodeEntitiesInfo::new(ros2_client::NodeName::new("/fr3", "teleop").unwrap());
        info.add_writer(gid);
        owners.note(std::iter::once(serde_yaml::to_value(&info).unwrap()));
        assert_eq!(owners.owner(gid).as_deref(), Some("/fr3/teleop"));
        assert_eq!(owners.owner(Gid::from([8u8; 16])), None);
        assert_eq!(qualified("/", "touch_locator"), "/touch_locator");
    }
}
