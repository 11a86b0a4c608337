//! Reading a bag: every record in file order (the order the node handled them), up to the end
//! or, for a truncated file, up to where it stops. Every length, size and CRC is checked
//! before it is trusted: a bag is untrusted input.

use super::{BagError, Role};
use mcap::records::Record;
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

/// MCAP's magic, at both ends of a file.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";
/// The largest chunk this reader decompresses: a chunk that says it holds more is damage,
/// not a reason to allocate (the node writes 256 KiB chunks; rosbag2 writes a few MiB).
pub const MAX_CHUNK_BYTES: u64 = 256 << 20;

/// The name of an MCAP opcode, for messages.
fn record_name(opcode: u8) -> &'static str {
    match opcode {
        0x01 => "Header",
        0x02 => "Footer",
        0x03 => "Schema",
        0x04 => "Channel",
        0x05 => "Message",
        0x06 => "Chunk",
        0x07 => "MessageIndex",
        0x08 => "ChunkIndex",
        0x09 => "Attachment",
        0x0A => "AttachmentIndex",
        0x0B => "Statistics",
        0x0C => "Metadata",
        0x0D => "MetadataIndex",
        0x0E => "SummaryOffset",
        0x0F => "DataEnd",
        _ => "unknown",
    }
}

/// Damage inside a bag: where, in which record, what.
fn corrupt(offset: usize, opcode: u8, what: impl std::fmt::Display) -> BagError {
    BagError::Corrupt { offset: offset as u64, record: record_name(opcode), what: what.to_string() }
}

/// Little-endian fields of a record body, every read checked against its end.
struct Fields<'a> {
    body: &'a [u8],
    at: usize,
}

impl<'a> Fields<'a> {
    fn take(&mut self, n: u64) -> Option<&'a [u8]> {
        let n = usize::try_from(n).ok()?;
        let end = self.at.checked_add(n).filter(|&e| e <= self.body.len())?;
        let out = &self.body[self.at..end];
        self.at = end;
        Some(out)
    }
    fn u32(&mut self) -> Option<u32> {
        Some(u32::from_le_bytes(self.take(4)?.try_into().ok()?))
    }
    fn u64(&mut self) -> Option<u64> {
        Some(u64::from_le_bytes(self.take(8)?.try_into().ok()?))
    }
}

/// Reads a bag from its bytes, checking every record length against the file, every chunk's
/// size against [`MAX_CHUNK_BYTES`] and every CRC the file carries. A file that ends early
/// gives its complete part with `truncated` set; damage inside it (a bad CRC, a chunk that
/// does not decompress, a record running past its chunk, an invalid opcode) is
/// [`BagError::Corrupt`], naming the offset and the record.
pub fn read_bag(bytes: &[u8]) -> Result<Bag, BagError> {
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err(BagError::Format("not an MCAP file (its first 8 bytes are not MCAP's magic)".into()));
    }
    // A file that ends with the magic is whole: a record running past its end is damage.
    let whole = bytes.len() >= 2 * MAGIC.len() && bytes.ends_with(MAGIC);
    let mut bag = Bag::default();
    let mut pos = MAGIC.len();
    let mut footer = false;
    while pos < bytes.len() && !footer {
        let left = bytes.len() - pos;
        if left < 9 {
            if whole {
                return Err(corrupt(pos, 0, "a record's header runs into the closing magic"));
            }
            bag.truncated = Some(format!("the file ends inside a record's header at offset {pos}"));
            break;
        }
        let opcode = bytes[pos];
        let len = Fields { body: bytes, at: pos + 1 }.u64().ok_or_else(|| corrupt(pos, opcode, "no length"))?;
        if len > (left - 9) as u64 {
            if whole {
                return Err(corrupt(pos, opcode, format!("its length ({len} bytes) runs past the end of the file")));
            }
            bag.truncated = Some(format!(
                "the file ends inside a {} record at offset {pos} ({len} bytes declared, {} left)",
                record_name(opcode),
                left - 9
            ));
            break;
        }
        let body = &bytes[pos + 9..pos + 9 + len as usize];
        match opcode {
            0x02 => footer = true,
            0x06 => read_chunk(&mut bag, body, pos)?,
            // The data section's CRC covers every byte before this record.
            0x0F => {
                let crc = Fields { body, at: 0 }.u32().ok_or_else(|| corrupt(pos, opcode, "too short"))?;
                if crc != 0 && crc != crc32fast::hash(&bytes[..pos]) {
                    return Err(corrupt(pos, opcode, "the data section's CRC does not match its bytes"));
                }
            }
            _ => read_record(&mut bag, opcode, body, pos)?,
        }
        pos += 9 + len as usize;
    }
    if !footer && bag.truncated.is_none() {
        bag.truncated = Some("the file ends before its footer".into());
    }
    if bag.profile.is_empty() && bag.messages.is_empty() {
        return Err(BagError::Format(bag.truncated.unwrap_or_else(|| "an MCAP file with no header".into())));
    }
    Ok(bag)
}

/// One record outside a chunk or inside one (`offset`: where it, or its chunk, starts).
/// Indexes and the summary are skipped: this reader needs none of them.
fn read_record(bag: &mut Bag, opcode: u8, body: &[u8], offset: usize) -> Result<(), BagError> {
    match opcode {
        0x01 | 0x03 | 0x04 | 0x05 | 0x09 | 0x0C => {}
        0x07 | 0x08 | 0x0A | 0x0B | 0x0D | 0x0E => return Ok(()),
        // 0x00 is no record; opcodes from 0x80 are private extensions, skipped as the spec says.
        0x00 => return Err(corrupt(offset, opcode, "opcode 0x00")),
        o if o >= 0x80 => return Ok(()),
        o => return Err(corrupt(offset, o, format!("opcode {o:#04x} is none of MCAP's"))),
    }
    if opcode == 0x09 {
        check_attachment_crc(body).map_err(|what| corrupt(offset, opcode, what))?;
    }
    // The parser is another crate's: a panic on input it did not expect is damage too.
    let parsed = std::panic::catch_unwind(|| mcap::parse_record(opcode, body))
        .map_err(|_| corrupt(offset, opcode, "the MCAP parser failed on it"))?;
    let record = parsed.map_err(|e| corrupt(offset, opcode, e))?;
    take(bag, record);
    Ok(())
}

/// An attachment's CRC (its last 4 bytes, over the rest; 0 = none).
fn check_attachment_crc(body: &[u8]) -> Result<(), String> {
    let split = body.len().checked_sub(4).ok_or("too short")?;
    let crc = Fields { body, at: split }.u32().ok_or("too short")?;
    if crc != 0 && crc != crc32fast::hash(&body[..split]) {
        return Err("its CRC does not match its bytes".into());
    }
    Ok(())
}

/// A chunk: its size checked before anything is allocated, decompressed, its CRC checked,
/// then its records.
fn read_chunk(bag: &mut Bag, body: &[u8], offset: usize) -> Result<(), BagError> {
    let bad = |what: String| corrupt(offset, 0x06, what);
    let mut f = Fields { body, at: 0 };
    let short = || bad("too short for its fields".into());
    let (_start, _end) = (f.u64().ok_or_else(short)?, f.u64().ok_or_else(short)?);
    let size = f.u64().ok_or_else(short)?;
    let crc = f.u32().ok_or_else(short)?;
    let name_len = f.u32().ok_or_else(short)?;
    let compression = f.take(u64::from(name_len)).ok_or_else(short)?;
    let records_len = f.u64().ok_or_else(short)?;
    let records = f.take(records_len).ok_or_else(|| bad(format!("its records ({records_len} bytes) run past it")))?;
    if size > MAX_CHUNK_BYTES {
        return Err(bad(format!("it says it holds {size} bytes uncompressed, above the reader's {MAX_CHUNK_BYTES}")));
    }
    let data = match compression {
        b"" => std::borrow::Cow::Borrowed(records),
        b"zstd" => std::borrow::Cow::Owned(
            zstd::bulk::decompress(records, size as usize).map_err(|e| bad(format!("zstd: {e}")))?,
        ),
        other => return Err(bad(format!("compression {:?} is not supported", String::from_utf8_lossy(other)))),
    };
    if data.len() as u64 != size {
        return Err(bad(format!("{} bytes uncompressed, {size} declared", data.len())));
    }
    if crc != 0 && crc != crc32fast::hash(&data) {
        return Err(bad("its uncompressed CRC does not match its records".into()));
    }
    let mut inner = Fields { body: &data, at: 0 };
    while inner.at < data.len() {
        let at = inner.at;
        let (Some(op), Some(len)) = (inner.take(1).map(|b| b[0]), inner.u64()) else {
            return Err(bad(format!("a record header at byte {at} of its records runs past it")));
        };
        let record =
            inner.take(len).ok_or_else(|| bad(format!("a {} record at byte {at} runs past it", record_name(op))))?;
        read_record(bag, op, record, offset)?;
    }
    Ok(())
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
