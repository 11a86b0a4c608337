//! The ROS 2 edge: the node (a thin pump of [`crate::driver`] over DDS) and the ros2-client
//! context, names and QoS it and the other participants use.

pub mod context;
pub mod controller;
pub mod graph;
pub mod node;
pub mod params;
pub mod resource;
