/* How sessions end. argv[1]: "returns", "continue", "leave", "leave-exit",
 * "event" (the program's own glutMainLoopEvent loop, forever),
 * "event-flag" (its own loop until the close callback). */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int running = 1;

static void display(void) { printf("display\n"); glClear(GL_COLOR_BUFFER_BIT); glFlush(); }
static void close_cb(void) { printf("close %d\n", glutGetWindow()); running = 0; }
static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("key %c\n", key);
    if (key == 'l')
        glutLeaveMainLoop();
}
static void bye(void) { printf("atexit\n"); }

int main(int argc, char **argv)
{
    const char *c = argc > 1 ? argv[1] : "";
    long n = 0;
    atexit(bye);
    glutInit(&argc, argv);
    if (strcmp(c, "returns") == 0 || strcmp(c, "leave") == 0 || strcmp(c, "event-flag") == 0)
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    if (strcmp(c, "continue") == 0)
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    printf("action %d\n", glutGet(GLUT_ACTION_ON_WINDOW_CLOSE));
    glutInitWindowSize(10, 10);
    glutCreateWindow("loops");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutCloseFunc(close_cb);
    if (strcmp(c, "continue") == 0) {
        glutCreateWindow("second");
        glutDisplayFunc(display);
        glutCloseFunc(close_cb);
    }
    if (strcmp(c, "event") == 0) {
        for (;;) {
            glutMainLoopEvent();
            printf("iteration %ld\n", ++n);
        }
    }
    if (strcmp(c, "event-flag") == 0) {
        while (running) {
            glutMainLoopEvent();
            printf("iteration %ld\n", ++n);
        }
        printf("loop done\n");
        return 0;
    }
    glutMainLoop();
    printf("returned init=%d\n", glutGet(GLUT_INIT_STATE));
    return 0;
}
