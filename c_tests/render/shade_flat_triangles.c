/* Flat shading of triangles: independent triangle i takes vertex 3i+3's
 * colour (the last of its three), strip and fan triangle i take vertex i+2's
 * (counting from 0 here). Panels: GL_TRIANGLES, GL_TRIANGLE_STRIP,
 * GL_TRIANGLE_FAN, each vertex a different colour. */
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
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        static const float v[6][2] = {{-0.9f, -0.9f}, {0.0f, -0.9f}, {-0.5f, 0.0f},
                                      {0.1f, -0.2f}, {0.9f, 0.3f}, {0.0f, 0.9f}};
        glColor3fv(colours[i]);
        glVertex2fv(v[i]);
    }
    glEnd();
    panel(1, 0, 3, 1);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(colours[i]);
        glVertex2f(-0.9f + 0.25f * i, (i % 2) ? 0.6f : -0.6f);
    }
    glEnd();
    panel(2, 0, 3, 1);
    glBegin(GL_TRIANGLE_FAN);
    glColor3fv(colours[7]);
    glVertex2f(0, 0);
    for (i = 0; i < 7; i++) {
        double a = 2 * M_PI * i / 6;
        glColor3fv(colours[i]);
        glVertex2f(0.9f * (float)cos(a), 0.9f * (float)sin(a));
    }
    glEnd();
    return end_test();
}
