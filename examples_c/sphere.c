/* sphere.c -- a sphere by recursive subdivision of a tetrahedron,
 * shown three times: as a wire frame, flat shaded and smooth shaded.
 *
 * Lecture 19, "Shading in OpenGL": the four steps (enable shading, specify
 * normals, materials and lights). Each triangle of the tetrahedron is split
 * into four and the new vertices are pushed out onto the unit sphere.
 *   left:   the triangles as line loops, lighting off
 *   middle: glShadeModel(GL_FLAT), one normal per triangle computed as
 *           (p1 - p0) x (p2 - p0), so every facet has a single shade
 *   right:  glShadeModel(GL_SMOOTH), the normal at a vertex of a unit
 *           sphere is the vertex itself, so the shading is smooth (Gouraud)
 * One positional light, a material with a specular highlight, glOrtho kept
 * aspect-correct in the reshape callback. Single buffered.
 *
 *   + / -   one more / one fewer subdivision (0 to 6, starts at 4)
 *
 * softgl-demo: --size 500x500
 * softgl-demo coarse: --size 500x500 --events "key:- key:-"
 */

#include <math.h>
#include <GL/glut.h>

typedef GLfloat point[3];

/* a regular tetrahedron inscribed in the unit sphere */
point v[4] = {
    {0.0, 0.0, 1.0},
    {0.0, 0.942809, -0.333333},
    {-0.816497, -0.471405, -0.333333},
    {0.816497, -0.471405, -0.333333}
};

int n = 4;      /* subdivision depth */
int mode;       /* 0 wire, 1 flat, 2 smooth: set by display */

void normal(point p)
{
    double d = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (d > 0.0) {
        p[0] /= d;
        p[1] /= d;
        p[2] /= d;
    }
}

/* a, b, c counter-clockwise seen from outside */
void triangle(point a, point b, point c)
{
    point u, w, f;
    int i;

    if (mode == 0) {
        glBegin(GL_LINE_LOOP);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
        glEnd();
        return;
    }
    if (mode == 1) {
        for (i = 0; i < 3; i++) {
            u[i] = b[i] - a[i];
            w[i] = c[i] - a[i];
        }
        f[0] = u[1] * w[2] - u[2] * w[1];
        f[1] = u[2] * w[0] - u[0] * w[2];
        f[2] = u[0] * w[1] - u[1] * w[0];
        normal(f);
        glBegin(GL_TRIANGLES);
        glNormal3fv(f);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
        glEnd();
        return;
    }
    glBegin(GL_TRIANGLES);
    glNormal3fv(a);
    glVertex3fv(a);
    glNormal3fv(b);
    glVertex3fv(b);
    glNormal3fv(c);
    glVertex3fv(c);
    glEnd();
}

void divide_triangle(point a, point b, point c, int m)
{
    point v1, v2, v3;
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
    normal(v1);
    normal(v2);
    normal(v3);
    divide_triangle(a, v1, v2, m - 1);
    divide_triangle(c, v2, v3, m - 1);
    divide_triangle(b, v3, v1, m - 1);
    divide_triangle(v1, v3, v2, m - 1);
}

void tetrahedron(int m)
{
    divide_triangle(v[0], v[2], v[3], m);
    divide_triangle(v[0], v[3], v[1], m);
    divide_triangle(v[0], v[1], v[2], m);
    divide_triangle(v[1], v[3], v[2], m);
}

void display(void)
{
    /* light position in each sphere's own frame: all three are lit alike */
    GLfloat light_pos[] = {2.0, 3.0, 4.0, 1.0};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glLoadIdentity();
    glTranslatef(-2.2, 0.0, 0.0);
    mode = 0;
    glDisable(GL_LIGHTING);
    glColor3f(0.9, 0.9, 0.9);
    tetrahedron(n);

    glLoadIdentity();
    mode = 1;
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glShadeModel(GL_FLAT);
    tetrahedron(n);

    glLoadIdentity();
    glTranslatef(2.2, 0.0, 0.0);
    mode = 2;
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glShadeModel(GL_SMOOTH);
    tetrahedron(n);

    glFlush();
}

void keys(unsigned char key, int x, int y)
{
    if (key == '+' && n < 6) n++;
    if (key == '-' && n > 0) n--;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-3.4, 3.4, -3.4 * (GLfloat) h / (GLfloat) w,
                3.4 * (GLfloat) h / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-3.4 * (GLfloat) w / (GLfloat) h,
                3.4 * (GLfloat) w / (GLfloat) h, -3.4, 3.4, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void myinit(void)
{
    GLfloat mat_ambient[] = {0.2, 0.2, 0.5, 1.0};
    GLfloat mat_diffuse[] = {0.4, 0.5, 1.0, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat mat_shininess[] = {50.0};
    GLfloat light_ambient[] = {0.1, 0.1, 0.1, 1.0};
    GLfloat light_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_specular[] = {1.0, 1.0, 1.0, 1.0};

    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0, 0.0, 0.0, 1.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("sphere");
    myinit();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keys);
    glutMainLoop();
    return 0;
}
