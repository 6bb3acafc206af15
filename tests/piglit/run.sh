#!/usr/bin/env bash
# Run piglit's GL 1.x set (the tests that apply to an OpenGL 1.0-1.5 implementation without
# GLSL: the GL 1.0-1.5 groups, the extension groups whose functionality is core in 1.5, the
# groups of the framebuffer-object (multisample too), pixel-buffer-object, rectangle-texture, S3TC, buffer-mapping,
# buffer-copy, point-sprite, texture-swizzle, texture-sRGB and framebuffer-sRGB extensions softgl
# lists, GLX)
# on softgl's libGL.so.1 under Xvfb, and compare with tests/piglit/expected.tsv: a test
# recorded as passing that no longer passes, or any new crash, fails the run.
#
# usage: tests/piglit/run.sh [--update] [-d DISPLAY_NUM] [-j JOBS] [-t REGEX]...
#   --update   rewrite expected.tsv from this run's results (after a change that is meant
#              to change them; review the diff)
#   -d N       use display :N (an X server already answering there, or an Xvfb started on it);
#              default: an Xvfb of its own on a display no other server holds
#   -t REGEX   run only the tests matching REGEX (no comparison for the rest)
# Needs: piglit and xvfb (apt-get install -y piglit xvfb), target/release/libsoftgl.so
# (cargo build --release). Results: target/piglit/softgl/ (piglit's results.json.bz2).
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=tests/piglit
UPDATE=0; DNUM=""; JOBS=2; INC=()
while [ $# -gt 0 ]; do
  case $1 in
    --update) UPDATE=1;;
    -d) DNUM=$2; shift;;
    -j) JOBS=$2; shift;;
    -t) INC+=("$2"); shift;;
    *) sed -n '2,16p' "$0"; exit 2;;
  esac
  shift
done
command -v piglit >/dev/null || { echo "piglit not installed: apt-get install -y piglit xvfb" >&2; exit 1; }
LIB=$PWD/target/release/libsoftgl.so
[ -e "$LIB" ] || { echo "$LIB missing: cargo build --release" >&2; exit 1; }
GLDIR=$PWD/target/piglit/gl
mkdir -p "$GLDIR"
ln -sf "$LIB" "$GLDIR/libGL.so.1"
OUT=$PWD/target/piglit/softgl
rm -rf "$OUT"

FULL=0
if [ ${#INC[@]} -eq 0 ]; then
  FULL=1
  INC=('^spec@!opengl 1\.[0-5]@'
       '^spec@(arb_multisample|arb_texture_cube_map|arb_texture_compression|arb_depth_texture|arb_occlusion_query|arb_vertex_buffer_object|arb_point_parameters|arb_texture_env_crossbar|ext_texture_env_combine|ext_fog_coord|ext_texture_lod_bias|sgis_generate_mipmap)@'
       '^spec@(ext_framebuffer_object|arb_framebuffer_object|ext_packed_depth_stencil|ext_framebuffer_blit|ext_framebuffer_multisample|arb_pixel_buffer_object|arb_texture_rectangle|ext_texture_compression_s3tc)@'
       '^spec@(arb_map_buffer_range|arb_copy_buffer)@'
       '^spec@(arb_point_sprite|ext_texture_swizzle|ext_texture_srgb|arb_framebuffer_srgb)@'
       '^spec@!opengl 2\.0@stencil-twoside$'
       '^glx@' '^security@' '^hiz@' '^object namespace pollution@')
fi
ARGS=()
for r in "${INC[@]}"; do ARGS+=(-t "$r"); done

# Whether an X server accepts connections on display :$1's socket (a socket file left by a
# server that is gone refuses them).
x_alive() {
  python3 -c 'import socket, sys; s = socket.socket(socket.AF_UNIX); s.settimeout(5); s.connect(sys.argv[1])' \
    "/tmp/.X11-unix/X$1" 2>/dev/null
}
XPID=""
XLOG=$PWD/target/piglit/xvfb.log
# -noreset: piglit closes its display and reopens it after its first context attempt
# (a 3.1 core context) fails, as it does on a GL 1.x library; a resetting server drops
# that second connection.
XARGS=(-screen 0 1024x768x24 -nolisten tcp -noreset)
if [ -n "$DNUM" ] && x_alive "$DNUM"; then
  echo "piglit: using the X server already answering on :$DNUM" >&2
else
  if [ -n "$DNUM" ]; then
    # A lock and socket left by a server that was killed would make Xvfb refuse the display.
    rm -f "/tmp/.X$DNUM-lock" "/tmp/.X11-unix/X$DNUM"
    Xvfb ":$DNUM" "${XARGS[@]}" >"$XLOG" 2>&1 &
    XPID=$!
  else
    # -displayfd: Xvfb takes the first display no other server holds and writes its number,
    # so a server of someone else's (another run, a desktop, a CI service) is never used.
    DFILE=$PWD/target/piglit/display
    rm -f "$DFILE"
    Xvfb -displayfd 3 "${XARGS[@]}" 3>"$DFILE" >"$XLOG" 2>&1 &
    XPID=$!
    for _ in $(seq 200); do
      [ -s "$DFILE" ] && break
      kill -0 $XPID 2>/dev/null || break
      sleep 0.1
    done
    DNUM=$(tr -dc 0-9 <"$DFILE" 2>/dev/null || true)
  fi
  trap 'kill $XPID 2>/dev/null || true' EXIT
  for _ in $(seq 200); do
    [ -n "$DNUM" ] && x_alive "$DNUM" && break
    kill -0 $XPID 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "$DNUM" ] || ! x_alive "$DNUM"; then
    echo "piglit: Xvfb ${DNUM:+:$DNUM }did not come up; its log:" >&2
    cat "$XLOG" >&2
    exit 1
  fi
  echo "piglit: Xvfb on :$DNUM" >&2
fi
export DISPLAY=:$DNUM
start=$(date +%s)
# piglit's exit status says whether it ran, not whether tests passed.
env PIGLIT_PLATFORM=glx LD_LIBRARY_PATH="$GLDIR" \
  piglit run -p glx -j "$JOBS" --timeout 60 -o -n softgl "${ARGS[@]}" opengl "$OUT" >"$OUT.log" 2>&1 || {
    tail -20 "$OUT.log" >&2; echo "piglit run failed" >&2; exit 1; }
echo "piglit: $(( $(date +%s) - start )) s" >&2
if ! x_alive "$DNUM"; then
  # Every test after the server went away fails: say so, or the regressions read as softgl's.
  echo "piglit: the X server on :$DNUM is gone after the run; its log:" >&2
  cat "$XLOG" >&2 2>/dev/null || true
fi

if [ $UPDATE = 1 ]; then
  [ $FULL = 1 ] || { echo "--update needs the full set (no -t)" >&2; exit 2; }
  python3 $HERE/compare.py --write $HERE/expected.tsv "$OUT"
else
  python3 $HERE/compare.py $HERE/expected.tsv "$OUT" $([ $FULL = 1 ] || echo --partial)
fi
# Every test that passes on Mesa and not on softgl has a recorded reason (tests/piglit/reasons.tsv;
# the table in docs/COVERAGE.md is `differences.py --markdown`).
if [ $FULL = 1 ]; then python3 $HERE/differences.py "$OUT" >/dev/null; fi
