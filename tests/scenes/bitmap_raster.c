/* bitmap_raster: where glBitmap, glDrawPixels and glCopyPixels land (3.7, 3.6.4, 4.3.3) when
 * the raster position is not an integer. With glOrtho(0, 100, 0, 100) on a 100 x 100 viewport,
 * glRasterPos2i(20, 20) gives the window position 19.9999981 (f32 rounding of the ortho
 * transform, the same in Mesa and softgl): 3.7's floor(x_r - x_o) puts a bitmap at 19,
 * Mesa (adding 1e-4 first) at 20. Lines of text in a 5 x 7 bitmap font at integer raster
 * positions (each glyph moves the position by 6), some glyphs with fractional origins;
 * glDrawPixels of a small gradient image at raster positions with .5 fractions (3.6.4's pixel
 * centres take a half down, Mesa's rounding up) and at positions just short of integers; and
 * glCopyPixels of a drawn block to such positions. 100x100, no depth buffer, dither off. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 100;
    *height = 100;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* 5 x 7 glyphs, rows bottom-up, bit 7 the leftmost column. */
static const GLubyte font[10][7] = {
    {0x70, 0x88, 0xC8, 0xA8, 0x98, 0x88, 0x70}, /* 0 */
    {0x70, 0x20, 0x20, 0x20, 0x20, 0x60, 0x20}, /* 1 */
    {0xF8, 0x40, 0x20, 0x10, 0x08, 0x88, 0x70}, /* 2 */
    {0x70, 0x88, 0x08, 0x30, 0x08, 0x88, 0x70}, /* 3 */
    {0x10, 0x10, 0xF8, 0x90, 0x50, 0x30, 0x10}, /* 4 */
    {0x70, 0x88, 0x08, 0x08, 0xF0, 0x80, 0xF8}, /* 5 */
    {0x70, 0x88, 0x88, 0xF0, 0x80, 0x40, 0x30}, /* 6 */
    {0x40, 0x40, 0x40, 0x20, 0x10, 0x08, 0xF8}, /* 7 */
    {0x70, 0x88, 0x88, 0x70, 0x88, 0x88, 0x70}, /* 8 */
    {0x60, 0x10, 0x08, 0x78, 0x88, 0x88, 0x70}, /* 9 */
};

static void text(int x, int y, const char *s, float xorig)
{
    glRasterPos2i(x, y);
    for (; *s; s++)
        glBitmap(5, 7, xorig, 0.0f, 6.0f, 0.0f, font[*s - '0']);
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 100, 100);
    glDisable(GL_DITHER);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 100, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glColor3f(1.0f, 1.0f, 0.6f);
    text(2, 90, "0123456789", 0.0f);
    glColor3f(0.6f, 1.0f, 1.0f);
    text(20, 80, "2468", 0.0f);
    text(30, 70, "13579", 0.0f);
    glColor3f(1.0f, 0.6f, 1.0f);
    text(43, 60, "5050", 0.00005f);
    text(15, 50, "777", -1.0f);

    /* A 4 x 3 gradient image. */
    GLubyte img[3][4][3];
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 4; i++) {
            img[j][i][0] = (GLubyte)(60 * i + 40);
            img[j][i][1] = (GLubyte)(90 * j + 40);
            img[j][i][2] = 200;
        }
    static const float at[6][2] = {{4.5f, 40.5f}, {12.5f, 40.0f}, {20.0f, 40.5f}, {28.49f, 40.51f}, {36.0f, 40.0f}, {44.7f, 40.3f}};
    for (int k = 0; k < 6; k++) {
        glRasterPos2f(at[k][0], at[k][1]);
        glDrawPixels(4, 3, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glRasterPos2i(60, 40); /* 59.9999962 */
    glDrawPixels(4, 3, GL_RGB, GL_UNSIGNED_BYTE, img);

    /* Copy the first line's first glyphs (rows 90..96, columns 2..20) to positions with .5
     * fractions and just short of integers. */
    glRasterPos2f(10.5f, 20.5f);
    glCopyPixels(2, 90, 18, 7, GL_COLOR);
    glRasterPos2i(40, 20);
    glCopyPixels(2, 90, 18, 7, GL_COLOR);
    glRasterPos2f(70.5f, 10.25f);
    glCopyPixels(2, 90, 18, 7, GL_COLOR);
}
