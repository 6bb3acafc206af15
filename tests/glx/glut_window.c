/* A GLUT program for the system freeglut on softgl's GLX (tests/glx.rs): a double-buffered
 * 320x240 window with depth, a smooth-shaded and a lit scene drawn with plain GL (no GLUT
 * shapes, so the image depends on the GL only). After the second frame it exits. Built
 * with -DREAD_X it first reads the window back with XGetImage (through the GLX current
 * display and drawable) into the PPM file named by GLX_READBACK; without it, the headless
 * GLUT writes the last frame (SOFTGL_GLUT_OUTPUT). */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef READ_X
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#endif

static int frames, width, height;

static void reshape(int w, int h) {
    width = w;
    height = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * w / h, 1.0 * w / h, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
}

static void quad(float x0, float y0, float x1, float y1, float z) {
    glNormal3f(0, 0, 1);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
}

#ifdef READ_X
static int shift_of(unsigned long m) {
    int s = 0;
    while (m && !(m & 1)) { m >>= 1; s++; }
    return s;
}

static void read_back(void) {
    Display *dpy = glXGetCurrentDisplay();
    GLXDrawable win = glXGetCurrentDrawable();
    const char *path = getenv("GLX_READBACK");
    if (!dpy || !win || !path) { fprintf(stderr, "no GLX display/drawable or GLX_READBACK\n"); exit(3); }
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, win, 0, 0, width, height, AllPlanes, ZPixmap);
    if (!img) { fprintf(stderr, "XGetImage failed\n"); exit(3); }
    FILE *f = fopen(path, "wb");
    fprintf(f, "P6\n%d %d\n255\n", width, height);
    int rs = shift_of(img->red_mask), gs = shift_of(img->green_mask), bs = shift_of(img->blue_mask);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char c[3] = {(p & img->red_mask) >> rs, (p & img->green_mask) >> gs, (p & img->blue_mask) >> bs};
            fwrite(c, 1, 3, f);
        }
    fclose(f);
    XDestroyImage(img);
}
#endif

static void display(void) {
    frames++;
    glClearColor(0.05f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRotatef(20.0f * frames, 0, 0, 1);
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.1f); glVertex3f(-2, -1.5f, 0);
    glColor3f(0.1f, 1, 0.2f); glVertex3f(2, -1.2f, -1);
    glColor3f(0.2f, 0.3f, 1); glVertex3f(0, 1.8f, 1);
    glEnd();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat pos[] = {1, 2, 3, 0}, diffuse[] = {0.9f, 0.8f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glRotatef(35, 1, 1, 0);
    glBegin(GL_QUADS);
    quad(-0.8f, -0.8f, 0.8f, 0.8f, 0.5f);
    glEnd();
    glDisable(GL_LIGHTING);
    glutSwapBuffers();
    printf("display %d %dx%d\n", frames, width, height);
    fflush(stdout);
    if (frames == 2) {
#ifdef READ_X
        read_back();
#endif
        exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutInitWindowPosition(0, 0); /* XGetImage needs the whole window on the screen */
    glutCreateWindow("softgl glx");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
