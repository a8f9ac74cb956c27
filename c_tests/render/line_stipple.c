/* Line stipple (§3.4.2): GL_LINES restart the pattern at every segment,
 * strips and loops carry the counter across their joints, each glBegin
 * restarts it; the repeat factor stretches each bit; a wide line stipples
 * whole columns; glDisable turns the pattern off again. Endpoints sit off
 * pixel centres so that the fragments are not edge cases of the line rule. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);

    /* Independent segments, 8 on / 8 off. */
    glLineStipple(1, 0x00ff);
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    for (i = 0; i < 4; i++) {
        glVertex2f(4.3f, 6.2f + 6 * i);
        glVertex2f(60.3f + 3 * i, 6.2f + 6 * i);
    }
    glEnd();

    /* A strip: the counter runs on across the joints. Dash-dot, factor 2. */
    glLineStipple(2, 0x27ff);
    glColor3f(0, 1, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(68.2f, 4.3f);
    glVertex2f(123.2f, 20.1f);
    glVertex2f(70.4f, 40.3f);
    glVertex2f(122.1f, 56.7f);
    glEnd();

    /* A loop drawn right to left and downwards (counted from each segment's
     * first vertex), factor 3. */
    glLineStipple(3, 0x5555);
    glColor3f(1, 0, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(58.6f, 70.3f);
    glVertex2f(8.2f, 78.4f);
    glVertex2f(20.3f, 122.2f);
    glEnd();

    /* A wide line: whole columns are dropped. */
    glLineWidth(3);
    glLineStipple(1, 0x0f0f);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(70.3f, 70.4f);
    glVertex2f(120.2f, 90.3f);
    glEnd();
    glLineWidth(1);

    /* Disabled again: solid. */
    glDisable(GL_LINE_STIPPLE);
    glColor3f(0, 1, 0);
    glBegin(GL_LINES);
    glVertex2f(70.3f, 110.4f);
    glVertex2f(120.2f, 112.3f);
    glEnd();
    return end_test();
}
