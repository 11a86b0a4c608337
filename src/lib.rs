//! touch_locator: find a hole by touching the object, from contact heights and a prior map
//! (Nemec, Simonič, Ude, "Active Touch Sensing for Robust Hole Detection in Assembly Tasks",
//! Sensors 2025).
//!
//! Layers, lowest first; a module uses only the layers below it (`tests/layers.rs` checks):
//! 1. [`rng`], [`tuning`], [`map`], [`kinematics`], [`msgs`]: foundations (pure).
//! 2. [`registration`], [`touch`]: which point to touch next and the guarded touch move (pure).
//! 3. [`session`] (one goal: both glued), [`bench`] (the seeded touch model, Table 1).
//! 4. [`params`]: the node's parameter table, from the core's tunables (pure).
//! 5. [`driver`]: everything between the wire and the session, sans-IO.
//! 6. [`bag`] (records and replays through the driver), [`plot`].
//! 7. [`ros`]: the node, a thin pump of the driver over DDS.
//! 8. [`sim`]: the simulated arm (plant physics, its ROS node, the pair harness).
//! 9. [`tools`]: the demo, the action client, the latency bench.
//!
//! No I/O and no clock below the pumps: the wall clock is read only in `ros`, `sim`'s node,
//! `tools`, the command line (`main.rs`, `cli`) and the bench's decision timing.

// A node driving an arm reports errors instead of panicking: no `unwrap` or `expect` outside
// tests (clippy fails the build on one).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod bag;
pub mod bench;
pub mod driver;
pub mod kinematics;
pub mod map;
pub mod msgs;
pub mod params;
pub mod plot;
pub mod registration;
pub mod rng;
pub mod ros;
pub mod session;
pub mod sim;
pub mod tools;
pub mod touch;
pub mod tuning;
