//! The `touch_locator` command line: parses arguments and hands over to the library.

// A node driving an arm reports errors instead of panicking: no `unwrap` or `expect` outside
// tests (clippy fails the build on one).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

mod cli;

use anyhow::Result;
use clap::{Parser, Subcommand};
use cli::bench::BenchArgs;
use cli::dds::{BenchLatencyArgs, DemoArgs, NodeArgs, SimArgs, SoakArgs};
use cli::files::{BagCommand, BookArgs, PlotArgs};
use std::path::PathBuf;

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
        Command::Bench(args) => cli::bench::run_bench(args),
        Command::Node(args) => cli::dds::run_node(args),
        Command::Demo(args) => cli::dds::run_demo(args),
        Command::Sim(args) => cli::dds::run_sim_command(args),
        Command::BenchLatency(args) => cli::dds::run_bench_latency(args),
        Command::Bag(BagCommand::Info { file }) => cli::files::run_bag_info(&file),
        Command::Replay { file, allow_truncated } => cli::files::run_replay(&file, allow_truncated),
        Command::Soak(args) => cli::dds::run_soak(args),
        Command::Params => {
            print!("{}", touch_locator::params::params_file_text());
            Ok(())
        }
        Command::Plot(args) => cli::files::run_plot(args),
        Command::Book(args) => cli::files::run_book(args),
    }
}
