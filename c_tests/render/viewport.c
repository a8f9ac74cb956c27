/* glViewport: the same triangle mapped into viewports of different sizes and
 * aspect ratios, one at an odd origin, one 1x1, and glDepthRange-free
 * mapping of NDC corners onto exact window pixels (a quad covering NDC
 * [-1,1]^2 fills its viewport exactly). */
#include "../common.h"

static void scene(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.8f, -0.8f);
    glColor3f(0, 1, 0);
    glVertex2f(0.8f, -0.8f);
    glColor3f(0, 0, 1);
    glVertex2f(0, 0.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 64, 64);
    scene();
    glViewport(70, 3, 55, 20);
    scene();
    glViewport(67, 30, 13, 90);
    scene();
    glViewport(85, 40, 37, 37);
    scene();
    glViewport(10, 70, 1, 1);
    scene();
    glViewport(20, 75, 40, 50);
    scene();
    return end_test();
}
