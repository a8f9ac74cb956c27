/* The same picture at every scale: a pattern of triangles (edges off the
 * pixel centres) drawn with object coordinates and glOrtho both scaled by s
 * (1e-6 ... 1e7), then translated by t (1e1 ... 1e7) with glOrtho
 * following. Prints "scale S DIFFERING_PIXELS" and "translate T DIFFERING"
 * against the picture at s = 1, t = 0. */
#include "extremes.h"

#define W 64
static GLubyte reference[W * W * 4];

static void pattern(double s, double t)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 12; i++) {
        double a = i * 0.5236 + 0.1, r = 0.9;
        double x0 = 0.013, y0 = -0.021;
        glColor3f((i % 3) / 2.0f, ((i / 3) % 2) * 1.0f, 0.5f + 0.04f * i);
        glVertex2d(t + s * x0, t + s * y0);
        glVertex2d(t + s * r * cos(a), t + s * r * sin(a));
        glVertex2d(t + s * r * cos(a + 0.45), t + s * r * sin(a + 0.45));
    }
    glEnd();
}

static int differing(void)
{
    int n = 0, i;
    glFinish();
    for (i = 0; i < W * W * 4; i += 4)
        if (memcmp(ex_buf + i, reference + i, 3) != 0)
            n++;
    return n;
}

static void view(double s, double t)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(t - s, t + s, t - s, t + s, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(void)
{
    static const double scales[] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};
    static const double moves[] = {1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};
    int i;
    ex_begin(W, W);
    view(1, 0);
    pattern(1, 0);
    glFinish();
    memcpy(reference, ex_buf, sizeof reference);
    for (i = 0; i < 13; i++) {
        view(scales[i], 0);
        pattern(scales[i], 0);
        printf("scale %g %d\n", scales[i], differing());
    }
    for (i = 0; i < 7; i++) {
        view(1, moves[i]);
        pattern(1, moves[i]);
        printf("translate %g %d\n", moves[i], differing());
    }
    return ex_end();
}
