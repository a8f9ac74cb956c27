/* glColorMask: first a clear to black with only green and alpha writable
 * turns the grey ground (0.4 everywhere) into (0.4, 0, 0.4, alpha 0): glClear
 * obeys the mask. Then each of 8 panels draws a white quad with a different
 * mask (R, G, B, A, RG, GB, RGB, none), and an orange bar is drawn with every
 * channel writable. Alpha is compared. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLboolean masks[8][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1},
                                          {1, 1, 0, 0}, {0, 1, 1, 0}, {1, 1, 1, 0}, {0, 0, 0, 0}};
    int i;
    begin_test(argc, argv, 128, 96);
    glClearColor(0.4f, 0.4f, 0.4f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        panel(i % 4, 1 + i / 4, 4, 3);
        glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
        glColor4f(1, 1, 1, 1);
        glRectf(-0.8f, -0.8f, 0.8f, 0.8f);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, 128, 32);
    glColor4f(1, 0.5f, 0, 0.5f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    return end_test();
}
