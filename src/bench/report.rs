//! Bench rows: statistics and the printed table.

use super::{paper_figure, Scenario, Trial};
use crate::registration::StrategyKind;

/// Mean, standard deviation and maximum.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RowStats {
    pub mean: f64,
    pub std: f64,
    pub max: f64,
}

impl RowStats {
    pub fn of(xs: &[f64]) -> RowStats {
        if xs.is_empty() {
            return RowStats { mean: f64::NAN, std: f64::NAN, max: f64::NAN };
        }
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        RowStats { mean, std: var.sqrt(), max: xs.iter().cloned().fold(f64::MIN, f64::max) }
    }
}

/// The `q` quantile by nearest rank (NaN for none).
pub fn percentile(xs: &[f64], q: f64) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    v[rank - 1]
}

/// One line of the table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Row {
    pub scenario: String,
    pub map: String,
    pub strategy: StrategyKind,
    pub trials: usize,
    pub success_rate: f64,
    /// Touches (descents) over all trials.
    pub touches: RowStats,
    /// Lateral path, touches and slides (mm), over all trials.
    pub path_mm: RowStats,
    /// Search time from the motion model (s), over all trials.
    pub model_time_s: RowStats,
    /// Mean wall-clock per decision (µs); varies between runs.
    pub decision_us: f64,
    /// 99th percentile of one decision's wall-clock (µs, nearest rank); varies between runs.
    pub decision_p99_us: f64,
    /// Max wall-clock of one decision (µs); varies between runs.
    pub decision_max_us: f64,
    /// 99th percentile of the probe choice alone (µs; the decision without the update).
    pub choice_p99_us: f64,
    /// Outcomes other than success, by name.
    pub failures: std::collections::BTreeMap<String, usize>,
    pub paper: Option<PaperFigure>,
    /// No strategy can average fewer touches on this map (known height, exact touches;
    /// `bound::touch_lower_bound`).
    pub touch_lower_bound: Option<f64>,
    /// Touches of each trial, in trial order (for the convergence curves of Figs. 8–13).
    pub touches_per_trial: Vec<u32>,
    /// Whether each trial succeeded, in trial order.
    pub succeeded_per_trial: Vec<bool>,
    /// Yaw scenarios: the largest |estimated − true yaw| (degrees) of a successful trial.
    pub yaw_error_max_deg: Option<f64>,
}

/// The paper's Table 1 entry.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PaperFigure {
    pub success_pct: f64,
    pub mean_touches: Option<f64>,
    pub std_touches: Option<f64>,
    pub time_s: f64,
}

impl Row {
    pub fn new(scenario: &Scenario, map: &str, strategy: StrategyKind, trials: &[Trial]) -> Row {
        let f = |g: fn(&Trial) -> f64| RowStats::of(&trials.iter().map(g).collect::<Vec<_>>());
        let decisions: Vec<f64> = trials.iter().flat_map(|t| t.decision_s.iter().cloned()).collect();
        let mut failures = std::collections::BTreeMap::new();
        for t in trials.iter().filter(|t| !t.succeeded) {
            *failures.entry(format!("{:?}", t.outcome)).or_insert(0) += 1;
        }
        Row {
            scenario: scenario.name.to_string(),
            map: map.to_string(),
            strategy,
            trials: trials.len(),
            success_rate: trials.iter().filter(|t| t.succeeded).count() as f64 / trials.len().max(1) as f64,
            touches: f(|t| t.touches as f64),
            path_mm: f(|t| t.path_m * 1000.0),
            model_time_s: f(|t| t.model_time_s),
            decision_us: RowStats::of(&decisions).mean * 1e6,
            decision_p99_us: percentile(&decisions, 0.99) * 1e6,
            decision_max_us: RowStats::of(&decisions).max * 1e6,
            choice_p99_us: percentile(
                &trials.iter().flat_map(|t| t.choice_s.iter().cloned()).collect::<Vec<_>>(),
                0.99,
            ) * 1e6,
            failures,
            paper: paper_figure(scenario.name, map, strategy).map(|(s, m, sd, t)| PaperFigure {
                success_pct: s,
                mean_touches: m,
                std_touches: sd,
                time_s: t,
            }),
            touch_lower_bound: None,
            touches_per_trial: trials.iter().map(|t| t.touches).collect(),
            succeeded_per_trial: trials.iter().map(|t| t.succeeded).collect(),
            yaw_error_max_deg: trials
                .iter()
                .filter(|t| t.succeeded)
                .filter_map(|t| t.yaw_error_rad)
                .map(|e| e.abs().to_degrees())
                .reduce(f64::max),
        }
    }
}

/// Prints the rows like the paper's Table 1, the published figure beside each row.
pub fn print_table(rows: &[Row], out: &mut impl std::io::Write) -> std::io::Result<()> {
    writeln!(
        out,
        "{:<15} {:<20} {:<13} {:>6} {:>8} {:>7} {:>6} {:>5} {:>6} {:>9} {:>8} {:>10} {:>10}   paper (success, mean ± std, time)",
        "scenario", "map", "strategy", "trials", "success", "mean", "std", "max", "bound", "path mm", "time s", "decide µs", "p99 µs"
    )?;
    for r in rows {
        let paper = match &r.paper {
            None => String::new(),
            Some(p) => match (p.mean_touches, p.std_touches) {
                (Some(m), Some(s)) => format!("{:.0}%, {m:.2} ± {s:.2}, {:.1} s", p.success_pct, p.time_s),
                _ => format!("{:.0}%, —, {:.1} s", p.success_pct, p.time_s),
            },
        };
        writeln!(
            out,
            "{:<15} {:<20} {:<13} {:>6} {:>7.0}% {:>7.2} {:>6.2} {:>5.0} {:>6} {:>9.1} {:>8.2} {:>10.0} {:>10.0}   {paper}",
            r.scenario,
            r.map,
            r.strategy.as_str(),
            r.trials,
            r.success_rate * 100.0,
            r.touches.mean,
            r.touches.std,
            r.touches.max,
            r.touch_lower_bound.map_or_else(|| "—".to_string(), |b| format!("{b:.2}")),
            r.path_mm.mean,
            r.model_time_s.mean,
            r.decision_us,
            r.decision_p99_us,
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::percentile;

    #[test]
    fn nearest_rank_percentiles() {
        let xs: Vec<f64> = (1..=200).map(f64::from).collect();
        assert_eq!(percentile(&xs, 0.99), 198.0);
        assert_eq!(percentile(&xs, 0.5), 100.0);
        assert_eq!(percentile(&[3.0], 0.99), 3.0);
        assert_eq!(percentile(&[5.0, 1.0, 4.0], 1.0), 5.0);
        assert!(percentile(&[], 0.99).is_nan());
    }
}
