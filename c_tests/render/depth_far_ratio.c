/* A near/far ratio of 1e9 (gluPerspective near 1e-3, far 1e6): window
 * depths of distant surfaces round to the far plane, and then must fail
 * GL_LESS against the cleared depth of 1.0 (Mesa draws nothing of them).
 * Left: quads at growing distances up to the far plane, each drawn over the
 * cleared depth; right: the same with GL_LEQUAL, which passes them. */
#include "../common.h"

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(90.0, 1.0, 1e-3, 1e6);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 8; i++) {
        /* Distances from 1e3 to 9.9e5, each quad a row of the image. */
        float d = (float)(1e3 * pow(990.0, i / 7.0));
        float y0 = d * (-1.0f + i * 0.25f), y1 = y0 + d * 0.2f;
        int k;
        for (k = 0; k < 2; k++) {
            float x0 = d * (k == 0 ? -0.95f : 0.05f), x1 = x0 + d * 0.9f;
            glDepthFunc(k == 0 ? GL_LESS : GL_LEQUAL);
            glColor3f(0.2f + 0.1f * i, 0.9f - 0.1f * i, k ? 0.9f : 0.3f);
            glBegin(GL_QUADS);
            glVertex3f(x0, y0, -d);
            glVertex3f(x1, y0, -d);
            glVertex3f(x1, y1, -d);
            glVertex3f(x0, y1, -d);
            glEnd();
        }
    }
    return end_test();
}
