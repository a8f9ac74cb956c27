/* cube_view.c -- a colour cube seen by a viewer you can move.
 *
 * Lecture 19, "Computer Viewing in OpenGL": the camera is positioned with
 * gluLookAt, the lens is chosen with glFrustum in the reshape callback.
 * Each corner of the cube has its own colour (x,y,z -> r,g,b) and the faces
 * are smooth shaded, so the colours blend across every face.
 *
 *   x / X, y / Y, z / Z   move the viewer along that axis (- / +)
 *   left / middle / right mouse button   spin about the x / y / z axis
 *   the idle callback keeps the cube spinning, 2 degrees a step
 *
 * softgl-demo: --size 500x500
 * softgl-demo moved: --size 500x500 --events "key:X key:X key:Y key:z"
 * softgl-demo spin: --size 500x500 --events "idle:30"
 * softgl-demo spin-z: --size 500x500 --events "click:right:250,250 idle:20"
 */

#include <stdlib.h>
#include <GL/glut.h>

GLfloat vertices[8][3] = {
    {-1.0, -1.0, -1.0}, {1.0, -1.0, -1.0}, {1.0, 1.0, -1.0}, {-1.0, 1.0, -1.0},
    {-1.0, -1.0, 1.0}, {1.0, -1.0, 1.0}, {1.0, 1.0, 1.0}, {-1.0, 1.0, 1.0}
};

GLfloat colors[8][3] = {
    {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 1.0, 0.0},
    {0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 1.0, 1.0}, {0.0, 1.0, 1.0}
};

static GLfloat theta[] = {0.0, 0.0, 0.0};
static int axis = 1;
static GLdouble viewer[] = {2.5, 2.0, 4.0};

/* one face, corners given counter-clockwise as seen from outside */
void face(int a, int b, int c, int d)
{
    glBegin(GL_POLYGON);
    glColor3fv(colors[a]);
    glVertex3fv(vertices[a]);
    glColor3fv(colors[b]);
    glVertex3fv(vertices[b]);
    glColor3fv(colors[c]);
    glVertex3fv(vertices[c]);
    glColor3fv(colors[d]);
    glVertex3fv(vertices[d]);
    glEnd();
}

void colorcube(void)
{
    face(0, 3, 2, 1);
    face(2, 3, 7, 6);
    face(0, 4, 7, 3);
    face(1, 2, 6, 5);
    face(4, 5, 6, 7);
    face(0, 1, 5, 4);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* camera first: gluLookAt is the viewing part of the modelview */
    glLoadIdentity();
    gluLookAt(viewer[0], viewer[1], viewer[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glRotatef(theta[0], 1.0, 0.0, 0.0);
    glRotatef(theta[1], 0.0, 1.0, 0.0);
    glRotatef(theta[2], 0.0, 0.0, 1.0);
    colorcube();

    glFlush();
    glutSwapBuffers();
}

void spin(void)
{
    theta[axis] += 2.0;
    if (theta[axis] > 360.0)
        theta[axis] -= 360.0;
    glutPostRedisplay();
}

void mouse(int btn, int state, int x, int y)
{
    if (state != GLUT_DOWN)
        return;
    if (btn == GLUT_LEFT_BUTTON) axis = 0;
    if (btn == GLUT_MIDDLE_BUTTON) axis = 1;
    if (btn == GLUT_RIGHT_BUTTON) axis = 2;
}

void keys(unsigned char key, int x, int y)
{
    if (key == 'x') viewer[0] -= 0.5;
    if (key == 'X') viewer[0] += 0.5;
    if (key == 'y') viewer[1] -= 0.5;
    if (key == 'Y') viewer[1] += 0.5;
    if (key == 'z') viewer[2] -= 0.5;
    if (key == 'Z') viewer[2] += 0.5;
    if (key == 27) exit(0);
    glutPostRedisplay();
}

/* the lens: a frustum that keeps the window's aspect ratio, near 2, far 20 */
void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glFrustum(-1.0, 1.0, -1.0 * (GLfloat) h / (GLfloat) w,
                  1.0 * (GLfloat) h / (GLfloat) w, 2.0, 20.0);
    else
        glFrustum(-1.0 * (GLfloat) w / (GLfloat) h,
                  1.0 * (GLfloat) w / (GLfloat) h, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutCreateWindow("colorcube viewer");
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutIdleFunc(spin);
    glutMouseFunc(mouse);
    glutKeyboardFunc(keys);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.3, 0.3, 0.35, 1.0);
    glutMainLoop();
}
