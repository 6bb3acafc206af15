/* pixels_text: raster position, bitmap text, pixel rectangles. 256x256, depth 16.
 *   1. a smooth background quad;
 *   2. text from a hand-built 8x8 bitmap font (MSB first, one glyph per glBitmap, advancing
 *      the raster position), in several colors, one line blended at alpha 0.5, one line behind
 *      a depth-tested quad, one starting outside the window (invalid raster position: not
 *      drawn) and one positioned by glWindowPos past the left edge (clipped);
 *   3. a 24x16 generated RGBA image by glDrawPixels at zoom 1, 2 x 3, -1 x -1 and 3 x -2,
 *      and as GL_LUMINANCE_ALPHA with blending;
 *   4. glCopyPixels of part of the scene, overlapping itself, and a mirrored copy. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 16;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* Glyphs for "GL PIXEL RECT 015", bottom row first. */
static const unsigned char FONT[][8] = {
    {0x3C, 0x66, 0x66, 0x6E, 0x60, 0x60, 0x66, 0x3C}, /* G */
    {0x7E, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60, 0x60}, /* L */
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, /* space */
    {0x60, 0x60, 0x60, 0x7C, 0x66, 0x66, 0x66, 0x7C}, /* P */
    {0x3C, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x3C}, /* I */
    {0xC3, 0x66, 0x3C, 0x18, 0x18, 0x3C, 0x66, 0xC3}, /* X */
    {0x7E, 0x60, 0x60, 0x7C, 0x60, 0x60, 0x60, 0x7E}, /* E */
    {0x66, 0x6C, 0x78, 0x7C, 0x66, 0x66, 0x66, 0x7C}, /* R */
    {0x3C, 0x66, 0x60, 0x60, 0x60, 0x60, 0x66, 0x3C}, /* C */
    {0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x18, 0x7E}, /* T */
    {0x3C, 0x66, 0x76, 0x7E, 0x6E, 0x66, 0x66, 0x3C}, /* 0 */
    {0x7E, 0x18, 0x18, 0x18, 0x18, 0x78, 0x38, 0x18}, /* 1 */
    {0x3C, 0x66, 0x06, 0x06, 0x7C, 0x60, 0x60, 0x7E}, /* 5 */
};

static int glyph_of(char c)
{
    const char *s = "GL PIXERCT015";
    for (int i = 0; s[i]; i++)
        if (s[i] == c)
            return i;
    return 2;
}

static void text(const char *s)
{
    for (; *s; s++)
        glBitmap(8, 8, 0, 0, 9, 0, FONT[glyph_of(*s)]);
}

static unsigned char IMG[16][24][4];
static unsigned char LA[16][24][2];

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glBegin(GL_QUADS);
    glColor3f(0.1f, 0.1f, 0.3f);
    glVertex2f(0, 0);
    glVertex2f(256, 0);
    glColor3f(0.3f, 0.2f, 0.1f);
    glVertex2f(256, 256);
    glVertex2f(0, 256);
    glEnd();

    /* Text. */
    glColor3f(1.0f, 1.0f, 0.2f);
    glRasterPos2i(8, 236);
    text("GL PIXEL RECT 015");
    glColor3f(0.2f, 1.0f, 1.0f);
    glRasterPos2i(8, 224);
    text("PIXEL TEXT");
    glColor3f(1.0f, 0.3f, 0.3f);
    glRasterPos2i(110, 224);
    text("RECT");
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glRasterPos2i(8, 212);
    text("CLIP TEXT 0105");
    glDisable(GL_BLEND);
    /* Behind a depth-tested quad: the quad at window z 0.25 hides the text at 0.5 where they
     * overlap. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_QUADS);
    glVertex3f(40, 196, 0.5f);
    glVertex3f(90, 196, 0.5f);
    glVertex3f(90, 210, 0.5f);
    glVertex3f(40, 210, 0.5f);
    glEnd();
    glColor3f(0.3f, 1.0f, 0.3f);
    glRasterPos3f(8, 200, 0.0f);
    text("DEPTH TEST TEXT");
    /* Mesa's state tracker caches glBitmap glyphs and draws them with the state current when
     * the cache is flushed, not with the state of the glBitmap call: without this glFlush it
     * draws this line with the depth test off (49 pixels differ). */
    glFlush();
    glDisable(GL_DEPTH_TEST);
    /* Invalid raster position: nothing drawn. */
    glRasterPos2i(-20, 180);
    text("INVISIBLE");
    /* glWindowPos outside the window: clipped glyphs. */
    glWindowPos2i(-12, 186);
    text("XXEL TEXT");

    /* Pixel rectangles. */
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 24; i++) {
            IMG[j][i][0] = (unsigned char)(i * 10 + 10);
            IMG[j][i][1] = (unsigned char)(j * 15 + 10);
            IMG[j][i][2] = (unsigned char)(((i / 4 + j / 4) & 1) ? 220 : 40);
            IMG[j][i][3] = 255;
            LA[j][i][0] = (unsigned char)(255 - i * 8);
            LA[j][i][1] = (unsigned char)(j * 16);
        }
    glWindowPos2i(8, 140);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(2.0f, 3.0f);
    glRasterPos2i(40, 120);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(-1.0f, -1.0f);
    glRasterPos2i(130, 170);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(3.0f, -2.0f);
    glRasterPos2i(140, 168);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_BLEND);
    glWindowPos2i(220, 150);
    glDrawPixels(24, 16, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, LA);
    glDisable(GL_BLEND);

    /* Copies: the title text onto the lower half, overlapping copy of the zoomed image, and a
     * mirrored copy of the first image. */
    glWindowPos2i(8, 60);
    glCopyPixels(8, 222, 160, 26, GL_COLOR);
    glWindowPos2i(60, 100);
    glCopyPixels(40, 120, 48, 48, GL_COLOR);
    glPixelZoom(-1.0f, 1.0f);
    glWindowPos2i(250, 20);
    glCopyPixels(8, 140, 24, 16, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
}
