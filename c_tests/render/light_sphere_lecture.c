/* The lecture's sphere: a tetrahedron subdivided four times, lit by one red
 * point light at (1, 2, 3) with the lecture's light colours; left with flat
 * shading (one normal per triangle), right with smooth shading (the normal
 * at each vertex is its position). */
#include "../common.h"

typedef float point[3];

static int smooth;

static void normalize3(point p)
{
    float d = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (d > 0) {
        p[0] /= d;
        p[1] /= d;
        p[2] /= d;
    }
}

static void triangle(point a, point b, point c)
{
    glBegin(GL_POLYGON);
    if (!smooth) {
        point n;
        n[0] = (a[0] + b[0] + c[0]) / 3;
        n[1] = (a[1] + b[1] + c[1]) / 3;
        n[2] = (a[2] + b[2] + c[2]) / 3;
        normalize3(n);
        glNormal3fv(n);
    }
    if (smooth)
        glNormal3fv(a);
    glVertex3fv(a);
    if (smooth)
        glNormal3fv(b);
    glVertex3fv(b);
    if (smooth)
        glNormal3fv(c);
    glVertex3fv(c);
    glEnd();
}

static void divide_triangle(point a, point b, point c, int m)
{
    point v1, v2, v3;
    int j;
    if (m > 0) {
        for (j = 0; j < 3; j++) v1[j] = a[j] + b[j];
        normalize3(v1);
        for (j = 0; j < 3; j++) v2[j] = a[j] + c[j];
        normalize3(v2);
        for (j = 0; j < 3; j++) v3[j] = b[j] + c[j];
        normalize3(v3);
        divide_triangle(a, v1, v2, m - 1);
        divide_triangle(c, v2, v3, m - 1);
        divide_triangle(b, v3, v1, m - 1);
        divide_triangle(v1, v3, v2, m - 1);
    } else {
        triangle(a, b, c);
    }
}

static void tetrahedron(int m)
{
    point v[4] = {{0.0f, 0.0f, 1.0f}, {0.0f, 0.942809f, -0.333333f},
                  {-0.816497f, -0.471405f, -0.333333f}, {0.816497f, -0.471405f, -0.333333f}};
    divide_triangle(v[0], v[1], v[2], m);
    divide_triangle(v[3], v[2], v[1], m);
    divide_triangle(v[0], v[3], v[1], m);
    divide_triangle(v[0], v[2], v[3], m);
}

int main(int argc, char **argv)
{
    GLfloat diffuse0[] = {1.0f, 0.0f, 0.0f, 1.0f};
    GLfloat ambient0[] = {1.0f, 0.0f, 0.0f, 1.0f};
    GLfloat specular0[] = {1.0f, 0.0f, 0.0f, 1.0f};
    GLfloat light0_pos[] = {1.0f, 2.0f, 3.0f, 1.0f};
    GLfloat mat_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat_diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    begin_test(argc, argv, 256, 128);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light0_pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, 128, 128);
    glShadeModel(GL_FLAT);
    smooth = 0;
    tetrahedron(4);
    glViewport(128, 0, 128, 128);
    glShadeModel(GL_SMOOTH);
    smooth = 1;
    tetrahedron(4);
    return end_test();
}
