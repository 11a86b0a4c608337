//! Strategy behaviour against the seeded touch model: the paper's invariants step by step,
//! success on every bundled map, base-height estimation, and the sans-IO contract.

use super::*;
use crate::bench::{Noise, TouchModel};
use crate::map::Map;
use nalgebra::{Point3, Rotation3, Vector3};
use std::path::Path;

pub(super) fn bundled(name: &str) -> Arc<Map> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps").join(format!("{name}.yaml"));
    Arc::new(Map::load(&path).unwrap())
}

pub(super) const MAPS: [&str; 3] = ["audio_socket", "taskboard_probe", "taskboard_connector"];

struct World {
    search: Search,
    model: TouchModel,
    true_p0: Cell,
    base_height: f64,
}

fn world(map: &Arc<Map>, strategy: StrategyKind, known: bool, noise: Noise, seed: u64) -> World {
    world_with(map, SearchParams { strategy, ..SearchParams::default() }, known, noise, seed)
}

fn world_with(map: &Arc<Map>, params: SearchParams, known: bool, noise: Noise, seed: u64) -> World {
    let r0 = map.base_from_map.unwrap_or_else(Rotation3::identity);
    let base_height = 0.013 * ((seed % 7) as f64 - 3.0) / 3.0;
    let guess = Point3::new(0.5, -0.1, 0.0) + r0 * Vector3::new(0.0, 0.0, base_height + 0.03);
    let model = TouchModel::draw(map.clone(), r0, guess, base_height, noise, crate::rng::Rng::stream(77, seed));
    let true_p0 = map.cell_of(model.map_point(&guess).xy());
    let setup = Setup {
        base_from_map: r0,
        initial_guess: guess,
        base_height_m: known.then_some(base_height),
        prior_sigma_m: 0.0,
        yaw_uncertainty_rad: 0.0,
    };
    World { search: Search::new(map.clone(), params, setup, seed).unwrap(), model, true_p0, base_height }
}

/// Runs to the end; `each` sees the search after every observation.
fn run(w: &mut World, mut each: impl FnMut(&Search, &TouchModel)) -> Finish {
    loop {
        let obs = match w.search.poll() {
            Request::Touch { target, .. } => w.model.touch(&target),
            Request::Slide { to } => w.model.slide(&to),
            Request::Finished(f) => return f,
        };
        w.search.observe(obs).unwrap();
        each(&w.search, &w.model);
    }
}

fn candidate_union(s: &Search) -> Option<CellSet> {
    s.candidates().map(|h| h.union(s.map()))
}

#[test]
fn paper_invariants_hold_step_by_step() {
    // Appendix, Theorem 1: S_s(k+1) ⊊ S_s(k), and the true first-touch point stays in S_s.
    for name in MAPS {
        let map = bundled(name);
        for seed in 0..25 {
            let mut w = world(&map, StrategyKind::Paper, true, Noise::NONE, seed);
            let p0 = w.true_p0;
            let mut prev: Option<CellSet> = None;
            let f = run(&mut w, |s, _| {
                let Some(cur) = candidate_union(s) else { return };
                if s.progress().last_region != Some(s.map().goal) {
                    assert!(cur.contains(p0), "{name} seed {seed}: the true point was eliminated");
                    if let Some(p) = &prev {
                        assert!(
                            cur.is_subset_of(p) && cur.count() < p.count(),
                            "{name} seed {seed}: S_s did not shrink strictly"
                        );
                    }
                }
                prev = Some(cur);
            });
            assert_eq!(f.outcome, Outcome::Succeeded, "{name} seed {seed}: {}", f.message);
            assert_eq!(w.model.last_region(), Some(map.goal), "{name} seed {seed}: reported success off the goal");
        }
    }
}

/// On exact touches, step by step for `seeds` searches on every map: the true first-touch
/// point is never ruled out, the candidates never grow, and the search ends in the hole; the
/// hole it reports lies in the goal region.
pub(super) fn keeps_the_true_point_and_never_grows(strategy: StrategyKind, seeds: u64) {
    for name in MAPS {
        let map = bundled(name);
        for seed in 0..seeds {
            let mut w = world(&map, strategy, true, Noise::NONE, seed);
            let p0 = w.true_p0;
            let mut prev: Option<CellSet> = None;
            let f = run(&mut w, |s, _| {
                let Some(cur) = candidate_union(s) else { return };
                assert!(cur.contains(p0), "{strategy} {name} seed {seed}: the true point was ruled out");
                if let Some(p) = &prev {
                    assert!(cur.is_subset_of(p), "{strategy} {name} seed {seed}: the candidates grew");
                }
                prev = Some(cur);
            });
            assert_eq!(f.outcome, Outcome::Succeeded, "{strategy} {name} seed {seed}: {}", f.message);
            assert_eq!(w.model.last_region(), Some(map.goal), "{strategy} {name} seed {seed}");
            let hole = f.hole_position.expect("a hole");
            assert_eq!(map.region_at(map.cell_of(w.model.map_point(&hole).xy())), map.goal);
        }
    }
}

#[test]
fn informed_keeps_the_true_point_and_never_grows_the_set() {
    keeps_the_true_point_and_never_grows(StrategyKind::Informed, 25);
}

#[test]
fn every_touching_strategy_finds_the_hole_on_every_map_without_noise() {
    for name in MAPS {
        let map = bundled(name);
        for strategy in [StrategyKind::Paper, StrategyKind::Informed, StrategyKind::Probabilistic, StrategyKind::Robust]
        {
            for seed in 100..115 {
                let mut w = world(&map, strategy, true, Noise::NONE, seed);
                let f = run(&mut w, |_, _| {});
                assert_eq!(f.outcome, Outcome::Succeeded, "{name} {strategy} seed {seed}: {}", f.message);
                assert_eq!(w.model.last_region(), Some(map.goal), "{name} {strategy} seed {seed}");
            }
        }
    }
}

#[test]
fn unknown_base_height_is_estimated_and_the_hole_found() {
    for name in ["audio_socket", "taskboard_probe"] {
        let map = bundled(name);
        for strategy in [StrategyKind::Paper, StrategyKind::Informed, StrategyKind::Probabilistic, StrategyKind::Robust]
        {
            for seed in 0..12 {
                let mut w = world(&map, strategy, false, Noise::NONE, seed);
                let mut phases = Vec::new();
                let f = run(&mut w, |s, _| phases.push(s.progress().phase));
                assert_eq!(f.outcome, Outcome::Succeeded, "{name} {strategy} seed {seed}: {}", f.message);
                assert_eq!(w.model.last_region(), Some(map.goal));
                let z0 = f.base_height_m.unwrap();
                assert!(
                    (z0 - w.base_height).abs() < 1e-9,
                    "{name} {strategy} seed {seed}: z0 {z0} vs {}",
                    w.base_height
                );
            }
        }
    }
}

#[test]
fn probabilistic_with_no_spread_is_the_deterministic_algorithm() {
    let map = bundled("audio_socket");
    for seed in 0..10 {
        let mut det = world(&map, StrategyKind::Paper, true, Noise::NONE, seed);
        let mut prob = world(&map, StrategyKind::Probabilistic, true, Noise::NONE, seed);
        prob.search.params.sigma_d = 0.0;
        prob.search.params.n_d = 1;
        let (mut a, mut b) = (Vec::new(), Vec::new());
        loop {
            let (ra, rb) = (det.search.poll(), prob.search.poll());
            match (&ra, &rb) {
                (Request::Touch { target: ta, .. }, Request::Touch { target: tb, .. }) => {
                    a.push(*ta);
                    b.push(*tb);
                    let (oa, ob) = (det.model.touch(ta), prob.model.touch(tb));
                    det.search.observe(oa).unwrap();
                    prob.search.observe(ob).unwrap();
                }
                (Request::Finished(fa), Request::Finished(fb)) => {
                    assert_eq!(fa.touches, fb.touches);
                    break;
                }
                _ => panic!("seed {seed}: diverged: {ra:?} vs {rb:?}"),
            }
        }
        assert_eq!(a, b, "seed {seed}");
    }
}

#[test]
fn probabilistic_survives_the_displacement_error_that_breaks_deterministic() {
    let map = bundled("audio_socket");
    let noise = Noise { displacement_scale: 1.2, ..Noise::NONE };
    let trials = 30;
    let mut ok = [0; 2];
    for seed in 0..trials {
        for (i, st) in [StrategyKind::Paper, StrategyKind::Probabilistic].into_iter().enumerate() {
            let mut w = world(&map, st, true, noise, seed);
            let f = run(&mut w, |_, _| {});
            if f.outcome == Outcome::Succeeded && w.model.last_region() == Some(map.goal) {
                ok[i] += 1;
            }
        }
    }
    assert!(ok[1] >= trials - 1, "probabilistic succeeded {} of {trials}", ok[1]);
    assert!(ok[1] > ok[0], "deterministic {} vs probabilistic {}", ok[0], ok[1]);
}

#[test]
fn combined_succeeds_where_a_coarse_spiral_misses() {
    let map = bundled("taskboard_connector");
    let (mut spiral_ok, mut combined_ok) = (0, 0);
    let (mut spiral_path, mut combined_path) = (0.0, 0.0);
    for seed in 0..20 {
        for st in [StrategyKind::Spiral, StrategyKind::Combined] {
            let mut params = SearchParams { strategy: st, ..SearchParams::default() };
            params.spiral.delta_r_m *= 2.0;
            let mut w = world_with(&map, params, true, Noise::NONE, seed);
            let f = run(&mut w, |_, _| {});
            let ok = f.outcome == Outcome::Succeeded && w.model.last_region() == Some(map.goal);
            let path = w.model.travel_m + w.model.slide_m;
            if st == StrategyKind::Spiral {
                spiral_ok += ok as u32;
                spiral_path += path;
            } else {
                combined_ok += ok as u32;
                combined_path += path;
            }
        }
    }
    assert_eq!(combined_ok, 20);
    assert!(spiral_ok < 20, "a 2x coarse spiral should miss the 4 mm goal sometimes");
    assert!(combined_path < spiral_path);
}

/// `combined` keeps the paper's probabilistic update (Eqs. 9–10) along the path beside its
/// exact hypotheses from the first touch (shown as S_s once it decides). On exact data the exact ones decide to the end;
/// with the arm moving 1.2× or 0.85× what it is told (and reading where it believes it is)
/// they are eliminated in some searches, and the belief goes on alone: every search with the
/// base height given still ends in the goal, none gives up to the plain spiral.
#[test]
fn combined_goes_on_with_its_belief_under_a_displacement_error() {
    let map = bundled("taskboard_connector");
    let trials = 20;
    let scaled = |s| Noise { displacement_scale: s, ..Noise::NONE };
    let cases = [(Noise::NONE, false), (scaled(1.2), true), (scaled(0.85), true)];
    // The base height given, and not (the exact hypotheses tell it, and the belief goes on
    // with the one they kept).
    for ((noise, off), known) in cases.into_iter().flat_map(|c| [(c, true), (c, false)]) {
        let (mut alone, mut misses) = (0, 0);
        for seed in 0..trials {
            let params = SearchParams { strategy: StrategyKind::Combined, ..SearchParams::default() };
            let mut w = world_with(&map, params, known, noise, seed);
            let mut alone_at = None;
            let f = run(&mut w, |s, _| alone_at = alone_at.or(s.belief().map(|_| s.touches())));
            // With the base height unknown as well, a search may settle on a wrong one (2 of
            // 20 here): it then ends NOT_FOUND or gives up, never a success off the goal.
            if !known && off && (f.outcome != Outcome::Succeeded || f.message.contains("gave up")) {
                assert!(f.outcome != Outcome::Inconsistent, "seed {seed}: {}", f.message);
                misses += 1;
                continue;
            }
            assert_eq!(f.outcome, Outcome::Succeeded, "seed {seed}: {}", f.message);
            assert_eq!(w.model.last_region(), Some(map.goal), "seed {seed}: not in the goal");
            assert!(!f.message.contains("gave up"), "seed {seed}: {}", f.message);
            let said = f.message.contains("the probabilistic one (Eqs. 9-10) went on");
            assert_eq!(
                said,
                alone_at.is_some(),
                "seed {seed}: the belief decided from touch {alone_at:?}: {}",
                f.message
            );
            alone += usize::from(said);
        }
        println!("{noise:?} known {known}: the belief went on alone in {alone} of {trials}, {misses} missed");
        assert!(misses <= 2, "{noise:?}: {misses} of {trials} searches missed with the base height unknown");
        if off {
            assert!(alone > 0, "the displacement error never eliminated the exact hypotheses: the test shows nothing");
        } else {
            assert_eq!(alone, 0, "exact data eliminated the exact hypotheses");
        }
    }
}

/// S_s of a belief: a uniform belief needs 95 % of its cells to hold 95 % of its mass.
#[test]
fn a_beliefs_credible_area() {
    let map = bundled("taskboard_connector");
    let cells = &map.regions[map.goal].cells;
    let grid = SearchParams::default().belief_grid(map.resolution_m);
    let b = Belief::uniform(cells, (0, 0), grid).unwrap();
    let n = cells.count() as f64;
    let area = b.credible_cells(0.95) as f64;
    assert!((area - 0.95 * n).abs() <= 1.0, "{area} of {n}");
    assert_eq!(b.credible_cells(1.0), cells.count());
}

#[test]
fn random_baseline_never_touches_a_point_twice() {
    let map = bundled("audio_socket");
    let params = SearchParams { strategy: StrategyKind::Random, max_touches: 100_000, ..SearchParams::default() };
    let mut w = world_with(&map, params, true, Noise::NONE, 3);
    let mut seen = std::collections::HashSet::new();
    loop {
        match w.search.poll() {
            Request::Touch { target, .. } => {
                let key = ((target.x * 1e5).round() as i64, (target.y * 1e5).round() as i64);
                assert!(seen.insert(key), "touched {target:?} twice");
                let o = w.model.touch(&target);
                w.search.observe(o).unwrap();
            }
            Request::Finished(f) => {
                assert_eq!(f.outcome, Outcome::Succeeded);
                break;
            }
            r => panic!("unexpected {r:?}"),
        }
    }
}

#[test]
fn r0_is_honoured_touch_targets_lie_in_the_map_plane() {
    // taskboard_probe approaches along robot x: every target keeps the initial guess's x.
    let map = bundled("taskboard_probe");
    let mut w = world(&map, StrategyKind::Informed, true, Noise::NONE, 5);
    let x0 = w.search.setup().initial_guess.x;
    loop {
        match w.search.poll() {
            Request::Touch { target, .. } => {
                assert!((target.x - x0).abs() < 1e-12, "target {target:?} left the plane x = {x0}");
                let o = w.model.touch(&target);
                w.search.observe(o).unwrap();
            }
            Request::Finished(f) => {
                assert_eq!(f.outcome, Outcome::Succeeded);
                let est = f.hole_position.unwrap();
                assert!((est - w.model.true_goal()).norm() < 0.0025, "hole {est:?} vs {:?}", w.model.true_goal());
                break;
            }
            r => panic!("unexpected {r:?}"),
        }
    }
}

#[test]
fn misuse_and_bad_observations_are_typed() {
    let map = bundled("audio_socket");
    let mut w = world(&map, StrategyKind::Paper, true, Noise::NONE, 1);
    assert_eq!(w.search.observe(Observation::NoContact), Err(SearchError::NotWaiting));
    let Request::Touch { target, .. } = w.search.poll() else { panic!() };
    // The same request until it is answered.
    assert_eq!(w.search.poll(), Request::Touch { target, phase: Phase::Registration });
    assert!(matches!(
        w.search.observe(Observation::Contact(Point3::new(f64::NAN, 0.0, 0.0))),
        Err(SearchError::NonFinite(_))
    ));
    // Still waiting after a refused observation; no contact at all is INCONSISTENT.
    w.search.observe(Observation::NoContact).unwrap();
    let Request::Finished(f) = w.search.poll() else { panic!() };
    assert_eq!(f.outcome, Outcome::Inconsistent);
    assert!(f.message.contains("without contact"));

    // A first contact 3 mm above the given base height matches no face.
    let mut w = world(&map, StrategyKind::Paper, true, Noise::NONE, 1);
    let z0 = w.search.setup().base_height_m.unwrap();
    w.search.poll();
    w.search.observe(Observation::Contact(Point3::new(0.5, 0.0, z0 + 0.003))).unwrap();
    let Request::Finished(f) = w.search.poll() else { panic!() };
    assert_eq!(f.outcome, Outcome::Inconsistent);

    // Budget.
    let mut w = world(&map, StrategyKind::Random, true, Noise::NONE, 1);
    w.search.params.max_touches = 3;
    let f = run(&mut w, |_, _| {});
    assert!(f.outcome == Outcome::NotFound || f.touches <= 3);
    if f.outcome == Outcome::NotFound {
        assert_eq!(f.touches, 3);
    }
    // Out-of-range parameters are refused at construction.
    let bad = SearchParams { n_d: 0, ..SearchParams::default() };
    let setup = w.search.setup().clone();
    assert_eq!(Search::new(map.clone(), bad, setup.clone(), 0).err().map(|e| e.name), Some("n_d"));
    for robust_alpha in [-0.1, f64::NAN, f64::INFINITY] {
        let d = SearchParams::default();
        let bad = SearchParams { informed: InformedParams { robust_alpha, ..d.informed }, ..d };
        let e = Search::new(map.clone(), bad, setup.clone(), 0).err().expect("refused");
        assert_eq!(e.name, "informed");
        assert!(e.reason.contains(&format!("robust_alpha: {robust_alpha:?}")), "{}", e.reason);
    }
}

#[test]
fn same_seed_same_numbers() {
    use crate::bench::{plan_rows, run_row, BenchPlan};
    let plan = BenchPlan {
        trials: 4,
        seed: 9,
        maps: Some(vec!["audio_socket".into(), "taskboard_connector".into()]),
        strategies: None,
        scenarios: Some(vec!["known".into(), "noisy".into(), "sliding".into()]),
        params: SearchParams::default(),
    };
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    let figures = || {
        plan_rows(&plan)
            .into_iter()
            .map(|(sc, m, st)| {
                let map = Arc::new(Map::load(dir.join(format!("{m}.yaml"))).unwrap());
                let r = run_row(&map, &sc, st, &plan, || {});
                (r.scenario, r.map, r.strategy, r.success_rate, r.touches, r.path_mm)
            })
            .collect::<Vec<_>>()
    };
    let (a, b) = (figures(), figures());
    assert!(!a.is_empty());
    assert_eq!(a, b);
}

#[test]
fn centring_locates_the_goal_point_to_the_tolerance() {
    // With hole_tolerance the search goes on after finding the goal until S_s is within it:
    // the true placement stays in S_s, so the reported centre lies within the tolerance (and
    // half a cell, the true point's place inside its cell) of the true goal point.
    const TOL_M: f64 = 0.0006;
    for name in MAPS {
        let map = bundled(name);
        let goal_xy = map.cell_center(map.goal_cell);
        let mut extra = Vec::new();
        for strategy in [StrategyKind::Paper, StrategyKind::Informed] {
            for seed in 0..12 {
                let known = seed % 3 != 0;
                let params = SearchParams { strategy, hole_tolerance_m: TOL_M, ..SearchParams::default() };
                let mut w = world_with(&map, params, known, Noise::NONE, seed);
                let f = run(&mut w, |_, _| {});
                let what = format!("{name} {strategy} seed {seed}");
                assert_eq!(f.outcome, Outcome::Succeeded, "{what}: {}", f.message);
                assert!(f.message.contains("centred on it"), "{what}: {}", f.message);
                let centre = w.model.map_point(&f.hole_centre.unwrap()).xy();
                let error = (centre - goal_xy).norm();
                assert!(error <= TOL_M + map.resolution_m, "{what}: centre {:.3} mm off", error * 1e3);
                // The hole position is still the touch that read the goal.
                let hole = w.model.map_point(&f.hole_position.unwrap()).xy();
                assert_eq!(map.region_at(map.cell_of(hole)), map.goal, "{what}");
                let mut plain = world(&map, strategy, known, Noise::NONE, seed);
                let g = run(&mut plain, |_, _| {});
                assert_eq!(g.hole_centre, g.hole_position, "{what}: without centring the centre is the touch");
                extra.push(f.touches as f64 - g.touches as f64);
            }
        }
        let mean = extra.iter().sum::<f64>() / extra.len() as f64;
        eprintln!("{name}: centring to {:.1} mm costs {mean:.2} touches on average", TOL_M * 1e3);
        assert!(extra.iter().all(|&e| e >= 0.0), "{name}: centring never saves touches: {extra:?}");
    }
}

#[test]
fn the_believed_map_origin_puts_the_goal_cell_at_the_estimate() {
    for name in MAPS {
        let map = bundled(name);
        let x12 = Noise { displacement_scale: 1.2, ..Noise::NONE };
        for (strategy, noise) in [
            (StrategyKind::Informed, Noise::NONE),
            (StrategyKind::Probabilistic, Noise::NONE),
            (StrategyKind::Robust, Noise::NONE),
            (StrategyKind::Robust, x12),
        ] {
            let mut w = world(&map, strategy, true, noise, 3);
            let r0 = w.search.setup().base_from_map;
            run(&mut w, |s, _| {
                let (Some(o), Some(e)) = (s.map_origin(), s.estimate()) else { return };
                let c = s.map().cell_center(s.map().goal_cell);
                let at = o + r0 * Vector3::new(c.x, c.y, s.map().goal_region().height_m);
                assert!((at - e).norm() < 1e-9, "{name} {strategy}: {at} vs {e}");
            });
        }
    }
}

/// A world whose true placement is the goal give or take `truth_sigma_m`, the search told
/// `prior_sigma_m` (0: no prior).
fn prior_world(map: &Arc<Map>, strategy: StrategyKind, truth_sigma_m: f64, prior_sigma_m: f64, seed: u64) -> World {
    let r0 = map.base_from_map.unwrap_or_else(Rotation3::identity);
    let base_height = 0.01;
    let guess = Point3::new(0.5, -0.1, 0.0) + r0 * Vector3::new(0.0, 0.0, base_height + 0.03);
    let rng = crate::rng::Rng::stream(91, seed);
    let model = TouchModel::draw_near_goal(map.clone(), r0, guess, base_height, Noise::NONE, truth_sigma_m, rng);
    let true_p0 = map.cell_of(model.map_point(&guess).xy());
    let setup = Setup {
        base_from_map: r0,
        initial_guess: guess,
        base_height_m: Some(base_height),
        prior_sigma_m,
        yaw_uncertainty_rad: 0.0,
    };
    let params = SearchParams { strategy, ..SearchParams::default() };
    World { search: Search::new(map.clone(), params, setup, seed).unwrap(), model, true_p0, base_height }
}

#[test]
fn the_vision_prior_never_loses_the_hole_and_pays_on_a_wide_first_set() {
    for name in MAPS {
        let map = bundled(name);
        for strategy in [StrategyKind::Paper, StrategyKind::Informed, StrategyKind::Probabilistic] {
            let (mut with, mut without) = (0u32, 0u32);
            for seed in 0..20 {
                for (prior, total) in [(0.002, &mut with), (0.0, &mut without)] {
                    let mut w = prior_world(&map, strategy, 0.002, prior, seed);
                    let f = run(&mut w, |_, _| {});
                    assert_eq!(
                        f.outcome,
                        Outcome::Succeeded,
                        "{name} {strategy} prior {prior} seed {seed}: {}",
                        f.message
                    );
                    assert_eq!(w.model.last_region(), Some(map.goal));
                    *total += f.touches;
                }
            }
            eprintln!(
                "{name} {strategy}: {:.2} touches with the 2 mm prior, {:.2} without",
                with as f64 / 20.0,
                without as f64 / 20.0
            );
            if strategy == StrategyKind::Paper {
                assert_eq!(with, without, "{name}: paper is the published algorithm, which has no prior");
            } else if name == "audio_socket" {
                // Where the first touch leaves a wide S_s the prior pays; on the task board's
                // maps the searches are near their bound with or without it (the bench's
                // `prior_*` rows have the 100-trial figures).
                assert!(with < without, "{name} {strategy}: the prior did not save touches ({with} vs {without})");
            }
        }
    }
}

#[test]
fn a_placement_outside_the_prior_is_still_found() {
    // The search is told 1 mm, the object lies anywhere within about 10 mm: most placements are
    // outside the deterministic modes' trust region (4 σ), which the touches rule out, and the
    // rest of S_s takes over; the probabilistic belief keeps a floor of weight everywhere.
    for name in MAPS {
        let map = bundled(name);
        for strategy in [StrategyKind::Paper, StrategyKind::Informed, StrategyKind::Probabilistic] {
            let mut outside = 0;
            for seed in 0..12 {
                let mut w = prior_world(&map, strategy, 0.01, 0.001, seed);
                let goal = map.goal_cell;
                let far = (w.true_p0.0 - goal.0) as f64 * map.resolution_m;
                let far = far.hypot((w.true_p0.1 - goal.1) as f64 * map.resolution_m);
                outside += usize::from(far > PRIOR_TRUST_SIGMAS * 0.001);
                let f = run(&mut w, |_, _| {});
                assert_eq!(
                    f.outcome,
                    Outcome::Succeeded,
                    "{name} {strategy} seed {seed} ({:.1} mm out): {}",
                    far * 1e3,
                    f.message
                );
                assert_eq!(w.model.last_region(), Some(map.goal), "{name} {strategy} seed {seed}");
            }
            assert!(outside >= 6, "{name}: only {outside} of 12 placements outside the trust region");
        }
    }
}

mod robust_search;
mod walls;
mod yaw_search;

/// `informed` plays the map's book where it holds the candidate set: after the first touch
/// the second lands at the book's move from the first (exact touches), and without the book
/// the same search plays its own choice; a search that starts in the goal needs neither.
#[test]
fn informed_plays_the_maps_book() {
    let map = bundled("audio_socket");
    let book = map.book.clone().expect("the bundled book");
    let bare = Arc::new(Map { book: None, ..(*map).clone() });
    let (mut played, mut differ) = (0, 0);
    for seed in 0..20 {
        let second = |m: &Arc<Map>| {
            let mut w = world(m, StrategyKind::Informed, true, Noise::NONE, seed);
            let Request::Touch { target, .. } = w.search.poll() else { panic!("no first touch") };
            w.search.observe(w.model.touch(&target)).unwrap();
            let cands = w.search.candidates().map(|h| h.list[0].clone());
            match w.search.poll() {
                Request::Touch { target, .. } => {
                    let at = m.cell_of(w.model.map_point(&target).xy());
                    Some(((at.0 - w.true_p0.0, at.1 - w.true_p0.1), cands?))
                }
                _ => None,
            }
        };
        let Some((delta, h)) = second(&map) else { continue };
        let want = book.get(h.region0, &h.cells, map.goal_cell).expect("the book holds every first face's set");
        assert_eq!(delta, want, "seed {seed}");
        played += 1;
        differ += usize::from(second(&bare).map(|(d, _)| d) != Some(delta));
    }
    assert!(played >= 15, "{played} searches made a second touch");
    assert!(differ > 0, "the book never changed a move");
}
