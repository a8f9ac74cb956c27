/* GL_QUADS with per-vertex colours (the split diagonal shows in the shading:
 * softgl splits as a fan from the first vertex, as llvmpipe does), a rotated
 * quad, and an incomplete last quad (ignored). */
#include "../common.h"

static void quad(float x, float y, float w, float h)
{
    glColor3f(1, 0, 0);
    glVertex2f(x, y);
    glColor3f(0, 1, 0);
    glVertex2f(x + w, y);
    glColor3f(0, 0, 1);
    glVertex2f(x + w, y + h);
    glColor3f(1, 1, 1);
    glVertex2f(x, y + h);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    quad(4, 4, 56, 56);
    quad(68.5f, 4.5f, 55, 40);
    glColor3f(1, 1, 0);
    glVertex2f(32, 66);
    glColor3f(0, 1, 1);
    glVertex2f(60, 94);
    glColor3f(1, 0, 1);
    glVertex2f(32, 122);
    glColor3f(0.2f, 0.2f, 0.2f);
    glVertex2f(4, 94);
    glVertex2f(70, 70); /* incomplete */
    glVertex2f(120, 70);
    glVertex2f(120, 120);
    glEnd();
    glBegin(GL_QUADS);
    quad(124, 124, -50, -50); /* clockwise corners */
    glEnd();
    return end_test();
}
