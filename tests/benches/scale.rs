//! How the registration core's cost grows with the map (issue 16): the audio_socket map drawn
//! at 400², 1600² and 4096² cells (the same 40 mm square at 0.1, 0.025 and 0.00977 mm per
//! cell, generated from maps/audio_socket.yaml, no large file in git). For each size: load,
//! one deterministic update, one probabilistic update (σ_d = 0.2, N_d = 20; on the search's
//! belief grid, and on the map's own cells), one `informed` decision and one `probabilistic`
//! decision (the belief's estimate), from the largest candidate set (a
//! first touch on the table); then the process's peak RSS so far (VmHWM: sizes run smallest
//! first, so each figure is that size's peak).
//!     cargo bench --bench scale

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use std::path::Path;
use std::time::Duration;
use touch_locator::map::Map;
use touch_locator::registration::{informed, Belief, BeliefGrid, Hypotheses, InformedParams, SearchParams};
use touch_locator::rng::Rng;

const SIDE_M: f64 = 0.04;

/// maps/audio_socket.yaml at `side` cells per side.
fn audio_socket_yaml(side: usize) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/audio_socket.yaml");
    let text = std::fs::read_to_string(&path).expect("maps/audio_socket.yaml");
    let line = text.lines().find(|l| l.starts_with("resolution:")).expect("a resolution line");
    text.replace(line, &format!("resolution: {}", SIDE_M / side as f64))
}

fn peak_rss_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let kb = status.lines().find_map(|l| l.strip_prefix("VmHWM:")).and_then(|v| v.split_whitespace().next());
    kb.and_then(|k| k.parse::<f64>().ok()).map_or(f64::NAN, |k| k / 1024.0)
}

fn benches(c: &mut Criterion) {
    let origin = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    for side in [400usize, 1600, 4096] {
        let yaml = audio_socket_yaml(side);
        let mut group = c.benchmark_group(format!("{side}x{side}"));
        group.sample_size(10).warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(4));
        group.bench_function("load", |b| b.iter(|| Map::from_yaml(&yaml, &origin).expect("map")));
        let map = Map::from_yaml(&yaml, &origin).expect("map");
        assert_eq!(map.width, side, "generated map size");
        let first = Hypotheses::after_first_touch(&map, 0.0, Some(0.0)).expect("table touch");
        let housing = map.regions.iter().find(|r| r.name == "housing").expect("housing").height_m;
        // The same physical move at every size: 6.0 mm, 3.5 mm.
        let cells = |m: f64| (m / map.resolution_m).round();
        let delta = (cells(-0.006) as i32, cells(0.0035) as i32);
        group.bench_function("deterministic update", |b| {
            b.iter_batched(|| first.clone(), |mut h| h.observe(&map, delta, housing), BatchSize::LargeInput)
        });
        // The belief on the grid the search uses (0.1 mm cells at most, 4 M of them), and on
        // the map's own cells for comparison.
        let grid = SearchParams::default().belief_grid(map.resolution_m);
        let belief = Belief::uniform(&first.list[0].cells, (0, 0), grid).expect("non-empty");
        let exact = Belief::uniform(&first.list[0].cells, (0, 0), BeliefGrid::EXACT).expect("non-empty");
        let housing_id = map.classify_height(housing).expect("housing face");
        for (name, b0) in [("probabilistic update N_d=20", &belief), ("probabilistic update N_d=20, map cells", &exact)]
        {
            if side == 400 && name.ends_with("map cells") {
                continue; // the same grid at 400²
            }
            group.bench_function(name, |b| {
                b.iter_batched(
                    || b0.clone(),
                    |mut p| p.move_and_observe(&map, (delta.0 as f64, delta.1 as f64), 0.2, 20, housing_id),
                    BatchSize::LargeInput,
                )
            });
        }
        let params = InformedParams::default();
        group.bench_function("informed decision", |b| {
            let mut rng = Rng::new(1);
            b.iter(|| informed::choose(&map, &first, &mut rng, &params))
        });
        group.bench_function("probabilistic decision", |b| b.iter(|| belief.estimate()));
        group.finish();
        eprintln!("{side}x{side}: peak RSS so far {:.0} MB", peak_rss_mb());
    }
}

criterion_group!(scale, benches);
criterion_main!(scale);
