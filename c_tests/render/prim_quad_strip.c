/* GL_QUAD_STRIP: a bent band of quads with per-vertex colours, and a strip
 * whose odd last vertex is ignored. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 8; i++) {
        float x = 8 + 16 * i, y = 10 + 3.0f * (i - 3.5f) * (i - 3.5f);
        glColor3f(i / 7.0f, 0.2f, 1.0f - i / 7.0f);
        glVertex2f(x, y + 30);
        glColor3f(1.0f, i / 7.0f, 0.0f);
        glVertex2f(x, y);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(0, 1, 0);
    glVertex2f(20, 90);
    glVertex2f(20, 120);
    glColor3f(0, 1, 1);
    glVertex2f(60, 96);
    glVertex2f(60, 114);
    glColor3f(1, 1, 1);
    glVertex2f(100, 90);
    glVertex2f(100, 120);
    glVertex2f(120, 105); /* odd vertex: ignored */
    glEnd();
    return end_test();
}
