/* glBlendFunc: every source factor (columns, left to right: ZERO, ONE,
 * SRC_COLOR, ONE_MINUS_SRC_COLOR, DST_COLOR, ONE_MINUS_DST_COLOR, SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA, DST_ALPHA, ONE_MINUS_DST_ALPHA, SRC_ALPHA_SATURATE)
 * against every destination factor (rows, bottom to top, the first ten).
 * In each 20x20 cell a smooth-shaded destination quad with alpha from 0.2 to
 * 0.9 is drawn unblended, then a translucent smooth-shaded source quad
 * overlapping its upper right part is blended over it. The context has
 * destination alpha (OSMESA_RGBA), and alpha is compared. */
#include "../common.h"

static const GLenum factors[11] = {
    GL_ZERO,      GL_ONE,       GL_SRC_COLOR,           GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};

static void quad(float x0, float y0, float x1, float y1, const float c[4][4])
{
    glBegin(GL_QUADS);
    glColor4fv(c[0]);
    glVertex2f(x0, y0);
    glColor4fv(c[1]);
    glVertex2f(x1, y0);
    glColor4fv(c[2]);
    glVertex2f(x1, y1);
    glColor4fv(c[3]);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    /* Affine in x and y (corner 2 = corner 1 + corner 3 - corner 0), so the
     * diagonal a quad is split along does not show. */
    static const float dst[4][4] = {
        {0.9f, 0.2f, 0.1f, 0.2f}, {0.2f, 0.8f, 0.3f, 0.5f}, {0.0f, 0.9f, 0.8f, 0.9f}, {0.7f, 0.3f, 0.6f, 0.6f}};
    static const float src[4][4] = {
        {0.3f, 0.9f, 0.6f, 0.3f}, {0.9f, 0.5f, 0.2f, 0.7f}, {1.0f, 0.2f, 0.5f, 0.9f}, {0.4f, 0.6f, 0.9f, 0.5f}};
    int i, j;
    begin_test(argc, argv, 220, 200);
    glClearColor(0.25f, 0.25f, 0.25f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(220, 200);
    for (j = 0; j < 10; j++) {
        for (i = 0; i < 11; i++) {
            float x = 20.0f * i, y = 20.0f * j;
            glDisable(GL_BLEND);
            quad(x + 1, y + 1, x + 15, y + 15, dst);
            glEnable(GL_BLEND);
            glBlendFunc(factors[i], factors[j]);
            quad(x + 5, y + 5, x + 19, y + 19, src);
        }
    }
    return end_test();
}
