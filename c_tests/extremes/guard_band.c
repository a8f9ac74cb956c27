/* Huge triangles: a triangle whose vertices lie H viewport-widths away
 * (H from 1 to 1e30) covers the viewport on one side of a line through it.
 * The same half-plane drawn as a small polygon (clipped to the viewport in
 * double precision) is the reference. Prints "guard H DIFFERING_PIXELS",
 * for a steep and a shallow line. */
#include "extremes.h"

#define W 64

/* Clips the half-plane left of P→Q (in NDC) to the square [-1.2, 1.2]². */
static int half_plane(const double p[2], const double q[2], double out[8][2])
{
    double sq[4][2] = {{-1.2, -1.2}, {1.2, -1.2}, {1.2, 1.2}, {-1.2, 1.2}};
    double dx = q[0] - p[0], dy = q[1] - p[1];
    int n = 0, i;
    for (i = 0; i < 4; i++) {
        const double *a = sq[i], *b = sq[(i + 1) % 4];
        double da = dx * (a[1] - p[1]) - dy * (a[0] - p[0]);
        double db = dx * (b[1] - p[1]) - dy * (b[0] - p[0]);
        if (da >= 0) {
            out[n][0] = a[0];
            out[n][1] = a[1];
            n++;
        }
        if ((da >= 0) != (db >= 0)) {
            double t = da / (da - db);
            out[n][0] = a[0] + t * (b[0] - a[0]);
            out[n][1] = a[1] + t * (b[1] - a[1]);
            n++;
        }
    }
    return n;
}

int main(void)
{
    static const double lines[2][2][2] = {{{-0.31, -0.77}, {0.23, 0.91}}, {{-0.93, 0.11}, {0.87, 0.29}}};
    static GLubyte ref[W * W * 4];
    int l, k, i;
    ex_begin(W, W);
    ex_identity();
    glColor3f(1, 1, 1);
    for (l = 0; l < 2; l++) {
        const double *p = lines[l][0], *q = lines[l][1];
        double poly[8][2];
        double dx = q[0] - p[0], dy = q[1] - p[1];
        int n = half_plane(p, q, poly);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_POLYGON);
        for (i = 0; i < n; i++)
            glVertex2d(poly[i][0], poly[i][1]);
        glEnd();
        glFinish();
        memcpy(ref, ex_buf, sizeof ref);
        for (k = 0; k <= 30; k += (k < 8 ? 1 : 2)) {
            double h = pow(10.0, k);
            int diff = 0;
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            /* Far along the line both ways, and far to its left. */
            glVertex2d(p[0] - h * dx, p[1] - h * dy);
            glVertex2d(p[0] + h * dx, p[1] + h * dy);
            glVertex2d(p[0] - h * dy, p[1] + h * dx);
            glEnd();
            glFinish();
            for (i = 0; i < W * W * 4; i += 4)
                if (memcmp(ex_buf + i, ref + i, 3) != 0)
                    diff++;
            printf("guard %d %g %d\n", l, h, diff);
        }
    }
    return ex_end();
}
