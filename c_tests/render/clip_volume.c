/* All six clip planes: a tilted, lit-looking slab of colour that crosses the
 * near and far planes of an orthographic view, and a large triangle that
 * crosses all four sides. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, 1, 3);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -2);
    glBegin(GL_TRIANGLES);
    glColor3f(0.3f, 0.3f, 1);
    glVertex3f(-3.5f, -2.5f, 0);
    glColor3f(0.3f, 1, 0.3f);
    glVertex3f(3.5f, -2.5f, 0);
    glColor3f(1, 0.3f, 0.3f);
    glVertex3f(0, 4, 0);
    glEnd();
    glRotatef(60, 0, 1, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0);
    glVertex3f(-3, -1, 0);
    glColor3f(1, 0, 1);
    glVertex3f(3, -1, 0);
    glColor3f(0, 1, 1);
    glVertex3f(3, 1, 0);
    glColor3f(1, 1, 1);
    glVertex3f(-3, 1, 0);
    glEnd();
    return end_test();
}
