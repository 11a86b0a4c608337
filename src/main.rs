//! The `touch_locator` command line: parses arguments and hands over to the library.

// A node driving an arm reports errors instead of panicking: no `unwrap` or `expect` outside
// tests (clippy fails the build on one).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use touch_locator::bench::{self, BenchPlan};
use touch_locator::map::Map;
use touch_locator::params::parse_ros_args;
use touch_locator::registration::{SearchParams, StrategyKind};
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
    /// The ROS 2 node: the `locate_hole` action on an FR3 (`--ros-args` as rcl takes them).
    Node(NodeArgs),
    /// A whole simulated search: the simulated FR3, the node and a client calling locate_hole.
    Demo(DemoArgs),
    /// The simulated FR3 as a ROS 2 node (loopback only): wrench, joint states, ground truth.
    Sim(SimArgs),
    /// Contact-stop latency of the node over DDS loopback, against a minimal plant played here.
    BenchLatency(BenchLatencyArgs),
    /// Inspect a recorded goal (MCAP).
    #[command(subcommand)]
    Bag(BagCommand),
    /// Replay a bag through the node's logic (no DDS) and compare every output. Exit 0: a
    /// complete bag whose every output matched; 1: a mismatch, or a truncated bag (its
    /// complete part replayed) without --allow-truncated; 2: a corrupt or unreadable bag.
    Replay {
        file: PathBuf,
        /// Exit 0 for a truncated bag whose complete part matches.
        #[arg(long)]
        allow_truncated: bool,
    },
    /// Print the node's parameters at their defaults as a ROS 2 params file (config/touch_locator.yaml).
    Params,
    /// Many goals through the action against the sim with random faults, cancels and second goals.
    Soak(SoakArgs),
    /// PNG figures: one per touch of a re-run bench trial (Figs. 3/6), or convergence curves from `bench --json` (Figs. 8-13).
    Plot(PlotArgs),
    /// Build a map's opening book (NAME.book.yaml beside NAME.yaml): `informed`'s first moves
    /// worked out once, offline; or, with --check, the exact expected touches with and without it.
    Book(BookArgs),
}

#[derive(clap::Args)]
struct BookArgs {
    /// Bundled map name or path to a map YAML.
    map: String,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// One-step moves played out exactly at each candidate set (1 to 1024; 64 builds a
    /// 400² map's book in about 25 s, 256 in about 100 s and saves a little more).
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u64).range(1..=1024))]
    candidates: u64,
    /// Candidate sets of fewer cells are left to the one-step choice.
    #[arg(long, default_value_t = 1)]
    min_cells: usize,
    /// Sets of this many cells or more choose by the rollout of the rollout: each of the
    /// --deep-candidates best moves (and the plain rollout's) played out with books of their
    /// own of --deep-inner candidates a set; 0 leaves it off. Minutes a map (the bundled books:
    /// 20000, 24, 24).
    #[arg(long, default_value_t = 0)]
    deep_cells: usize,
    /// Moves tried at a deep set, besides `informed`'s own and the plain rollout's (1 to 1024).
    #[arg(long, default_value_t = 24, requires = "deep_cells", value_parser = clap::value_parser!(u64).range(1..=1024))]
    deep_candidates: u64,
    /// Candidates a set of the books a deep set's moves are played out with (1 to 1024).
    #[arg(long, default_value_t = 24, requires = "deep_cells", value_parser = clap::value_parser!(u64).range(1..=1024))]
    deep_inner: u64,
    /// Build nothing: work out the exact expected touches of `informed` alone and with the
    /// map's book (which must be current) and compare them with the figures it was built
    /// with; exit 1 when there is no book or they differ.
    #[arg(long)]
    check: bool,
}

#[derive(clap::Args)]
struct PlotArgs {
    /// A recorded goal (MCAP): one picture per touch, from the bag alone.
    file: Option<PathBuf>,
    /// `bench --json` output: draw P(success within k touches) per (scenario, map) instead.
    #[arg(long)]
    bench: Option<PathBuf>,
    /// Bundled map name or path to a map YAML (per-touch figures).
    #[arg(long, default_value = "audio_socket")]
    map: String,
    /// Strategy of the re-run search.
    #[arg(long, default_value = "paper")]
    strategy: StrategyKind,
    /// Bench scenario (known, unknown, noisy, sliding, sliding_coarse): noise and base-height knowledge.
    #[arg(long, default_value = "known")]
    scenario: String,
    /// Bench seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Bench trial index (same placement as that trial of `bench --seed`).
    #[arg(long, default_value_t = 0)]
    trial: u64,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Output folder (created).
    #[arg(long)]
    out: PathBuf,
}

#[derive(Subcommand)]
enum BagCommand {
    /// Topics with types and counts, duration, the goal and the result.
    Info { file: PathBuf },
}

#[derive(clap::Args)]
struct BenchLatencyArgs {
    /// Contacts to measure.
    #[arg(long, default_value_t = 50)]
    contacts: usize,
    /// Force at contact (N); above the node's force_threshold, below its max_force.
    #[arg(long, default_value_t = 8.0)]
    force: f64,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Node parameter, `name:=value` (repeatable); the default speeds up the motion between contacts.
    #[arg(long = "param", default_values_t = ["approach_speed:=0.04".to_string(), "travel_speed:=0.2".to_string()])]
    params: Vec<String>,
    /// Bound of the whole run (s).
    #[arg(long, default_value_t = 600.0)]
    timeout_s: f64,
}

#[derive(clap::Args)]
struct DemoArgs {
    /// Bundled map name or path to a map YAML.
    #[arg(long, default_value = "audio_socket")]
    map: String,
    /// Strategy (empty: the node's `strategy` parameter, `informed`).
    #[arg(long, default_value = "")]
    strategy: String,
    /// Seed of the object's true placement.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Do not tell the node the base height (Alg. 2 estimates it).
    #[arg(long)]
    unknown_height: bool,
    /// Simulated seconds per wall second.
    #[arg(long, default_value_t = 1.0)]
    time_scale: f64,
    /// Touch budget (0: the node's `max_touches`).
    #[arg(long, default_value_t = 0)]
    max_touches: u32,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Extra node parameter, `name:=value` (repeatable).
    #[arg(long = "param")]
    params: Vec<String>,
    /// Folder for the goal's MCAP bag.
    #[arg(long, default_value = "out/bags")]
    record_dir: PathBuf,
    /// Do not record a bag.
    #[arg(long)]
    no_record: bool,
    /// Fault the sim injects: dropout@K, spike@K:N or nojoint@K:J.
    #[arg(long)]
    fault: Option<String>,
    /// Cancel the goal after this many touches.
    #[arg(long)]
    cancel_after: Option<u32>,
    /// The sim turns the object this much about the map normal, unknown to the node (degrees).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    yaw_error_deg: f64,
    /// The goal's yaw_uncertainty: the object may be turned by up to this either way (degrees).
    #[arg(long, default_value_t = 0.0)]
    yaw_uncertainty_deg: f64,
    /// Show the node's and the sim's logs here instead of in a log file beside the bag
    /// (so does setting RUST_LOG).
    #[arg(short, long)]
    verbose: bool,
}

#[derive(clap::Args)]
struct SoakArgs {
    /// Consecutive goals (1 to 10000).
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    goals: u32,
    /// Seed of the faults, cancels and second goals (same seed, same plan).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// A busy loop on the other core for the whole run.
    #[arg(long)]
    hog: bool,
    /// Folder of the bundled maps.
    #[arg(long, default_value = "maps")]
    maps_dir: PathBuf,
    /// Where the bags and the log go.
    #[arg(long, default_value = "out/soak")]
    out: PathBuf,
}

#[derive(clap::Args)]
struct NodeArgs {
    /// The robot model (FR3 URDF).
    #[arg(long, default_value = "config/fr3.urdf")]
    urdf: PathBuf,
    /// Keep DDS on loopback whatever ROS_AUTOMATIC_DISCOVERY_RANGE says.
    #[arg(long)]
    loopback: bool,
    /// `--ros-args -p name:=value --params-file FILE -r from:=to __ns:=/ns __node:=name`.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    ros_args: Vec<String>,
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
    /// Fault on the K-th approach: dropout@K (wrench stops), spike@K:N (N newtons for 20 ms) or nojoint@K:J (joint states without fr3_jointJ).
    #[arg(long)]
    fault: Option<Fault>,
    /// The FR3 URDF (default: config/fr3.urdf here, else in the crate).
    #[arg(long)]
    urdf: Option<PathBuf>,
    /// The controller the sim stands in for: generic (stiffness from ~/impedance_setpoint),
    /// franka_example (stiffness only through its set_cartesian_stiffness service), crisp or
    /// fzi_compliance (only through their node's stiffness parameters).
    #[arg(long, default_value = "generic")]
    controller: String,
    /// ROS arguments: --ros-args -r from:=to -r __node:=name -r __ns:=/ns ...
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    ros_args: Vec<String>,
}

#[derive(clap::Args)]
struct BenchArgs {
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
    /// Informed: leave the maps' opening books unplayed (`touch_locator book`).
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

fn main() -> Result<()> {
    let cli = Cli::parse();
    tracing_subscriber::fmt()
        .with_env_filter(
            // RustDDS reports its own shutdown (entities removed after the participant) as errors.
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| {
                tracing_subscriber::EnvFilter::new("info,rustdds=error,rustdds::dds::pubsub=off,ros2_client=error")
            }),
        )
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_writer(std::io::stderr)
        .init();
    match cli.command {
        Command::Bench(args) => run_bench(args),
        Command::Node(args) => run_node(args),
        Command::Demo(args) => run_demo(args),
        Command::Sim(args) => run_sim_command(args),
        Command::BenchLatency(args) => run_bench_latency(args),
        Command::Bag(BagCommand::Info { file }) => {
            let bytes = std::fs::read(&file).with_context(|| format!("bag {}", file.display()))?;
            let bag = touch_locator::bag::read::read_bag(&bytes).map_err(|e| unreadable(&file, e))?;
            print!("{}", touch_locator::bag::info::describe(&bag, bytes.len()));
            Ok(())
        }
        Command::Replay { file, allow_truncated } => run_replay(&file, allow_truncated),
        Command::Soak(args) => run_soak(args),
        Command::Params => {
            print!("{}", touch_locator::params::params_file_text());
            Ok(())
        }
        Command::Plot(args) => run_plot(args),
        Command::Book(args) => run_book(args),
    }
}

fn run_book(args: BookArgs) -> Result<()> {
    let opts = touch_locator::tools::book::BookOptions {
        map: args.map,
        maps_dir: args.maps_dir,
        candidates: args.candidates as usize,
        min_cells: args.min_cells,
        deep: (args.deep_cells > 0).then_some(touch_locator::map::Deep {
            cells: args.deep_cells,
            candidates: args.deep_candidates as usize,
            inner: args.deep_inner as usize,
        }),
        check: args.check,
    };
    touch_locator::tools::book::run(&opts)
}

fn run_plot(args: PlotArgs) -> Result<()> {
    use touch_locator::plot;
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    if let Some(file) = &args.file {
        let bytes = std::fs::read(file).with_context(|| format!("bag {}", file.display()))?;
        let bag = touch_locator::bag::read::read_bag(&bytes).map_err(|e| unreadable(file, e))?;
        for p in plot::bag::plot_bag(&bag, &args.out)? {
            println!("{}", p.display());
        }
        return Ok(());
    }
    if let Some(json) = &args.bench {
        let text = std::fs::read_to_string(json).with_context(|| format!("reading {}", json.display()))?;
        for p in plot::plot_bench_json(&text, &args.out)? {
            println!("{}", p.display());
        }
        return Ok(());
    }
    let Some(scenario) = bench::scenarios().into_iter().find(|s| s.name == args.scenario) else {
        bail!("unknown scenario {:?}", args.scenario);
    };
    let path = Map::resolve(&args.map, &args.maps_dir);
    let map = Arc::new(Map::load(&path).with_context(|| format!("loading map {}", path.display()))?);
    let mut params = SearchParams { strategy: args.strategy, ..SearchParams::default() };
    if args.strategy == StrategyKind::Random {
        params.max_touches = params.max_touches.max(100_000);
    }
    let steps = plot::record_trial(&map, &scenario, &params, args.seed, args.trial)?;
    let title = format!("{} {}", map.name, args.strategy.as_str());
    let mut summary = String::from("k\tcontact_cell\tcandidate_cells\tp_e\n");
    for st in &steps {
        let p = plot::render_step(&map, st, &title, &args.out)?;
        println!("{}", p.display());
        summary += &format!("{}\t{:?}\t{}\t{:?}\n", st.k, st.contacts.last(), st.candidate_cells, st.pe);
    }
    std::fs::write(args.out.join("steps.txt"), summary)?;
    Ok(())
}

fn run_replay(file: &std::path::Path, allow_truncated: bool) -> Result<()> {
    let bytes = std::fs::read(file).with_context(|| format!("bag {}", file.display()))?;
    let bag = touch_locator::bag::read::read_bag(&bytes).map_err(|e| unreadable(file, e))?;
    let report = touch_locator::bag::replay::replay(&bag).map_err(|e| unreadable(file, e))?;
    println!("{}", report.summary());
    if !report.matched() || (report.truncated.is_some() && !allow_truncated) {
        std::process::exit(1);
    }
    Ok(())
}

/// A bag the tools cannot read (corrupt, or not a bag): said on stderr, exit 2.
fn unreadable(file: &std::path::Path, e: touch_locator::bag::BagError) -> anyhow::Error {
    eprintln!("Error: {}: {e}", file.display());
    std::process::exit(2)
}

/// Re-executes in a private, loopback-only network namespace unless already in one, so that
/// DDS stays on this machine.
fn ensure_private_netns(what: &str) -> Result<()> {
    use touch_locator::tools::demo;
    if !demo::in_private_netns() {
        if !nix_is_root() {
            bail!("{what} opens DDS participants and runs only in a private network namespace: run it as root (it makes one) or under netns-run");
        }
        let status = demo::reexec_in_private_netns()?;
        std::process::exit(status.code().unwrap_or(1));
    }
    Ok(())
}

fn run_bench_latency(args: BenchLatencyArgs) -> Result<()> {
    use touch_locator::tools::latency;
    ensure_private_netns("bench-latency")?;
    let opts = latency::LatencyOptions {
        contacts: args.contacts,
        force_n: args.force,
        maps_dir: touch_locator::ros::resource::find_resource(&args.maps_dir),
        node_params: args.params,
        timeout: std::time::Duration::from_secs_f64(args.timeout_s),
    };
    let report = runtime()?.block_on(latency::run_latency(opts))?;
    latency::print_report(&report);
    Ok(())
}

fn run_demo(args: DemoArgs) -> Result<()> {
    use touch_locator::tools::demo;
    ensure_private_netns("the demo")?;
    let opts = demo::DemoOptions {
        map: args.map,
        maps_dir: touch_locator::ros::resource::find_resource(&args.maps_dir),
        strategy: args.strategy,
        seed: args.seed,
        unknown_height: args.unknown_height,
        time_scale: args.time_scale,
        sim_args: args
            .fault
            .iter()
            .flat_map(|f| ["--fault".to_string(), f.clone()])
            .chain(
                (args.yaw_error_deg != 0.0)
                    .then(|| ["--yaw-error".to_string(), args.yaw_error_deg.to_radians().to_string()])
                    .into_iter()
                    .flatten(),
            )
            .collect(),
        yaw_uncertainty_rad: args.yaw_uncertainty_deg.to_radians(),
        node_params: args.params,
        max_touches: args.max_touches,
        cancel_after: args.cancel_after,
        log_file: (!args.verbose && std::env::var_os("RUST_LOG").is_none()).then(|| {
            let stamp = touch_locator::bag::record::utc_stamp(
                std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64),
            );
            args.record_dir.join(format!("{stamp}_demo_{}.log", args.seed))
        }),
        record_dir: (!args.no_record).then_some(args.record_dir),
    };
    // A fault may end the goal elsewhere; a turn is for the yaw range to meet.
    let expect_hole = opts.cancel_after.is_none() && args.fault.is_none();
    let report = runtime()?.block_on(demo::run_demo(opts))?;
    demo::print_report(&report);
    if expect_hole && !report.inside_true_hole {
        bail!("the search did not end inside the true hole");
    }
    Ok(())
}

fn run_soak(args: SoakArgs) -> Result<()> {
    use touch_locator::tools::soak;
    ensure_private_netns("the soak run")?;
    let opts = soak::SoakOptions {
        goals: args.goals,
        seed: args.seed,
        maps_dir: touch_locator::ros::resource::find_resource(&args.maps_dir),
        out_dir: args.out,
        hog: args.hog,
    };
    std::fs::create_dir_all(&opts.out_dir).with_context(|| format!("soak folder {}", opts.out_dir.display()))?;
    let report = runtime()?.block_on(soak::run_soak(opts))?;
    soak::print_report(&report, args.goals);
    if !report.ok(args.goals) {
        bail!("the soak run failed");
    }
    Ok(())
}

fn nix_is_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("Uid:")).map(|l| l.split_whitespace().nth(1) == Some("0")))
        .unwrap_or(false)
}

fn runtime() -> Result<tokio::runtime::Runtime> {
    Ok(tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?)
}

/// Resolves once SIGINT or SIGTERM arrives.
async fn shutdown_signal() {
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = term => {}
    }
}

fn run_node(args: NodeArgs) -> Result<()> {
    let ros = touch_locator::params::parse_ros_args(&args.ros_args).map_err(anyhow::Error::msg)?;
    if !ros.user_args.is_empty() {
        bail!("unexpected arguments {:?}: ROS arguments go after --ros-args", ros.user_args);
    }
    let urdf = touch_locator::ros::resource::find_resource(&args.urdf);
    let cli = touch_locator::ros::node::NodeOptionsCli { ros, urdf, force_loopback: args.loopback };
    runtime()?.block_on(touch_locator::ros::node::run_node(cli, shutdown_signal()))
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
    opts.controller = args.controller;
    opts.base_height_m = args.base_height.unwrap_or(opts.base_height_m);
    opts.wrench_noise_n = args.wrench_noise.unwrap_or(opts.wrench_noise_n);
    opts.wrench_bias_n = three("wrench-bias", args.wrench_bias)?.unwrap_or(opts.wrench_bias_n);
    opts.initial_guess = three("initial-guess", args.initial_guess)?;
    runtime()?.block_on(run_sim(opts, ros, shutdown_signal()))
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
