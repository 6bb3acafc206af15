#!/bin/sh
# Check the generated headers in include/GL (run from anywhere; exits non-zero on any problem):
#  1. a small program including our gl.h, glext.h and osmesa.h compiles with -Werror as
#     C89/C99 (gcc -pedantic-errors) and C++98/C++11 (g++ -pedantic-errors), with and
#     without GL_GLEXT_PROTOTYPES;
#  2. every GL_* value our headers define that the system <GL/gl.h> (+ the glext.h it
#     includes) also defines is the same: one program includes ONLY the system header,
#     one only ours, both print the values, and the outputs are compared.
set -eu
export LC_ALL=C
ROOT=$(cd "$(dirname "$0")/.." && pwd)
INC="$ROOT/include"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail=0

cat > "$TMP/use.c" <<'EOF'
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
int main(void)
{
    GLint64 i64 = 0; GLuint64 u64 = 0; GLsync sync = 0; GLhalf half = 0; GLhandleARB h = 0;
    PFNGLTEXIMAGE3DPROC teximage3d = 0; PFNGLDEBUGMESSAGECALLBACKPROC debugcb = 0;
    OSMESAproc proc = 0; OSMesaContext ctx = 0;
    (void)i64; (void)u64; (void)sync; (void)half; (void)h; (void)teximage3d; (void)debugcb;
    (void)proc; (void)ctx;
    return (sizeof(GLint64) == 8 && sizeof(GLuint64) == 8 && GL_TEXTURE_3D == 0x806F
            && OSMESA_RGBA == GL_RGBA) ? 0 : 1;
}
EOF
cp "$TMP/use.c" "$TMP/use.cpp"
for std in c89 c99; do
    for def in -DSOFTGL_NONE -DGL_GLEXT_PROTOTYPES; do
        if gcc -std=$std -pedantic-errors -Wall -Wextra -Werror $def -I"$INC" "$TMP/use.c" -o "$TMP/use" \
            && "$TMP/use"; then echo "ok: C $std $def"; else echo "FAIL: C $std $def"; fail=1; fi
    done
done
for std in c++98 c++11; do
    for def in -DSOFTGL_NONE -DGL_GLEXT_PROTOTYPES; do
        if g++ -std=$std -pedantic-errors -Wall -Wextra -Werror $def -I"$INC" "$TMP/use.cpp" -o "$TMP/use" \
            && "$TMP/use"; then echo "ok: C++ $std $def"; else echo "FAIL: C++ $std $def"; fail=1; fi
    done
done

# Enum values.  GL_GLEXT_VERSION differs by design (registry date), so it is left out.
sed -n 's/^#define \(GL_[A-Za-z0-9_]*\) .*/\1/p' "$INC/GL/gl.h" "$INC/GL/glext.h" \
    | grep -v '^GL_GLEXT_VERSION$' | sort -u > "$TMP/names"
{
    echo '#include <stdio.h>'
    echo '#include <GL/gl.h>'
    echo 'int main(void) {'
    while read -r n; do
        printf '#ifdef %s\nprintf("%s %%llu\\n", (unsigned long long)(%s));\n#endif\n' "$n" "$n" "$n"
    done < "$TMP/names"
    echo 'return 0; }'
} > "$TMP/values.c"
gcc -std=gnu99 -w -I/usr/include "$TMP/values.c" -o "$TMP/sys_values"   # system headers only
gcc -std=gnu99 -w -I"$INC" "$TMP/values.c" -o "$TMP/our_values"        # our headers only
"$TMP/sys_values" > "$TMP/sys.txt"
"$TMP/our_values" > "$TMP/our.txt"
nsys=$(wc -l < "$TMP/sys.txt")
nour=$(wc -l < "$TMP/our.txt")
# every name of ours the system defines must have our value
if join "$TMP/sys.txt" "$TMP/our.txt" | awk '$2 != $3 { print "value mismatch: " $0; bad = 1 } END { exit bad }'; then
    echo "ok: $nsys of our $nour GL_* values are defined by the system headers, all equal"
else
    fail=1
fi
if [ "$nour" -ne "$(wc -l < "$TMP/names")" ]; then
    echo "FAIL: our headers do not define every name they list"; fail=1
fi
exit $fail
