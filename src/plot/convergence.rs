//! Convergence curves like the paper's Figs. 8–13: P(success within k touches) against k,
//! one curve per strategy, one figure per (scenario, map), from `bench --json` rows.

use super::{draw_err, font, SIZE};
use anyhow::{bail, Context, Result};
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// `P(success with ≤ k touches)` for k = 0..=k_max: non-decreasing, ending at the success rate
/// when `k_max` is at least the largest touch count of a successful trial.
pub fn convergence_curve(touches: &[u32], succeeded: &[bool], k_max: u32) -> Vec<f64> {
    let n = touches.len().max(1) as f64;
    let mut hist = vec![0usize; k_max as usize + 1];
    for (&t, &ok) in touches.iter().zip(succeeded) {
        if ok && t <= k_max {
            hist[t as usize] += 1;
        }
    }
    let mut acc = 0usize;
    hist.iter()
        .map(|&c| {
            acc += c;
            acc as f64 / n
        })
        .collect()
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// One curve's source: strategy name, per-trial touches and success.
type Series = (String, Vec<u32>, Vec<bool>);

/// Reads `bench --json` output and writes `DIR/convergence_SCENARIO_MAP.png` per (scenario, map).
pub fn plot_bench_json(json: &str, dir: &Path) -> Result<Vec<PathBuf>> {
    let rows: Vec<serde_json::Value> = serde_json::from_str(json).context("bench JSON: expected an array of rows")?;
    let mut groups: BTreeMap<(String, String), Vec<Series>> = BTreeMap::new();
    for r in &rows {
        let s = |k: &str| r[k].as_str().map(str::to_string).with_context(|| format!("row without `{k}`"));
        let touches: Vec<u32> = serde_json::from_value(r["touches_per_trial"].clone())
            .context("row without `touches_per_trial` (re-run `touch_locator bench --json`)")?;
        let ok: Vec<bool> =
            serde_json::from_value(r["succeeded_per_trial"].clone()).context("row without `succeeded_per_trial`")?;
        if touches.len() != ok.len() {
            bail!("touches_per_trial and succeeded_per_trial differ in length");
        }
        groups.entry((s("scenario")?, s("map")?)).or_default().push((s("strategy")?, touches, ok));
    }
    let mut out = Vec::new();
    for ((scenario, map), series) in &groups {
        out.push(render(scenario, map, series, dir)?);
    }
    Ok(out)
}

fn render(scenario: &str, map: &str, series: &[Series], dir: &Path) -> Result<PathBuf> {
    let path = dir.join(format!("convergence_{scenario}_{map}.png"));
    // The x axis ends where the slowest non-random strategy has converged (random needs
    // hundreds of touches and would flatten the others); at least 10, at most 60.
    let k_of = |s: &Series| s.1.iter().zip(&s.2).filter(|(_, &ok)| ok).map(|(&t, _)| t).max().unwrap_or(0);
    let k_max = series.iter().filter(|s| s.0 != "random").map(k_of).max().unwrap_or(10).clamp(10, 60);
    let f = font();
    let file = path.clone();
    let root = BitMapBackend::new(&file, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("{scenario} / {map}: P(success within k touches)"), (f, 16))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(0f64..k_max as f64, 0f64..1.02f64)
        .map_err(draw_err)?;
    chart.configure_mesh().x_desc("touches k").y_desc("P(success)").label_style((f, 12)).draw().map_err(draw_err)?;
    for (i, (name, touches, ok)) in series.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let curve = convergence_curve(touches, ok, k_max);
        let rate = ok.iter().filter(|&&b| b).count() as f64 / ok.len().max(1) as f64;
        chart
            .draw_series(LineSeries::new(curve.iter().enumerate().map(|(k, &p)| (k as f64, p)), c.stroke_width(2)))
            .map_err(draw_err)?
            .label(format!("{name} ({:.0} %)", rate * 100.0))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((f, 12))
        .draw()
        .map_err(draw_err)?;
    root.present().map_err(draw_err)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_is_monotone_and_ends_at_the_success_rate() {
        let touches = [3, 5, 5, 9, 2, 40];
        let ok = [true, true, false, true, true, false];
        let c = convergence_curve(&touches, &ok, 12);
        assert_eq!(c.len(), 13);
        assert!(c.windows(2).all(|w| w[1] >= w[0]));
        assert_eq!(c[0], 0.0);
        assert_eq!(c[2], 1.0 / 6.0);
        assert_eq!(c[5], 3.0 / 6.0);
        assert!((c[12] - 4.0 / 6.0).abs() < 1e-12, "ends at the success rate");
    }

    #[test]
    fn bench_rows_give_one_figure_per_scenario_and_map() {
        use crate::bench::{plan_rows, run_row, BenchPlan};
        use crate::registration::{SearchParams, StrategyKind};
        let plan = BenchPlan {
            trials: 8,
            seed: 1,
            maps: Some(vec!["audio_socket".into()]),
            strategies: Some(vec![StrategyKind::Paper, StrategyKind::Probabilistic]),
            scenarios: Some(vec!["known".into()]),
            params: SearchParams::default(),
        };
        let map = std::sync::Arc::new(
            crate::map::Map::load(concat!(env!("CARGO_MANIFEST_DIR"), "/maps/audio_socket.yaml")).unwrap(),
        );
        let rows: Vec<_> = plan_rows(&plan).iter().map(|(sc, _, st)| run_row(&map, sc, *st, &plan, || {})).collect();
        for r in &rows {
            assert_eq!(r.touches_per_trial.len(), 8);
            let k = *r.touches_per_trial.iter().max().unwrap();
            let c = convergence_curve(&r.touches_per_trial, &r.succeeded_per_trial, k);
            assert!(c.windows(2).all(|w| w[1] >= w[0]));
            assert!((c[k as usize] - r.success_rate).abs() < 1e-12);
        }
        let dir = tempfile::tempdir().unwrap();
        let files = plot_bench_json(&serde_json::to_string(&rows).unwrap(), dir.path()).unwrap();
        assert_eq!(files.len(), 1);
        assert!(files[0].ends_with("convergence_known_audio_socket.png"));
        assert!(std::fs::metadata(&files[0]).unwrap().len() > 1000);
    }
}
