/* GLU viewing at its edges: gluLookAt with up parallel to the view
 * direction and with eye = centre, gluPerspective with fovy near 0, 180
 * and beyond, aspect 0, zNear 0 and negative. Prints the matrix each call
 * makes ("matrix CASE m0..m15", 6 significant digits), the pixels a unit
 * cube at the origin then covers ("drawn CASE N"), and the GL error. */
#include "extremes.h"

#define W 32

static void cube(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    int i, j;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++)
        for (j = 0; j < 4; j++)
            glVertex3fv(v[f[i][j]]);
    glEnd();
}

static void show(const char *name, GLenum which)
{
    GLfloat m[16];
    int i;
    glGetFloatv(which, m);
    printf("matrix %s", name);
    for (i = 0; i < 16; i++) {
        double x = m[i];
        if (x == 0)
            x = 0;
        printf(" %.6g", x);
    }
    printf("\n");
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    cube();
    printf("drawn %s %d\n", name, ex_count_not(0, 0, 0));
    printf("error %s 0x%04x\n", name, glGetError());
}

static void look(const char *name, double ex, double ey, double ez, double cx, double cy, double cz, double ux,
                 double uy, double uz)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -3, 3, -20, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
    show(name, GL_MODELVIEW_MATRIX);
}

static void persp(const char *name, double fovy, double aspect, double n, double f)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    show(name, GL_PROJECTION_MATRIX);
}

int main(void)
{
    ex_begin(W, W);
    glColor3f(1, 1, 1);
    glDisable(GL_DEPTH_TEST);
    look("lookat_normal", 0, 0, 5, 0, 0, 0, 0, 1, 0);
    look("lookat_up_parallel", 0, 0, 5, 0, 0, 0, 0, 0, 1);
    look("lookat_up_antiparallel", 0, 5, 0, 0, 0, 0, 0, -3, 0);
    look("lookat_eye_is_centre", 1, 2, 3, 1, 2, 3, 0, 1, 0);
    look("lookat_up_zero", 0, 0, 5, 0, 0, 0, 0, 0, 0);
    persp("perspective_normal", 60, 1, 1, 10);
    persp("perspective_fovy_1e-6", 1e-6, 1, 1, 10);
    persp("perspective_fovy_179.999", 179.999, 1, 1, 10);
    persp("perspective_fovy_180", 180, 1, 1, 10);
    persp("perspective_fovy_270", 270, 1, 1, 10);
    persp("perspective_aspect_0", 60, 0, 1, 10);
    persp("perspective_znear_0", 60, 1, 0, 10);
    persp("perspective_znear_negative", 60, 1, -1, 10);
    persp("perspective_near_is_far", 60, 1, 3, 3);
    glEnable(GL_DEPTH_TEST);
    persp("perspective_znear_0_depth", 60, 1, 0, 10);
    return ex_end();
}
