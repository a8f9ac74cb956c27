/* glDepthRange: two crossing quads (red tilts from depth 0 to 1, blue is flat
 * at z = 0) under four ranges: [0,1], [0.5,1] for the blue one only (pushed
 * back), reversed [1,0] (GL_LESS then keeps the farther one) and [0.3,0.3]
 * (everything at one depth, the first drawn wins). */
#include "../common.h"

static void scene(double red_near, double red_far, double blue_near, double blue_far)
{
    glDepthRange(red_near, red_far);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-0.9f, -0.5f, -1);
    glVertex3f(0.9f, -0.5f, 1);
    glVertex3f(0.9f, 0.5f, 1);
    glVertex3f(-0.9f, 0.5f, -1);
    glEnd();
    glDepthRange(blue_near, blue_far);
    glBegin(GL_QUADS);
    glColor3f(0, 0, 1);
    glVertex3f(-0.4f, -0.9f, 0);
    glVertex3f(0.4f, -0.9f, 0);
    glVertex3f(0.4f, 0.9f, 0);
    glVertex3f(-0.4f, 0.9f, 0);
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    panel(0, 1, 2, 2);
    scene(0, 1, 0, 1);
    panel(1, 1, 2, 2);
    scene(0, 1, 0.5, 1);
    panel(0, 0, 2, 2);
    scene(1, 0, 1, 0);
    panel(1, 0, 2, 2);
    scene(0.3, 0.3, 0.3, 0.3);
    glDepthRange(0, 1);
    return end_test();
}
