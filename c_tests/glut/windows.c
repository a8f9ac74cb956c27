/* Several windows, a subwindow, and window management calls. */
#include <GL/freeglut.h>
#include <stdio.h>

static int top, second, sub;

static void show(const char *what)
{
    printf("%s: window %d pos %d,%d size %dx%d parent %d children %d fullscreen %d\n", what, glutGetWindow(),
           glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
           glutGet(GLUT_WINDOW_PARENT), glutGet(GLUT_WINDOW_NUM_CHILDREN), glutGet(GLUT_FULL_SCREEN));
}

static void display(void) { show("display"); glClear(GL_COLOR_BUFFER_BIT); glutSwapBuffers(); }
static void reshape(int w, int h) { printf("reshape %d: %d %d\n", glutGetWindow(), w, h); glViewport(0, 0, w, h); }
static void position(int x, int y) { printf("position %d: %d %d\n", glutGetWindow(), x, y); }
static void status(int s) { printf("status %d: %d\n", glutGetWindow(), s); }
static void close_cb(void) { printf("close %d\n", glutGetWindow()); }

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("key %c in window %d\n", key, glutGetWindow());
    switch (key) {
    case 'f': glutFullScreen(); break;
    case 'g': glutLeaveFullScreen(); break;
    case 's': glutReshapeWindow(50, 40); show("after glutReshapeWindow"); break;
    case 'p': glutPositionWindow(7, 9); break;
    case 'h': glutHideWindow(); break;
    case 'w': glutShowWindow(); break;
    case 'd': glutDestroyWindow(sub); printf("destroyed sub, current %d\n", glutGetWindow()); break;
    case 'x': glutDestroyWindow(glutGetWindow()); break;
    }
}

static void setup(void)
{
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutPositionFunc(position);
    glutWindowStatusFunc(status);
    glutCloseFunc(close_cb);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(30, 20);
    top = glutCreateWindow("top");
    setup();
    sub = glutCreateSubWindow(top, 2, 3, 10, 5);
    setup();
    glutInitWindowPosition(100, 200);
    glutInitWindowSize(16, 12);
    second = glutCreateWindow("second");
    setup();
    printf("ids %d %d %d current %d\n", top, sub, second, glutGetWindow());
    glutSetWindow(top);
    show("main");
    glutMainLoop();
    return 3;
}
