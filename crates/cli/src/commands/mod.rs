//! One module per subcommand.

pub mod bench;
pub mod demo;
pub mod synth;
pub mod inspect;
