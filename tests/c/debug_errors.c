/* SOFTGL_DEBUG=1 prints each GL error once per entry point (tests/api.rs checks stderr). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

int main(void) {
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) return 1;
    glEnable(0x1234);
    glEnable(0x1234);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, 0x4321);
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    printf("errors %d\n", glGetError() != GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return 0;
}
