/* Which depth separations a 24-bit depth buffer still resolves, for
 * near/far ratios from 10 to 1e9 (near = 1) at eye distances around 1.5,
 * 10, 100 and 1000: a red square at distance d, then a green one at
 * d·(1 − s) with GL_LESS, at 16 distances spread over 2% around each (so
 * the result does not hang on where one distance happens to round).
 * s sweeps down by half decades from 0.1. Prints
 * "depth RATIO D S_ALL S_HALF": the smallest s above which every separation
 * resolved at all 16 distances, and the smallest s at which at least half
 * of them did (0: none). */
#include "extremes.h"

static void square(double d, float r, float g)
{
    glColor3f(r, g, 0);
    glBegin(GL_QUADS);
    glVertex3d(-d, -d, -d);
    glVertex3d(d, -d, -d);
    glVertex3d(d, d, -d);
    glVertex3d(-d, d, -d);
    glEnd();
}

int main(void)
{
    static const double ratios[] = {1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    static const double dists[] = {1.5, 10, 100, 1000};
    int ri, di, j;
    ex_begin(4, 4);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (ri = 0; ri < 9; ri++) {
        double f = ratios[ri];
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, f);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        for (di = 0; di < 4; di++) {
            double d0 = dists[di], s_all = 0, s_half = 0;
            int all_so_far = 1;
            if (d0 * 1.03 >= f)
                continue;
            for (j = 2; j <= 20; j++) {
                double s = pow(10.0, -j / 2.0);
                int k, won = 0;
                for (k = 0; k < 16; k++) {
                    double d = d0 * (1 + 0.00137 * k);
                    const GLubyte *p;
                    glClearColor(0, 0, 0, 1);
                    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                    square(d, 1, 0);
                    square(d * (1 - s), 0, 1);
                    p = ex_pixel(2, 2);
                    won += p[1] == 255;
                }
                if (won == 16 && all_so_far)
                    s_all = s;
                else
                    all_so_far = 0;
                if (won >= 8)
                    s_half = s;
            }
            printf("depth %g %g %g %g\n", f, d0, s_all, s_half);
        }
    }
    /* Ratio 1 (near = far) is no frustum at all. */
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 1);
    printf("ratio1_error 0x%04x\n", glGetError());
    glLoadIdentity();
    return ex_end();
}
