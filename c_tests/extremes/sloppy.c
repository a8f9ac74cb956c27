/* A course-style program with the mistakes the misuse report exists for
 * (run with SOFTGL_DEBUG=1 or `softgl run --check`): GL calls before the
 * window exists, a depth test without GLUT_DEPTH, lighting with no light
 * enabled, a lit cube under glScalef without GL_NORMALIZE, a light name out
 * of range, a glPushMatrix without glPopMatrix every frame, a glTranslatef
 * between glBegin and glEnd, one glPopMatrix too many on the projection
 * stack, a call softgl does not implement, and, in the last frame, a glBegin
 * that is never ended. */
#include <GL/glut.h>

static float angle;
static int frame;

void init()
{
    glClearColor(0.1, 0.1, 0.2, 1.0);
    glEnable(GL_DEPTH_TEST);
}

void face(float nx, float ny, float nz)
{
    glNormal3f(nx, ny, nz);
    glBegin(GL_QUADS);
    glVertex3f(-0.3, -0.3, 0.3);
    glVertex3f(0.3, -0.3, 0.3);
    glVertex3f(0.3, 0.3, 0.3);
    glVertex3f(-0.3, 0.3, 0.3);
    glEnd();
}

void display()
{
    frame++;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0 + 8);
    glHistogram(GL_HISTOGRAM, 256, GL_RGB, GL_FALSE);

    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glRotatef(angle, 0, 1, 0);
    glScalef(2, 2, 2);
    face(0, 0, 1);

    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9, -0.9);
    glTranslatef(0.1, 0, 0);
    glVertex2f(-0.7, -0.9);
    glVertex2f(-0.8, -0.7);
    glEnd();

    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    if (frame == 3)
        glBegin(GL_LINES);
    glutSwapBuffers();
}

void idle()
{
    angle += 10;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    init();
    glutCreateWindow("sloppy");
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
