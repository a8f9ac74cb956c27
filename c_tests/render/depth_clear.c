/* glClearDepth (piglit's depthrange-clear idea): the depth buffer is cleared
 * to 0, 0.25, 0.5, 0.75 and 1 in turn, and after each clear a ramp from depth 0
 * (left) to 1 (right) is drawn with GL_LESS in the next row: only the part
 * nearer than the clear value appears. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const double clears[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
    int i;
    begin_test(argc, argv, 128, 80);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 5; i++) {
        glClearDepth(clears[i]);
        glClear(GL_DEPTH_BUFFER_BIT);
        panel(0, i, 1, 5);
        glBegin(GL_QUADS);
        glColor3f(1, 0.2f * i, 0);
        glVertex3f(-1, -0.8f, -1);
        glColor3f(0, 0.2f * i, 1);
        glVertex3f(1, -0.8f, 1);
        glVertex3f(1, 0.8f, 1);
        glColor3f(1, 0.2f * i, 0);
        glVertex3f(-1, 0.8f, -1);
        glEnd();
    }
    return end_test();
}
