//! `touch_locator bench`: its arguments and the run (the table or JSON rows on stdout).

use anyhow::{bail, Context, Result};
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use touch_locator::bench::{self, BenchPlan};
use touch_locator::map::Map;
use touch_locator::registration::{SearchParams, StrategyKind};

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Trials per row (1 to 1000000).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    trials: u64,
    /// Seed of the true placements (same seed, same numbers).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Only these maps, comma-separated: bundled names, and map files (a path or a .yaml
    /// name; their rows are the known, unknown, noisy and prior scenarios, named by the file).
    #[arg(long, value_delimiter = ',')]
    map: Option<Vec<String>>,
    /// Only these strategies, comma-separated.
    #[arg(long, value_delimiter = ',')]
    strategy: Option<Vec<StrategyKind>>,
    /// Only these scenarios (known, unknown, noisy, noisy_085, noisy_position, noisy_scale,
    /// yaw_5, yaw_5_unknown, yaw_20, yaw_20_still, sliding, sliding_coarse, prior_2mm, prior_2mm_unused,
    /// prior_5mm, prior_5mm_unused), comma-separated.
    #[arg(long, value_delimiter = ',')]
    scenario: Option<Vec<String>>,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Print JSON rows instead of the table.
    #[arg(long)]
    json: bool,
    /// σ_d of the probabilistic strategy (fraction of ‖d‖).
    #[arg(long, default_value_t = 0.2)]
    sigma_d: f64,
    /// N_d of the probabilistic strategy.
    #[arg(long, default_value_t = 20)]
    n_d: u32,
    /// α of the informed strategy's cost-to-go.
    #[arg(long)]
    alpha: Option<f64>,
    /// α of the robust strategy's cost-to-go.
    #[arg(long)]
    robust_alpha: Option<f64>,
    /// Candidates of the informed strategy.
    #[arg(long)]
    candidates: Option<usize>,
    /// Exploration candidates of the informed strategy.
    #[arg(long)]
    explore: Option<usize>,
    /// Informed: look two touches ahead below this many candidate cells (0: never).
    #[arg(long)]
    lookahead_below: Option<usize>,
    /// Informed and robust: leave the maps' opening books unplayed (`touch_locator book`).
    #[arg(long)]
    no_book: bool,
    /// The yaw scenarios: once the hole is found, touch on until the yaw is known to ± this
    /// (degrees; the node's `yaw_tolerance`, in rad there). 0 = stop at the hole.
    #[arg(long, default_value_t = 0.0)]
    yaw_tolerance_deg: f64,
    /// Probabilistic: the belief's cells no finer than this (m; 0 = the map's own cells).
    #[arg(long)]
    belief_resolution: Option<f64>,
    /// Probabilistic: most cells the belief holds before its grid coarsens.
    #[arg(long)]
    belief_max_cells: Option<usize>,
}

pub fn run_bench(args: BenchArgs) -> Result<()> {
    let names: Vec<String> = bench::scenarios().iter().map(|s| s.name.to_string()).collect();
    if let Some(sc) = &args.scenario {
        if let Some(bad) = sc.iter().find(|s| !names.contains(s)) {
            bail!("unknown scenario `{bad}`; one of: {}", names.join(", "));
        }
    }
    let mut params = SearchParams { sigma_d: args.sigma_d, n_d: args.n_d, ..SearchParams::default() };
    if let Some(a) = args.alpha {
        params.informed.alpha = a;
    }
    if let Some(a) = args.robust_alpha {
        params.informed.robust_alpha = a;
    }
    if let Some(l) = args.lookahead_below {
        params.informed.lookahead_below_cells = l;
    }
    params.informed.use_book = !args.no_book;
    params.yaw_tolerance_rad = args.yaw_tolerance_deg.to_radians();
    if let Some(e) = args.explore {
        params.informed.explore = e;
    }
    if let Some(c) = args.candidates {
        params.informed.candidates = c;
    }
    if let Some(r) = args.belief_resolution {
        params.belief_resolution_m = r;
    }
    if let Some(n) = args.belief_max_cells {
        params.belief_max_cells = n;
    }
    params.validate()?;
    let plan = BenchPlan {
        trials: args.trials,
        seed: args.seed,
        maps: args.map,
        strategies: args.strategy,
        scenarios: args.scenario,
        params,
    };
    if let Some(unknown) = plan
        .maps
        .iter()
        .flatten()
        .find(|m| !bench::is_map_file(m) && !bench::scenarios().iter().any(|sc| sc.maps.contains(&m.as_str())))
    {
        bail!(
            "--map {unknown}: not a bundled map (audio_socket, taskboard_probe, taskboard_connector) nor a .yaml file"
        );
    }
    let rows = bench::plan_rows(&plan);
    if rows.is_empty() {
        bail!("the filters select no row (see --help for the maps, strategies and scenarios)");
    }
    let mut maps = std::collections::HashMap::new();
    for (_, m, _) in &rows {
        if !maps.contains_key(m) {
            let map = if bench::is_map_file(m) {
                // The error names the file and the field.
                Map::load(m)?
            } else {
                let path = args.maps_dir.join(format!("{m}.yaml"));
                Map::load(&path).with_context(|| format!("loading bundled map {}", path.display()))?
            };
            maps.insert(m.clone(), Arc::new(map));
        }
    }
    let bar = indicatif::ProgressBar::new(rows.len() as u64 * plan.trials);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} trials  {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut out = Vec::new();
    for (sc, m, st) in &rows {
        bar.set_message(format!("{} / {m} / {st}", sc.name));
        let label = if bench::is_map_file(m) { m.as_str() } else { maps[m].name.as_str() };
        out.push(bench::run_row_as(label, &maps[m], sc, *st, &plan, || bar.inc(1)));
    }
    bar.finish_and_clear();
    let write = || -> std::io::Result<()> {
        let mut stdout = std::io::stdout().lock();
        if args.json {
            serde_json::to_writer_pretty(&mut stdout, &out)?;
            writeln!(stdout)?;
        } else {
            writeln!(stdout, "touch_locator bench: {} trials per row, seed {}", plan.trials, plan.seed)?;
            bench::print_table(&out, &mut stdout)?;
            writeln!(stdout, "touches: descents, first included; path: lateral travel and sliding; time: motion model (travel 50 mm/s, approach and slide 10 mm/s, 5 mm lift); decide: wall clock per decision; bound: no strategy can average fewer touches on that map (known height, exact touches; see src/bench/bound.rs)")?;
        }
        stdout.flush()
    };
    unless_reader_left(write())
}

/// A write's result, except that a reader that closed the pipe early (`bench | head`) is
/// not an error: the output it wanted has been written.
fn unless_reader_left(r: std::io::Result<()>) -> Result<()> {
    match r {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}
