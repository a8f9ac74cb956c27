/* GL_TRIANGLE_STRIP: a curved ribbon (alternating windings inside the strip
 * are fine: the strip's facing follows its first triangle) and a strip of
 * exactly three vertices. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 14; i++) {
        double a = M_PI * i / 13;
        double r = (i % 2) ? 40 : 58;
        glColor3f(i / 13.0f, (i % 2) ? 1.0f : 0.2f, 1.0f - i / 13.0f);
        glVertex2f(64 + (float)(r * cos(a)), 20 + (float)(r * sin(a)));
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 1, 0);
    glVertex2f(50, 100);
    glColor3f(0, 1, 1);
    glVertex2f(78, 100);
    glColor3f(1, 0, 1);
    glVertex2f(64, 124);
    glEnd();
    /* Two vertices: nothing. */
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(0, 0);
    glVertex2f(128, 128);
    glEnd();
    return end_test();
}
