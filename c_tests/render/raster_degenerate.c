/* Degenerate primitives (piglit's degenerate-prims): triangles of zero area,
 * lines of zero length and repeated vertices draw nothing; a quad with two
 * equal corners is a triangle. A green reference square shows the program ran. */
#include "../common.h"

int main(int argc, char **argv)
{
    begin_test(argc, argv, 64, 64);
    pixel_projection(64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glRectf(2, 2, 10, 10);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 20); glVertex2f(30, 20); glVertex2f(50, 20);       /* collinear */
    glVertex2f(20, 30.5f); glVertex2f(20, 30.5f); glVertex2f(40, 50); /* repeated */
    glVertex2f(5, 40); glVertex2f(5, 40); glVertex2f(5, 40);          /* a point */
    glVertex2f(10.5f, 60.5f); glVertex2f(30.5f, 40.5f); glVertex2f(50.5f, 20.5f); /* diagonal through centres */
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(40.5f, 5.5f); glVertex2f(40.5f, 5.5f);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_QUADS);
    glVertex2f(40, 30); glVertex2f(60, 30); glVertex2f(60, 30); glVertex2f(50, 50);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(20, 50); glVertex2f(30, 50); glVertex2f(40, 50); glVertex2f(50, 50);
    glEnd();
    return end_test();
}
