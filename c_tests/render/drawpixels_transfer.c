/* glDrawPixels through pixel transfer and in many formats and types, each a
 * 16x8 image zoomed 3x at its own raster position:
 * row 1: GL_RGBA floats beyond [0, 1] clamped; the same with RED/GREEN
 *        SCALE and BLUE/ALPHA BIAS; bytes;
 * row 2: GL_COLOR_INDEX bytes through I_TO_R..I_TO_A maps set with each of
 *        glPixelMapusv, uiv and fv; a GL_BITMAP colour-index image;
 * row 3: GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA (blended), GL_BGR;
 * row 4: the packed types 5_6_5, 4_4_4_4_REV, BGRA 8_8_8_8_REV,
 *        2_10_10_10_REV, and GL_SHORT, GL_UNSIGNED_INT, GL_BYTE.
 * Alpha is compared. (GL_MAP_COLOR, the index shift and offset and
 * GL_UNPACK_LSB_FIRST for bitmaps are checked by unit tests: Mesa's
 * drivers draw them differently from the spec, see docs/pixels.md.) */
#include "../common.h"

#define W 16
#define H 8

static GLfloat fimg[H][W][4];
static GLubyte bytes[H][W][4];
static GLubyte index_img[H][W];
static GLubyte bits[H][2];
static GLushort u16[H][W];
static GLuint u32[H][W][4];
static GLshort s16[H][W][3];
static GLbyte s8[H][W];

static int slot;

static void at_slot(void)
{
    glRasterPos2i(4 + (slot % 5) * 50, 4 + (slot / 5) * 28);
    slot++;
}

static void draw(GLenum format, GLenum type, const void *p)
{
    at_slot();
    glDrawPixels(W, H, format, type, p);
}

int main(int argc, char **argv)
{
    int x, y, i;
    GLushort imap_r[4] = {0, 65535, 20000, 40000};
    GLuint imap_g[4] = {0xffffffffu, 0, 0x80000000u, 0x40000000u};
    GLfloat imap_b[4] = {1, 0.5f, 0.25f, 0}, imap_a[4] = {1, 1, 1, 1};
    begin_test(argc, argv, 256, 128);
    pixel_projection(256, 128);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelZoom(3, 3);
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            fimg[y][x][0] = -0.5f + x / 7.0f;
            fimg[y][x][1] = y / 7.0f;
            fimg[y][x][2] = 1.5f - (x + y) / 10.0f;
            fimg[y][x][3] = 0.25f + x / 20.0f;
            for (i = 0; i < 4; i++)
                bytes[y][x][i] = (GLubyte)(17 * x + 31 * y + 60 * i);
            index_img[y][x] = (GLubyte)(x + y);
            u16[y][x] = (GLushort)(x * 4099 + y * 7919);
            for (i = 0; i < 4; i++)
                u32[y][x][i] = (GLuint)(x * 268435456u + y * 33554432u + i * 1000000000u);
            s16[y][x][0] = (GLshort)(-20000 + x * 3000);
            s16[y][x][1] = (GLshort)(y * 4000);
            s16[y][x][2] = (GLshort)(32767 - x * y * 300);
            s8[y][x] = (GLbyte)(-100 + 14 * x);
        }
        bits[y][0] = (GLubyte)(0x5A ^ y);
        bits[y][1] = (GLubyte)(0xC3 + y);
    }
    /* Row 1. */
    draw(GL_RGBA, GL_FLOAT, fimg);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, -0.25f);
    glPixelTransferi(GL_ALPHA_BIAS, 1);
    draw(GL_RGBA, GL_FLOAT, fimg);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelTransferi(GL_ALPHA_BIAS, 0);
    draw(GL_RGBA, GL_UNSIGNED_BYTE, bytes);
    slot = 5;
    /* Row 2: colour indices. */
    glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 4, imap_r);
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 4, imap_g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, imap_b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, imap_a);
    draw(GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index_img);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    draw(GL_COLOR_INDEX, GL_BITMAP, bits);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    slot = 10;
    /* Row 3. */
    draw(GL_LUMINANCE, GL_UNSIGNED_SHORT, u16);
    draw(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, bytes);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw(GL_ALPHA, GL_UNSIGNED_BYTE, bytes);
    glDisable(GL_BLEND);
    draw(GL_BGR, GL_UNSIGNED_BYTE, bytes);
    draw(GL_GREEN, GL_UNSIGNED_BYTE, bytes);
    /* Row 4. */
    draw(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, u16);
    draw(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, u16);
    draw(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, u32);
    draw(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, u32);
    draw(GL_RGB, GL_SHORT, s16);
    glPixelZoom(2, 1);
    draw(GL_RGBA, GL_UNSIGNED_INT, u32);
    draw(GL_RED, GL_BYTE, s8);
    return end_test();
}
