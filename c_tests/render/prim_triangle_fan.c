/* GL_TRIANGLE_FAN: a disc of 20 triangles around an off-centre hub, and a
 * half disc. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(50.3f, 60.7f);
    for (i = 0; i <= 20; i++) {
        double a = 2 * M_PI * i / 20;
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), 0.5f);
        glVertex2f(56 + 44 * (float)cos(a), 64 + 44 * (float)sin(a));
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0, 0, 1);
    glVertex2f(110, 10);
    for (i = 0; i <= 6; i++) {
        double a = M_PI * i / 6;
        glColor3f(1, i / 6.0f, 0);
        glVertex2f(110 + 16 * (float)cos(a), 10 + 16 * (float)sin(a));
    }
    glEnd();
    return end_test();
}
