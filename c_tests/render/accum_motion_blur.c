/* Motion blur with the accumulation buffer: a white square moves right in
 * six steps; each frame the accumulation buffer decays (GL_MULT 0.6) and the
 * new frame is added (GL_ACCUM 0.4), leaving a fading trail. The result is
 * returned into a front buffer cleared to grey, with blue not writable for
 * the bottom band (the colour mask applies to GL_RETURN), and GL_LOAD of the
 * last frame is returned into the top band through a scissor. */
#include "../common.h"

static void frame(int i)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glRectf(-0.9f + 0.25f * i, -0.4f, -0.6f + 0.25f * i, 0.4f);
    glColor4f(1, 0.2f, 0.2f, 0.5f);
    glRectf(-0.9f, -0.9f + 0.2f * i, 0.9f, -0.8f + 0.2f * i);
}

int main(int argc, char **argv)
{
    const int w = 128, h = 96;
    int i;
    begin_accum_test(argc, argv, w, h);
    glClearColor(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 6; i++) {
        frame(i);
        glAccum(GL_MULT, 0.6f);
        glAccum(GL_ACCUM, 0.4f);
    }
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 16, w, h - 16);
    glAccum(GL_RETURN, 1.5f);
    glScissor(0, 0, w, 16);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* The last frame loaded (the square at step 5) and returned, top band. */
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 0);
    frame(5);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, h);
    glAccum(GL_LOAD, 0.5f);
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glScissor(0, 0, w, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, h - 16, w, 16);
    glAccum(GL_RETURN, 2.0f);
    glDisable(GL_SCISSOR_TEST);
    return end_test();
}
