/* Prints every callback GLUT makes, with its arguments, one line each. */
#include <GL/freeglut.h>
#include <stdio.h>

static int frame;

static void display(void)
{
    frame++;
    printf("display %d t=%d\n", frame, glutGet(GLUT_ELAPSED_TIME));
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    printf("reshape %d %d (window %dx%d)\n", w, h, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glViewport(0, 0, w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    printf("keyboard %d %d %d mods=%d\n", key, x, y, glutGetModifiers());
    if (key == 'r')
        glutPostRedisplay();
}

static void keyboard_up(unsigned char key, int x, int y) { printf("keyboard_up %d %d %d\n", key, x, y); }
static void special(int key, int x, int y) { printf("special %d %d %d mods=%d\n", key, x, y, glutGetModifiers()); }
static void special_up(int key, int x, int y) { printf("special_up %d %d %d\n", key, x, y); }
static void mouse(int b, int s, int x, int y) { printf("mouse %d %d %d %d mods=%d\n", b, s, x, y, glutGetModifiers()); }
static void motion(int x, int y) { printf("motion %d %d\n", x, y); }
static void passive(int x, int y) { printf("passive %d %d\n", x, y); }
static void wheel(int w, int d, int x, int y) { printf("wheel %d %d %d %d\n", w, d, x, y); }
static void entry(int s) { printf("entry %d\n", s); }
static void visibility(int s) { printf("visibility %d\n", s); }
static void status(int s) { printf("status %d\n", s); }
static void close_cb(void) { printf("close window=%d\n", glutGetWindow()); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(64, 48);
    printf("window %d\n", glutCreateWindow("trace"));
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutMouseWheelFunc(wheel);
    glutEntryFunc(entry);
    glutVisibilityFunc(visibility);
    glutWindowStatusFunc(status);
    glutCloseFunc(close_cb);
    fflush(stdout);
    glutMainLoop();
    printf("not reached\n");
    return 3;
}
