#!/usr/bin/env bash
# Install what softgl's examples and tests need on Debian 12: a C compiler, Mesa's OSMesa
# (the reference the tests compare against), GLU, freeglut and libGL (the system libraries
# the GLUT tests link against before running on softgl), pkg-config, and Xvfb with the X fonts and Xlib
# headers (the GLX tests draw into X windows), the EGL headers and Mesa's EGL (the EGL tests build
# against them and compare with Mesa). Safe to run again: apt is
# skipped when everything is installed, and is only run as root. Then check for Rust.
set -euo pipefail

packages=(gcc g++ python3 libosmesa6-dev libglu1-mesa-dev libglut-dev libgl-dev libegl-dev libegl-mesa0 pkg-config xvfb xfonts-base libx11-dev)

missing=()
if command -v dpkg-query >/dev/null 2>&1; then
    for p in "${packages[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
            missing+=("$p")
        fi
    done
else
    echo "setup.sh: no dpkg-query (not Debian?); install ${packages[*]} or equivalents yourself" >&2
fi

if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" -eq 0 ]; then
        apt-get update
        apt-get install -y "${packages[@]}"
    else
        echo "setup.sh: missing packages: ${missing[*]}" >&2
        echo "setup.sh: run as root, or: sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
fi

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup.sh: cargo not found. softgl needs Rust 1.80 or newer (Debian 12's rustc is older):" >&2
    if [ -x "$HOME/.cargo/bin/cargo" ]; then
        echo "  it is installed in ~/.cargo/bin; run: . \"\$HOME/.cargo/env\"" >&2
    else
        echo "  curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y" >&2
        echo "  . \"\$HOME/.cargo/env\"" >&2
    fi
    exit 1
fi

echo "setup.sh: ok ($(cargo --version), $(cc --version | head -n 1))"
