//! The simulated FR3: [`plant`] is the pure physics of a probe on a Cartesian impedance
//! controller touching the object of a map (no clock, no I/O); [`node`] drives it as a ROS 2
//! node (`touch_locator sim`), its pure parts (ticks, faults, messages) kept apart from DDS;
//! [`pair`] steps the node's driver against the simulated arm on a fake clock (the tests' harness).

pub mod node;
pub mod pair;
pub mod plant;

pub use plant::{Placement, Plant, PlantConfig, PlantError, Truth, Wrench};
