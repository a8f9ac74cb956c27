/* quadrics.c -- a little scene built from GLU quadrics, in four styles.
 *
 * GLU's quadric objects tessellate spheres, cylinders (and cones, a
 * cylinder with one radius 0) and disks, with normals for lighting. One
 * quadric object is made with gluNewQuadric and its draw style changed
 * with gluQuadricDrawStyle: the table top and legs are filled
 * (GLU_FILL), the globe is a wire frame of its slices and stacks
 * (GLU_LINE), the lamp shade shows only its outline (GLU_SILHOUETTE), and
 * the ball beside it is a cloud of its vertices (GLU_POINT). The vase is a
 * cone frustum open at the top: two-sided lighting lights its inside with
 * the normals reversed. The floor is a partial disk (gluPartialDisk), a
 * 300-degree fan. One directional light; flat or smooth normals with 'n'.
 *
 *   s       every object in the next style (fill, line, silhouette, point)
 *   n       GLU_FLAT / GLU_SMOOTH normals
 *   arrows  turn the scene
 *
 * softgl-demo: --size 640x480
 * softgl-demo filled: --size 640x480 --events "key:s"
 * softgl-demo lines: --size 640x480 --events "key:s key:s"
 * softgl-demo flat: --size 640x480 --events "key:s key:n special:LEFT special:LEFT"
 *
 * (The flat render is all filled: SGI's GLU computes no per-face normal for
 * the line, silhouette and point styles under GLU_FLAT and draws with
 * whatever its uninitialised variables hold, so those pictures differ from
 * run to run on Mesa.)
 */

#include <stdlib.h>
#include <GL/glut.h>

GLUquadricObj *quad;
int all_style = -1; /* -1: each object its own style */
GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
GLenum normals = GLU_SMOOTH;
GLfloat spin = -30.0, tilt = 20.0;

void material(GLfloat r, GLfloat g, GLfloat b, GLfloat shininess)
{
    GLfloat colour[4], white[4] = {0.6, 0.6, 0.6, 1.0};
    colour[0] = r;
    colour[1] = g;
    colour[2] = b;
    colour[3] = 1.0;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void style(GLenum own)
{
    gluQuadricDrawStyle(quad, all_style < 0 ? own : styles[all_style]);
    gluQuadricNormals(quad, normals);
    gluQuadricOrientation(quad, GLU_OUTSIDE);
}

void table(void)
{
    int i;
    material(0.55, 0.35, 0.2, 10.0);
    style(GLU_FILL);
    /* top: a disk on each side of a short cylinder */
    glPushMatrix();
    glTranslatef(0.0, 0.0, 1.0);
    gluCylinder(quad, 1.6, 1.6, 0.1, 40, 1);
    glTranslatef(0.0, 0.0, 0.1);
    gluDisk(quad, 0.0, 1.6, 40, 4);
    glPopMatrix();
    /* four legs */
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glRotatef(45.0 + 90.0 * i, 0.0, 0.0, 1.0);
        glTranslatef(1.1, 0.0, 0.0);
        gluCylinder(quad, 0.08, 0.05, 1.0, 12, 2);
        glPopMatrix();
    }
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, -9.0, 4.5, 0.0, 0.0, 0.7, 0.0, 0.0, 1.0);
    glRotatef(tilt, 1.0, 0.0, 0.0);
    glRotatef(spin, 0.0, 0.0, 1.0);

    /* the floor: a partial disk, a fan of 300 degrees */
    material(0.3, 0.35, 0.45, 5.0);
    style(GLU_FILL);
    gluPartialDisk(quad, 0.5, 3.5, 30, 5, 30.0, 300.0);

    table();

    /* the globe on the table, a wire frame */
    glPushMatrix();
    glTranslatef(-0.6, 0.3, 1.6);
    glRotatef(23.5, 0.0, 1.0, 0.0);
    material(0.3, 0.8, 0.4, 30.0);
    style(GLU_LINE);
    gluSphere(quad, 0.45, 18, 12);
    glPopMatrix();

    /* the lamp: a silhouette shade on a thin stand */
    glPushMatrix();
    glTranslatef(0.7, 0.2, 1.11);
    material(0.8, 0.8, 0.7, 50.0);
    style(GLU_FILL);
    gluDisk(quad, 0.0, 0.2, 16, 1);
    gluCylinder(quad, 0.03, 0.03, 0.6, 8, 1);
    glTranslatef(0.0, 0.0, 0.45);
    material(1.0, 0.8, 0.3, 20.0);
    style(GLU_SILHOUETTE);
    gluCylinder(quad, 0.45, 0.2, 0.4, 24, 3);
    glPopMatrix();

    /* the vase: open at the top; two-sided lighting lights its inside */
    glPushMatrix();
    glTranslatef(0.1, -0.8, 1.1);
    material(0.7, 0.2, 0.3, 60.0);
    style(GLU_FILL);
    gluCylinder(quad, 0.15, 0.28, 0.6, 20, 3);
    glPopMatrix();

    /* a ball on the floor, as points */
    glPushMatrix();
    glTranslatef(2.0, -1.5, 0.45);
    material(0.9, 0.9, 0.2, 40.0);
    style(GLU_POINT);
    gluSphere(quad, 0.45, 24, 16);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (GLfloat)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 's':
        all_style = all_style == 3 ? -1 : all_style + 1;
        break;
    case 'n':
        normals = normals == GLU_SMOOTH ? GLU_FLAT : GLU_SMOOTH;
        glShadeModel(normals == GLU_FLAT ? GL_FLAT : GL_SMOOTH);
        break;
    case 27:
        exit(0);
    }
    glutPostRedisplay();
}

void special(int key, int x, int y)
{
    if (key == GLUT_KEY_LEFT) spin -= 10.0;
    if (key == GLUT_KEY_RIGHT) spin += 10.0;
    if (key == GLUT_KEY_UP) tilt -= 5.0;
    if (key == GLUT_KEY_DOWN) tilt += 5.0;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    GLfloat light[4] = {-2.0, -3.0, 5.0, 0.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("GLU quadrics");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);

    glClearColor(0.05, 0.05, 0.08, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPointSize(2.0);
    quad = gluNewQuadric();

    glutMainLoop();
    return 0;
}
