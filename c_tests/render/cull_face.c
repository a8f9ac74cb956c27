/* Face culling by window-space winding. Columns: culling off, GL_FRONT,
 * GL_BACK, GL_FRONT_AND_BACK; bottom row glFrontFace(GL_CCW), top row
 * GL_CW. Each panel has a counter-clockwise red triangle, a clockwise blue
 * quad, a counter-clockwise green polygon and a yellow line (lines and points
 * are never culled). */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLenum modes[4] = {0, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    int i, row;
    begin_test(argc, argv, 256, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    for (row = 0; row < 2; row++) {
        glFrontFace(row ? GL_CW : GL_CCW);
        for (i = 0; i < 4; i++) {
            panel(i, row, 4, 2);
            if (modes[i]) {
                glEnable(GL_CULL_FACE);
                glCullFace(modes[i]);
            } else {
                glDisable(GL_CULL_FACE);
            }
            glColor3f(1, 0, 0);
            glBegin(GL_TRIANGLES);
            glVertex2f(-0.9f, -0.9f);
            glVertex2f(-0.1f, -0.9f);
            glVertex2f(-0.5f, -0.1f);
            glEnd();
            glColor3f(0, 0, 1);
            glBegin(GL_QUADS);
            glVertex2f(0.1f, -0.9f);
            glVertex2f(0.1f, -0.1f);
            glVertex2f(0.9f, -0.1f);
            glVertex2f(0.9f, -0.9f);
            glEnd();
            glColor3f(0, 1, 0);
            glBegin(GL_POLYGON);
            glVertex2f(-0.9f, 0.1f);
            glVertex2f(-0.1f, 0.1f);
            glVertex2f(-0.1f, 0.9f);
            glVertex2f(-0.5f, 0.95f);
            glVertex2f(-0.9f, 0.9f);
            glEnd();
            glColor3f(1, 1, 0);
            glBegin(GL_LINES);
            glVertex2f(0.1f, 0.5f);
            glVertex2f(0.9f, 0.5f);
            glEnd();
            glBegin(GL_POINTS);
            glVertex2f(0.5f, 0.8f);
            glEnd();
        }
    }
    glDisable(GL_CULL_FACE);
    return end_test();
}
