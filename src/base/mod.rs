//! The bottom layer: what every stage shares and nothing above it owns. It imports no other
//! module of the crate but `gl`, so any stage may use it without an import running back up
//! the pipeline (tools/check_layers.py).

pub mod cpu;
pub mod debug;
pub mod geom;
pub mod light;
pub mod limits;
