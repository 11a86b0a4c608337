//! The sparse shift paths of `CellSet` (issue 16's acceleration) change no answer: on every
//! bundled map, every strategy in the known, unknown-height, noisy and prior scenarios gives the
//! same outcome and the same touches per trial with them as with the plain word-by-word
//! paths. One test in its own binary: the switch is process-wide.

use std::sync::Arc;
use touch_locator::bench::{run_trial, scenarios, MotionModel};
use touch_locator::map::{set_sparse_shifts, Map};
use touch_locator::registration::{SearchParams, StrategyKind};

const TRIALS: u64 = 6;

#[test]
fn sparse_and_plain_shift_paths_give_the_same_searches() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    let scenarios: Vec<_> =
        scenarios().into_iter().filter(|s| ["known", "unknown", "noisy", "prior_2mm"].contains(&s.name)).collect();
    assert_eq!(scenarios.len(), 4);
    let mut compared = 0;
    for name in ["audio_socket", "taskboard_probe", "taskboard_connector"] {
        let map = Arc::new(Map::load(root.join(format!("{name}.yaml"))).unwrap());
        for scenario in &scenarios {
            for strategy in StrategyKind::ALL {
                let mut params = SearchParams { strategy, ..SearchParams::default() };
                if strategy == StrategyKind::Random {
                    params.max_touches = 300;
                }
                let run = |sparse: bool| -> Vec<(String, u32)> {
                    set_sparse_shifts(sparse);
                    (0..TRIALS)
                        .map(|k| {
                            let t = run_trial(&map, scenario, &params, 1, k, &MotionModel::default());
                            (format!("{:?}", t.outcome), t.touches)
                        })
                        .collect()
                };
                let (fast, plain) = (run(true), run(false));
                assert_eq!(fast, plain, "{name}, {}, {strategy:?}", scenario.name);
                compared += fast.len();
            }
        }
    }
    set_sparse_shifts(true);
    assert_eq!(compared, 3 * 4 * StrategyKind::ALL.len() * TRIALS as usize);
}
