//! Reading a bag leniently: every record up to the end or up to the damage of a truncated
//! file, in file order (the order the node handled them).

use super::{BagError, Role};
use mcap::records::Record;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};
use std::collections::BTreeMap;

/// A channel of a bag.
#[derive(Debug, Clone)]
pub struct ChannelInfo {
    pub topic: String,
    pub type_name: String,
    pub schema_encoding: String,
    pub message_encoding: String,
    pub metadata: BTreeMap<String, String>,
}

/// One message record.
#[derive(Debug, Clone)]
pub struct BagMessage {
    pub channel_id: u16,
    pub log_ns: u64,
    pub publish_ns: u64,
    pub data: Vec<u8>,
}

/// What could be read of a bag.
#[derive(Debug, Clone, Default)]
pub struct Bag {
    pub profile: String,
    pub schemas: BTreeMap<u16, (String, String, Vec<u8>)>,
    pub channels: BTreeMap<u16, ChannelInfo>,
    pub messages: Vec<BagMessage>,
    /// Metadata records by name, in file order.
    pub metadata: Vec<(String, BTreeMap<String, String>)>,
    /// Attachments (name, bytes), in file order: the map's height image.
    pub attachments: Vec<(String, Vec<u8>)>,
    /// Why reading stopped before the footer: `Some` for a truncated or damaged file.
    pub truncated: Option<String>,
}

impl Bag {
    /// The first metadata record called `name`.
    pub fn metadata(&self, name: &str) -> Option<&BTreeMap<String, String>> {
        self.metadata.iter().find(|(n, _)| n == name).map(|(_, m)| m)
    }

    /// The role of each channel, from the `touch_locator` metadata's topic table.
    pub fn roles(&self) -> Result<BTreeMap<u16, Role>, BagError> {
        let meta =
            self.metadata("touch_locator").ok_or_else(|| BagError::Format("no `touch_locator` metadata".into()))?;
        let table: BTreeMap<String, String> = serde_json::from_str(meta.get("topics").map_or("{}", String::as_str))
            .map_err(|e| BagError::Format(format!("topic table: {e}")))?;
        let mut roles = BTreeMap::new();
        for (key, topic) in &table {
            let Some(role) = Role::from_key(key) else { continue };
            for (id, ch) in &self.channels {
                if &ch.topic == topic && ch.type_name == role.type_name() {
                    roles.insert(*id, role);
                }
            }
        }
        Ok(roles)
    }
}

/// Reads a bag from its bytes; a truncated file gives its complete part and `truncated`.
pub fn read_bag(bytes: &[u8]) -> Result<Bag, BagError> {
    let mut reader = LinearReader::new_with_options(LinearReaderOptions::default().with_skip_end_magic(true));
    let mut bag = Bag::default();
    let mut fed = false;
    let mut footer = false;
    loop {
        let request = match reader.next_event() {
            None => break,
            Some(Err(e)) => {
                bag.truncated = Some(e.to_string());
                break;
            }
            Some(Ok(LinearReadEvent::ReadRequest(_))) => true,
            Some(Ok(LinearReadEvent::Record { data, opcode })) => {
                match mcap::parse_record(opcode, data) {
                    Ok(record) => footer = take(&mut bag, record),
                    Err(e) => {
                        bag.truncated = Some(e.to_string());
                        break;
                    }
                }
                false
            }
        };
        if footer {
            break;
        }
        if request {
            if fed {
                reader.notify_read(0);
            } else {
                reader.insert(bytes.len()).copy_from_slice(bytes);
                reader.notify_read(bytes.len());
                fed = true;
            }
        }
    }
    if !footer && bag.truncated.is_none() {
        bag.truncated = Some("the file ends before its footer".into());
    }
    if bag.profile.is_empty() && bag.messages.is_empty() {
        return Err(BagError::Format(bag.truncated.unwrap_or_else(|| "not an MCAP file".into())));
    }
    Ok(bag)
}

/// Keeps one record; true at the footer.
fn take(bag: &mut Bag, record: Record<'_>) -> bool {
    match record {
        Record::Header(h) => bag.profile = h.profile,
        Record::Schema { header, data } => {
            bag.schemas.insert(header.id, (header.name, header.encoding, data.into_owned()));
        }
        Record::Channel(c) => {
            let (type_name, schema_encoding) = bag
                .schemas
                .get(&c.schema_id)
                .map_or((String::new(), String::new()), |(n, e, _)| (n.clone(), e.clone()));
            bag.channels.insert(
                c.id,
                ChannelInfo {
                    topic: c.topic,
                    type_name,
                    schema_encoding,
                    message_encoding: c.message_encoding,
                    metadata: c.metadata,
                },
            );
        }
        Record::Message { header, data } => bag.messages.push(BagMessage {
            channel_id: header.channel_id,
            log_ns: header.log_time,
            publish_ns: header.publish_time,
            data: data.into_owned(),
        }),
        Record::Metadata(m) => bag.metadata.push((m.name, m.metadata)),
        Record::Attachment { header, data, .. } => bag.attachments.push((header.name, data.into_owned())),
        Record::Footer(_) => return true,
        _ => {}
    }
    false
}
