//! touch_locator: find a hole by touching the object, from contact heights and a prior map
//! (Nemec, Simonič, Ude, "Active Touch Sensing for Robust Hole Detection in Assembly Tasks",
//! Sensors 2025).
//!
//! The pure core: [`map`] (the prior map), [`registration`] (which point to touch next, what
//! each touch tells), [`bench`] (a seeded touch model and the Table 1 benchmark). No I/O and
//! no clock inside the core; drivers feed it.

pub mod bench;
pub mod kinematics;
pub mod map;
pub mod registration;
pub mod rng;
pub mod ros;

pub mod sim;
pub mod touch;
