//! The ROS 2 edge: message mirrors and the node's parameters, adapted to ros2-client.
//! Pure parts only; nothing here opens a DDS participant.

pub mod context;
pub mod demo;
pub mod goal;
pub mod msgs;
pub mod node;
pub mod params;
pub mod recording;
pub mod route;
