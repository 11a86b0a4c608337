//! Yaw through the search: a turned object found when its yaw is searched, a round map
//! that needs no yaw, and `yaw_tolerance`'s touches after the hole
//! ([`crate::registration::yaw`]).

use super::*;

/// The object turned `yaw_deg` about the map normal against the orientation the search is
/// given; the search told `told_deg` of yaw uncertainty.
fn yawed_world(map: &Arc<Map>, strategy: StrategyKind, yaw_deg: f64, told_deg: f64, seed: u64) -> World {
    let r0 = map.base_from_map.unwrap_or_else(Rotation3::identity);
    let base_height = 0.0;
    let guess = Point3::new(0.5, -0.1, 0.0) + r0 * Vector3::new(0.0, 0.0, 0.03);
    let truth = r0 * Rotation3::from_axis_angle(&Vector3::z_axis(), yaw_deg.to_radians());
    let model =
        TouchModel::draw(map.clone(), truth, guess, base_height, Noise::NONE, crate::rng::Rng::stream(78, seed));
    let true_p0 = map.cell_of(model.map_point(&guess).xy());
    let setup = Setup {
        base_from_map: r0,
        initial_guess: guess,
        base_height_m: Some(base_height),
        prior_sigma_m: 0.0,
        yaw_uncertainty_rad: told_deg.to_radians(),
    };
    let params = SearchParams { strategy, ..SearchParams::default() };
    World { search: Search::new(map.clone(), params, setup, seed).unwrap(), model, true_p0, base_height }
}

/// A task board turned 8° off its given orientation: told ±10°, `informed` and `robust`
/// end in the hole, and the true yaw lies within the yaws still left (give or take a step);
/// told nothing, `informed` rules the true placement out in some of 40 searches.
#[test]
fn a_turned_object_is_found_when_the_yaw_is_searched() {
    let map = bundled("taskboard_connector");
    let step = yaw::yaw_step(&map);
    let mut broken = 0;
    for seed in 0..10 {
        for strategy in [StrategyKind::Informed, StrategyKind::Robust] {
            let mut w = yawed_world(&map, strategy, 8.0, 10.0, seed);
            let f = run(&mut w, |_, _| {});
            assert_eq!(f.outcome, Outcome::Succeeded, "{strategy} seed {seed}: {}", f.message);
            assert_eq!(w.model.last_region(), Some(map.goal), "{strategy} seed {seed}");
            let (yaw, lo, hi) = w.search.yaw_estimate().expect("hypotheses left");
            let truth = 8f64.to_radians();
            assert!(lo - step <= truth && truth <= hi + step, "{strategy} seed {seed}: yaws {lo}..{hi} left, true 8°");
            assert!((lo..=hi).contains(&yaw), "{strategy} seed {seed}: estimate {yaw} outside {lo}..{hi}");
        }
    }
    for seed in 0..40 {
        let mut w = yawed_world(&map, StrategyKind::Informed, 8.0, 0.0, seed);
        let f = run(&mut w, |_, _| {});
        if f.outcome != Outcome::Succeeded || w.model.last_region() != Some(map.goal) {
            broken += 1;
        }
    }
    assert!(broken > 0, "an 8° yaw broke no search that ignores it: the test shows nothing");
}

/// A round map turned up to ±20°: told the range it searches no yaw (a turn about the goal
/// maps it onto itself), only lets a touch fit a face a cell away, since the turned touches
/// fall between its cells. Every search ends in the hole, and telling the range costs at
/// most 0.2 touches on average against the same searches told nothing (the mark).
#[test]
fn a_turned_round_map_is_found_without_searching_its_yaw() {
    let map = bundled("audio_socket");
    let noise = Noise { yaw_range_rad: 20f64.to_radians(), ..Noise::NONE };
    let (mut told, mut untold) = (0u32, 0u32);
    let seeds = 100;
    for seed in 0..seeds {
        let mut w = world(&map, StrategyKind::Informed, true, noise, seed);
        let setup = Setup { yaw_uncertainty_rad: 20f64.to_radians(), ..w.search.setup().clone() };
        w.search = Search::new(map.clone(), SearchParams::default(), setup, seed).unwrap();
        let f = run(&mut w, |s, _| assert_eq!(s.progress().yaw_hypotheses, 0, "no yaw is searched"));
        assert_eq!(f.outcome, Outcome::Succeeded, "seed {seed}: {}", f.message);
        assert_eq!(w.model.last_region(), Some(map.goal), "seed {seed}");
        assert_eq!((f.yaw_rad, f.yaw_spread_rad), (0.0, 0.0));
        told += f.touches;
        let mut w = world(&map, StrategyKind::Informed, true, noise, seed);
        untold += run(&mut w, |_, _| {}).touches;
    }
    let cost = f64::from(told) / seeds as f64 - f64::from(untold) / seeds as f64;
    assert!(cost <= 0.2, "telling a round map ±20° costs {cost:.2} touches a search");
}

/// With `yaw_tolerance` the search touches on after the hole until the yaw is known to it:
/// the task board turned 3°, told ±5°, ends SUCCEEDED with the touch that found the hole
/// truly in it, and the true yaw within `map_yaw ± spread`, the spread within the tolerance.
#[test]
fn yaw_tolerance_touches_on_until_the_yaw_is_known() {
    let map = bundled("taskboard_connector");
    let tol = 1f64.to_radians();
    for seed in 0..6 {
        let mut w = yawed_world(&map, StrategyKind::Informed, 3.0, 5.0, seed);
        let params = SearchParams { yaw_tolerance_rad: tol, ..SearchParams::default() };
        w.search = Search::new(map.clone(), params, w.search.setup().clone(), seed).unwrap();
        let f = run(&mut w, |_, _| {});
        assert_eq!(f.outcome, Outcome::Succeeded, "seed {seed}: {}", f.message);
        let found = f.hole_position.and_then(|p| w.model.region_of_contact(&p));
        assert_eq!(found, Some(map.goal), "seed {seed}: the reported hole is not in the hole");
        let err = (f.yaw_rad - 3f64.to_radians()).abs();
        assert!(err <= f.yaw_spread_rad && f.yaw_spread_rad <= tol, "seed {seed}: {f:?}");
        assert!(f.message.contains("found its yaw"), "{}", f.message);
    }
}

/// Below the grid's cell of play: `yaw_tolerance` one grid step (0.2° on a 400² board). The
/// grid's hypotheses alone stop near ±0.5°; the particles ([`super::super::yaw_fine`]) take
/// over and every search ends SUCCEEDED in the hole with the true yaw within the step of
/// `map_yaw` and within its spread.
#[test]
fn yaw_tolerance_of_one_step_finds_the_yaw_within_the_step() {
    for (name, yaw_deg) in [("taskboard_connector", 3.37), ("taskboard_probe", -4.21), ("taskboard_connector", -0.93)] {
        let map = bundled(name);
        let step = yaw::yaw_step(&map);
        for seed in 0..3 {
            let mut w = yawed_world(&map, StrategyKind::Informed, yaw_deg, 5.0, seed);
            let params = SearchParams { yaw_tolerance_rad: step, max_touches: 60, ..SearchParams::default() };
            w.search = Search::new(map.clone(), params, w.search.setup().clone(), seed).unwrap();
            let f = run(&mut w, |_, _| {});
            assert_eq!(f.outcome, Outcome::Succeeded, "{name} seed {seed}: {}", f.message);
            let found = f.hole_position.and_then(|p| w.model.region_of_contact(&p));
            assert_eq!(found, Some(map.goal), "{name} seed {seed}: the reported hole is not in the hole");
            let err = (f.yaw_rad - yaw_deg.to_radians()).abs();
            assert!(f.message.contains("found its yaw"), "{name} seed {seed}: {}", f.message);
            assert!(err <= f.yaw_spread_rad && f.yaw_spread_rad <= step, "{name} seed {seed}: {f:?}");
        }
    }
}
