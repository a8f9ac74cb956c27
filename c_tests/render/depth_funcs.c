/* All eight depth functions (piglit's depthfunc), one per panel (bottom row:
 * NEVER LESS EQUAL LEQUAL, top row: GREATER NOTEQUAL GEQUAL ALWAYS). Each
 * panel has a grey reference band at depth 0.5 drawn with GL_LESS; then a
 * green ramp from depth 0 (left) to 1 (right) over the band and a blue band
 * at exactly the reference depth are drawn with the panel's function. */
#include "../common.h"

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void band(float y0, float y1)
{
    glBegin(GL_QUADS);
    glVertex3f(-0.9f, y0, 0);
    glVertex3f(0.9f, y0, 0);
    glVertex3f(0.9f, y1, 0);
    glVertex3f(-0.9f, y1, 0);
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 256, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 8; i++) {
        panel(i % 4, i / 4, 4, 2);
        glDepthFunc(GL_LESS);
        glColor3f(0.5f, 0.5f, 0.5f);
        band(-0.6f, 0.6f);
        glDepthFunc(funcs[i]);
        /* z from -1 (depth 0) to 1 (depth 1); the identity projection maps
         * z_ndc = z, and window depth = (z + 1) / 2. */
        glBegin(GL_QUADS);
        glColor3f(0, 1, 0);
        glVertex3f(-1, -0.9f, -1);
        glVertex3f(1, -0.9f, 1);
        glVertex3f(1, 0.1f, 1);
        glVertex3f(-1, 0.1f, -1);
        glEnd();
        glColor3f(0, 0, 1);
        band(0.3f, 0.9f);
    }
    return end_test();
}
