/* Geometry far outside the viewport (piglit's triangle-guardband-viewport):
 * huge triangles are clipped to the viewport, never drawn beyond it; also a
 * viewport partly outside the window, and one larger than the window. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A small viewport; the triangle reaches a thousand viewports away. */
    glViewport(10, 10, 40, 30);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1000, -1000);
    glColor3f(0, 1, 0);
    glVertex2f(1000, -1000);
    glColor3f(0, 0, 1);
    glVertex2f(0, 1000);
    glEnd();
    /* A viewport hanging over the left and top window edges. */
    glViewport(-30, 70, 80, 80);
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 1);
    glVertex2f(0.9f, -0.9f);
    glColor3f(1, 0, 1);
    glVertex2f(0.9f, 0.9f);
    glColor3f(1, 1, 1);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
    /* A viewport larger than the window, with a triangle crossing its edge. */
    glViewport(60, -100, 200, 200);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex2f(-0.9f, 0.1f);
    glColor3f(0.5f, 0, 1);
    glVertex2f(5.0f, 0.5f);
    glColor3f(0, 0.5f, 0.5f);
    glVertex2f(-0.8f, 0.9f);
    glEnd();
    return end_test();
}
