//! The command line's subcommands (bin-local): each one's arguments and the code that hands
//! them to the library, grouped by what they touch.

pub mod bench;
pub mod dds;
pub mod files;
