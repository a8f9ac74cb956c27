/* A course-style program: a lit sphere and a cube seen through
 * gluPerspective/gluLookAt, turned with the arrow keys. */
#include <GL/glut.h>

static float angle = 20.0f;

static void display(void)
{
    static const GLfloat light[] = {1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat red[] = {0.8f, 0.2f, 0.1f, 1.0f};
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 1, 5, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glRotatef(angle, 0, 1, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    {
        GLUquadric *q = gluNewQuadric();
        gluSphere(q, 1.0, 24, 16);
        gluDeleteQuadric(q);
    }
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.3f);
    glBegin(GL_LINE_LOOP);
    glVertex3f(-1.5f, -1.2f, 0); glVertex3f(1.5f, -1.2f, 0); glVertex3f(1.5f, 1.2f, 0); glVertex3f(-1.5f, 1.2f, 0);
    glEnd();
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void special(int key, int x, int y)
{
    (void)x; (void)y;
    if (key == GLUT_KEY_LEFT) angle -= 15;
    if (key == GLUT_KEY_RIGHT) angle += 15;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("spin");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutSpecialFunc(special);
    glutMainLoop();
    return 0;
}
