/* Timers and idle ticks on the virtual clock: prints when each fires. */
#include <GL/glut.h>
#include <stdio.h>

static int displays, rearm = 3, idles;

static void display(void)
{
    displays++;
    printf("display %d t=%d\n", displays, glutGet(GLUT_ELAPSED_TIME));
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

static void timer(int value)
{
    printf("timer %d t=%d\n", value, glutGet(GLUT_ELAPSED_TIME));
    if (value == 2 && rearm-- > 0)
        glutTimerFunc(30, timer, 2);
    if (value == 3)
        glutPostRedisplay();
}

static void idle(void)
{
    idles++;
    printf("idle %d t=%d\n", idles, glutGet(GLUT_ELAPSED_TIME));
    if (idles == 2)
        glutPostRedisplay();
    if (idles == 3)
        glutTimerFunc(5, timer, 9);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitWindowSize(8, 8);
    glutCreateWindow("timers");
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutTimerFunc(100, timer, 1);
    glutTimerFunc(50, timer, 2);
    glutTimerFunc(100, timer, 3);
    glutTimerFunc(0, timer, 4);
    glutMainLoop();
    return 3;
}
