/* Triangles at the eye: crossing the near plane, with a vertex at w = 0,
 * just in front of or behind the eye (w = ±1e-30), entirely behind it, and
 * behind it with huge coordinates. Prints "near CASE DRAWN_PIXELS SUM"
 * (SUM: the drawn pixels' positions summed, a cheap fingerprint). */
#include "extremes.h"

#define W 64

static void show(const char *name)
{
    long sum = 0;
    int n = 0, i;
    glFinish();
    for (i = 0; i < W * W; i++)
        if (ex_buf[i * 4] | ex_buf[i * 4 + 1] | ex_buf[i * 4 + 2]) {
            n++;
            sum += i;
        }
    printf("near %s %d %ld 0x%04x\n", name, n, sum, glGetError());
}

static void tri4(const float a[4], const float b[4], const float c[4])
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex4fv(a);
    glColor3f(0, 1, 0);
    glVertex4fv(b);
    glColor3f(0, 0, 1);
    glVertex4fv(c);
    glEnd();
}

int main(void)
{
    static const float a[4] = {-0.6f, -0.5f, 0, 1}, b[4] = {0.7f, -0.4f, 0, 1};
    float c[4];
    ex_begin(W, W);
    ex_identity();
    glShadeModel(GL_SMOOTH);
    c[0] = 0.1f; c[1] = 0.8f; c[2] = 0; c[3] = 1; tri4(a, b, c); show("in_front");
    c[3] = 1e-30f; tri4(a, b, c); show("w_1e-30");
    c[3] = 0; tri4(a, b, c); show("w_0");
    c[3] = -1e-30f; tri4(a, b, c); show("w_-1e-30");
    c[3] = -1; tri4(a, b, c); show("w_-1");
    c[0] = 1e30f; c[1] = 1e30f; c[3] = -1e-3f; tri4(a, b, c); show("behind_huge");
    c[0] = 0.1f; c[1] = 0.8f; c[2] = -5; c[3] = 1; tri4(a, b, c); show("before_near");
    c[2] = -1e30f; tri4(a, b, c); show("before_near_huge");
    {
        static const float d[4] = {-0.6f, -0.5f, 0, -1}, e[4] = {0.7f, -0.4f, 0, -1}, f[4] = {0.1f, 0.8f, 0, -1};
        tri4(d, e, f);
        show("all_behind");
    }
    /* In perspective: a floor from under the eye to far away. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, 1, 0.1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(-1e6f, -1, 1e6f);
    glVertex3f(1e6f, -1, 1e6f);
    glVertex3f(0, -1, -1e6f);
    glEnd();
    show("floor_through_eye");
    return ex_end();
}
