/* Flat shading of quads and polygons: independent quad i takes its last
 * vertex's colour (4i+4 counting from 1), quad-strip quad i vertex 2i+4, and
 * a GL_POLYGON its first vertex. Panels: GL_QUADS, GL_QUAD_STRIP, GL_POLYGON. */
#include "../common.h"

static const float colours[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}};

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    panel(0, 0, 3, 1);
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++) {
        static const float v[8][2] = {{-0.9f, -0.9f}, {0.0f, -0.9f}, {0.0f, 0.0f}, {-0.9f, 0.0f},
                                      {0.1f, 0.1f}, {0.9f, 0.1f}, {0.9f, 0.9f}, {0.1f, 0.9f}};
        glColor3fv(colours[i]);
        glVertex2fv(v[i]);
    }
    glEnd();
    panel(1, 0, 3, 1);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(colours[i]);
        glVertex2f(-0.9f + 0.6f * (i / 2), (i % 2) ? 0.7f : -0.7f);
    }
    glEnd();
    panel(2, 0, 3, 1);
    glBegin(GL_POLYGON);
    for (i = 0; i < 7; i++) {
        double a = 2 * M_PI * i / 7;
        glColor3fv(colours[(i + 2) % 8]);
        glVertex2f(0.9f * (float)cos(a), 0.9f * (float)sin(a));
    }
    glEnd();
    return end_test();
}
