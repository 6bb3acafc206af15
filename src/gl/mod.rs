//! GL types and enum values. `enums.rs` is generated from the Khronos registry by
//! `tools/gen_gl.py`; do not edit it by hand.
pub mod enums;
pub mod types;

pub use enums::*;
pub use types::*;
