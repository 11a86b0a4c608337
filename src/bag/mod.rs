//! MCAP bags in the rosbag2 layout: one per goal, recorded by the node, replayed offline.
//!
//! [`record`] is the node's hook: a cheap handle that hands CDR payloads to a writer thread
//! ([`writer`] holds the MCAP side: schemas, channels, chunks, metadata). [`read`] reads a
//! bag leniently (a truncated file yields its complete part), [`replay`] drives a
//! [`crate::session::Session`] from a bag's inputs on its recorded clock and compares what it
//! produces with the recorded outputs, [`info`] summarises a bag.
//!
//! What a bag holds (channels, the start record, the clock) is the driver's vocabulary:
//! [`crate::driver::record`]. A bag is self-contained: the map's YAML is in the
//! `touch_locator` metadata and its height image, if any, an attachment; replay and `plot`
//! read only the bag.

mod compare;
pub mod info;
pub mod read;
pub mod record;
pub mod replay;
pub mod schema;
mod writer;

pub use writer::BagWriter;

pub use crate::driver::record::{
    log_time_ns, now_s, BagStart, Record, Role, Topics, CANCEL_TOPIC, PARAMS_TOPIC, TICK_TOPIC,
};

/// Failures of recording, reading and replaying bags.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    #[error("bag {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    #[error("bag: {0}")]
    Format(String),
    /// Damage inside the file (not a missing tail).
    #[error("bag corrupt at offset {offset}, in a {record} record: {what}")]
    Corrupt { offset: u64, record: &'static str, what: String },
    #[error("bag: the writer thread stopped")]
    WriterGone,
}

/// The map a bag recorded, from its bytes alone. A bag is untrusted like a map file: its
/// map's YAML, height image and book are held to the caps a map's files are read with
/// ([`crate::map::MAX_YAML_BYTES`], [`crate::map::MAX_IMAGE_BYTES`],
/// [`crate::map::MAX_BOOK_BYTES`]) before they are parsed, and no error quotes them.
pub fn recorded_map(bag: &read::Bag) -> Result<crate::map::MapSources, BagError> {
    let m = bag.metadata("touch_locator").ok_or_else(|| BagError::Format("no `touch_locator` metadata".into()))?;
    let get = |k: &str| m.get(k).ok_or_else(|| BagError::Format(format!("metadata `touch_locator` lacks `{k}`")));
    let capped = |what: &str, len: usize, cap: u64| {
        if len as u64 > cap {
            Err(BagError::Format(format!("the map's {what} is over the {cap} bytes a map's may have")))
        } else {
            Ok(())
        }
    };
    let image = match m.get(MAP_IMAGE_KEY) {
        None => None,
        Some(name) => {
            let data = bag
                .attachments
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, data)| data)
                .ok_or_else(|| BagError::Format(format!("the map's height image `{name}` is not attached")))?;
            capped("height image", data.len(), crate::map::MAX_IMAGE_BYTES)?;
            Some(data.clone())
        }
    };
    let yaml = get("map_yaml")?;
    capped("YAML (`map_yaml`)", yaml.len(), crate::map::MAX_YAML_BYTES)?;
    let book = m.get(MAP_BOOK_KEY);
    if let Some(b) = book {
        capped(&format!("opening book (`{MAP_BOOK_KEY}`)"), b.len(), crate::map::MAX_BOOK_BYTES)?;
    }
    Ok(crate::map::MapSources { path: get("map_path")?.into(), yaml: yaml.clone(), image, book: book.cloned() })
}

/// The `touch_locator` metadata key holding the map's opening book, when it had one.
pub const MAP_BOOK_KEY: &str = "map_book";

/// The `touch_locator` metadata key naming the attachment that holds the map's height image.
pub const MAP_IMAGE_KEY: &str = "map_image";
