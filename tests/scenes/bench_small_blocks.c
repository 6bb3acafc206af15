/* bench_small_blocks (benchmark): 20000 separate glBegin(GL_TRIANGLES)/glEnd blocks of one
 * small colored triangle each, the pattern of many legacy programs (one block per object or
 * per face), where per-glEnd overhead dominates. 1024x768, depth 24. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

void scene_draw(int frame)
{
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1024, 0, 768, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 20000; i++) {
        float x = (float)((i * 53 + frame * 7) % 1000) + 5.0f, y = (float)((i * 97) % 740) + 10.0f;
        glBegin(GL_TRIANGLES);
        glColor3f((i & 255) / 255.0f, ((i >> 3) & 255) / 255.0f, 0.5f);
        glVertex3f(x, y, 0.0f);
        glVertex3f(x + 9.0f, y + 2.0f, 0.0f);
        glVertex3f(x + 3.0f, y + 8.0f, 0.0f);
        glEnd();
    }
}
