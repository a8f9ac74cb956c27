/* glLineWidth: aliased lines of widths 1 to 6 (including 1.5 and 2.5) that
 * are horizontal, vertical, x-major and y-major diagonal. A wide aliased line
 * is a run of pixels across the minor axis. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const float widths[8] = {1, 1.5f, 2, 2.5f, 3, 4, 5, 6};
    int i;
    begin_test(argc, argv, 256, 128);
    pixel_projection(256, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        float x = 6 + 31 * i;
        glLineWidth(widths[i]);
        glBegin(GL_LINES);
        glColor3f(1, 1, 1);
        glVertex2f(x, 120.5f); /* horizontal */
        glVertex2f(x + 26, 120.5f);
        glColor3f(1, 0, 0);
        glVertex2f(x + 2.5f, 112); /* vertical */
        glVertex2f(x + 2.5f, 72);
        glColor3f(0, 1, 0);
        glVertex2f(x + 8, 72); /* y-major */
        glVertex2f(x + 20, 110);
        glColor3f(0, 0.5f, 1);
        glVertex2f(x, 40); /* x-major */
        glVertex2f(x + 26, 60);
        glColor3f(1, 1, 0);
        glVertex2f(x, 4); /* 45 degrees */
        glVertex2f(x + 26, 30);
        glEnd();
    }
    return end_test();
}
