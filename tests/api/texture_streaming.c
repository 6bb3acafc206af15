/* A new texture for every draw (piglit streaming-texture-leak's pattern): the images that
 * pending draws hold must stay bounded, not pile up until glFinish. 300 draws, each with its
 * own 4 MB texture (1.2 GB in all), must leave the process under 512 MB at its peak (at most two segments of 64 MB of images are held; measured 143-151 MB on an idle machine and with CPU hogs, 367 MB in a CI run, where the allocator kept more of the freed images resident), and the
 * last draw must show its texture. */
#include "check.h"
#include <sys/resource.h>

#define W 160
#define H 160
#define TEX 1024
#define DRAWS 300

static unsigned int texels[TEX * TEX];

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    pixel_ortho(W, H);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < DRAWS; i++) {
        /* Texel bytes R, G, B, A: the last texture is green, the others red. */
        if (i == 0 || i == DRAWS - 1)
            for (int k = 0; k < TEX * TEX; k++) texels[k] = i == 0 ? 0xff0000ffu : 0xff00ff00u;
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0), glVertex2f(0, 0);
        glTexCoord2f(1, 0), glVertex2f(W, 0);
        glTexCoord2f(1, 1), glVertex2f(W, H);
        glTexCoord2f(0, 1), glVertex2f(0, H);
        glEnd();
        glDeleteTextures(1, &t);
    }
    glFinish();
    unsigned char px[4];
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 0 && px[1] == 255 && px[2] == 0, "last_texture_shown", "expected (0,255,0), got (%d,%d,%d)", px[0],
          px[1], px[2]);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("peak resident set: %ld MB over %d draws of 4 MB textures\n", ru.ru_maxrss / 1024, DRAWS);
    check(ru.ru_maxrss < 512 * 1024, "peak_memory_bounded", "expected under 512 MB resident, got %ld MB",
          ru.ru_maxrss / 1024);
    check_error("no_error", GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
