/* Slivers and degenerate triangles. A sliver of length 50 px and height
 * e px (1 to 1e-9) whose long edge lies on a row of pixel centres:
 * "sliver E FRAGMENTS" (the centres strictly inside, or on its bottom edge,
 * which is included). Collinear triangles, repeated vertices and
 * degenerate triangles with huge coordinates draw nothing:
 * "degenerate NAME FRAGMENTS". */
#include "extremes.h"

#define W 64

static void tri(double ax, double ay, double bx, double by, double cx, double cy)
{
    glBegin(GL_TRIANGLES);
    glVertex2d(ax, ay);
    glVertex2d(bx, by);
    glVertex2d(cx, cy);
    glEnd();
}

int main(void)
{
    int k;
    ex_begin(W, W);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, W, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    for (k = 0; k <= 9; k++) {
        double e = pow(10.0, -k);
        glClear(GL_COLOR_BUFFER_BIT);
        /* Counter-clockwise; bottom edge on y = 10.5 (pixel centres). */
        tri(5.25, 10.5, 55.25, 10.5, 55.25, 10.5 + e);
        printf("sliver %g %d\n", e, ex_count_not(0, 0, 0));
    }
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1, 1, 30, 30, 60, 60);
    printf("degenerate collinear %d\n", ex_count_not(0, 0, 0));
    glClear(GL_COLOR_BUFFER_BIT);
    tri(20, 20, 20, 20, 40, 50);
    printf("degenerate repeated %d\n", ex_count_not(0, 0, 0));
    glClear(GL_COLOR_BUFFER_BIT);
    tri(-1e30, -1e30, 1e30, 1e30, 3e30, 3e30);
    printf("degenerate huge_collinear %d\n", ex_count_not(0, 0, 0));
    glClear(GL_COLOR_BUFFER_BIT);
    tri(32, 32, 32, 32, 32, 32);
    printf("degenerate point %d\n", ex_count_not(0, 0, 0));
    /* A sliver from -1e7 to 1e7 px across the window, 0.5 px high. */
    glClear(GL_COLOR_BUFFER_BIT);
    tri(-1e7, 20.3, 1e7, 20.3, 1e7, 20.8);
    printf("sliver_long 0.5 %d\n", ex_count_not(0, 0, 0));
    return ex_end();
}
