/* Stippled antialiased lines (GL_LINE_SMOOTH with GL_LINE_STIPPLE): each
 * run of set pattern bits drawn as a smooth segment of its own, in several
 * directions, widths and repeat factors, blended over a background; the
 * stipple counter carried along a strip and restarted by each GL_LINES
 * segment. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLushort patterns[4] = {0x00ff, 0x0f0f, 0x3333, 0xf0c3};
    int i, j;
    begin_test(argc, argv, 256, 256);
    pixel_projection(256, 256);
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (j = 0; j < 4; j++) {
        float cx = 34.5f + 62.0f * j, cy = 190.3f;
        glLineStipple(1 + j % 3, patterns[j]);
        glLineWidth(1.0f + j);
        glBegin(GL_LINES);
        for (i = 0; i < 8; i++) {
            float a = (float)(i * M_PI / 4 + 0.15);
            glColor4f(1, 1, 0.2f, 1);
            glVertex2f(cx + 4 * cosf(a), cy + 4 * sinf(a));
            glColor4f(0.2f, 1, 1, 0.8f);
            glVertex2f(cx + 28 * cosf(a), cy + 28 * sinf(a));
        }
        glEnd();
    }
    for (j = 0; j < 4; j++) {
        glLineStipple(j + 1, patterns[3 - j]);
        glLineWidth(1.0f + 0.5f * j);
        glBegin(GL_LINES);
        glColor4f(1, 0.3f, 0.3f, 1);
        glVertex2f(10.3f, 130.2f - 14 * j);
        glColor4f(0.3f, 0.3f, 1, 1);
        glVertex2f(245.6f, 136.9f - 14 * j);
        glEnd();
    }
    glLineStipple(2, 0x1f1f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 1);
    for (i = 0; i < 12; i++)
        glVertex2f(12.0f + 20.0f * i, 30.0f + 12.0f * (i % 2) + 0.37f * i);
    glEnd();
    glLineWidth(1.0f);
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_LOOP);
    glColor3f(0.9f, 0.6f, 0.1f);
    glVertex2f(30.2f, 50.4f);
    glVertex2f(120.7f, 54.1f);
    glColor3f(0.1f, 0.9f, 0.6f);
    glVertex2f(200.5f, 70.6f);
    glVertex2f(90.1f, 68.8f);
    glEnd();
    return end_test();
}
