/* glPointSize: aliased points of sizes 1 to 10 in steps of 0.5 (a size is
 * rounded to a whole number of pixels), with centres at pixel centres (upper
 * rows) and at pixel corners (lower rows). */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 256, 64);
    pixel_projection(256, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 19; i++) {
        float size = 1.0f + 0.5f * i;
        glPointSize(size);
        glBegin(GL_POINTS);
        glColor3f(1, (float)i / 18, 0);
        glVertex2f(8.5f + 13 * i, 48.5f);
        glColor3f(0, (float)i / 18, 1);
        glVertex2f(8.0f + 13 * i, 16.0f);
        glEnd();
    }
    return end_test();
}
