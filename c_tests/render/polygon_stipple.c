/* glPolygonStipple: the pattern is aligned to the window, not to the
 * polygon. A 32x32 pattern (a diagonal stripe, a filled corner square and
 * a dot grid) fills quads at x offsets 0, 5, 13 and 32+7 and y offsets that
 * are not multiples of 32, so the stripe's phase shows whether it moved
 * with them (it must not). A second pattern is unpacked with
 * GL_UNPACK_LSB_FIRST and a row length. Points and lines drawn with the
 * stipple enabled are not stippled; glGetPolygonStipple round-trips (a bar
 * is drawn only if it does), and glPushAttrib(GL_POLYGON_STIPPLE_BIT)
 * restores the first pattern. */
#include "../common.h"
#include <string.h>

static GLubyte pattern[128];
static GLubyte wide_pattern[32 * 8];

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    int x, y, i;
    GLubyte back[128];
    begin_test(argc, argv, 192, 128);
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            int on = ((x + y) % 16 < 4) || (x < 8 && y < 8) || (x % 8 == 6 && y % 8 == 6);
            if (on)
                pattern[y * 4 + x / 8] |= (GLubyte)(0x80 >> (x % 8));
        }
    /* The same kind of pattern in a wider image, least significant bit first. */
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++)
            if ((x / 4 + y / 4) % 2 == 0 || x == y)
                wide_pattern[y * 8 + 2 + x / 8] |= (GLubyte)(1 << (x % 8));

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 192, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1.0f, 0.8f, 0.2f);
    quad(0, 0, 40, 40);
    glColor3f(0.2f, 0.9f, 0.4f);
    quad(45, 3, 85, 43);
    glColor3f(0.3f, 0.5f, 1.0f);
    quad(93, 11, 133, 51);
    glColor3f(0.9f, 0.3f, 0.8f);
    quad(139, 20, 179, 60);

    glGetPolygonStipple(back);
    if (memcmp(back, pattern, sizeof pattern) == 0) {
        glColor3f(1, 1, 1);
        quad(0, 122, 192, 126);
    }

    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 16);
    glPolygonStipple(wide_pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glColor3f(0.9f, 0.9f, 0.9f);
    quad(3, 66, 70, 118);
    /* Not stippled: points and lines. */
    glColor3f(1.0f, 0.2f, 0.2f);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++)
        glVertex2f(80.5f + 6 * i, 70.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(80.3f, 80.5f);
    glVertex2f(130.3f, 80.5f);
    glEnd();
    glPopAttrib();
    glColor3f(0.5f, 0.9f, 0.9f);
    quad(140, 66, 188, 118);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.4f, 0.4f, 0.4f);
    quad(80, 90, 130, 110);
    return end_test();
}
