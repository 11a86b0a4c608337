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

/// The map a bag recorded, from its bytes alone.
pub fn recorded_map(bag: &read::Bag) -> Result<crate::map::MapSources, BagError> {
    let m = bag.metadata("touch_locator").ok_or_else(|| BagError::Format("no `touch_locator` metadata".into()))?;
    let get = |k: &str| m.get(k).ok_or_else(|| BagError::Format(format!("metadata `touch_locator` lacks `{k}`")));
    let image = match m.get(MAP_IMAGE_KEY) {
        None => None,
        Some(name) => Some(
            bag.attachments
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, data)| data.clone())
                .ok_or_else(|| BagError::Format(format!("the map's height image `{name}` is not attached")))?,
        ),
    };
    let book = m.get(MAP_BOOK_KEY).cloned();
    if book.as_ref().is_some_and(|b| b.len() as u64 > crate::map::MAX_BOOK_BYTES) {
        let cap = crate::map::MAX_BOOK_BYTES;
        return Err(BagError::Format(format!(
            "the map's opening book (`{MAP_BOOK_KEY}`) is over the {cap} bytes a book may have"
        )));
    }
    Ok(crate::map::MapSources { path: get("map_path")?.into(), yaml: get("map_yaml")?.clone(), image, book })
}

/// The `touch_locator` metadata key holding the map's opening book, when it had one.
pub const MAP_BOOK_KEY: &str = "map_book";

/// The `touch_locator` metadata key naming the attachment that holds the map's height image.
pub const MAP_IMAGE_KEY: &str = "map_image";
