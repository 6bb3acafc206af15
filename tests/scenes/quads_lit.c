/* quads_lit: how quadrilaterals split (2.6.1, 3.5.1 asks only for a convex combination of
 * the vertices' values). A 6 x 6 grid of lit quads with a positional light, a sharp specular
 * highlight and per-vertex diffuse colors through GL_COLOR_MATERIAL (so the colors across each
 * quad are far from affine), drawn four times in the four quadrants of the window: with
 * glBegin(GL_QUADS) (llvmpipe splits these along 0-2 when no vertex is outside the view
 * volume), from a display list and with glDrawElements (Mesa splits indexed quads along 1-3),
 * and as one GL_QUAD_STRIP per row (first to fourth vertex). A seventh row of quads crosses
 * the window's right edge (clipped: 1-3). Perspective off, no depth test, dither off.
 * 256x256. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

#define N 6
static GLfloat pos[N + 1][N + 1][3], nrm[N + 1][N + 1][3], col[N + 1][N + 1][4];

static void grid(void)
{
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            float u = (float)i / N, v = (float)j / N;
            float z = 0.25f * sinf(5.0f * u + 1.0f) * cosf(4.0f * v);
            pos[j][i][0] = u * 2.0f - 1.0f;
            pos[j][i][1] = v * 2.0f - 1.0f;
            pos[j][i][2] = z;
            /* Normals tilted in a checker pattern: the lighting varies sharply per vertex. */
            float t = ((i + j) & 1) ? 0.7f : -0.5f;
            float nx = t * cosf(3.0f * v), ny = t * sinf(2.0f * u), nz = 1.0f;
            float l = sqrtf(nx * nx + ny * ny + nz * nz);
            nrm[j][i][0] = nx / l;
            nrm[j][i][1] = ny / l;
            nrm[j][i][2] = nz / l;
            col[j][i][0] = (i * 5 + j * 3) % 7 / 6.0f;
            col[j][i][1] = (i * 2 + j * 5) % 5 / 4.0f;
            col[j][i][2] = 0.3f + 0.7f * ((i + 2 * j) % 3) / 2.0f;
            col[j][i][3] = 1.0f;
        }
}

static void vtx(int i, int j)
{
    glColor4fv(col[j][i]);
    glNormal3fv(nrm[j][i]);
    glVertex3fv(pos[j][i]);
}

static void quads_immediate(void)
{
    glBegin(GL_QUADS);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            vtx(i, j);
            vtx(i + 1, j);
            vtx(i + 1, j + 1);
            vtx(i, j + 1);
        }
    glEnd();
}

static void quadrant(int q)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(q & 1 ? 0.5f : -0.5f, q & 2 ? 0.5f : -0.5f, 0.0f);
    glScalef(0.45f, 0.45f, 0.45f);
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    grid();

    GLfloat lp[4] = {0.3f, 0.4f, 1.2f, 1.0f}, white[4] = {0.8f, 0.8f, 0.8f, 1}, spec[4] = {0.5f, 0.5f, 0.5f, 1}, amb[4] = {0.1f, 0.1f, 0.1f, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

    /* Bottom left: glBegin(GL_QUADS), every vertex inside. */
    quadrant(0);
    quads_immediate();

    /* Bottom right: the same from a display list. */
    glNewList(1, GL_COMPILE);
    quads_immediate();
    glEndList();
    quadrant(1);
    glCallList(1);
    glDeleteLists(1, 1);

    /* Top left: glDrawElements over the grid's arrays. */
    static GLuint idx[N * N * 4];
    int k = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            idx[k++] = j * (N + 1) + i;
            idx[k++] = j * (N + 1) + i + 1;
            idx[k++] = (j + 1) * (N + 1) + i + 1;
            idx[k++] = (j + 1) * (N + 1) + i;
        }
    quadrant(2);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_FLOAT, 0, col);
    glDrawElements(GL_QUADS, N * N * 4, GL_UNSIGNED_INT, idx);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Top right: a quad strip per row. */
    quadrant(3);
    for (int j = 0; j < N; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= N; i++) {
            vtx(i, j);
            vtx(i, j + 1);
        }
        glEnd();
    }

    /* A row of quads crossing the right edge of the window. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.75f, 0.0f, 0.0f);
    glScalef(0.5f, 0.12f, 0.5f);
    glBegin(GL_QUADS);
    for (int i = 0; i < N; i++) {
        vtx(i, 2);
        vtx(i + 1, 2);
        vtx(i + 1, 3);
        vtx(i, 3);
    }
    glEnd();

    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}
