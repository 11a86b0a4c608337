//! Tools above the node and the sim: the demo (a whole simulated search), the action client
//! the demo and the tests use, the contact-stop latency bench and the soak run. They open DDS participants
//! (all but `book`, which builds a map's opening book).

pub mod book;
pub mod client;
pub mod demo;
pub mod latency;
pub mod soak;
