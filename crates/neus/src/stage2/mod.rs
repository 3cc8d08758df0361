//! Stage 2 of Factored-NeuS: light visibility and indirect illumination distilled from the frozen stage-1 model
//! (METHOD.md §2).

pub mod config;
pub mod decode;
pub mod fields;
pub mod march;
pub mod sampler;
pub mod targets;
pub mod train;
pub mod transport;

pub use fields::{FieldWorkspace, IndirectField, Stage2Fields, VisibilityField};
pub use march::{MarchOutputs, march_secondary};
pub use targets::{TargetPool, build_pool};
pub use train::{Stage2StepRecord, Stage2Trainer};
pub use transport::Stage2Transport;
