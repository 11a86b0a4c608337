//! The node's recording hook: encodes a message (CDR, as on the wire) and hands it to a
//! writer thread over a bounded channel, so the driver loop never waits for the disk.
//!
//! A full channel drops the message and counts it; the count goes into the bag's result
//! metadata, and replay refuses a bag that lost messages.

use super::writer::BagWriter;
use super::{log_time_ns, BagError, BagStart, Record, Role};
use crate::msgs::{LocateHoleResult, Time};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, SyncSender, TrySendError};
use std::thread::JoinHandle;
use std::time::Duration;

/// Messages in flight to the writer thread (a few seconds of every topic).
const QUEUE: usize = 1 << 16;

enum Command {
    Message { role: Role, log_ns: u64, publish_ns: u64, data: Vec<u8> },
    Flush,
    Finish(BTreeMap<String, String>),
}

/// One goal's bag being written.
pub struct Recorder {
    tx: SyncSender<Command>,
    epoch_ns: u64,
    dropped: u64,
    path: PathBuf,
    thread: Option<JoinHandle<Result<(), BagError>>>,
    /// Wait for the writer rather than drop ([`BagSink::lossless`]).
    lossless: bool,
}

/// `2025-12-13_10-47-05`, UTC, from nanoseconds since the epoch.
pub fn utc_stamp(ns: u64) -> String {
    let secs = ns / 1_000_000_000;
    let (days, rem) = (secs / 86_400, secs % 86_400);
    // Howard Hinnant's civil_from_days.
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}_{:02}-{:02}-{:02}", rem / 3600, rem / 60 % 60, rem % 60)
}

impl Recorder {
    /// Opens `dir/<time>_goal<seed>_<map>.mcap` and writes its header and goal metadata.
    pub fn start(dir: &Path, start: &BagStart, now_ns: u64) -> Result<Recorder, BagError> {
        let io = |path: &Path| {
            let path = path.display().to_string();
            move |source| BagError::Io { path, source }
        };
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let map = Path::new(&start.goal.map).file_stem().and_then(|s| s.to_str()).unwrap_or("map").to_string();
        let name = format!("{}_goal{}_{map}.mcap", utc_stamp(now_ns), start.seed);
        let path = dir.join(&name);
        let file = File::create(&path).map_err(io(&path))?;
        let mut writer = BagWriter::new(BufWriter::new(file), &name, start)?;
        writer.flush()?;
        let (tx, rx) = sync_channel::<Command>(QUEUE);
        let thread = std::thread::Builder::new()
            .name("bag writer".into())
            .spawn(move || {
                let mut writer = writer;
                while let Ok(cmd) = rx.recv() {
                    match cmd {
                        Command::Message { role, log_ns, publish_ns, data } => {
                            writer.write(role, log_ns, publish_ns, &data)?
                        }
                        Command::Flush => writer.flush()?,
                        Command::Finish(result) => {
                            use std::io::Write as _;
                            let mut out = writer.finish(result)?;
                            return out.flush().map_err(|source| BagError::Io { path: "bag".into(), source });
                        }
                    }
                }
                Err(BagError::WriterGone)
            })
            .map_err(io(&path))?;
        Ok(Recorder { tx, epoch_ns: start.epoch_ns, dropped: 0, path, thread: Some(thread), lossless: false })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Records a CDR payload on `role`'s channel: handled `at` after the node started; `stamp`
    /// is its header stamp (the publish time), the log time when it has none.
    pub fn record(&mut self, role: Role, at: Duration, stamp: Option<Time>, data: Vec<u8>) {
        let log_ns = log_time_ns(self.epoch_ns, at);
        let publish_ns = stamp.map_or(log_ns, |s| u64::try_from(s.to_nanos()).unwrap_or(0));
        if data.is_empty() {
            self.dropped += 1;
            return;
        }
        let cmd = Command::Message { role, log_ns, publish_ns, data };
        if self.lossless {
            if self.tx.send(cmd).is_err() {
                self.dropped += 1;
            }
            return;
        }
        match self.tx.try_send(cmd) {
            Ok(()) => {}
            Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => self.dropped += 1,
        }
    }

    /// Ends the chunk being written (after each touch: a crash keeps every finished touch).
    pub fn flush(&mut self) {
        let _ = self.tx.try_send(Command::Flush);
    }

    /// Closes the bag: `result` goes into the `touch_locator_result` metadata.
    pub fn finish(mut self, result: BTreeMap<String, String>) -> Result<PathBuf, BagError> {
        self.close(result)?;
        Ok(self.path.clone())
    }

    fn close(&mut self, mut result: BTreeMap<String, String>) -> Result<(), BagError> {
        let Some(thread) = self.thread.take() else { return Ok(()) };
        result.insert("dropped_messages".into(), self.dropped.to_string());
        self.tx.send(Command::Finish(result)).map_err(|_| BagError::WriterGone)?;
        thread.join().map_err(|_| BagError::WriterGone)?
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        let result = BTreeMap::from([("outcome".to_string(), "UNFINISHED".to_string())]);
        let _ = self.close(result);
    }
}

/// What became of a goal's bag, for the pump to log.
#[derive(Debug)]
pub enum BagEvent {
    Recording(PathBuf),
    Written(PathBuf),
    NotRecording(BagError),
    NotClosed(BagError),
}

/// The recorder of the goal in progress, fed the driver's [`Record`]s.
#[derive(Default)]
pub struct BagSink {
    recorder: Option<Recorder>,
    lossless: bool,
}

impl BagSink {
    /// A sink that waits for the bag writer instead of dropping a message when its queue is
    /// full: for writing a recorded goal's records all at once (tests, tools), never for the
    /// node, whose loop must not wait on the disk.
    pub fn lossless() -> BagSink {
        BagSink { recorder: None, lossless: true }
    }

    /// Does what `rec` says; the bag's start and end are reported.
    pub fn apply(&mut self, rec: Record) -> Option<BagEvent> {
        match rec {
            Record::Start(start) => {
                let now_ns = log_time_ns(start.epoch_ns, start.at);
                match Recorder::start(Path::new(&start.params.record_dir), &start, now_ns) {
                    Ok(mut r) => {
                        r.lossless = self.lossless;
                        let path = r.path().to_path_buf();
                        self.recorder = Some(r);
                        Some(BagEvent::Recording(path))
                    }
                    Err(e) => Some(BagEvent::NotRecording(e)),
                }
            }
            Record::Message { role, at, stamp, cdr } => {
                if let Some(r) = &mut self.recorder {
                    r.record(role, at, stamp, cdr);
                }
                None
            }
            Record::Flush => {
                if let Some(r) = &mut self.recorder {
                    r.flush();
                }
                None
            }
            Record::Finish { result, interrupted, .. } => self.finish(result.as_ref(), interrupted),
        }
    }

    /// Records the result (none when the node stopped first) and closes the bag.
    fn finish(&mut self, result: Option<&LocateHoleResult>, interrupted: bool) -> Option<BagEvent> {
        let r = self.recorder.take()?;
        let mut meta = BTreeMap::new();
        match result {
            Some(res) => {
                let outcome = match res.outcome() {
                    _ if interrupted => "INTERRUPTED".to_string(),
                    Some(o) => format!("{o:?}"),
                    None => res.outcome.to_string(),
                };
                meta.insert("outcome".to_string(), outcome);
                meta.insert("result".to_string(), serde_json::to_string(res).unwrap_or_default());
            }
            None => {
                meta.insert("outcome".to_string(), "INTERRUPTED".to_string());
                meta.insert("result".to_string(), "the node stopped before the goal ended".to_string());
            }
        }
        Some(match r.finish(meta) {
            Ok(path) => BagEvent::Written(path),
            Err(e) => BagEvent::NotClosed(e),
        })
    }
}
