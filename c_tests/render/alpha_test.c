/* glAlphaFunc: eight panels, one per function (bottom row NEVER, LESS,
 * EQUAL, LEQUAL; top row GREATER, NOTEQUAL, GEQUAL, ALWAYS), reference 0.5.
 * In each, a quad whose alpha rises from 0 to 1 left to right (and colour
 * with it) is drawn near the eye under the depth test, then a flat bar with
 * alpha exactly 0.5, then a blue quad farther away over the whole panel:
 * where the alpha test discarded a fragment it wrote no depth, so the blue
 * shows there. A strip along the bottom uses reference 1.5, clamped to 1,
 * with GL_LESS: everything but alpha 1 passes. */
#include "../common.h"

static void rect(float x0, float y0, float x1, float y1, float z, float a0, float a1)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.1f, a0);
    glVertex3f(x0, y0, z);
    glColor4f(0.2f, 1.0f, 0.1f, a1);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glColor4f(1.0f, 0.2f, 0.1f, a0);
    glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 160, 96);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 160, 0, 96, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 8; i++) {
        float x = 40.0f * (i % 4), y = 16.0f + 40.0f * (i / 4);
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_NEVER + i, 0.5f);
        rect(x + 2, y + 12, x + 38, y + 38, 0.5f, 0.0f, 1.0f);
        rect(x + 2, y + 2, x + 38, y + 10, 0.5f, 0.5f, 0.5f);
        glDisable(GL_ALPHA_TEST);
        glColor4f(0.2f, 0.3f, 1.0f, 1.0f);
        glRectf(x + 1, y + 1, x + 39, y + 39);
    }
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_LESS, 1.5f);
    rect(2, 2, 158, 14, 0.5f, 0.0f, 1.0f);
    return end_test();
}
