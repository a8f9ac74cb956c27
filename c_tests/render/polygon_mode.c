/* glPolygonMode for front and back faces separately. Columns: front FILL,
 * LINE, POINT; rows: back FILL, LINE, POINT. Each panel has a front-facing
 * (counter-clockwise) smooth triangle on the left and a back-facing quad on
 * the right; point mode draws the vertices, line mode the edges. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLenum modes[3] = {GL_FILL, GL_LINE, GL_POINT};
    int f, b;
    begin_test(argc, argv, 192, 192);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(3);
    for (f = 0; f < 3; f++) {
        for (b = 0; b < 3; b++) {
            panel(f, 2 - b, 3, 3);
            glPolygonMode(GL_FRONT, modes[f]);
            glPolygonMode(GL_BACK, modes[b]);
            glBegin(GL_TRIANGLES);
            glColor3f(1, 0, 0);
            glVertex2f(-0.9f, -0.8f);
            glColor3f(0, 1, 0);
            glVertex2f(-0.1f, -0.6f);
            glColor3f(0, 0, 1);
            glVertex2f(-0.6f, 0.8f);
            glEnd();
            glBegin(GL_QUADS);
            glColor3f(1, 1, 0);
            glVertex2f(0.1f, -0.7f);
            glColor3f(0, 1, 1);
            glVertex2f(0.2f, 0.7f);
            glColor3f(1, 0, 1);
            glVertex2f(0.85f, 0.75f);
            glColor3f(1, 1, 1);
            glVertex2f(0.8f, -0.8f);
            glEnd();
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return end_test();
}
