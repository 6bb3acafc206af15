#!/usr/bin/env bash
# Debian's xscreensaver GL hacks (xscreensaver-gl, xscreensaver-gl-extra: EGL programs) on
# softgl and on Mesa, each drawing on the root window of a private Xvfb for a few seconds:
#   softgl        LD_LIBRARY_PATH = target/release/dropin (libEGL.so.1 and libGL.so.1 are softgl's)
#   glvnd         the system libglvnd libEGL.so.1 / libGL.so.1 with softgl as the EGL vendor
#                 (__EGL_VENDOR_LIBRARY_FILENAMES, no LD_LIBRARY_PATH)
#   mesa          the system libEGL (Mesa, llvmpipe)
# and with MODES="softgl+glbit glvnd+glbit ..." also the runs with tests/egl/hack_shim.c
# turning the hacks' eglChooseConfig request for EGL_OPENGL_ES_BIT into EGL_OPENGL_BIT
# (needed before softgl's configs carried the ES bit; measurement only).
# A run "draws" when the root window has non-black pixels after the time; "crash" when the
# hack died of a signal, "exit N" when it exited by itself. Frames are eglSwapBuffers calls
# (counted by the shim in every mode). Writes target/xscreensaver/results.tsv and prints a
# summary. Needs: apt-get install -y xscreensaver-gl xscreensaver-gl-extra xvfb; cargo build --release.
# Usage: bash tests/egl/xscreensaver.sh [-d DISPLAY_NUMBER] [-n SAMPLE] [-t SECONDS] [hack ...]
set -uo pipefail
cd "$(dirname "$0")/../.."
disp=63 sample=20 secs=4
while getopts "d:n:t:" o; do
    case $o in d) disp=$OPTARG ;; n) sample=$OPTARG ;; t) secs=$OPTARG ;; *) exit 2 ;; esac
done
shift $((OPTIND - 1))
hackdir=/usr/libexec/xscreensaver
dropin=$PWD/target/release/dropin
out=$PWD/target/xscreensaver
mkdir -p "$out"
[ -e "$dropin/libEGL.so.1" ] || { echo "build first: cargo build --release" >&2; exit 2; }
cc -O1 -o "$out/xgrab" tests/egl/xgrab.c -lX11 || exit 2
cc -O1 -shared -fPIC -o "$out/hack_shim.so" tests/egl/hack_shim.c -ldl || exit 2

if [ $# -gt 0 ]; then
    hacks=("$@")
else
    mapfile -t all < <(for f in "$hackdir"/*; do
        [ -x "$f" ] && head -c 4 "$f" | grep -q ELF && readelf -d "$f" 2>/dev/null | grep -q 'libEGL' && basename "$f"
    done)
    # An even spread over the alphabetical list.
    hacks=()
    n=${#all[@]}
    for ((i = 0; i < sample && i < n; i++)); do hacks+=("${all[$((i * n / sample))]}"); done
    echo "${#all[@]} EGL hacks installed; sample of ${#hacks[@]}"
fi

Xvfb ":$disp" -br -noreset -screen 0 320x240x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null' EXIT
export DISPLAY=":$disp"
for _ in $(seq 50); do "$out/xgrab" >/dev/null 2>&1 && break; sleep 0.1; done

run_one() { # mode hack -> "status<TAB>frames<TAB>lit"
    local mode=$1 hack=$2 frames="$out/frames" env=()
    rm -f "$frames"
    "$out/xgrab" clear
    case $mode in
        softgl) env=(LD_LIBRARY_PATH="$dropin") ;;
        softgl+glbit) env=(LD_LIBRARY_PATH="$dropin" HACK_GL_BIT=1) ;;
        glvnd) env=(__EGL_VENDOR_LIBRARY_FILENAMES="$dropin/glvnd/egl_vendor.d/50_softgl.json") ;;
        glvnd+glbit) env=(__EGL_VENDOR_LIBRARY_FILENAMES="$dropin/glvnd/egl_vendor.d/50_softgl.json" HACK_GL_BIT=1) ;;
        mesa) env=(LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe) ;;
    esac
    env "${env[@]}" LD_PRELOAD="$out/hack_shim.so" HACK_FRAMES="$frames" \
        "$hackdir/$hack" -root >"$out/$hack.$mode.log" 2>&1 &
    local pid=$! status
    for ((k = 0; k < secs * 10; k++)); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
    local lit
    lit=$("$out/xgrab" | cut -d' ' -f1)
    if kill -0 $pid 2>/dev/null; then
        kill $pid; wait $pid 2>/dev/null
        status=running
    else
        wait $pid; local rc=$?
        if [ $rc -gt 128 ]; then status="crash($((rc - 128)))"; else status="exit($rc)"; fi
    fi
    [ "${lit:-0}" -gt 0 ] && status="draws/$status" || status="black/$status"
    printf '%s\t%s\t%s' "$status" "$(f=$(tr -dc 0-9 <"$frames" 2>/dev/null); echo "${f:-0}")" "${lit:-0}"
}

modes=(${MODES:-softgl glvnd mesa})
printf 'hack\tmode\tstatus\tframes\tlit_pixels\n' >"$out/results.tsv"
for h in "${hacks[@]}"; do
    for mode in "${modes[@]}"; do
        r=$(run_one "$mode" "$h")
        printf '%s\t%s\t%s\n' "$h" "$mode" "$r" | tee -a "$out/results.tsv"
    done
done
echo "== summary (of ${#hacks[@]}; frames in ${secs}s)"
for mode in "${modes[@]}"; do
    awk -F'\t' -v m="$mode" '$2 == m { n++; if ($3 ~ /^draws/) d++; if ($3 ~ /crash/) c++; f += $4 }
        END { printf "%-13s draws %d of %d, crashes %d, frames %d\n", m, d, n, c, f }' "$out/results.tsv"
done
# Frame-rate ratio per hack where both draw (softgl frames / Mesa frames).
awk -F'\t' '$2 == "softgl" && $3 ~ /^draws/ { s[$1] = $4 } $2 == "mesa" && $3 ~ /^draws/ { m[$1] = $4 }
    END { for (h in s) if (h in m && m[h] > 0) printf "ratio %s %.2f (%d / %d frames)\n", h, s[h] / m[h], s[h], m[h] }' "$out/results.tsv" | sort
