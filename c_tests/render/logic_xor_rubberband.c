/* Rubber-band rectangles with GL_XOR, as interactive course programs draw
 * them: over a smooth-shaded background, an outline rectangle (four 1-pixel
 * wide quads) is XORed in white at one place and XORed again (erased), then
 * drawn at its new place, twice more as the "mouse" moves; the last one
 * stays. A filled XOR rectangle over the result inverts it, and a
 * glRecti drawn twice with XOR leaves the picture unchanged. */
#include "../common.h"

static void outline(int x0, int y0, int x1, int y1)
{
    glRecti(x0, y0, x1, y0 + 1);
    glRecti(x0, y1 - 1, x1, y1);
    glRecti(x0, y0 + 1, x0 + 1, y1 - 1);
    glRecti(x1 - 1, y0 + 1, x1, y1 - 1);
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 96);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 128, 0, 96, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* Two triangles, not a quad: the Mesa drivers split a quad differently. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex2i(0, 0);
    glColor3f(0.1f, 0.8f, 0.2f);
    glVertex2i(128, 0);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex2i(128, 96);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex2i(0, 0);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex2i(128, 96);
    glColor3f(0.8f, 0.8f, 0.1f);
    glVertex2i(0, 96);
    glEnd();

    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3f(1, 1, 1);
    for (i = 0; i < 3; i++) {
        outline(10 + 7 * i, 10 + 5 * i, 60 + 13 * i, 50 + 9 * i);
        if (i < 2)
            outline(10 + 7 * i, 10 + 5 * i, 60 + 13 * i, 50 + 9 * i);
    }
    glColor3f(0.5f, 1.0f, 0.25f);
    glRecti(80, 8, 120, 40);
    glRecti(90, 60, 120, 90);
    glRecti(90, 60, 120, 90);
    glDisable(GL_COLOR_LOGIC_OP);
    return end_test();
}
