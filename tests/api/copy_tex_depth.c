/* glCopyTexImage2D / glCopyTexSubImage2D with depth internal formats (3.8.2): the texels are
 * the depth buffer's values in [0, 1], read back with glGetTexImage(GL_DEPTH_COMPONENT,
 * GL_FLOAT) and compared with depths computed by hand from the drawn quad; without a
 * depth buffer the copy is GL_INVALID_OPERATION. */
#include "check.h"

#define W 16
#define H 16

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    pixel_ortho(W, H);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    /* Object z = 0.5 under glOrtho(-1, 1) maps to window depth (1 - 0.5) / 2 = 0.25. */
    quad(0, 0, 8, 16, 0.5f);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, W, H, 0);
    check_error("copyteximage_depth_no_error", GL_NO_ERROR);
    GLint ifmt = 0, dsize = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &ifmt);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &dsize);
    check_true("copyteximage_depth_is_depth_texture", dsize > 0, "GL_TEXTURE_DEPTH_SIZE > 0");
    static float tex[W * H];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, tex);
    double maxerr_in = 0, maxerr_out = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double e = fabs(tex[y * W + x] - (x < 8 ? 0.25 : 1.0));
            if (x < 8 && e > maxerr_in) maxerr_in = e;
            if (x >= 8 && e > maxerr_out) maxerr_out = e;
        }
    printf("copyteximage depth: max error %.3g inside the quad (0.25), %.3g outside (1.0)\n", maxerr_in, maxerr_out);
    /* 24-bit depth: 0.25 is stored as round(0.25 * (2^24 - 1)) / (2^24 - 1). */
    check_true("copyteximage_depth_values", maxerr_in < 1e-6 && maxerr_out < 1e-6, "depths within 1e-6");

    /* Sub-image: clear to 0.5 and copy a 4x4 block to texel (10, 2). */
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 10, 2, 0, 0, 4, 4);
    check_error("copytexsubimage_depth_no_error", GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, tex);
    int bad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double e = (x >= 10 && x < 14 && y >= 2 && y < 6) ? 0.5 : (x < 8 ? 0.25 : 1.0);
            bad += fabs(tex[y * W + x] - e) > 1e-6;
        }
    check_int("copytexsubimage_depth_texels_wrong", 0, bad);

    /* A depth copy without a depth buffer is an error and leaves the texture alone. */
    OSMesaContext nodepth = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static unsigned char buf2[W * H * 4];
    OSMesaMakeCurrent(nodepth, buf2, GL_UNSIGNED_BYTE, W, H);
    drain_errors();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, W, H, 0);
    check_error("copyteximage_depth_without_depth_buffer", GL_INVALID_OPERATION);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    OSMesaDestroyContext(nodepth);
    OSMesaDestroyContext(ctx);
    return api_done();
}
