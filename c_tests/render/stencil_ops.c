/* glStencilOp: every operation in every slot. Eight columns, one per
 * operation (KEEP, ZERO, REPLACE with reference 0x3c, INCR, DECR, INVERT,
 * INCR_WRAP, DECR_WRAP); six rows: the operation as the stencil-fail op
 * (function GL_NEVER), as the depth-fail op (behind an occluder written
 * only to the depth buffer), as the depth-pass op, on a stencil cleared to 0
 * (bottom three rows) and to 255 (top three). Each quad is drawn twice, so
 * saturation and wrapping show. A seventh row applies GL_INVERT through the
 * write mask 0x0f on 0. Then every stencil value is shown as its own colour:
 * for v in 0..255 a full-window quad with glStencilFunc(GL_EQUAL, v, 0xff). */
#include "../common.h"

#ifndef GL_INCR_WRAP
#define GL_INCR_WRAP 0x8507
#define GL_DECR_WRAP 0x8508
#endif

static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    int col, row, v;
    begin_stencil_test(argc, argv, 160, 112);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 160, 0, 112, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 48, 160, 48);
    glClearStencil(255);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    /* The occluders of the depth-fail rows, depth only. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(0, 16, 160, 32, 0.5f);
    quad(0, 64, 160, 80, 0.5f);

    glEnable(GL_STENCIL_TEST);
    for (row = 0; row < 6; row++) {
        int slot = row % 3;
        for (col = 0; col < 8; col++) {
            GLenum o[3] = {GL_KEEP, GL_KEEP, GL_KEEP};
            o[slot] = ops[col];
            glStencilFunc(slot == 0 ? GL_NEVER : GL_ALWAYS, 0x3c, 0xff);
            glStencilOp(o[0], o[1], o[2]);
            quad(20.0f * col + 2, 16.0f * row + 2, 20.0f * col + 18, 16.0f * row + 14, 0.0f);
            quad(20.0f * col + 2, 16.0f * row + 2, 20.0f * col + 18, 16.0f * row + 14, 0.0f);
        }
    }
    glStencilMask(0x0f);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    quad(2, 98, 158, 110, -0.5f);
    glStencilMask(0xff);

    /* Show the stencil buffer. */
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (v = 0; v < 256; v++) {
        glStencilFunc(GL_EQUAL, v, 0xff);
        glColor4f(v / 255.0f, ((v * 37) % 256) / 255.0f, ((v * 101) % 256) / 255.0f, 1.0f);
        quad(0, 0, 160, 112, 0.0f);
    }
    return end_test();
}
