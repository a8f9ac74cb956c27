/* GL_POINTS of size 1 at integer, quarter and near-integer positions: each
 * point lights the pixel that contains it (x_w, y_w truncated). */
#include "../common.h"

int main(int argc, char **argv)
{
    static const float frac[8] = {0.0f, 0.125f, 0.25f, 0.5f, 0.75f, 0.875f, 0.99f, 0.999f};
    int i, j;
    begin_test(argc, argv, 64, 64);
    pixel_projection(64, 64);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            glColor3f(0.2f + 0.1f * i, 1.0f - 0.1f * j, 0.5f);
            glVertex2f(3 + 8 * i + frac[i], 3 + 8 * j + frac[j]);
        }
    }
    glEnd();
    /* Points exactly on the window edges: x = 0 and y = 63.999 are inside,
     * x = 64 is outside. */
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(0.0f, 0.5f);
    glVertex2f(63.5f, 63.999f);
    glVertex2f(64.0f, 10.5f);
    glVertex2f(10.5f, -0.01f);
    glEnd();
    return end_test();
}
