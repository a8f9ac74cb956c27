/* A single-buffered program with its own event loop that draws between its
 * glutMainLoopEvent calls, outside any callback and without glFlush: GLUT
 * notices the changed pixels at the next call, and each is a frame. */
#include <GL/freeglut.h>

static void display(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

static void clear_to(float r, float g, float b)
{
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(8, 8);
    glutCreateWindow("own loop");
    glutDisplayFunc(display);
    glutMainLoopEvent(); /* the display: black */
    clear_to(1, 0, 0);
    glutMainLoopEvent(); /* red */
    glutMainLoopEvent(); /* nothing drawn: no frame */
    clear_to(0, 0, 1);
    glutMainLoopEvent(); /* blue */
    clear_to(0, 1, 0);
    glFlush();
    return 0; /* green: flushed, a frame at exit */
}
