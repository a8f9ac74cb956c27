/* glDrawPixels of one 12x8 RGBA image (every pixel a different colour, alpha
 * varying) at unit zoom and zoomed: enlarged (2, 3), mirrored in x, in y and
 * both (-1, 1), (1, -1), (-2, -1.6), shrunk (0.4, 0.4) and fractional
 * (1.6, 2.4), each at its own raster position; then a 13-pixel-wide GL_RGB
 * image with rows padded to the unpack alignment of 4, drawn with
 * GL_UNPACK_SKIP_PIXELS/ROWS and ROW_LENGTH selecting a 5x4 window of it.
 * A raster position outside the view volume (invalid) draws nothing; last
 * the image is blended (its alpha varies) over the others. Fractional
 * raster positions are rounded to the pixel grid first; the fractional
 * zooms are chosen so that no pixel centre falls exactly between two
 * groups (where the drivers' interpolation decides, each its own way). */
#include "../common.h"

#define W 12
#define H 8

static GLubyte rgba[H][W][4];
/* 13 pixels a row: 39 bytes, padded to 40 by the default alignment. */
static GLubyte rgb[H][40];

static void draw_at(float x, float y, float zx, float zy)
{
    glRasterPos2f(x, y);
    glPixelZoom(zx, zy);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

int main(int argc, char **argv)
{
    int x, y;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            rgba[y][x][0] = (GLubyte)(20 * x + 10);
            rgba[y][x][1] = (GLubyte)(30 * y + 15);
            rgba[y][x][2] = (GLubyte)(255 - 9 * (x + y));
            rgba[y][x][3] = (GLubyte)(128 + 10 * x);
        }
        for (x = 0; x < 13; x++) {
            rgb[y][3 * x + 0] = (GLubyte)(255 - 19 * x);
            rgb[y][3 * x + 1] = (GLubyte)(40 * y);
            rgb[y][3 * x + 2] = (GLubyte)(60 + 13 * x);
        }
    }
    draw_at(2, 2, 1, 1);
    draw_at(20, 2, 2, 3);
    draw_at(60, 10, -1, 1);
    draw_at(62, 10, 1, -1);
    draw_at(110, 40.25f, -2, -1.6f);
    draw_at(2.25f, 40.25f, 0.4f, 0.4f);
    draw_at(10.25f, 40.25f, 1.6f, 2.4f);
    /* Part of the RGB image: skip 3 pixels and 2 rows of 13-pixel rows. */
    glPixelZoom(3, 3);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 13);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glRasterPos2i(40, 70);
    glDrawPixels(5, 4, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* Invalid raster position: no fragments. */
    glRasterPos2f(-10, 60);
    glPixelZoom(1, 1);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    /* Blended over what is there. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPixelZoom(4, 2);
    glRasterPos2i(70, 90);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_BLEND);
    return end_test();
}
