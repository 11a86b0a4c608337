//! The simulated FR3: pure physics of a probe on a Cartesian impedance controller touching
//! the object of a map. No clock and no I/O; a driver steps it and carries its state to ROS.

pub mod plant;

pub use plant::{Placement, Plant, PlantConfig, PlantError, Truth, Wrench};
