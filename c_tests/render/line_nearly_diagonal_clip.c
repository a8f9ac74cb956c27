/* Nearly diagonal lines through clip rectangles taller than wide and wider
 * than tall. The ends are off the 1/256-pixel grid so that |dx| and |dy|
 * compare one way before snapping and the other way after: a 48x144 window
 * (taller than wide) holds lines whose |dx| is 3/4096 pixel above |dy|
 * before snapping and 1/256 below it after; a 48x12 scissor box (wider
 * than tall) holds lines the other way round. Every fragment inside the
 * rectangle is drawn, whichever axis the line's walk takes. */
#include "../common.h"

#define U (1.0f / 256.0f) /* the sub-pixel unit */

/* A line a -> b, ends given in window pixels (the projection maps object
 * coordinates to them). */
static void line(float ax, float ay, float bx, float by)
{
    glVertex2f(ax, ay);
    glVertex2f(bx, by);
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 48, 144);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 48, 0, 144, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* The window (48 wide): |dx| = 46 + 3/16 U, |dy| = 46 + 2/16 U
     * unsnapped; 46 and 46 + U snapped. The ends are within two pixels of
     * the window's sides, inside the view volume. */
    glBegin(GL_LINES);
    for (i = 0; i < 3; i++) {
        float y = 2.0f + 20.0f * i;
        glColor3f(1, 0.5f * i, 0);
        line(1 + 10 / 16.0f * U, y + 7 / 16.0f * U, 47 + 13 / 16.0f * U, y + 46 + 9 / 16.0f * U);
        /* Falling: a.y's fraction rounds up, b.y's down. */
        glColor3f(0, 1, 0.5f * i);
        line(1 + 10 / 16.0f * U, y + 46 + 9 / 16.0f * U, 47 + 13 / 16.0f * U, y + 7 / 16.0f * U);
    }
    /* One drawn from its other end. */
    glColor3f(1, 1, 1);
    line(47 + 13 / 16.0f * U, 20 + 46 + 9 / 16.0f * U + 10, 1 + 10 / 16.0f * U, 20 + 7 / 16.0f * U + 10);
    glEnd();
    /* A scissor box 48 wide and 12 tall: |dx| = 46 + 2/16 U, |dy| = 46 +
     * 3/16 U unsnapped; 46 + U and 46 snapped. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 100, 48, 12);
    glBegin(GL_LINES);
    for (i = 0; i < 3; i++) {
        float y = 60.0f + 12.0f * i;
        glColor3f(0.5f * i, 0.5f, 1);
        line(1 + 7 / 16.0f * U, y + 10 / 16.0f * U, 47 + 9 / 16.0f * U, y + 46 + 13 / 16.0f * U);
        glColor3f(1, 0, 1 - 0.5f * i);
        line(1 + 7 / 16.0f * U, y + 46 + 13 / 16.0f * U, 47 + 9 / 16.0f * U, y + 10 / 16.0f * U);
    }
    glEnd();
    glDisable(GL_SCISSOR_TEST);
    return end_test();
}
