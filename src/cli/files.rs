//! The commands over files, no DDS: `book`, `plot`, `bag info` and `replay`.

use anyhow::{bail, Context, Result};
use std::path::PathBuf;
use std::sync::Arc;
use touch_locator::bench;
use touch_locator::map::Map;
use touch_locator::registration::{SearchParams, StrategyKind};

#[derive(clap::Args)]
pub struct BookArgs {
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
pub struct PlotArgs {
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

#[derive(clap::Subcommand)]
pub enum BagCommand {
    /// Topics with types and counts, duration, the goal and the result.
    Info { file: PathBuf },
}

/// `bag info`: the bag's topics, duration, goal and result.
pub fn run_bag_info(file: &std::path::Path) -> Result<()> {
    let bytes = std::fs::read(file).with_context(|| format!("bag {}", file.display()))?;
    let bag = touch_locator::bag::read::read_bag(&bytes).map_err(|e| unreadable(file, e))?;
    print!("{}", touch_locator::bag::info::describe(&bag, bytes.len()));
    Ok(())
}

pub fn run_book(args: BookArgs) -> Result<()> {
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

pub fn run_plot(args: PlotArgs) -> Result<()> {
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

pub fn run_replay(file: &std::path::Path, allow_truncated: bool) -> Result<()> {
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
