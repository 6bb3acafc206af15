/* glCopyTexSubImage with an offset near INT_MAX: the offset plus the size (or the border)
 * must not wrap around before the range check, so the call raises GL_INVALID_VALUE (3.8.2:
 * the subregion must lie inside the level) and leaves the texture alone. Found by softgl-fuzz
 * (seed 6771: glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 10, INT_MAX, 37, 42, 2, 2) on a 32-texel
 * level indexed far outside it; the bounds check caught it and reported GL_OUT_OF_MEMORY). */
#include "check.h"
#include <limits.h>

int main(void) {
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check_true("bind", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16), "GL_TRUE");
    static unsigned char texels[8 * 8 * 4];
    memset(texels, 0x40, sizeof texels);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    check_error("setup", GL_NO_ERROR);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    const int offs[][2] = {{0, INT_MAX}, {INT_MAX, 0}, {INT_MAX - 1, 0}, {0, INT_MAX - 1}, {INT_MIN, 0}, {0, INT_MIN}};
    for (unsigned i = 0; i < sizeof offs / sizeof offs[0]; i++) {
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, offs[i][0], offs[i][1], 0, 0, 2, 2);
        check_error(N("glCopyTexSubImage2D offset (%d, %d)", offs[i][0], offs[i][1]), GL_INVALID_VALUE);
    }
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, INT_MAX, 0, 0, 2);
    check_error("glCopyTexSubImage1D offset INT_MAX", GL_INVALID_VALUE);

    /* The texture still holds its texels (the copy would have written white). */
    unsigned char got[8 * 8 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    int changed = 0;
    for (size_t i = 0; i < sizeof got; i++)
        changed += got[i] != 0x40;
    check_int("texels changed", 0, changed);
    /* An in-range copy still works. */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 0, 0, 2, 2);
    check_error("in-range copy", GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    check_hex("texel (7,7) white", 0xffffffffu, ((unsigned *)got)[7 * 8 + 7]);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
