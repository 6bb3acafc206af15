/* tests/safe_api.rs's lit, fogged, textured sphere through the C entry points (the oracle
 * for the safe Rust API): the same calls in the same order, the sphere computed with the
 * same f32 operations. Writes the 64x64 RGBA image, top row first, to argv[1]. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>

#define N 64
static const float PI = 3.14159265358979323846f;

static void sphere(unsigned stacks, unsigned slices) {
    for (unsigned i = 0; i < stacks; i++) {
        float a0 = PI * (float)i / (float)stacks, a1 = PI * (float)(i + 1) / (float)stacks;
        glBegin(GL_QUAD_STRIP);
        for (unsigned j = 0; j <= slices; j++) {
            float b = 2.0f * PI * (float)j / (float)slices;
            float as[2] = {a0, a1};
            for (int k = 0; k < 2; k++) {
                float a = as[k];
                float x = sinf(a) * cosf(b), y = cosf(a), z = sinf(a) * sinf(b);
                glNormal3f(x, y, z);
                glTexCoord2f((float)j / (float)slices * 4.0f, a / PI * 2.0f);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv) {
    static unsigned char buf[N * N * 4], tex[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (argc < 2 || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, N, N)) return 1;
    glViewport(0, 0, N, N);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 1.0f, 0.3f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 4.5f);
    glEnable(GL_TEXTURE_2D);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const float pos[] = {1.0f, 1.5f, 2.0f, 0.0f}, dif[] = {0.9f, 0.85f, 0.8f, 1.0f}, one[] = {1, 1, 1, 1};
    const float amb[] = {0.15f, 0.15f, 0.2f, 1.0f}, spec[] = {0.8f, 0.8f, 0.8f, 1.0f}, shin[] = {24.0f};
    const float fogc[] = {0.1f, 0.1f, 0.15f, 1.0f}, mode[] = {(float)GL_MODULATE};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, one);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_SHININESS, shin);
    glFogfv(GL_FOG_COLOR, fogc);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            unsigned char *p = tex + (y * 8 + x) * 4;
            int on = (x + y) % 2 == 0;
            p[0] = on ? 250 : 40; p[1] = on ? 240 : 90; p[2] = on ? 40 : 230; p[3] = 255;
        }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    sphere(12, 16);
    glEndList();
    glCallList(list);
    glFinish();
    FILE *f = fopen(argv[1], "wb");
    if (!f) return 2;
    for (int y = N - 1; y >= 0; y--) fwrite(buf + y * N * 4, 1, N * 4, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    return 0;
}
