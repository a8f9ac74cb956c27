/* glDrawPixels fragments take each texture unit's own raster texture
 * coordinates (§2.13, §3.6.4). Two units textured with different 4x4
 * textures (GL_NEAREST; coordinates at texel centres): unit 0 modulates,
 * unit 1 adds, on a 16x16 colour ramp. Bottom row, left to right: both
 * units at different coordinates; both, unit 1's with q = 2 (divided per
 * fragment); unit 1 alone (unit 0 disabled: unit 1 still samples at its
 * own coordinates); both at opposite corners. Middle row: the same four
 * zoomed by 1.25. Top row: glWindowPos, which takes each unit's current
 * coordinates as they are. Mesa's drivers sample every unit but unit 0 at
 * (0, 0) for pixel rectangles (c_tests/tolerances.txt);
 * c_tests/analytic/raster_texcoords.c checks softgl's values.
 * raster_texcoords_bitmap is this for bitmaps. */
#include "../common.h"
#include "raster_texcoords.h"

typedef void (*window_pos2f)(GLfloat, GLfloat);

#define N 16

static GLubyte img[N][N][4];

/* The image, zoomed by 1.25 on the middle row. */
static void draw(int row)
{
    float zoom = row == 1 ? 1.25f : 1.0f;
    glPixelZoom(zoom, zoom);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1.0f, 1.0f);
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
            img[y][x][0] = (GLubyte)(200 - x * 5);
            img[y][x][1] = (GLubyte)(100 + y * 5);
            img[y][x][2] = (GLubyte)(180 - x * 3 - y * 3);
            img[y][x][3] = 255;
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
        at(0, row, a0, a1);
        draw(row);
        at(1, row, b0, b1);
        draw(row);

        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_TEXTURE_2D);
        at(2, row, a0, c1);
        draw(row);
        glEnable(GL_TEXTURE_2D);

        at(3, row, d0, d1);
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
