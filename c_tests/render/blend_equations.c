/* glBlendEquation and glBlendColor: five rows, bottom to top FUNC_ADD,
 * FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN and MAX, each with five factor
 * pairs (columns): (ONE, ONE), (SRC_ALPHA, ONE_MINUS_SRC_ALPHA),
 * (CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR), (CONSTANT_ALPHA,
 * ONE_MINUS_CONSTANT_ALPHA), (DST_COLOR, SRC_COLOR). A smooth destination
 * quad is drawn unblended, a smooth translucent source quad blended over
 * half of it. A sixth row blends with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) under
 * five colour masks (R; G and A; none; RGB; all): only unmasked channels
 * take the blended value. Alpha is compared. */
#include "../common.h"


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
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    static const GLenum pairs[5][2] = {{GL_ONE, GL_ONE},
                                       {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                                       {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR},
                                       {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA},
                                       {GL_DST_COLOR, GL_SRC_COLOR}};
    /* Affine (corner 2 = corner 1 + corner 3 - corner 0): the split of a
     * quad does not show. */
    static const float dst[4][4] = {
        {0.9f, 0.2f, 0.1f, 0.3f}, {0.2f, 0.8f, 0.3f, 0.5f}, {0.0f, 0.9f, 0.4f, 0.9f}, {0.7f, 0.3f, 0.2f, 0.7f}};
    static const float src[4][4] = {
        {0.3f, 0.7f, 0.6f, 0.2f}, {0.8f, 0.5f, 0.2f, 0.6f}, {0.9f, 0.7f, 0.4f, 1.0f}, {0.4f, 0.9f, 0.8f, 0.6f}};
    int i, j;
    begin_test(argc, argv, 160, 192);
    glClearColor(0.2f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_projection(160, 192);
    glBlendColor(0.2f, 0.5f, 0.8f, 0.35f);
    for (j = 0; j < 5; j++) {
        for (i = 0; i < 5; i++) {
            float x = 32.0f * i, y = 32.0f * j;
            glDisable(GL_BLEND);
            quad(x + 2, y + 2, x + 24, y + 24, dst);
            glEnable(GL_BLEND);
            glBlendEquation(eqs[j]);
            glBlendFunc(pairs[i][0], pairs[i][1]);
            quad(x + 8, y + 8, x + 30, y + 30, src);
        }
    }
    glBlendEquation(GL_FUNC_ADD);
    for (i = 0; i < 5; i++) {
        static const GLboolean masks[5][4] = {{1, 0, 0, 0}, {0, 1, 0, 1}, {0, 0, 0, 0}, {1, 1, 1, 0}, {1, 1, 1, 1}};
        float x = 32.0f * i, y = 160.0f;
        glDisable(GL_BLEND);
        quad(x + 2, y + 2, x + 24, y + 24, dst);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
        quad(x + 8, y + 8, x + 30, y + 30, src);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    return end_test();
}
