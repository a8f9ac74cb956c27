/* One misuse of GLUT per argv[1]. */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }

static void on_error(const char *fmt, va_list ap)
{
    printf("handler: ");
    vprintf(fmt, ap);
    printf("\n");
}

static void on_warning(const char *fmt, va_list ap)
{
    printf("warning handler: ");
    vprintf(fmt, ap);
    printf("\n");
}

int main(int argc, char **argv)
{
    const char *c = argc > 1 ? argv[1] : "";
    if (strcmp(c, "noinit") == 0) {
        glutCreateWindow("x");
    } else if (strcmp(c, "errorfunc") == 0) {
        glutInitErrorFunc(on_error);
        glutInitWarningFunc(on_warning);
        printf("window %d\n", glutCreateWindow("x"));
        glutInit(&argc, argv);
        glutSetWindow(7);
        glutPostRedisplay();
        printf("still running\n");
        return 0;
    }
    glutInit(&argc, argv);
    if (strcmp(c, "nowindow") == 0) {
        glutPostRedisplay();
    } else if (strcmp(c, "nowindows") == 0) {
        glutMainLoop();
    } else if (strcmp(c, "index") == 0) {
        glutInitDisplayMode(GLUT_INDEX);
        glutCreateWindow("x");
    } else if (strcmp(c, "nodisplay") == 0) {
        glutCreateWindow("x");
        glutMainLoop();
    } else if (strcmp(c, "twice") == 0) {
        glutInit(&argc, argv);
    } else if (strcmp(c, "modifiers") == 0) {
        glutCreateWindow("x");
        printf("modifiers %d\n", glutGetModifiers());
        glutSetWindow(42);
        printf("window %d\n", glutGetWindow());
        return 0;
    } else if (strcmp(c, "script") == 0) {
        glutCreateWindow("x");
        glutDisplayFunc(display);
        printf("main loop\n");
        fflush(stdout);
        glutMainLoop();
    }
    printf("not reached\n");
    return 3;
}
