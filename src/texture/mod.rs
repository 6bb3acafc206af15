//! Texturing (3.8): texture objects and images, formats and uploads, sampling, environments.
//! Being built; not yet wired into the pipeline.
