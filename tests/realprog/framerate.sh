#!/usr/bin/env bash
# Real programs' frame rates on softgl and on Mesa llvmpipe (2 threads), issue 24: each program
# runs for SECONDS under a private Xvfb, once per mode per round, the modes alternated
# (softgl, mesa, softgl, mesa, ...) so that a machine-wide slowdown hits both; frames are its
# glXSwapBuffers / eglSwapBuffers calls, counted by tests/egl/hack_shim.c (LD_PRELOAD). Prints
# the median frames per second of each mode and the ratio of softgl's time per frame to
# llvmpipe's (below 1: softgl faster), and writes target/realprog/framerate.tsv.
#   softgl  LD_LIBRARY_PATH = target/release/dropin (libGL.so.1 and libEGL.so.1 are softgl's)
#   mesa    the system libraries with LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2
# The programs: mesa-utils' glxgears (its own 300x300 window, and -fullscreen), and
# xscreensaver's GL hacks (EGL, unmodified: they ask for an OpenGL ES config and bind desktop
# GL, which softgl's configs serve; -root, -delay 0 so that the hack's own frame pacing does
# not cap both sides). Frame counts only: the animations depend on
# time, so images are not compared here (the compare tests and the sweep hold the error).
# Usage: bash tests/realprog/framerate.sh [-t SECONDS] [-r ROUNDS] [program ...]
#   program: glxgears | glxgears-fullscreen | an xscreensaver hack name (e.g. gears, atlantis)
# Needs: apt-get install -y mesa-utils xscreensaver-gl xscreensaver-gl-extra xvfb; cargo build --release.
set -uo pipefail
cd "$(dirname "$0")/../.."
secs=5 rounds=3
while getopts "t:r:" o; do
    case $o in t) secs=$OPTARG ;; r) rounds=$OPTARG ;; *) sed -n 2,20p "$0"; exit 2 ;; esac
done
shift $((OPTIND - 1))
dropin=$PWD/target/release/dropin
out=$PWD/target/realprog
mkdir -p "$out"
[ -e "$dropin/libGL.so.1" ] || { echo "build first: cargo build --release" >&2; exit 2; }
cc -O1 -shared -fPIC -o "$out/hack_shim.so" tests/egl/hack_shim.c -ldl || exit 2
hackdir=/usr/libexec/xscreensaver
if [ $# -gt 0 ]; then
    progs=("$@")
else
    progs=(glxgears glxgears-fullscreen)
    for h in gears atlantis superquadrics pipes moebius sproingies glplanet lament; do
        [ -x "$hackdir/$h" ] && progs+=("$h")
    done
fi

Xvfb -displayfd 3 -br -noreset -screen 0 800x600x24 -nolisten tcp 3>"$out/display" >"$out/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null' EXIT
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
export DISPLAY=":$(tr -dc 0-9 <"$out/display")"
sleep 0.5

command_of() { # program -> the command line
    case $1 in
        glxgears) echo glxgears ;;
        glxgears-fullscreen) echo glxgears -fullscreen ;;
        *) echo "$hackdir/$1 -root -delay 0" ;;
    esac
}

run_one() { # mode program -> frames per second (0 if it drew none)
    local mode=$1 prog=$2 frames="$out/frames" env=()
    rm -f "$frames"
    case $mode in
        softgl) env=(LD_LIBRARY_PATH="$dropin") ;;
        mesa) env=(LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2) ;;
    esac
    # shellcheck disable=SC2046
    env "${env[@]}" LD_PRELOAD="$out/hack_shim.so" HACK_FRAMES="$frames" \
        $(command_of "$prog") >"$out/$prog.$mode.log" 2>&1 &
    local pid=$!
    sleep "$secs"
    kill $pid 2>/dev/null
    wait $pid 2>/dev/null
    local n
    n=$(tr -dc 0-9 <"$frames" 2>/dev/null); n=${n:-0}
    awk -v n="$n" -v s="$secs" 'BEGIN { printf "%.1f", n / s }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

printf 'program\tsoftgl_fps\tmesa_fps\ttime_ratio\n' >"$out/framerate.tsv"
printf '%-22s %12s %12s %12s\n' program "softgl fps" "llvmpipe fps" "time ratio"
for p in "${progs[@]}"; do
    s=() m=()
    for ((r = 0; r < rounds; r++)); do
        s+=("$(run_one softgl "$p")")
        m+=("$(run_one mesa "$p")")
    done
    sm=$(printf '%s\n' "${s[@]}" | median)
    mm=$(printf '%s\n' "${m[@]}" | median)
    ratio=$(awk -v s="$sm" -v m="$mm" 'BEGIN { if (s > 0 && m > 0) printf "%.2f", m / s; else print "-" }')
    printf '%s\t%s\t%s\t%s\n' "$p" "$sm" "$mm" "$ratio" >>"$out/framerate.tsv"
    printf '%-22s %12s %12s %12s   (softgl %s; llvmpipe %s)\n' "$p" "$sm" "$mm" "$ratio" "${s[*]}" "${m[*]}"
done
echo "time ratio = softgl's time per frame / llvmpipe's (below 1: softgl faster); $rounds rounds of ${secs}s, medians"
