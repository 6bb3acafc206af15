//! softgl-fuzz as a library: the call-stream generator and its memory machinery, for the
//! `softgl-fuzz` driver (src/main.rs) and the libFuzzer target (tools/fuzz/fuzz). See
//! docs/FUZZING.md.

pub mod gen;
pub mod lib_gl;
pub mod pixel;
pub mod sys;
#[rustfmt::skip]
pub mod table;
