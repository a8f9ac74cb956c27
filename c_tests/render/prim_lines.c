/* GL_LINES in 24 directions from a common centre, with per-vertex colours,
 * plus horizontal and vertical lines on pixel centres and on pixel edges
 * (the diamond-exit rule decides which pixels they cover). */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    for (i = 0; i < 24; i++) {
        double a = 2 * M_PI * i / 24;
        glColor3f(1, 1, 1);
        glVertex2f(64.3f + 8 * (float)cos(a), 64.6f + 8 * (float)sin(a));
        glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2);
        glVertex2f(64.3f + 56 * (float)cos(a), 64.6f + 56 * (float)sin(a));
    }
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    /* On pixel centres. */
    glVertex2f(2.5f, 2.5f);
    glVertex2f(30.5f, 2.5f);
    glVertex2f(2.5f, 4.5f);
    glVertex2f(2.5f, 30.5f);
    /* On pixel edges. */
    glVertex2f(98.0f, 2.0f);
    glVertex2f(126.0f, 2.0f);
    glVertex2f(126.0f, 4.0f);
    glVertex2f(126.0f, 30.0f);
    /* Right to left and top to bottom. */
    glVertex2f(30.5f, 124.5f);
    glVertex2f(2.5f, 124.5f);
    glVertex2f(4.5f, 122.5f);
    glVertex2f(4.5f, 98.5f);
    /* Exact diagonals. */
    glVertex2f(100.5f, 100.5f);
    glVertex2f(125.5f, 125.5f);
    glVertex2f(100.0f, 125.0f);
    glVertex2f(125.0f, 100.0f);
    glEnd();
    return end_test();
}
