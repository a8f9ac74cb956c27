/* A single-buffered program that draws outside its display callback: each
 * mouse press paints the pixel under the pointer, a timer paints the bottom
 * row, each followed by glFlush (the classic "click to draw points"). */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int displays;

static void display(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    if (++displays == 2) {
        /* Render-and-quit: the second display paints the top-left pixel green and exits. */
        glColor3f(0, 1, 0);
        glRecti(0, glutGet(GLUT_WINDOW_HEIGHT) - 1, 1, glutGet(GLUT_WINDOW_HEIGHT));
        glFlush();
        exit(0);
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

static void mouse(int button, int state, int x, int y)
{
    int h = glutGet(GLUT_WINDOW_HEIGHT);
    (void)button;
    if (state != GLUT_DOWN)
        return;
    glColor3f(1, 0, 0);
    glRecti(x, h - 1 - y, x + 1, h - y);
    glFlush();
}

static void timer(int value)
{
    (void)value;
    glColor3f(0, 0, 1);
    glRecti(0, 0, glutGet(GLUT_WINDOW_WIDTH), 1);
    glFlush();
}

static void keyboard(unsigned char key, int x, int y)
{
    printf("key %c %d %d\n", key, x, y);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(40, 30);
    glutCreateWindow("paint");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutKeyboardFunc(keyboard);
    glutTimerFunc(50, timer, 0);
    glutMainLoop();
    return 3;
}
