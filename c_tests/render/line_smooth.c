/* GL_LINE_SMOOTH: antialiased lines of widths 1 to 5 (and 0.5, 2.5) in
 * eight directions, blended with glBlendFunc(GL_SRC_ALPHA,
 * GL_ONE_MINUS_SRC_ALPHA) over a grey background as demos draw them, smooth
 * and flat shaded, and a line strip and loop whose joints overlap. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const float widths[7] = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 0.5f, 2.5f};
    int i, j;
    begin_test(argc, argv, 256, 256);
    pixel_projection(256, 256);
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (j = 0; j < 7; j++) {
        float cx = 20.5f + 36.0f * j, cy = 200.3f;
        glLineWidth(widths[j]);
        glShadeModel(j % 2 ? GL_FLAT : GL_SMOOTH);
        glBegin(GL_LINES);
        for (i = 0; i < 8; i++) {
            float a = (float)(i * M_PI / 8 + 0.1);
            glColor4f(1, 1, 0.2f, 1);
            glVertex2f(cx + 3 * cosf(a), cy + 3 * sinf(a) - 40 * (i % 4 == 3));
            glColor4f(0.2f, 1, 1, 0.8f);
            glVertex2f(cx + 16 * cosf(a), cy + 16 * sinf(a) * (i < 4 ? 1 : -1) - 40 * (i % 4 == 3));
        }
        glEnd();
    }
    glShadeModel(GL_SMOOTH);
    for (j = 0; j < 5; j++) {
        glLineWidth(1.0f + j);
        glBegin(GL_LINES);
        glColor4f(1, 0.3f, 0.3f, 1);
        glVertex2f(10.3f, 120.2f - 14 * j);
        glColor4f(0.3f, 0.3f, 1, 1);
        glVertex2f(245.6f, 128.9f - 14 * j);
        glEnd();
    }
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 1);
    for (i = 0; i < 12; i++)
        glVertex2f(12.0f + 20.0f * i, 20.0f + 12.0f * (i % 2) + 0.37f * i);
    glEnd();
    glLineWidth(1.0f);
    glBegin(GL_LINE_LOOP);
    glColor3f(0.9f, 0.6f, 0.1f);
    glVertex2f(30.2f, 40.4f);
    glVertex2f(120.7f, 44.1f);
    glVertex2f(200.5f, 60.6f);
    glVertex2f(90.1f, 58.8f);
    glEnd();
    return end_test();
}
