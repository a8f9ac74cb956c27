/* The lecture's cube_view: a colour cube seen with gluLookAt(1,1,1, 0,0,0,
 * 0,1,0) through glOrtho (left), and placed with glTranslatef(0,0,-d) and
 * glRotatef(90, 0,1,0)... then gluLookAt from another corner through a
 * perspective (right). Depth test on. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 256, 128);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glViewport(0, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -4, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0., 1.0, 0.0);
    draw_cube(1);

    glViewport(128, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    draw_cube(1);
    return end_test();
}
