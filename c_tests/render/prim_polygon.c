/* GL_POLYGON: convex polygons with 3, 5, 6 and 12 vertices and smooth colours
 * (drawn as a fan from the first vertex), and polygons of 1 and 2 vertices
 * (nothing). */
#include "../common.h"

static void ngon(float cx, float cy, float r, int n, float phase)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < n; i++) {
        double a = phase + 2 * M_PI * i / n;
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), (float)i / n);
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    ngon(32, 32, 26, 3, 0.3f);
    ngon(96, 32, 26, 5, 0.1f);
    ngon(32, 96, 26, 6, 0.0f);
    ngon(96, 96, 26, 12, 0.2f);
    glColor3f(1, 1, 1);
    glBegin(GL_POLYGON);
    glVertex2f(64, 64);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(0, 64);
    glVertex2f(128, 64);
    glEnd();
    return end_test();
}
