/* GL_LINE_LOOP: a star whose last vertex joins the first, a long loop of
 * many short segments (as piglit's lineloop), and loops of 1 and 2 vertices. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 10; i++) {
        double a = M_PI / 2 + 2 * M_PI * i / 10, r = (i % 2) ? 12 : 30;
        glColor3f(i % 2, 0.5f, 1 - i % 2);
        glVertex2f(40 + (float)(r * cos(a)), 40 + (float)(r * sin(a)));
    }
    glEnd();
    glColor3f(0, 1, 0);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 500; i++) {
        double a = 2 * M_PI * i / 500;
        glVertex2f(92 + 26 * (float)cos(a), 92 + 26 * (float)sin(a));
    }
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(100, 20);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0);
    glVertex2f(80.5f, 10.5f);
    glColor3f(0, 0, 1);
    glVertex2f(120.5f, 30.5f);
    glEnd();
    return end_test();
}
