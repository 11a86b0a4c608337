//! The node's memory does not grow with the goals it serves: the part of it that each goal
//! makes anew (its bag: the writer thread, its channel, the MCAP writer and its zstd
//! context) is all given back when the bag closes. Measured by malloc's own count of bytes in
//! use (glibc's mallinfo2), which sees the C libraries' allocations too and does not depend
//! on page faults or on what the allocator keeps cached.

#![cfg(all(target_os = "linux", target_env = "gnu"))]

mod common;

/// glibc's `struct mallinfo2` (malloc.h).
#[repr(C)]
struct Mallinfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> Mallinfo2;
}

/// Bytes malloc has handed out and not had back, over all arenas and threads: Rust's
/// allocations (the system allocator is malloc) and the C libraries' (zstd's contexts).
fn live_bytes() -> i64 {
    // SAFETY: mallinfo2 takes no arguments and returns a plain struct.
    let m = unsafe { mallinfo2() };
    (m.uordblks + m.hblkhd) as i64
}

/// One goal's records (a short search on audio_socket, through the pure driver).
fn one_goals_records(dir: &std::path::Path) -> Vec<touch_locator::driver::record::Record> {
    use touch_locator::driver::Input;
    let (mut pair, goal, ..) = common::recording_pair(5, dir, |_| ());
    pair.step();
    pair.send(Input::Goal { goal, id: "memory".into() });
    let r = pair.run_until_result(120.0).expect("the goal ended");
    assert_eq!(r.outcome, 0, "{}", r.message);
    pair.records().cloned().collect()
}

/// Writes the same goal's bag `n` times, as the node does for `n` goals.
fn write_bags(records: &[touch_locator::driver::record::Record], n: usize) {
    use touch_locator::bag::record::{BagEvent, BagSink};
    let mut sink = BagSink::default();
    for _ in 0..n {
        let mut written = false;
        for rec in records.iter().cloned() {
            if let Some(BagEvent::Written(_)) = sink.apply(rec) {
                written = true;
            }
        }
        assert!(written, "the bag was written");
    }
}

#[test]
fn a_closed_bag_gives_all_its_memory_back() {
    let dir = tempfile::tempdir().unwrap();
    let records = one_goals_records(dir.path());
    write_bags(&records, 3); // warm: lazily made statics, the first thread's TLS
    let before = live_bytes();
    write_bags(&records, 30);
    let grown = live_bytes() - before;
    eprintln!("live heap after 30 more bags: {grown:+} bytes");
    assert!(grown < 64 * 1024, "30 bags left {grown} bytes behind ({} per bag)", grown / 30);
}
