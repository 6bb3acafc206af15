//! Provides the drop-in library names: target/<profile>/dropin/ gets libOSMesa.so.8,
//! libOSMesa.so, libGL.so.1 and libGL.so as symlinks to ../libsoftgl.so, so that a program
//! linked against Mesa's libOSMesa or libGL runs on softgl with
//! `LD_LIBRARY_PATH=target/release/dropin`. The links resolve once `cargo build` has placed
//! libsoftgl.so in target/<profile>/.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let Some(out) = std::env::var_os("OUT_DIR") else { return };
    // OUT_DIR is <target>/<profile>/build/softgl-<hash>/out.
    let Some(profile_dir) = PathBuf::from(out).ancestors().nth(3).map(PathBuf::from) else { return };
    let dropin = profile_dir.join("dropin");
    if std::fs::create_dir_all(&dropin).is_err() {
        return;
    }
    #[cfg(unix)]
    for name in ["libOSMesa.so.8", "libOSMesa.so", "libGL.so.1", "libGL.so"] {
        let link = dropin.join(name);
        let _ = std::fs::remove_file(&link);
        let _ = std::os::unix::fs::symlink("../libsoftgl.so", &link);
    }
}
