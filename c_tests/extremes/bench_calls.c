/* Not a test: the cost of a GL call, to measure what the misuse report's
 * hooks cost when it is off (docs/robustness.md). Sends N glColor3f +
 * glVertex3f pairs as points outside the view volume (so nothing is
 * rasterized) and prints the best of 7 runs in ns per call. */
#include "extremes.h"
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 2000000, i;
    double best = 1e9;
    int r;
    ex_begin(16, 16);
    for (r = 0; r < 7; r++) {
        double t0 = now();
        glBegin(GL_POINTS);
        for (i = 0; i < n; i++) {
            glColor3f(1, 0, 0);
            glVertex3f(5, 5, 5);
        }
        glEnd();
        glFinish();
        t0 = now() - t0;
        if (t0 < best)
            best = t0;
    }
    printf("ns_per_call %.2f\n", best * 1e9 / (2.0 * n));
    return ex_end();
}
