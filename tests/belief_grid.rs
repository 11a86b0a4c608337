//! The probabilistic belief's grid (issue 16): on the bundled maps (0.1 mm cells) the
//! search's default grid is the map's own cells, and every trial whose belief stays within
//! the budget gives the same outcome and touches as the unbounded definition; the trials
//! whose belief grows wider are counted, and still succeed as often. On a map drawn 4× finer
//! the belief is kept at 0.1 mm and within its budget, and the search still finds the hole.

use std::path::Path;
use std::sync::Arc;
use touch_locator::bench::{run_trial_setup, scenarios, Scenario};
use touch_locator::map::Map;
use touch_locator::registration::{Outcome, Request, SearchParams, StrategyKind};

const TRIALS: u64 = 30;

fn exact(params: &SearchParams) -> SearchParams {
    SearchParams { belief_resolution_m: 0.0, belief_max_cells: usize::MAX, ..params.clone() }
}

/// One bench trial: its outcome, touches, and the most cells its belief held.
fn trial(map: &Arc<Map>, scenario: &Scenario, params: &SearchParams, k: u64) -> (Outcome, u32, usize) {
    let (mut search, mut model) = run_trial_setup(map, scenario, params, 1, k);
    let mut most = 0usize;
    loop {
        let obs = match search.poll() {
            Request::Touch { target, .. } => model.touch(&target),
            Request::Slide { to } => model.slide(&to),
            Request::Finished(f) => return (f.outcome, f.touches, most),
        };
        search.observe(obs).unwrap();
        if let Some(b) = search.belief() {
            let (_, _, w, h, _) = b.grid();
            most = most.max(w * h);
        }
    }
}

#[test]
fn on_the_bundled_maps_the_default_grid_is_the_definition_within_its_budget() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    let names = ["known", "unknown", "noisy", "prior_2mm"];
    let scenarios: Vec<_> = scenarios().into_iter().filter(|s| names.contains(&s.name)).collect();
    assert_eq!(scenarios.len(), names.len());
    let params = SearchParams { strategy: StrategyKind::Probabilistic, ..SearchParams::default() };
    let (mut within, mut wider, mut wider_succeeded) = (0, 0, 0);
    for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
        let map = Arc::new(Map::load(root.join(format!("{name}.yaml"))).unwrap());
        let grid = params.belief_grid(map.resolution_m);
        assert_eq!(grid.min_scale, 1, "{name}: 0.1 mm maps keep their cells");
        for scenario in &scenarios {
            for k in 0..TRIALS {
                let (outcome, touches, most) = trial(&map, scenario, &exact(&params), k);
                let bounded = trial(&map, scenario, &params, k);
                if most <= params.belief_max_cells {
                    within += 1;
                    assert_eq!((bounded.0, bounded.1), (outcome, touches), "{name}, {}, trial {k}", scenario.name);
                } else {
                    wider += 1;
                    wider_succeeded += usize::from(bounded.0 == Outcome::Succeeded);
                    assert!(
                        bounded.2 <= params.belief_max_cells,
                        "{name}, {}, trial {k}: {} cells",
                        scenario.name,
                        bounded.2
                    );
                }
            }
        }
    }
    eprintln!("{within} trials within the budget (the same), {wider} wider ({wider_succeeded} succeeded)");
    assert!(within >= 100, "most trials fit the budget: {within} of {}", within + wider);
    assert_eq!(wider_succeeded, wider, "the trials whose belief was coarsened still succeed");
}

#[test]
fn a_fine_map_keeps_its_belief_coarse_and_bounded_and_finds_the_hole() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    let text = std::fs::read_to_string(root.join("audio_socket.yaml")).unwrap();
    let line = text.lines().find(|l| l.starts_with("resolution:")).unwrap();
    let map = Arc::new(Map::from_yaml(&text.replace(line, "resolution: 0.000025"), &root).unwrap());
    assert_eq!(map.width, 1600);
    let params = SearchParams { strategy: StrategyKind::Probabilistic, ..SearchParams::default() };
    assert_eq!(params.belief_grid(map.resolution_m).min_scale, 4, "0.1 mm = 4 cells of 25 µm");
    let known = scenarios().into_iter().find(|s| s.name == "known").unwrap();
    for trial in 0..4 {
        let (mut search, mut model) = run_trial_setup(&map, &known, &params, 1, trial);
        let (mut scales, mut most) = (Vec::new(), 0usize);
        let outcome = loop {
            let obs = match search.poll() {
                Request::Touch { target, .. } => model.touch(&target),
                Request::Slide { to } => model.slide(&to),
                Request::Finished(f) => break f.outcome,
            };
            search.observe(obs).unwrap();
            if let Some(b) = search.belief() {
                let (_, scale, w, h, p) = b.grid();
                assert_eq!(p.len(), w * h);
                scales.push(scale);
                most = most.max(w * h);
            }
        };
        assert_eq!(outcome, Outcome::Succeeded, "trial {trial}");
        assert_eq!(model.last_region(), Some(map.goal), "trial {trial}: the probe is in the hole");
        assert!(scales.iter().all(|&s| s >= 4), "trial {trial}: scales {scales:?}");
        assert!(most <= params.belief_max_cells, "trial {trial}: {most} cells");
    }
}

#[test]
fn belief_grid_parameters_are_checked() {
    let bad = [
        SearchParams { belief_resolution_m: f64::NAN, ..SearchParams::default() },
        SearchParams { belief_resolution_m: -1e-4, ..SearchParams::default() },
        SearchParams { belief_max_cells: 10, ..SearchParams::default() },
    ];
    for p in bad {
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, "belief", "{e:?}");
    }
    assert!(SearchParams::default().validate().is_ok());
}
