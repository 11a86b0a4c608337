//! Who else publishes on a topic: the DDS writers discovered on it, named by the ROS node
//! that owns each (from the participants' `ros_discovery_info`, rmw's map of nodes to
//! readers and writers). crisp's controller ignores its target while its topic has more than
//! one publisher; the node looks before each goal and names the other one.

use futures::StreamExt;
use ros2_client::{Gid, MessageTypeName, Node};
use serde::Deserialize;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use tracing::warn;

/// The writers' owners, per participant as each last announced them, kept current by a task.
#[derive(Clone, Default)]
pub struct WriterOwners(Arc<Mutex<HashMap<Gid, Vec<NodeEntities>>>>);

/// `rmw_dds_common/msg/ParticipantEntitiesInfo`, the sample each participant keeps on
/// `ros_discovery_info` (reliable, transient local): its nodes and their readers and writers.
#[derive(Deserialize)]
struct ParticipantEntities {
    gid: Gid,
    node_entities_info_seq: Vec<NodeEntities>,
}

/// `rmw_dds_common/msg/NodeEntitiesInfo`.
#[derive(Deserialize)]
struct NodeEntities {
    node_namespace: String,
    node_name: String,
    #[allow(dead_code)] // on the wire before the writers; not needed here
    reader_gid_seq: Vec<Gid>,
    writer_gid_seq: Vec<Gid>,
}

impl WriterOwners {
    /// Reads `ros_discovery_info` from now on with a reader of its own (every participant's
    /// last sample arrives as it is matched, transient local, and each update after), so no
    /// announcement is lost to a full event queue.
    pub fn watch(node: &mut Node, context: &ros2_client::Context) -> anyhow::Result<WriterOwners> {
        let qos = super::context::latched_qos().history(ros2_client::qos::History::KeepLast { depth: 64 });
        let ty = MessageTypeName::new("rmw_dds_common", "ParticipantEntitiesInfo");
        let topic = context
            .create_topic("ros_discovery_info".into(), ty, &qos)
            .map_err(|e| anyhow::anyhow!("ros_discovery_info topic: {e:?}"))?;
        let reader = node
            .create_subscription::<ParticipantEntities>(&topic, Some(qos))
            .map_err(|e| anyhow::anyhow!("ros_discovery_info reader: {e:?}"))?;
        let owners = WriterOwners::default();
        let table = owners.clone();
        tokio::spawn(async move {
            let stream = reader.async_stream();
            futures::pin_mut!(stream);
            while let Some(sample) = stream.next().await {
                match sample {
                    Ok((info, _)) => table.note(info),
                    Err(e) => warn!("ros_discovery_info sample unreadable: {e:?}"),
                }
            }
        });
        Ok(owners)
    }

    /// Takes one participant's announcement (it replaces the one before).
    fn note(&self, info: ParticipantEntities) {
        self.0.lock().unwrap_or_else(|p| p.into_inner()).insert(info.gid, info.node_entities_info_seq);
    }

    /// The node owning `writer`, if its participant announced it.
    pub fn owner(&self, writer: Gid) -> Option<String> {
        let table = self.0.lock().unwrap_or_else(|p| p.into_inner());
        table
            .values()
            .flatten()
            .find(|n| n.writer_gid_seq.contains(&writer))
            .map(|n| qualified(&n.node_namespace, &n.node_name))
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

    /// An announcement names the writers of each node; a later one of the same participant
    /// replaces it (a node gone, its writers unknown).
    #[test]
    fn announced_writers_are_named_by_their_node() {
        let owners = WriterOwners::default();
        let (participant, gid) = (Gid::from([1u8; 16]), Gid::from([7u8; 16]));
        let node = |name: &str, writers: Vec<Gid>| NodeEntities {
            node_namespace: "/fr3".into(),
            node_name: name.into(),
            reader_gid_seq: vec![],
            writer_gid_seq: writers,
        };
        owners.note(ParticipantEntities { gid: participant, node_entities_info_seq: vec![node("teleop", vec![gid])] });
        assert_eq!(owners.owner(gid).as_deref(), Some("/fr3/teleop"));
        assert_eq!(owners.owner(Gid::from([8u8; 16])), None);
        owners.note(ParticipantEntities { gid: participant, node_entities_info_seq: vec![node("other", vec![])] });
        assert_eq!(owners.owner(gid), None);
        assert_eq!(qualified("/", "touch_locator"), "/touch_locator");
    }
}
