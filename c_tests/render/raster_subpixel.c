/* Sub-pixel precision: narrow rectangles whose left and right edges sit at
 * a pixel centre plus k/512 of a pixel (k = -4..4), and tiny triangles at
 * 1/16-pixel offsets. With 8 sub-pixel bits, offsets below 1/512 snap onto
 * the centre and the edge rule decides. */
#include "../common.h"

int main(int argc, char **argv)
{
    int k, i, j;
    begin_test(argc, argv, 64, 64);
    pixel_projection(64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    for (k = -4; k <= 4; k++) {
        float off = k / 512.0f;
        float x = 4.5f + 6 * (k + 4);
        glColor3f(k < 0 ? 1.0f : 0.3f, k == 0 ? 1.0f : 0.3f, k > 0 ? 1.0f : 0.3f);
        /* Vertical edges at x + off and x + 3 + off, horizontal at y + off. */
        glBegin(GL_QUADS);
        glVertex2f(x + off, 4.5f + off);
        glVertex2f(x + 3 + off, 4.5f + off);
        glVertex2f(x + 3 + off, 14.5f + off);
        glVertex2f(x + off, 14.5f + off);
        glEnd();
    }
    /* Triangles of about one pixel, moved in 1/16 steps. */
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            float x = 4 + 7 * i + i / 16.0f, y = 22 + 5 * j + j / 16.0f;
            glBegin(GL_TRIANGLES);
            glColor3f(1, 1, 1);
            glVertex2f(x, y);
            glVertex2f(x + 1.5f, y + 0.25f);
            glVertex2f(x + 0.5f, y + 1.5f);
            glEnd();
        }
    }
    return end_test();
}
