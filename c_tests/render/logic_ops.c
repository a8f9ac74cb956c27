/* glLogicOp: the sixteen operations, one panel each (GL_CLEAR bottom left
 * to GL_SET top right, row by row). In each panel the destination is four
 * vertical bars of colours with mixed bits, and the fragments are a quad of
 * horizontal bands with blending enabled too (the logic op replaces it);
 * colour mask red-green-alpha on the top-right quarter of each panel. */
#include "../common.h"

static const GLubyte dst[4][4] = {{0xff, 0x00, 0x00, 0xff}, {0x5a, 0xc3, 0x0f, 0xff}, {0x33, 0x33, 0xcc, 0x80}, {0xf0, 0x81, 0x7e, 0x40}};
static const GLubyte src[3][4] = {{0xaa, 0x55, 0xff, 0xff}, {0x0f, 0xf0, 0x3c, 0x7f}, {0xff, 0xff, 0x00, 0x00}};

static void rect(int x0, int y0, int x1, int y1)
{
    glBegin(GL_QUADS);
    glVertex2i(x0, y0);
    glVertex2i(x1, y0);
    glVertex2i(x1, y1);
    glVertex2i(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    int op, i;
    begin_test(argc, argv, 160, 160);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 160, 0, 160, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (op = 0; op < 16; op++) {
        int x = 40 * (op % 4), y = 40 * (op / 4);
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        for (i = 0; i < 4; i++) {
            glColor4ubv(dst[i]);
            rect(x + 2 + 9 * i, y + 2, x + 11 + 9 * i, y + 38);
        }
        glEnable(GL_BLEND);
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_CLEAR + op);
        for (i = 0; i < 3; i++) {
            glColor4ubv(src[i]);
            rect(x + 4, y + 4 + 10 * i, x + 36, y + 12 + 10 * i);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
        glColor4ub(0x99, 0x66, 0xff, 0x3c);
        rect(x + 20, y + 32, x + 38, y + 38);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    return end_test();
}
