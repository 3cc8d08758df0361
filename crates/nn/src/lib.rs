//! Differentiable CPU compute engine: encodings, fused MLPs, activations, Adam and parameter storage.
//!
//! It knows nothing of rays or light.
