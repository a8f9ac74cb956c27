/* GL_LINE_STRIP: a zigzag and a spiral with per-vertex colours. Segments are
 * half-open, so joints are not drawn twice. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 12; i++) {
        glColor3f(i / 11.0f, 1.0f - i / 11.0f, 0.3f);
        glVertex2f(6.0f + 10.0f * i, (i % 2) ? 30.0f : 6.25f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 60; i++) {
        double a = 0.35 * i, r = 4 + 0.75 * i;
        glColor3f(0.4f + 0.01f * i, 0.3f, 1.0f - 0.01f * i);
        glVertex2f(64 + (float)(r * cos(a)), 80 + (float)(r * sin(a)));
    }
    glEnd();
    /* A strip of one vertex draws nothing; of two, one segment. */
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(120, 120);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(110.5f, 40.5f);
    glVertex2f(110.5f, 60.5f);
    glEnd();
    return end_test();
}
