//! The `touch_locator` command line: parses arguments and hands over to the library.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::sync::Arc;
use touch_locator::bench::{self, BenchPlan};
use touch_locator::map::Map;
use touch_locator::registration::{SearchParams, StrategyKind};
use touch_locator::ros::params::parse_ros_args;
use touch_locator::sim::node::{run_sim, Fault, SimOptions};

#[derive(Parser)]
#[command(name = "touch_locator", version, about = "Find a hole by touch: map registration from contact heights")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Seeded trials of every strategy on every bundled map, as the paper's Table 1.
    Bench(BenchArgs),
    /// The simulated FR3 as a ROS 2 node (loopback only): wrench, joint states, ground truth.
    Sim(SimArgs),
}

#[derive(clap::Args)]
struct SimArgs {
    /// Bundled map name (file stem in --maps-dir) or a path to a map YAML.
    #[arg(long, default_value = "audio_socket")]
    map: String,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Seed of the true placement and the sensor noise.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Rotation of the object about the map normal, unknown to the node (rad).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    yaw_error: f64,
    /// True base-plane height z0 along the map normal (m); default: ready TCP 5 cm above the top face.
    #[arg(long, allow_hyphen_values = true)]
    base_height: Option<f64>,
    /// The arm moves this times every commanded lateral displacement.
    #[arg(long, default_value_t = 1.0)]
    displacement_scale: f64,
    /// Simulated seconds per wall second.
    #[arg(long, default_value_t = 1.0)]
    time_scale: f64,
    /// Force noise, 1 sigma per component (N); default: the plant's.
    #[arg(long)]
    wrench_noise: Option<f64>,
    /// Constant force offset x,y,z (N); default: the plant's.
    #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
    wrench_bias: Option<Vec<f64>>,
    /// Robot-frame point x,y,z whose map point is drawn uniformly (m); default: above the ready TCP.
    #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
    initial_guess: Option<Vec<f64>>,
    /// Fault on the K-th approach: dropout@K or spike@K:N.
    #[arg(long)]
    fault: Option<Fault>,
    /// The FR3 URDF (default: config/fr3.urdf here, else in the crate).
    #[arg(long)]
    urdf: Option<PathBuf>,
    /// ROS arguments: --ros-args -r from:=to -r __node:=name -r __ns:=/ns ...
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    ros_args: Vec<String>,
}

#[derive(clap::Args)]
struct BenchArgs {
    /// Trials per row.
    #[arg(long, default_value_t = 100)]
    trials: u64,
    /// Seed of the true placements (same seed, same numbers).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Only these maps (bundled names), comma-separated.
    #[arg(long, value_delimiter = ',')]
    map: Option<Vec<String>>,
    /// Only these strategies, comma-separated.
    #[arg(long, value_delimiter = ',')]
    strategy: Option<Vec<StrategyKind>>,
    /// Only these scenarios (known, unknown, noisy, sliding, sliding_coarse), comma-separated.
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
    /// Candidates of the informed strategy.
    #[arg(long)]
    candidates: Option<usize>,
    /// Exploration candidates of the informed strategy.
    #[arg(long)]
    explore: Option<usize>,
    /// Informed: look two touches ahead below this many candidate cells (0: never).
    #[arg(long)]
    lookahead_below: Option<usize>,
}

fn main() -> Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info")),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    match cli.command {
        Command::Bench(args) => run_bench(args),
        Command::Sim(args) => run_sim_command(args),
    }
}

fn three(field: &str, values: Option<Vec<f64>>) -> Result<Option<[f64; 3]>> {
    values.map(|v| <[f64; 3]>::try_from(v).map_err(|v| anyhow::anyhow!("--{field}: need x,y,z, got {v:?}"))).transpose()
}

fn run_sim_command(args: SimArgs) -> Result<()> {
    let ros = parse_ros_args(&args.ros_args).map_err(|e| anyhow::anyhow!(e))?;
    if let Some(extra) = ros.user_args.first() {
        bail!("unexpected argument `{extra}` (ROS arguments go after --ros-args)");
    }
    let map = Map::resolve(&args.map, &args.maps_dir);
    let mut opts = SimOptions::for_map(&map).with_context(|| format!("map {}", map.display()))?;
    opts.seed = args.seed;
    opts.yaw_error_rad = args.yaw_error;
    opts.displacement_scale = args.displacement_scale;
    opts.time_scale = args.time_scale;
    opts.fault = args.fault;
    opts.urdf = args.urdf;
    opts.base_height_m = args.base_height.unwrap_or(opts.base_height_m);
    opts.wrench_noise_n = args.wrench_noise.unwrap_or(opts.wrench_noise_n);
    opts.wrench_bias_n = three("wrench-bias", args.wrench_bias)?.unwrap_or(opts.wrench_bias_n);
    opts.initial_guess = three("initial-guess", args.initial_guess)?;
    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?;
    runtime.block_on(async {
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())?;
        let stop = async move {
            tokio::select! {
                _ = tokio::signal::ctrl_c() => {}
                _ = term.recv() => {}
            }
        };
        run_sim(opts, ros, stop).await
    })
}

fn run_bench(args: BenchArgs) -> Result<()> {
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
    if let Some(l) = args.lookahead_below {
        params.informed.lookahead_below_cells = l;
    }
    if let Some(e) = args.explore {
        params.informed.explore = e;
    }
    if let Some(c) = args.candidates {
        params.informed.candidates = c;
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
    let rows = bench::plan_rows(&plan);
    if rows.is_empty() {
        bail!("the filters select no row (see --help for the maps, strategies and scenarios)");
    }
    let mut maps = std::collections::HashMap::new();
    for (_, m, _) in &rows {
        if !maps.contains_key(m) {
            let path = args.maps_dir.join(format!("{m}.yaml"));
            let map = Map::load(&path).with_context(|| format!("loading bundled map {}", path.display()))?;
            maps.insert(*m, Arc::new(map));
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
        out.push(bench::run_row(&maps[m], sc, *st, &plan, || bar.inc(1)));
    }
    bar.finish_and_clear();
    let mut stdout = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut stdout, &out)?;
        println!();
    } else {
        println!("touch_locator bench: {} trials per row, seed {}", plan.trials, plan.seed);
        bench::print_table(&out, &mut stdout)?;
        println!("touches: descents, first included; path: lateral travel and sliding; time: motion model (travel 50 mm/s, approach and slide 10 mm/s, 5 mm lift); decide: wall clock per decision");
    }
    Ok(())
}
