//! The ROS 2 edge: message mirrors and the node's parameters, adapted to ros2-client.
//! `client`, `context`, `demo`, `latency` and `node` open DDS participants; the rest is pure.

pub mod client;
pub mod context;
pub mod demo;
pub mod goal;
pub mod latency;
pub mod msgs;
pub mod node;
pub mod params;
pub mod recording;
pub mod route;
