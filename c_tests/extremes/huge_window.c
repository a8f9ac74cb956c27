/* Window sizes no GL can draw into are refused, never allocated: a
 * 100000x100000 glutInitWindowSize keeps the default 300x300, a
 * glutReshapeWindow to 2^30 x 2^30 is ignored, and the process stays
 * small. Prints "size W H" after creation and after the reshape, and the
 * peak resident size in MiB. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

static int frames;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    frames++;
    if (frames == 1) {
        glutReshapeWindow(1 << 30, 1 << 30);
        glutPostRedisplay();
    } else {
        struct rusage u;
        getrusage(RUSAGE_SELF, &u);
        printf("size %d %d\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        printf("peak_mib %ld\n", u.ru_maxrss / 1024);
        fflush(stdout);
        exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInitWindowSize(100000, 100000);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutCreateWindow("huge");
    printf("size %d %d\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glutDisplayFunc(display);
    glutIdleFunc(glutPostRedisplay);
    glutMainLoop();
    return 0;
}
