/* reshape_draws.c - a single-buffered program whose reshape callback draws
 * and flushes before the display callback runs (as course programs do that
 * call their display function from reshape). Both are frames: red (the
 * reshape's), then blue (the display's); a "reshape:WxH" event adds another
 * red and blue pair. */
#include <GL/glut.h>

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

static void display(void)
{
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("reshape_draws");
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
