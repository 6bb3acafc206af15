//! The generated headers: they compile as C89/C99/C++98/C++11 with -Werror and their enum
//! values agree with the system's <GL/gl.h> (tools/check_headers.sh), and the generator's
//! output is what is committed (when the Khronos registry is beside the repository).

mod common;

use common::repo_root;
use std::process::Command;

#[test]
fn headers_compile_and_match_system_values() {
    let out =
        Command::new("sh").arg(repo_root().join("tools/check_headers.sh")).output().expect("run check_headers.sh");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    println!("{text}");
    assert!(out.status.success(), "tools/check_headers.sh failed:\n{text}");
}

#[test]
fn generated_files_are_up_to_date() {
    let root = repo_root();
    let shared = root.join("../shared");
    let (registry, glx, osmesa) =
        (shared.join("khronos/gl.xml"), shared.join("khronos/glx.xml"), shared.join("osmesa-functions.txt"));
    if !registry.exists() || !glx.exists() || !osmesa.exists() {
        eprintln!("SKIP: ../shared/khronos/gl.xml not found; cannot regenerate");
        return;
    }
    let tmp = common::out_dir("generated");
    for d in ["tools", "include/GL", "src/gl", "src/capi"] {
        std::fs::create_dir_all(tmp.join(d)).unwrap();
    }
    std::fs::copy(root.join("tools/gen_gl.py"), tmp.join("tools/gen_gl.py")).unwrap();
    let st = Command::new("python3")
        .current_dir(&tmp)
        .arg("tools/gen_gl.py")
        .arg("--registry")
        .arg(&registry)
        .arg("--glx-registry")
        .arg(&glx)
        .arg("--osmesa-list")
        .arg(&osmesa)
        .status()
        .expect("run python3 tools/gen_gl.py");
    assert!(st.success(), "generator failed");
    for f in [
        "include/GL/gl.h",
        "include/GL/glext.h",
        "include/GL/osmesa.h",
        "src/gl/enums.rs",
        "src/capi/attrib_gen.rs",
        "src/capi/ext_gen.rs",
        "src/capi/gles1_gen.rs",
    ] {
        let a = std::fs::read(root.join(f)).unwrap();
        let b = std::fs::read(tmp.join(f)).unwrap();
        assert!(a == b, "{f} differs from the generator's output: run python3 tools/gen_gl.py");
    }
}
