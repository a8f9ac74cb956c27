/* glBitmap fragments take each texture unit's own raster texture
 * coordinates (§2.13, §3.7). Two units textured with different 4x4
 * textures (GL_NEAREST; coordinates at texel centres): unit 0 modulates,
 * unit 1 adds. Bottom row, left to right: both units at different
 * coordinates; both, unit 1's with q = 2 (divided per fragment); unit 1
 * alone (unit 0 disabled: unit 1 still samples at its own coordinates);
 * both at opposite corners. Middle row: the same four after an empty
 * bitmap moved the raster position (the coordinates stay). Top row:
 * glWindowPos, which takes each unit's current coordinates as they are.
 * Mesa's drivers texture bitmaps with the current coordinates rather than
 * the raster position's, so here the two are always the same;
 * c_tests/analytic/raster_texcoords.c checks where they differ.
 * raster_texcoords_drawpixels is this for pixel rectangles. */
#include "../common.h"
#include "raster_texcoords.h"

typedef void (*window_pos2f)(GLfloat, GLfloat);

#define N 16

static GLubyte bits[N][N / 8];

/* The bitmap; on the middle row the raster position is first moved up
 * by an empty bitmap (which keeps its coordinates). The flush is for
 * Mesa: its bitmap cache draws consecutive bitmaps of one raster colour
 * with the first one's texture coordinates. */
static void draw(int row)
{
    if (row == 1) {
        glBitmap(0, 0, 0.0f, 0.0f, 0.0f, 22.0f, NULL);
    }
    glBitmap(N, N, 0.0f, 0.0f, 0.0f, 0.0f, &bits[0][0]);
    glFlush();
}

int main(int argc, char **argv)
{
    static const GLfloat a0[4] = {0.125f, 0.375f, 0.0f, 1.0f};
    static const GLfloat a1[4] = {0.875f, 0.625f, 0.0f, 1.0f};
    static const GLfloat b0[4] = {0.625f, 0.875f, 0.0f, 1.0f};
    static const GLfloat b1[4] = {0.75f, 0.25f, 0.0f, 2.0f}; /* (0.375, 0.125) */
    static const GLfloat c1[4] = {0.375f, 0.875f, 0.0f, 1.0f};
    static const GLfloat d0[4] = {0.875f, 0.125f, 0.0f, 1.0f};
    static const GLfloat d1[4] = {0.125f, 0.875f, 0.0f, 1.0f};
    window_pos2f window_pos = (window_pos2f)OSMesaGetProcAddress("glWindowPos2f");
    GLuint tex[2];
    int x, y, row;
    begin_test(argc, argv, 104, 72);
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            int dx = 2 * x - (N - 1), dy = 2 * y - (N - 1);
            if (dx * dx + dy * dy < 15 * 15 && ((x + y) % 4 != 0))
                bits[y][x / 8] |= (GLubyte)(0x80 >> (x % 8));
        }
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 104, 0, 72, 0, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);

    glActiveTexture(GL_TEXTURE0);
    make_texture(tex[0], 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    make_texture(tex[1], 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glEnable(GL_TEXTURE_2D);

    glColor4f(0.7f, 0.6f, 0.5f, 1.0f);
    for (row = 0; row < 2; row++) {
        at(0, 0, a0, a1);
        draw(row);
        at(1, 0, b0, b1);
        draw(row);

        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_TEXTURE_2D);
        at(2, 0, a0, c1);
        draw(row);
        glEnable(GL_TEXTURE_2D);

        at(3, 0, d0, d1);
        draw(row);
    }

    /* glWindowPos: the current coordinates. */
    glMultiTexCoord4fv(GL_TEXTURE0, b0);
    glMultiTexCoord4fv(GL_TEXTURE1, c1);
    window_pos(4.0f, 50.0f);
    draw(0);
    glMultiTexCoord4fv(GL_TEXTURE0, d0);
    glMultiTexCoord4fv(GL_TEXTURE1, a1);
    window_pos(28.0f, 50.0f);
    draw(0);
    return end_test();
}
