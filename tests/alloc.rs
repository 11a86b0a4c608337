//! What loading a hostile map allocates, counted by a global allocator that keeps the peak:
//! a small PNG whose header claims 22 000² pixels (the decoder once allocated 952 MB for it
//! before the size was refused) or 65 535² at 16 bits (8.6 GB) is refused with less than
//! 50 MB allocated at any moment. One test in this file: the peak is process-wide.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is passed on to the system allocator unchanged; only counted.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn a_png_header_claiming_a_huge_image_is_refused_before_allocating_it() {
    let dir = tempfile::tempdir().unwrap();
    let (w, h) = (64u32, 64u32);
    let grey: Vec<u16> = (0..w * h).map(|i| (i % 7) as u16 * 100).collect();
    let png = common::png16(w, h, &grey);
    // A 941 KB file, as in the report: the real data padded with an ancillary chunk.
    let mut padded = png[..33].to_vec();
    let pad = vec![0u8; 940_000];
    padded.extend_from_slice(&(pad.len() as u32).to_be_bytes());
    let mut chunk = b"ruSt".to_vec(); // ancillary, unknown: skipped by a decoder
    chunk.extend_from_slice(&pad);
    padded.extend_from_slice(&chunk);
    padded.extend_from_slice(&crc32fast::hash(&chunk).to_be_bytes());
    padded.extend_from_slice(&png[33..]);
    let yaml = "name: big\nresolution: 0.001\nsize: [0.064, 0.064]\ngoal: hole\nbase_name: table\nheight_image: h.png\nheight_scale: 0.0001\nregions:\n  - {name: hole, height: 0.0}\n";
    std::fs::write(dir.path().join("big.yaml"), yaml).unwrap();
    for (cw, ch, depth) in [(22_000u32, 22_000u32, 16u8), (22_000, 22_000, 8), (65_535, 65_535, 16)] {
        std::fs::write(dir.path().join("h.png"), common::with_claimed_size(&padded, cw, ch, depth)).unwrap();
        let before = LIVE.load(Ordering::Relaxed);
        PEAK.store(before, Ordering::Relaxed);
        let e = touch_locator::map::Map::load(dir.path().join("big.yaml")).expect_err("refused");
        let peak = PEAK.load(Ordering::Relaxed) - before;
        let text = e.to_string();
        assert_eq!(e.field(), Some("height_image"), "{text}");
        assert!(text.contains(&format!("{cw}x{ch}")), "{text}");
        assert!(peak < 50 << 20, "{cw}x{ch} at {depth} bits: {peak} bytes allocated at the peak");
        eprintln!("{cw}x{ch} at {depth} bits refused; peak {:.1} MB allocated", peak as f64 / 1e6);
    }
}
