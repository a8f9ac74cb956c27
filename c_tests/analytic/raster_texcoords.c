/* glDrawPixels and glBitmap fragments take each texture unit's raster
 * texture coordinates (OpenGL 1.5 §2.13: glRasterPos transforms each
 * unit's current coordinates by its texture matrix; §3.6.4, §3.7: the
 * fragments carry the raster position's data), whatever the current
 * coordinates are by the time they are drawn.
 * Unit 0: a 4x4 texture, texel (i, j) = (20 + 40i, 20 + 40j, 0),
 * GL_MODULATE; unit 1: texel (i, j) = (0, 0, 10 + 40i + 10j), GL_ADD; both
 * GL_NEAREST, coordinates at texel centres. A white image or raster colour
 * then gives (20 + 40i0, 20 + 40j0, 10 + 40i1 + 10j1); a black image with
 * unit 0 disabled (0, 0, 10 + 40i1 + 10j1). One pixel of each is printed.
 *   pixels: unit 0 (1, 2), unit 1 (3, 0): 60 100 130.
 *   pixels_unit1_alone: unit 1 (2, 3), black image: 0 0 120.
 *   pixels_q2: unit 0 (1, 0) and unit 1 (2, 0) both with q = 2: 60 20 90.
 *   bitmap_texture_matrix: unit 0 (0.125, 0.125) + (0.25, 0.5) = (1, 2),
 *     unit 1 (0.125, 0.125) + (0.5, 0.25) = (2, 1), the matrices reset
 *     before glBitmap: 60 100 100.
 *   bitmap_current_changed: raster unit 0 (3, 1), unit 1 (1, 3); then both
 *     current coordinates set to (0, 0) before glBitmap: 140 60 80.
 * Mesa 22.3 (both drivers): pixel rectangles sample every unit but 0 at
 * (0, 0) (pixels 60 100 10, pixels_unit1_alone 0 0 10, pixels_q2 60 20 10);
 * bitmaps at the current coordinates, untransformed (bitmap_texture_matrix
 * 20 20 10, bitmap_current_changed 20 20 10), although
 * GL_CURRENT_RASTER_TEXTURE_COORDS reports the raster position's. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];
static GLubyte white[8 * 8 * 4], black[8 * 8 * 4], bits[8];

static void texture(int unit)
{
    GLubyte d[4][4][4];
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            d[j][i][0] = (GLubyte)(unit ? 0 : 20 + 40 * i);
            d[j][i][1] = (GLubyte)(unit ? 0 : 20 + 40 * j);
            d[j][i][2] = (GLubyte)(unit ? 10 + 40 * i + 10 * j : 0);
            d[j][i][3] = 255;
        }
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, unit + 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, unit ? GL_ADD : GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

/* The raster position at (4, 4) with each unit's current coordinates. */
static void raster(float s0, float t0, float q0, float s1, float t1, float q1)
{
    glMultiTexCoord4f(GL_TEXTURE0, s0, t0, 0.0f, q0);
    glMultiTexCoord4f(GL_TEXTURE1, s1, t1, 0.0f, q1);
    glRasterPos2f(4.0f, 4.0f);
}

static void show(const char *name)
{
    GLubyte p[4];
    glReadPixels(6, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s %d %d %d\n", name, p[0], p[1], p[2]);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    int i;
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    for (i = 0; i < 8 * 8 * 4; i++) {
        white[i] = 255;
        black[i] = (GLubyte)(i % 4 == 3 ? 255 : 0);
    }
    for (i = 0; i < 8; i++)
        bits[i] = 0xff;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    texture(0);
    texture(1);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

    raster(0.375f, 0.625f, 1.0f, 0.875f, 0.125f, 1.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
    show("pixels");

    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    raster(0.125f, 0.125f, 1.0f, 0.625f, 0.875f, 1.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, black);
    show("pixels_unit1_alone");
    glEnable(GL_TEXTURE_2D);

    raster(0.75f, 0.25f, 2.0f, 1.25f, 0.25f, 2.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
    show("pixels_q2");

    glMatrixMode(GL_TEXTURE);
    glActiveTexture(GL_TEXTURE0);
    glTranslatef(0.25f, 0.5f, 0.0f);
    glActiveTexture(GL_TEXTURE1);
    glTranslatef(0.5f, 0.25f, 0.0f);
    raster(0.125f, 0.125f, 1.0f, 0.125f, 0.125f, 1.0f);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    show("bitmap_texture_matrix");

    raster(0.875f, 0.375f, 1.0f, 0.375f, 0.875f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    show("bitmap_current_changed");
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
