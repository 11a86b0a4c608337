//! The Table 1 benchmark: seeded trials of every strategy on every bundled map.
//!
//! Each row is one (scenario, map, strategy); trial `k` of a map and scenario uses the same
//! true placement for every strategy. Touch counts, success and path lengths are
//! deterministic for a seed; only the decision times vary from run to run.

pub mod bound;
mod convex;
pub mod model;
mod overlap;
mod report;

pub use model::{Noise, TouchModel};
pub use report::{print_table, Row, RowStats};

use crate::map::Map;
use crate::registration::{Outcome, Request, Search, SearchParams, Setup, StrategyKind};
use crate::rng::Rng;
use nalgebra::{Point3, Rotation3};
use std::sync::Arc;
use std::time::Instant;

/// A family of rows: which maps, which strategies, under which conditions.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: &'static str,
    pub about: &'static str,
    pub maps: &'static [&'static str],
    pub strategies: &'static [StrategyKind],
    pub known_height: bool,
    pub noise: Noise,
    /// Multiplies the spiral's δr (2 = "set 2× too coarse").
    pub delta_r_factor: f64,
    /// The true placement: 0 = uniform over the map (the first touch anywhere); else the map
    /// point under the initial guess is the goal give or take a Gaussian of this σ (m).
    pub placement_sigma_m: f64,
    /// Tell the search that σ (the goal's `initial_guess_sigma`).
    pub use_prior: bool,
    /// The yaw half-range the search is told (rad, the goal's `yaw_uncertainty`).
    pub yaw_uncertainty_rad: f64,
}

/// A vision-prior scenario: the placement drawn around the goal with `sigma_m`, the prior
/// used by the search or not.
fn prior_scenario(name: &'static str, about: &'static str, sigma_m: f64, use_prior: bool) -> Scenario {
    Scenario {
        name,
        about,
        maps: &["audio_socket", "taskboard_probe", "taskboard_connector"],
        strategies: &[Paper, Probabilistic, Informed, Robust],
        known_height: true,
        noise: Noise::NONE,
        delta_r_factor: 1.0,
        placement_sigma_m: sigma_m,
        use_prior,
        yaw_uncertainty_rad: 0.0,
    }
}

/// A yaw scenario: the object turned by a yaw uniform within `±range_deg` of the given
/// orientation on every map, the search told that range (or told 0: `told` false).
fn yaw_scenario(name: &'static str, about: &'static str, range_deg: f64, told: bool) -> Scenario {
    turned_scenario(name, about, range_deg, if told { range_deg } else { 0.0 })
}

/// The object turned uniformly within ±`range_deg`, the search told ±`told_deg`.
fn turned_scenario(name: &'static str, about: &'static str, range_deg: f64, told_deg: f64) -> Scenario {
    Scenario {
        noise: Noise { yaw_range_rad: range_deg.to_radians(), ..Noise::NONE },
        strategies: &[Informed, Robust],
        yaw_uncertainty_rad: told_deg.to_radians(),
        ..noisy_scenario(name, about, Noise::NONE)
    }
}

/// A noise scenario: every map, known height, the first touch uniform over the map.
fn noisy_scenario(name: &'static str, about: &'static str, noise: Noise) -> Scenario {
    Scenario {
        name,
        about,
        maps: &["audio_socket", "taskboard_probe", "taskboard_connector"],
        strategies: &[Paper, Probabilistic, Informed, Robust],
        known_height: true,
        noise,
        delta_r_factor: 1.0,
        placement_sigma_m: 0.0,
        use_prior: false,
        yaw_uncertainty_rad: 0.0,
    }
}

use StrategyKind::*;

/// spiral vs combined on the connector board, known height.
fn sliding_scenario(name: &'static str, about: &'static str, noise: Noise, delta_r_factor: f64) -> Scenario {
    Scenario {
        name,
        about,
        maps: &["taskboard_connector"],
        strategies: &[Spiral, Combined],
        known_height: true,
        noise,
        delta_r_factor,
        placement_sigma_m: 0.0,
        use_prior: false,
        yaw_uncertainty_rad: 0.0,
    }
}

/// The scenarios of the paper's Table 1 (and ours beside them).
pub fn scenarios() -> Vec<Scenario> {
    let all_maps: &'static [&'static str] = &["audio_socket", "taskboard_probe", "taskboard_connector"];
    vec![
        Scenario {
            name: "known",
            about: "known base height, exact touches",
            maps: all_maps,
            strategies: &[Random, Paper, Probabilistic, Informed, Robust],
            known_height: true,
            noise: Noise::NONE,
            delta_r_factor: 1.0,
            placement_sigma_m: 0.0,
            use_prior: false,
            yaw_uncertainty_rad: 0.0,
        },
        Scenario {
            name: "unknown",
            about: "unknown base height (Alg. 2 first)",
            maps: &["audio_socket", "taskboard_probe"],
            strategies: &[Paper, Probabilistic, Informed, Robust],
            known_height: false,
            noise: Noise::NONE,
            delta_r_factor: 1.0,
            placement_sigma_m: 0.0,
            use_prior: false,
            yaw_uncertainty_rad: 0.0,
        },
        noisy_scenario(
            "noisy",
            "robot moves 1.2x the commanded displacement, registration assumes 1.0x",
            Noise { displacement_scale: 1.2, ..Noise::NONE },
        ),
        noisy_scenario(
            "noisy_085",
            "robot moves 0.85x the commanded displacement",
            Noise { displacement_scale: 0.85, ..Noise::NONE },
        ),
        noisy_scenario(
            "noisy_position",
            "every touch 0.3 mm off (1 sigma per axis)",
            Noise { position_sigma_m: 0.0003, ..Noise::NONE },
        ),
        noisy_scenario(
            "noisy_scale",
            "the object 1.05x its map in the plane",
            Noise { map_scale: 1.05, ..Noise::NONE },
        ),
        yaw_scenario("yaw_5", "object turned within +-5 deg, the search told +-5 deg", 5.0, true),
        yaw_scenario("yaw_5_unknown", "object turned within +-5 deg, the search told 0", 5.0, false),
        yaw_scenario("yaw_20", "object turned within +-20 deg, the search told +-20 deg", 20.0, true),
        turned_scenario("yaw_20_still", "object not turned, the search told +-20 deg (what telling costs)", 0.0, 20.0),
        sliding_scenario("sliding", "spiral vs combined, sliding in contact", Noise::NONE, 1.0),
        sliding_scenario("sliding_coarse", "spiral's δr set 2x too coarse", Noise::NONE, 2.0),
        sliding_scenario(
            "sliding_noisy",
            "sliding, the robot moves 1.2x the commanded displacement (and reads where it believes it is)",
            Noise { displacement_scale: 1.2, ..Noise::NONE },
            1.0,
        ),
        sliding_scenario(
            "sliding_085",
            "sliding, the robot moves 0.85x the commanded displacement",
            Noise { displacement_scale: 0.85, ..Noise::NONE },
            1.0,
        ),
        sliding_scenario(
            "sliding_scale",
            "sliding, the object 1.05x its map in the plane",
            Noise { map_scale: 1.05, ..Noise::NONE },
            1.0,
        ),
        prior_scenario("prior_2mm", "placement ~ N(guess, 2 mm), prior used", 0.002, true),
        prior_scenario("prior_2mm_unused", "placement ~ N(guess, 2 mm), prior not used", 0.002, false),
        prior_scenario("prior_5mm", "placement ~ N(guess, 5 mm), prior used", 0.005, true),
        prior_scenario("prior_5mm_unused", "placement ~ N(guess, 5 mm), prior not used", 0.005, false),
    ]
}

/// The paper's published figure for a row: (success %, mean, std, time s), if it has one.
pub fn paper_figure(scenario: &str, map: &str, strategy: StrategyKind) -> Option<(f64, Option<f64>, Option<f64>, f64)> {
    // The paper's searches started from a camera's estimate of the object: its published
    // figures stand beside the rows that use a vision prior too.
    let scenario = match scenario {
        "prior_2mm" | "prior_5mm" => "known",
        s => s,
    };
    Some(match (scenario, map, strategy) {
        ("known", "audio_socket", Random) => (100.0, Some(37.37), Some(36.55), 71.0),
        ("known", "audio_socket", Paper) => (100.0, Some(5.83), Some(2.04), 11.1),
        ("unknown", "audio_socket", Paper) => (100.0, Some(6.37), Some(2.53), 12.8),
        ("noisy", "audio_socket", Paper) => (85.0, Some(6.78), Some(3.0), 12.1),
        ("noisy", "audio_socket", Probabilistic) => (100.0, Some(6.76), Some(2.32), 12.8),
        ("known", "taskboard_probe", Paper) => (100.0, Some(4.07), Some(1.18), 8.7),
        ("sliding", "taskboard_connector", Combined) => (100.0, None, None, 7.8),
        _ => return None,
    })
}

/// Durations of the motions, to turn touches and paths into a search time.
#[derive(Debug, Clone, Copy)]
pub struct MotionModel {
    pub travel_speed_mps: f64,
    pub approach_speed_mps: f64,
    pub slide_speed_mps: f64,
    /// Lift above the surface before travelling (m).
    pub lift_m: f64,
}

impl Default for MotionModel {
    fn default() -> Self {
        MotionModel { travel_speed_mps: 0.05, approach_speed_mps: 0.01, slide_speed_mps: 0.01, lift_m: 0.005 }
    }
}

/// One trial's figures.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Trial {
    pub succeeded: bool,
    pub outcome: Outcome,
    pub touches: u32,
    pub path_m: f64,
    pub model_time_s: f64,
    /// Wall-clock spent deciding (poll + observe), per decision.
    #[serde(skip)]
    pub decision_s: Vec<f64>,
    /// Wall-clock of the probe choice alone (poll), per decision.
    #[serde(skip)]
    pub choice_s: Vec<f64>,
    /// The search's yaw estimate minus the object's true yaw at the end (rad), in the yaw
    /// scenarios.
    pub yaw_error_rad: Option<f64>,
}

/// The search and the touch model of trial `trial`, before its first touch.
pub fn run_trial_setup(
    map: &Arc<Map>,
    scenario: &Scenario,
    params: &SearchParams,
    seed: u64,
    trial: u64,
) -> (Search, TouchModel) {
    let base_from_map = map.base_from_map.unwrap_or_else(Rotation3::identity);
    let mut rng = Rng::stream(seed, trial);
    let base_height = rng.range(-0.02, 0.02);
    let guess = Point3::new(0.45, 0.05, 0.0) + base_from_map * nalgebra::Vector3::new(0.0, 0.0, base_height + 0.03);
    let model_rng = Rng::stream(seed ^ 0x5eed, trial);
    let model = match scenario.placement_sigma_m {
        s if s > 0.0 => {
            TouchModel::draw_near_goal(map.clone(), base_from_map, guess, base_height, scenario.noise, s, model_rng)
        }
        _ => TouchModel::draw(map.clone(), base_from_map, guess, base_height, scenario.noise, model_rng),
    };
    let setup = Setup {
        base_from_map,
        initial_guess: guess,
        base_height_m: scenario.known_height.then_some(base_height),
        prior_sigma_m: if scenario.use_prior { scenario.placement_sigma_m } else { 0.0 },
        yaw_uncertainty_rad: scenario.yaw_uncertainty_rad,
    };
    let mut params = params.clone();
    params.spiral.delta_r_m *= scenario.delta_r_factor;
    let search = match Search::new(map.clone(), params, setup, rng.next_u64()) {
        Ok(s) => s,
        Err(e) => panic!("bench parameters invalid: {e}"),
    };
    (search, model)
}

/// Runs one trial.
pub fn run_trial(
    map: &Arc<Map>,
    scenario: &Scenario,
    params: &SearchParams,
    seed: u64,
    trial: u64,
    motion: &MotionModel,
) -> Trial {
    let (mut search, mut model) = run_trial_setup(map, scenario, params, seed, trial);
    let mut decision_s = Vec::new();
    let mut choice_s = Vec::new();
    loop {
        let t = Instant::now();
        let req = search.poll();
        choice_s.push(t.elapsed().as_secs_f64());
        decision_s.push(t.elapsed().as_secs_f64());
        let obs = match &req {
            Request::Touch { target, .. } => model.touch(target),
            Request::Slide { to } => model.slide(to),
            Request::Finished(f) => {
                // The touch the search reports as the hole truly in the goal (the last one, but
                // for centring or yaw touches after it).
                let found = f.hole_position.and_then(|p| model.region_of_contact(&p));
                let succeeded = f.outcome == Outcome::Succeeded && found == Some(map.goal);
                let touches = f.touches;
                let time = touches as f64 * (2.0 * motion.lift_m / motion.approach_speed_mps)
                    + model.travel_m / motion.travel_speed_mps
                    + model.slide_m / motion.slide_speed_mps;
                let yaw_error_rad = yaw_error(map, scenario, search.yaw_estimate(), model.yaw_rad);
                return Trial {
                    yaw_error_rad,
                    succeeded,
                    outcome: f.outcome,
                    touches,
                    path_m: model.travel_m + model.slide_m,
                    model_time_s: time,
                    decision_s,
                    choice_s,
                };
            }
        };
        let t = Instant::now();
        if let Err(e) = search.observe(obs) {
            panic!("bench driver misuse: {e}");
        }
        if let Some(last) = decision_s.last_mut() {
            *last += t.elapsed().as_secs_f64();
        }
    }
}

/// The estimated minus the true yaw, to the nearest turn the map cannot tell from none
/// (360°/k for symmetry order k); `None` outside the yaw scenarios or on a round map.
fn yaw_error(map: &Map, scenario: &Scenario, estimate: Option<(f64, f64, f64)>, truth: f64) -> Option<f64> {
    if scenario.noise.yaw_range_rad <= 0.0 {
        return None;
    }
    let order = crate::registration::yaw::symmetry(map);
    if order == crate::registration::yaw::ROUND {
        return None;
    }
    let period = std::f64::consts::TAU / order as f64;
    let e = estimate?.0 - truth;
    Some(e - period * (e / period).round())
}

/// What to run.
#[derive(Debug, Clone)]
pub struct BenchPlan {
    pub trials: u64,
    pub seed: u64,
    pub maps: Option<Vec<String>>,
    pub strategies: Option<Vec<StrategyKind>>,
    pub scenarios: Option<Vec<String>>,
    pub params: SearchParams,
}

/// The scenarios that apply to any map (a user's own file): the sliding ones are set up for
/// one bundled map's goal.
pub const ANY_MAP_SCENARIOS: &[&str] = &[
    "known",
    "unknown",
    "noisy",
    "noisy_085",
    "noisy_position",
    "noisy_scale",
    "yaw_5",
    "yaw_5_unknown",
    "yaw_20",
    "yaw_20_still",
    "prior_2mm",
    "prior_2mm_unused",
    "prior_5mm",
    "prior_5mm_unused",
];

/// Whether a `--map` entry names a file (a path, or a `.yaml` name) rather than a bundled map.
pub fn is_map_file(name: &str) -> bool {
    name.ends_with(".yaml") || name.ends_with(".yml") || name.contains('/')
}

/// The rows the plan selects, in table order: (scenario, map, strategy). The map is a
/// bundled name or, for each file `plan.maps` names, that file's path (the rows of
/// [`ANY_MAP_SCENARIOS`]).
pub fn plan_rows(plan: &BenchPlan) -> Vec<(Scenario, String, StrategyKind)> {
    let files: Vec<&String> = plan.maps.iter().flatten().filter(|m| is_map_file(m)).collect();
    let mut rows = Vec::new();
    for sc in scenarios() {
        if plan.scenarios.as_ref().is_some_and(|s| !s.iter().any(|n| n == sc.name)) {
            continue;
        }
        let bundled =
            sc.maps.iter().map(|m| m.to_string()).filter(|m| plan.maps.as_ref().is_none_or(|ms| ms.contains(m)));
        let own = files.iter().filter(|_| ANY_MAP_SCENARIOS.contains(&sc.name)).map(|f| f.to_string());
        for m in bundled.chain(own) {
            for &st in sc.strategies {
                if plan.strategies.as_ref().is_some_and(|ss| !ss.contains(&st)) {
                    continue;
                }
                rows.push((sc.clone(), m.clone(), st));
            }
        }
    }
    rows
}

/// Runs one row; the row names the map by its `name` (see [`run_row_as`]).
pub fn run_row(
    map: &Arc<Map>,
    scenario: &Scenario,
    strategy: StrategyKind,
    plan: &BenchPlan,
    tick: impl FnMut(),
) -> Row {
    run_row_as(&map.name, map, scenario, strategy, plan, tick)
}

/// Runs one row, naming the map `label` (a user's map by its file).
pub fn run_row_as(
    label: &str,
    map: &Arc<Map>,
    scenario: &Scenario,
    strategy: StrategyKind,
    plan: &BenchPlan,
    mut tick: impl FnMut(),
) -> Row {
    let mut params = plan.params.clone();
    params.strategy = strategy;
    if strategy == Random {
        params.max_touches = params.max_touches.max(100_000);
    }
    let trials: Vec<Trial> = (0..plan.trials)
        .map(|k| {
            let t = run_trial(map, scenario, &params, plan.seed, k, &MotionModel::default());
            tick();
            t
        })
        .collect();
    let mut row = Row::new(scenario, label, strategy, &trials);
    if bound_applies(map, scenario) {
        row.touch_lower_bound = Some(bound::touch_lower_bound(map));
    }
    row
}

/// Whether [`bound::touch_lower_bound`]'s argument holds for the scenario's touches: a known
/// base height and exact touches, the object perhaps turned. A turn is a fixed rotation of
/// every commanded displacement, so each later touch is still a translate of the first in the
/// object's frame, and the first touch is uniform over the map's cells; except on a round map,
/// whose turned first touches are redrawn to stay on the map's square as the search lays it
/// (fewer table cells, so the figure would not be the one computed), where it has none.
fn bound_applies(map: &Map, scenario: &Scenario) -> bool {
    let turned = scenario.noise.yaw_range_rad > 0.0;
    let exact = Noise { yaw_range_rad: 0.0, ..scenario.noise } == Noise::NONE;
    scenario.known_height
        && exact
        && (!turned || crate::registration::yaw::symmetry(map) != crate::registration::yaw::ROUND)
}
