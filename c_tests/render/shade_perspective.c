/* Perspective-correct colour interpolation: a long floor receding from the
 * camera with red near and blue far corners (colours interpolate in eye
 * space, so the change crowds towards the horizon), and a line in depth. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, 1, 0.5, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1, 2, 0, 0, -10, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-2, 0, 1);
    glColor3f(1, 1, 0);
    glVertex3f(2, 0, 1);
    glColor3f(0, 0, 1);
    glVertex3f(2, 0, -40);
    glColor3f(1, 0, 0);
    glVertex3f(-2, 0, 1);
    glColor3f(0, 0, 1);
    glVertex3f(2, 0, -40);
    glColor3f(0, 1, 0);
    glVertex3f(-2, 0, -40);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex3f(-1.5f, 0.8f, 0);
    glColor3f(0, 0, 0);
    glVertex3f(1, 0.8f, -30);
    glEnd();
    return end_test();
}
