/* Smooth (Gouraud) shading for every primitive type, with distinct vertex
 * colours: 3x3 panels, lines, line strip, line loop, triangles, strip, fan,
 * quads, quad strip, polygon. */
#include "../common.h"

static const float colours[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}};

static void ring(GLenum mode, int n, float r)
{
    int i;
    glBegin(mode);
    for (i = 0; i < n; i++) {
        double a = 2 * M_PI * i / n + 0.3;
        glColor3fv(colours[i % 8]);
        glVertex2f(r * (float)cos(a), r * (float)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 192, 192);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLineWidth(3);
    panel(0, 2, 3, 3);
    ring(GL_LINES, 8, 0.9f);
    panel(1, 2, 3, 3);
    ring(GL_LINE_STRIP, 7, 0.9f);
    panel(2, 2, 3, 3);
    ring(GL_LINE_LOOP, 7, 0.9f);
    panel(0, 1, 3, 3);
    ring(GL_TRIANGLES, 6, 0.9f);
    panel(1, 1, 3, 3);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(colours[i]);
        glVertex2f(-0.9f + 0.25f * i, (i % 2) ? 0.7f : -0.7f);
    }
    glEnd();
    panel(2, 1, 3, 3);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(0, 0);
    for (i = 0; i < 8; i++) {
        double a = 2 * M_PI * i / 7;
        glColor3fv(colours[i % 7]);
        glVertex2f(0.9f * (float)cos(a), 0.9f * (float)sin(a));
    }
    glEnd();
    panel(0, 0, 3, 3);
    ring(GL_QUADS, 4, 0.9f);
    panel(1, 0, 3, 3);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(colours[i]);
        glVertex2f(-0.9f + 0.6f * (i / 2), (i % 2) ? 0.7f : -0.7f);
    }
    glEnd();
    panel(2, 0, 3, 3);
    ring(GL_POLYGON, 7, 0.9f);
    return end_test();
}
