/* Clipping of lines and points: lines crossing each side of the view volume
 * (and its near and far planes) are cut; a point is drawn only when its
 * centre is inside the volume, whatever its size. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        double a = 2 * M_PI * i / 16 + 0.05;
        glColor3f(1, 1, 1);
        glVertex3f(0.2f * (float)cos(a), 0.2f * (float)sin(a), 0);
        glColor3f(i % 2, 0.5f, 1 - i % 2);
        /* Odd lines leave through the near or far plane instead. */
        glVertex3f(1.8f * (float)cos(a), 1.8f * (float)sin(a), (i % 2) ? ((i % 4) == 1 ? 3.0f : -3.0f) : 0.0f);
    }
    glEnd();
    glPointSize(7);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 0);
    glVertex3f(0, 0, 0);         /* inside */
    glVertex3f(0.97f, 0.5f, 0);  /* centre inside, square crosses the edge */
    glVertex3f(1.03f, -0.5f, 0); /* centre outside: nothing */
    glVertex3f(-0.5f, 0.5f, 1.5f); /* beyond the near plane: nothing */
    glVertex3f(0.5f, 0.5f, -0.99f); /* just inside the far plane */
    glEnd();
    return end_test();
}
