/* lecture_sphere.c -- benchmark (a): the lecture's sphere.
 *
 * A tetrahedron subdivided 5 times (4096 triangles), drawn three times side
 * by side as sphere.c draws it: line loops with lighting off, flat shaded
 * with one normal per facet, smooth shaded with the vertex as normal. One
 * positional light, a specular material, glOrtho. The subdivision is
 * recomputed every frame in immediate mode, as the course program does.
 * 500x500.
 */
#include "sphere.h"

#define DEPTH 5

static int mode; /* 0 wire, 1 flat, 2 smooth */

static void triangle(GLfloat *a, GLfloat *b, GLfloat *c)
{
    if (mode == 0) {
        glBegin(GL_LINE_LOOP);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
        glEnd();
    } else if (mode == 1) {
        GLfloat u[3], w[3], f[3];
        int i;
        for (i = 0; i < 3; i++) {
            u[i] = b[i] - a[i];
            w[i] = c[i] - a[i];
        }
        f[0] = u[1] * w[2] - u[2] * w[1];
        f[1] = u[2] * w[0] - u[0] * w[2];
        f[2] = u[0] * w[1] - u[1] * w[0];
        bench_normalize(f);
        glBegin(GL_TRIANGLES);
        glNormal3fv(f);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
        glEnd();
    } else {
        glBegin(GL_TRIANGLES);
        glNormal3fv(a);
        glVertex3fv(a);
        glNormal3fv(b);
        glVertex3fv(b);
        glNormal3fv(c);
        glVertex3fv(c);
        glEnd();
    }
}

static void divide(GLfloat *a, GLfloat *b, GLfloat *c, int m)
{
    bench_point v1, v2, v3;
    int j;
    if (m <= 0) {
        triangle(a, b, c);
        return;
    }
    for (j = 0; j < 3; j++) {
        v1[j] = a[j] + b[j];
        v2[j] = a[j] + c[j];
        v3[j] = b[j] + c[j];
    }
    bench_normalize(v1);
    bench_normalize(v2);
    bench_normalize(v3);
    divide(a, v1, v2, m - 1);
    divide(c, v2, v3, m - 1);
    divide(b, v3, v1, m - 1);
    divide(v1, v3, v2, m - 1);
}

static void tetrahedron(int m)
{
    divide(bench_tetra[0], bench_tetra[2], bench_tetra[3], m);
    divide(bench_tetra[0], bench_tetra[3], bench_tetra[1], m);
    divide(bench_tetra[0], bench_tetra[1], bench_tetra[2], m);
    divide(bench_tetra[1], bench_tetra[3], bench_tetra[2], m);
}

static void setup(void)
{
    GLfloat mat_ambient[] = {0.2f, 0.2f, 0.5f, 1.0f};
    GLfloat mat_diffuse[] = {0.4f, 0.5f, 1.0f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat light_ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.4, 3.4, -3.4, 3.4, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    printf("# triangles %d\n", 3 * 4 * (1 << (2 * DEPTH)));
}

static void draw(int frame)
{
    GLfloat light_pos[] = {2.0f, 3.0f, 4.0f, 1.0f};
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(-2.2f, 0.0f, 0.0f);
    mode = 0;
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.9f);
    tetrahedron(DEPTH);

    glLoadIdentity();
    mode = 1;
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glShadeModel(GL_FLAT);
    tetrahedron(DEPTH);

    glLoadIdentity();
    glTranslatef(2.2f, 0.0f, 0.0f);
    mode = 2;
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glShadeModel(GL_SMOOTH);
    tetrahedron(DEPTH);
}

int main(int argc, char **argv)
{
    static const struct scene s = {"lecture_sphere", 500, 500, 60, setup, draw, NULL};
    return bench_run(&s, argc, argv);
}
