//! Criterion benchmarks of the registration core on the 400×400 audio_socket map: one
//! deterministic elimination step, one probabilistic update (N_d = 20), one `informed`
//! decision, one `robust` decision. Each starts from the largest candidate set (a first
//! touch on the table); `robust`'s from every scale hypothesis at once over that set, the
//! largest any of its decisions on that map can face (after the take-over every set is a
//! part of it); and one on taskboard_connector (more faces), its scales split by a touch
//! into cells with and without a miss to spare.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use std::path::Path;
use touch_locator::map::Map;
use touch_locator::registration::{informed, robust, yaw, Belief, BeliefGrid, Hypotheses, InformedParams};
use touch_locator::rng::Rng;

fn bundled(name: &str) -> Map {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("maps/{name}.yaml"));
    Map::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn benches(c: &mut Criterion) {
    let map = bundled("audio_socket");
    // First touch on the table (z = 0 with the base plane at 0): S_s = every table cell.
    let first = Hypotheses::after_first_touch(&map, 0.0, Some(0.0)).expect("table touch");
    let housing = map.regions.iter().find(|r| r.name == "housing").expect("housing").height_m;

    c.bench_function("deterministic update (400x400, S_s = table)", |b| {
        b.iter_batched(|| first.clone(), |mut h| h.observe(&map, (-60, 35), housing), BatchSize::SmallInput)
    });

    let belief = Belief::uniform(&first.list[0].cells, (0, 0), BeliefGrid::EXACT).expect("non-empty");
    let housing_id = map.classify_height(housing).expect("housing face");
    c.bench_function("probabilistic update N_d=20 (400x400, S_s = table)", |b| {
        b.iter_batched(
            || belief.clone(),
            |mut p| p.move_and_observe(&map, (-60.0, 35.0), 0.2, 20, housing_id),
            BatchSize::SmallInput,
        )
    });

    let params = InformedParams::default();
    let mut unknown = Hypotheses::after_first_touch(&map, 0.0, None).expect("hypotheses");
    c.bench_function("informed decision (400x400, S_s = table)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&map, &first, &mut rng, &params))
    });
    let every_scale = robust::spread(&first, 0.2, 20, 0);
    c.bench_function("robust decision, 21 scales (400x400, S_s = table)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&map, &every_scale, &mut rng, &params))
    });
    // The task board: more faces (a count per face per candidate), and after the take-over
    // each scale's cells split between those with a miss to spare and those without.
    let board = bundled("taskboard_connector");
    let base = board.regions[board.base].height_m;
    let on_base = Hypotheses::after_first_touch(&board, base, Some(0.0)).expect("base touch");
    let mut board_scales = robust::spread(&on_base, 0.2, 20, robust::MISMATCHES);
    let top = (0..board.regions.len()).max_by_key(|&r| if r == board.base { 0 } else { board.regions[r].area_cells() });
    let top = board.regions[top.expect("a face")].height_m;
    board_scales.observe(&board, (40, -30), top);
    c.bench_function("robust decision, 21 scales x 2 miss levels (taskboard_connector, S_s = base)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&board, &board_scales, &mut rng, &params))
    });
    // Yaw: the symmetry test (once per map), and a decision over ±5° of yaws on the task
    // board's base (101 yaws), its largest set.
    c.bench_function("yaw symmetry (400x400 audio_socket: round)", |b| b.iter(|| yaw::find_symmetry(&map)));
    c.bench_function("yaw symmetry (400x400 taskboard_connector: none)", |b| b.iter(|| yaw::find_symmetry(&board)));
    let yaws = yaw::yaws(&board, 5f64.to_radians());
    let every_yaw = yaw::spread(&on_base, &yaws);
    c.bench_function("informed decision over +-5 deg of yaw (taskboard_connector, S_s = base)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&board, &every_yaw, &mut rng, &params))
    });
    // A round map told ±20°: no yaw to search (one yaw), the hypotheses a cell wide
    // (`Map::near_regions`), so its largest decision is the table's, a cell wider.
    assert_eq!(yaw::yaws(&map, 20f64.to_radians()), vec![0.0]);
    let mut near_table = first.clone();
    for h in &mut near_table.list {
        h.near = true;
        h.cells = map.near_regions()[h.region0].clone().with_fill(false).indexed();
    }
    c.bench_function("informed decision over +-20 deg of yaw (400x400 audio_socket: round, S_s = table)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&map, &near_table, &mut rng, &params))
    });
    c.bench_function("near regions, once per map (400x400 taskboard_connector, 7 faces)", |b| {
        b.iter_batched(|| bundled("taskboard_connector"), |m| m.near_regions().len(), BatchSize::LargeInput)
    });
    unknown.list.retain(|h| h.cells.count() > 0);
    c.bench_function("informed decision, unknown base height (3 hypotheses)", |b| {
        let mut rng = Rng::new(1);
        b.iter(|| informed::choose(&map, &unknown, &mut rng, &params))
    });
}

criterion_group! {
    name = registration;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = benches
}
criterion_main!(registration);
