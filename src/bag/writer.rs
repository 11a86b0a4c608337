//! The MCAP side of a bag: header profile `ros2`, a `ros2msg` schema and a `cdr` channel per
//! role, messages in chunks, the `touch_locator` and `rosbag2` metadata records.

use super::schema::schema_text;
use super::{log_time_ns, BagError, BagStart, Role, MAP_IMAGE_KEY};
use std::collections::BTreeMap;
use std::io::{Seek, Write};

/// Uncompressed bytes per chunk: a crash loses at most the chunk being written.
pub const CHUNK_SIZE: u64 = 256 * 1024;

/// The QoS rosbag2 stores per channel (`offered_qos_profiles`, its Humble integer form).
/// Latched roles (`/tf_static`, `~/markers`) are offered transient local with depth 1, so that
/// `ros2 bag play` latches them as the node does.
fn qos_yaml(role: Role) -> String {
    let forever = "    sec: 2147483647\n    nsec: 4294967295\n";
    let (depth, durability) = if role.latched() { (1, 1) } else { (10, 2) };
    format!(
        "- history: 1\n  depth: {depth}\n  reliability: {}\n  durability: {durability}\n  deadline:\n{forever}  lifespan:\n{forever}  liveliness: 1\n  liveliness_lease_duration:\n{forever}  avoid_ros_namespace_conventions: false\n",
        if role.best_effort() { 2 } else { 1 }
    )
}

struct ChannelOut {
    role: Role,
    id: u16,
    topic: String,
    qos: String,
    count: u64,
}

/// Writes one bag.
pub struct BagWriter<W: Write + Seek> {
    out: mcap::Writer<W>,
    channels: Vec<ChannelOut>,
    sequence: u32,
    bounds: Option<(u64, u64)>,
    file_name: String,
}

impl<W: Write + Seek> BagWriter<W> {
    /// Starts a bag: header, schemas, channels and the `touch_locator` metadata.
    pub fn new(w: W, file_name: &str, start: &BagStart) -> Result<Self, BagError> {
        let options = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("touch_locator ", env!("CARGO_PKG_VERSION")))
            .chunk_size(Some(CHUNK_SIZE))
            // One zstd context on the writer thread: a bag's chunks (256 KiB) are too small
            // for zstd's worker threads to pay off, and a pool of them per bag is two more OS
            // threads, and their buffers, made and freed for every goal.
            .compression_threads(0);
        let mut out = options.create(w)?;
        let mut channels = Vec::new();
        for role in Role::ALL {
            let Some(topic) = start.topics.name(role) else { continue };
            let text = schema_text(role.type_name()).map_err(|e| BagError::Format(e.to_string()))?;
            let schema = out.add_schema(role.type_name(), "ros2msg", text.as_bytes())?;
            let qos = qos_yaml(role);
            let metadata = BTreeMap::from([("offered_qos_profiles".to_string(), qos.clone())]);
            let id = out.add_channel(schema, topic, "cdr", &metadata)?;
            channels.push(ChannelOut { role, id, topic: topic.to_string(), qos, count: 0 });
        }
        let topics: BTreeMap<&str, &str> = start.topics.0.iter().map(|(r, n)| (r.key(), n.as_str())).collect();
        let fields = [
            ("format", "touch_locator bag 1".to_string()),
            ("goal", serde_json::to_string(&start.goal).map_err(|e| BagError::Format(e.to_string()))?),
            ("goal_id", start.goal_id.clone()),
            ("seed", start.seed.to_string()),
            ("epoch_ns", start.epoch_ns.to_string()),
            ("params", start.params.to_yaml()),
            ("map_path", start.map.path.display().to_string()),
            ("map_yaml", start.map.yaml.clone()),
            ("urdf", start.urdf.clone()),
            ("topics", serde_json::to_string(&topics).map_err(|e| BagError::Format(e.to_string()))?),
        ];
        let mut metadata: BTreeMap<String, String> = fields.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        if let Some(book) = &start.map.book {
            metadata.insert(super::MAP_BOOK_KEY.into(), book.clone());
        }
        if let Some(image) = &start.map.image {
            let name = "map_height_image.png".to_string();
            metadata.insert(MAP_IMAGE_KEY.into(), name.clone());
            let at = log_time_ns(start.epoch_ns, start.at);
            let media_type = "image/png".to_string();
            let data = std::borrow::Cow::Borrowed(image.as_slice());
            out.attach(&mcap::Attachment { log_time: at, create_time: at, name, media_type, data })?;
        }
        out.write_metadata(&mcap::records::Metadata { name: "touch_locator".into(), metadata })?;
        Ok(BagWriter { out, channels, sequence: 0, bounds: None, file_name: file_name.into() })
    }

    /// One message: its CDR payload, receive/publish time (log) and header stamp (publish).
    pub fn write(&mut self, role: Role, log_ns: u64, publish_ns: u64, data: &[u8]) -> Result<(), BagError> {
        let ch = self
            .channels
            .iter_mut()
            .find(|c| c.role == role)
            .ok_or_else(|| BagError::Format(format!("no channel for {role:?}")))?;
        ch.count += 1;
        self.sequence = self.sequence.wrapping_add(1);
        let header = mcap::records::MessageHeader {
            channel_id: ch.id,
            sequence: self.sequence,
            log_time: log_ns,
            publish_time: publish_ns,
        };
        self.out.write_to_known_channel(&header, data)?;
        self.bounds = Some(self.bounds.map_or((log_ns, log_ns), |(a, b)| (a.min(log_ns), b.max(log_ns))));
        Ok(())
    }

    /// Ends the current chunk and flushes it to the file.
    pub fn flush(&mut self) -> Result<(), BagError> {
        Ok(self.out.flush()?)
    }

    /// The result metadata (`touch_locator_result`), `rosbag2`'s metadata, the summary.
    pub fn finish(mut self, result: BTreeMap<String, String>) -> Result<W, BagError> {
        self.out.write_metadata(&mcap::records::Metadata { name: "touch_locator_result".into(), metadata: result })?;
        let yaml = self.rosbag2_yaml();
        let metadata = BTreeMap::from([("serialized_metadata".to_string(), yaml)]);
        self.out.write_metadata(&mcap::records::Metadata { name: "rosbag2".into(), metadata })?;
        self.out.finish()?;
        Ok(self.out.into_inner())
    }

    /// `rosbag2_bagfile_information` as `ros2 bag info` reads it (version 5).
    fn rosbag2_yaml(&self) -> String {
        let (start, end) = self.bounds.unwrap_or((0, 0));
        let total: u64 = self.channels.iter().map(|c| c.count).sum();
        let mut y = String::from("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n");
        y += &format!("  duration:\n    nanoseconds: {}\n", end - start);
        y += &format!("  starting_time:\n    nanoseconds_since_epoch: {start}\n  message_count: {total}\n");
        y += "  topics_with_message_count:\n";
        for c in &self.channels {
            let qos = c.qos.trim_end().replace('\n', "\\n");
            y += &format!(
                "    - topic_metadata:\n        name: {}\n        type: {}\n        serialization_format: cdr\n        offered_qos_profiles: \"{}\"\n      message_count: {}\n",
                c.topic,
                c.role.type_name(),
                qos,
                c.count
            );
        }
        y += "  compression_format: \"\"\n  compression_mode: \"\"\n";
        y += &format!("  relative_file_paths:\n    - {}\n", self.file_name);
        y += &format!(
            "  files:\n    - path: {}\n      starting_time:\n        nanoseconds_since_epoch: {start}\n      duration:\n        nanoseconds: {}\n      message_count: {total}\n",
            self.file_name,
            end - start
        );
        y
    }
}
