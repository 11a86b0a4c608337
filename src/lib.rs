//! touch_locator: find a hole by touching the object, from contact heights and a prior map
//! (Nemec, Simonič, Ude, "Active Touch Sensing for Robust Hole Detection in Assembly Tasks",
//! Sensors 2025).
//!
//! The pure core: [`map`] (the prior map), [`registration`] (which point to touch next, what
//! each touch tells), [`touch`] (the guarded touch move), [`session`] (one goal: both glued),
//! [`kinematics`] (FR3 forward/inverse kinematics), [`bench`] (a seeded touch model and the
//! Table 1 benchmark), [`sim`] (the simulated arm's physics). No I/O and no clock inside; the
//! drivers feed them: [`ros`] (the ROS 2 node and simulated FR3 over DDS).

pub mod bag;
pub mod bench;
pub mod kinematics;
pub mod map;
pub mod plot;
pub mod registration;
pub mod rng;
pub mod ros;
pub mod session;
pub mod sim;
pub mod touch;
