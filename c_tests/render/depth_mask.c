/* glDepthMask: with the mask off, a near red square writes no depth, so a
 * farther green square drawn later covers it (left); with the mask on the red
 * square hides the green one (right). glClear does not touch a masked depth
 * buffer: the blue bar at the end is tested against the depths left before
 * that clear. */
#include "../common.h"

static void square(float x, float y, float s, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x, y, z);
    glVertex3f(x + s, y, z);
    glVertex3f(x + s, y + s, z);
    glVertex3f(x, y + s, z);
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glOrtho(0, 128, 0, 64, -1, 1);
    glDepthMask(GL_FALSE);
    glColor3f(1, 0, 0);
    square(8, 8, 32, 0.5f); /* near (depth 0.25) */
    glDepthMask(GL_TRUE);
    glColor3f(0, 1, 0);
    square(24, 24, 32, -0.5f); /* far (depth 0.75) */
    glColor3f(1, 0, 0);
    square(72, 8, 32, 0.5f);
    glColor3f(0, 1, 0);
    square(88, 24, 32, -0.5f);
    /* A masked clear changes nothing. */
    glDepthMask(GL_FALSE);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_TRUE);
    /* At depth 0.5: passes over the background (1.0) and the far green squares
     * (0.75), fails over the red square of the right half (0.25). */
    glColor3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(0, 28, 0);
    glVertex3f(128, 28, 0);
    glVertex3f(128, 36, 0);
    glVertex3f(0, 36, 0);
    glEnd();
    return end_test();
}
