//! One module per subcommand.

pub mod bench;
pub mod bench_stage1;
pub mod demo;
pub mod eval;
pub mod export;
pub mod inspect;
pub mod prepare;
pub mod relight;
pub mod render;
pub mod synth;
pub mod train;
pub mod view;
