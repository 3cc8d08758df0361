//! The stage-1 fields: the SDF network (value + feature vector), the three colour heads and the background field.
//!
//! Fields own their shapes; parameters live in one `Vec<nn::Parameter>` owned by the model, so a single Adam and a
//! single checkpoint cover everything. Each field remembers the indices of its parameters in that list.

pub mod background;
pub mod heads;
pub mod reflect;
pub mod sdf;

pub use background::{BackgroundField, BackgroundWorkspace};
pub use heads::{ColourHeads, HeadOutputs, HeadWorkspace};
pub use sdf::{SdfField, SdfWorkspace};
