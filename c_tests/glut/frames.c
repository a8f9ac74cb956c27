/* Each display clears to the next colour of a list and draws a white
 * square in the bottom-left quarter. argv[1]: "single" or "double";
 * argv[2] (optional): "noswap" (double-buffered display that never swaps),
 * "noreshape" (no reshape callback: GLUT's default viewport), "exitkey". */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const float colours[][4] = {
    {1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1},
};
static int n, dbl, noswap;

static void display(void)
{
    const float *c = colours[n++ % 6];
    glClearColor(c[0], c[1], c[2], c[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRectf(-1, -1, 0, 0);
    if (dbl && !noswap)
        glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    printf("reshape %d %d\n", w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    if (key == 'q')
        exit(0);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    dbl = argc > 1 && strcmp(argv[1], "double") == 0;
    noswap = argc > 2 && strcmp(argv[2], "noswap") == 0;
    glutInitDisplayMode(GLUT_RGBA | (dbl ? GLUT_DOUBLE : GLUT_SINGLE));
    glutInitWindowSize(40, 30);
    glutCreateWindow("frames");
    glutDisplayFunc(display);
    if (!(argc > 2 && strcmp(argv[2], "noreshape") == 0))
        glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 3;
}
