/* GL_ADD, negative accumulation values and the clamping of GL_RETURN: a
 * colour ramp is loaded into the accumulation buffer, then each of six
 * scissored columns adds a different negative bias and returns with a
 * different weight: results below 0 return as 0, above 1 as 1. (Every
 * accumulation value stays within [-1, 1]: beyond, the spec leaves the
 * result undefined and Mesa's 16-bit values wrap around.) A negative
 * accumulation clear value, cleared in a scissored band, returns as black
 * with a negative weight turning it positive. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const float bias[6] = {0.0f, -0.25f, -0.5f, -0.75f, -0.9f, -1.0f};
    static const float weight[6] = {1.0f, 2.0f, 3.0f, 4.0f, -1.0f, -0.5f};
    const int w = 120, h = 96;
    int i;
    begin_accum_test(argc, argv, w, h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A ramp: red across, green up, blue constant, alpha down. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(0, 0, 0.6f, 1);
    glVertex2f(-1, -1);
    glColor4f(1, 0, 0.6f, 1);
    glVertex2f(1, -1);
    glColor4f(1, 1, 0.6f, 0.2f);
    glVertex2f(1, 1);
    glColor4f(0, 1, 0.6f, 0.2f);
    glVertex2f(-1, 1);
    glEnd();
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    for (i = 0; i < 6; i++) {
        glScissor(i * w / 6, 16, w / 6, h - 16);
        glAccum(GL_ADD, bias[i]);
        glAccum(GL_RETURN, weight[i]);
    }
    /* A negative clear value: returned with weight 1 it is black, with -1 it
     * is the magnitude. */
    glClearAccum(-0.4f, -1.5f, 0.25f, -0.8f);
    glScissor(0, 0, w, 16);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(0, 0, w / 2, 16);
    glAccum(GL_RETURN, 1.0f);
    glScissor(w / 2, 0, w / 2, 16);
    glAccum(GL_RETURN, -1.0f);
    glDisable(GL_SCISSOR_TEST);
    return end_test();
}
