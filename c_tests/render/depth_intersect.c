/* Depth interpolation: three quads pierce one another in perspective, so the
 * visible boundaries are their lines of intersection. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1, 1.5f, 4, 0, 0, 0, 0, 1, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-1, -1, -1);
    glVertex3f(1, -1, 1);
    glVertex3f(1, 1, 1);
    glVertex3f(-1, 1, -1);
    glColor3f(0, 1, 0);
    glVertex3f(-1, -1, 1);
    glVertex3f(1, -1, -1);
    glVertex3f(1, 1, -1);
    glVertex3f(-1, 1, 1);
    glColor3f(0, 0, 1);
    glVertex3f(-1.2f, 0.3f, -1.2f);
    glVertex3f(1.2f, -0.3f, -1.2f);
    glVertex3f(1.2f, -0.3f, 1.2f);
    glVertex3f(-1.2f, 0.3f, 1.2f);
    glEnd();
    return end_test();
}
