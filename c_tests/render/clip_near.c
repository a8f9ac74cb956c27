/* Near-plane clipping in perspective: a floor running from behind the camera
 * to far in front, a triangle that pierces the near plane, and a fan around
 * the eye; the parts in front of the near plane remain. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Floor from z = +5 (behind the eye) to z = -20. */
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-3, -1, 5);
    glColor3f(1, 1, 0);
    glVertex3f(3, -1, 5);
    glColor3f(0, 0, 1);
    glVertex3f(3, -1, -20);
    glColor3f(0, 1, 0);
    glVertex3f(-3, -1, -20);
    glEnd();
    /* A triangle with one corner behind the near plane. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex3f(0.2f, 0.1f, 0.5f);
    glColor3f(1, 0, 1);
    glVertex3f(1.5f, 0.8f, -4);
    glColor3f(0, 1, 1);
    glVertex3f(-0.5f, 1.2f, -3);
    glEnd();
    /* Blades around the viewer, each crossing the near plane. */
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex3f(0, -0.3f, 1);
    for (i = 0; i <= 6; i++) {
        double a = M_PI * i / 6;
        glColor3f((float)i / 6, 0.3f, 1 - (float)i / 6);
        glVertex3f(-2.5f * (float)cos(a), -0.5f, -1.5f - 2.5f * (float)sin(a));
    }
    glEnd();
    return end_test();
}
