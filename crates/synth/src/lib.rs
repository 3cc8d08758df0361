//! A small physically based path tracer that renders datasets with full ground truth.
