/* GLU quadrics in every draw style, lit, one per panel of a 4 x 3 grid:
 * spheres, cylinders, a cone seen from inside, disks and partial disks.
 * Rendered by softgl's GLU over softgl's GL and by Mesa's GLU over Mesa's
 * GL (tests/shapes.rs compares the two), and by softgl's GLU over Mesa's GL
 * (which must give Mesa's picture exactly: the same geometry).
 *
 *   ./quadrics_scene out.pam
 */
#include "../common.h"

#define W 256
#define H 192

static GLUquadric *q;

static void view(int col, int row)
{
    panel(col, row, 4, 3);
    /* gluPerspective(40, 1, 1, 20) and a camera 5 away looking down at
     * the origin from -y, +z, made with GL calls only (so that this program
     * can also run with Mesa's GL under softgl's GLU, whose quadrics call
     * the GL by name). */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.364, 0.364, -0.364, 0.364, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(-53.13f, 1, 0, 0);
}

static void style(GLenum draw, GLenum normals, GLenum orientation)
{
    gluQuadricDrawStyle(q, draw);
    gluQuadricNormals(q, normals);
    gluQuadricOrientation(q, orientation);
}

int main(int argc, char **argv)
{
    static const GLfloat light_pos[4] = {1.0f, -2.0f, 3.0f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat gold[4] = {0.9f, 0.7f, 0.2f, 1};
    static const GLfloat teal[4] = {0.2f, 0.7f, 0.7f, 1};

    begin_test(argc, argv, W, H);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    glPointSize(2.0f);
    q = gluNewQuadric();

    /* Top row: spheres. */
    view(0, 2);
    style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE);
    gluSphere(q, 1.2, 24, 16);
    view(1, 2);
    glShadeModel(GL_FLAT);
    style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE);
    gluSphere(q, 1.2, 12, 8);
    glShadeModel(GL_SMOOTH);
    view(2, 2);
    style(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE);
    gluSphere(q, 1.2, 16, 10);
    view(3, 2);
    style(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE);
    gluSphere(q, 1.2, 20, 12);

    /* Middle row: cylinders and a cone. */
    view(0, 1);
    glTranslatef(0, 0, -1);
    style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE);
    gluCylinder(q, 1.0, 0.6, 2.0, 20, 4);
    view(1, 1);
    glTranslatef(0, 0, -1);
    style(GLU_LINE, GLU_NONE, GLU_OUTSIDE);
    glDisable(GL_LIGHTING);
    glColor3f(0.4f, 0.9f, 0.4f);
    gluCylinder(q, 1.0, 1.0, 2.0, 12, 3);
    glEnable(GL_LIGHTING);
    view(2, 1);
    glTranslatef(0, 0, -1);
    style(GLU_SILHOUETTE, GLU_SMOOTH, GLU_OUTSIDE);
    gluCylinder(q, 1.0, 0.3, 2.0, 16, 5);
    view(3, 1);
    glTranslatef(0, 0, -0.8f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE);
    gluCylinder(q, 1.3, 0.0, 1.6, 18, 3);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* Bottom row: disks. */
    view(0, 0);
    style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE);
    gluDisk(q, 0.4, 1.4, 24, 3);
    view(1, 0);
    style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE);
    gluPartialDisk(q, 0.0, 1.4, 16, 2, 30.0, 250.0);
    view(2, 0);
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.5f, 0.9f);
    style(GLU_LINE, GLU_NONE, GLU_OUTSIDE);
    gluPartialDisk(q, 0.5, 1.4, 12, 3, -60.0, 200.0);
    view(3, 0);
    glColor3f(1.0f, 0.9f, 0.4f);
    style(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE);
    gluPartialDisk(q, 0.5, 1.4, 12, 3, 90.0, 270.0);
    style(GLU_POINT, GLU_NONE, GLU_OUTSIDE);
    gluDisk(q, 0.0, 0.4, 10, 2);

    gluDeleteQuadric(q);
    return end_test();
}
