/* Huge triangles: a triangle whose vertices lie H viewport-widths away
 * (H from 1 to 1e30), two of them on a line through the viewport, covers
 * the viewport on one side of that line. The reference is the same
 * half-plane as a small polygon clipped to the viewport in double
 * precision, for the line through the two vertices as glVertex2f rounds
 * them (so what is measured is the implementation's error, not the
 * input's). The far points sit asymmetrically (H and 0.7·H along the line)
 * so that no rounding cancels by symmetry. Prints "guard LINE H
 * DIFFERING_PIXELS" for a steep and a shallow line. */
#include "extremes.h"

#define W 64

/* Clips the half-plane left of A->B to the square [-1.2, 1.2]^2. A and B
 * are floats far away: their difference is exact in double and the line's
 * offset n.A is a sum of two exact products rounded once, so the line is
 * placed to double precision relative to its distance from the origin. */
static int half_plane(const double a[2], const double b[2], double out[8][2])
{
    double sq[4][2] = {{-1.2, -1.2}, {1.2, -1.2}, {1.2, 1.2}, {-1.2, 1.2}};
    double nx = -(b[1] - a[1]), ny = b[0] - a[0];
    double c = fma(nx, a[0], ny * a[1]);
    double len = hypot(nx, ny);
    int n = 0, i;
    nx /= len;
    ny /= len;
    c /= len;
    for (i = 0; i < 4; i++) {
        const double *s0 = sq[i], *s1 = sq[(i + 1) % 4];
        double da = nx * s0[0] + ny * s0[1] - c;
        double db = nx * s1[0] + ny * s1[1] - c;
        if (da >= 0) {
            out[n][0] = s0[0];
            out[n][1] = s0[1];
            n++;
        }
        if ((da >= 0) != (db >= 0)) {
            double t = da / (da - db);
            out[n][0] = s0[0] + t * (s1[0] - s0[0]);
            out[n][1] = s0[1] + t * (s1[1] - s0[1]);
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
        double dx = q[0] - p[0], dy = q[1] - p[1];
        for (k = 0; k <= 30; k += (k < 8 ? 1 : 2)) {
            double h = pow(10.0, k), poly[8][2], a[2], b[2];
            /* Far along the line both ways, and far to its left. */
            float fa[2] = {(float)(p[0] - h * dx), (float)(p[1] - h * dy)};
            float fb[2] = {(float)(p[0] + 0.7 * h * dx), (float)(p[1] + 0.7 * h * dy)};
            float fc[2] = {(float)(p[0] - h * dy), (float)(p[1] + h * dx)};
            int diff = 0, n;
            a[0] = fa[0]; a[1] = fa[1];
            b[0] = fb[0]; b[1] = fb[1];
            n = half_plane(a, b, poly);
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_POLYGON);
            for (i = 0; i < n; i++)
                glVertex2d(poly[i][0], poly[i][1]);
            glEnd();
            glFinish();
            memcpy(ref, ex_buf, sizeof ref);
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            glVertex2fv(fa);
            glVertex2fv(fb);
            glVertex2fv(fc);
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
