/* glOrtho and gluOrtho2D: the same cube under a square orthographic view,
 * one that does not keep the aspect ratio (stretched), one with left > right
 * (mirrored), and gluOrtho2D drawing in pixel units. */
#include "../common.h"
#include "../shapes.h"

static void cube(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30, 1, 0, 0);
    glRotatef(40, 0, 1, 0);
    draw_cube(0.6f);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    panel(0, 1, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    cube();
    panel(1, 1, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -1, 1, -2, 2);
    cube();
    panel(0, 0, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(1, -1, -1, 1, -2, 2);
    cube();
    panel(1, 0, 2, 2);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 64, 0, 64);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 0);
    glRectf(8, 8, 40, 24);
    glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(20, 30);
    glVertex2f(56, 30);
    glVertex2f(38, 60);
    glEnd();
    return end_test();
}
