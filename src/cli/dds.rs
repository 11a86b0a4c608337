//! The commands that open DDS participants: `node`, `sim`, `demo`, `soak` and
//! `bench-latency` (all but the node in a private, loopback-only network namespace).

use anyhow::{bail, Context, Result};
use std::path::PathBuf;
use touch_locator::map::Map;
use touch_locator::params::parse_ros_args;
use touch_locator::sim::node::{run_sim, Fault, SimOptions};

#[derive(clap::Args)]
pub struct BenchLatencyArgs {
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
pub struct DemoArgs {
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
pub struct SoakArgs {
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
pub struct NodeArgs {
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
pub struct SimArgs {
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

pub fn run_bench_latency(args: BenchLatencyArgs) -> Result<()> {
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

pub fn run_demo(args: DemoArgs) -> Result<()> {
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

pub fn run_soak(args: SoakArgs) -> Result<()> {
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

pub fn run_node(args: NodeArgs) -> Result<()> {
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

pub fn run_sim_command(args: SimArgs) -> Result<()> {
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
