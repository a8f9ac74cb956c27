/* Flat shading of lines: each segment takes the colour of its second vertex
 * (the provoking vertex of segment i is vertex i+1). Panels: GL_LINES,
 * GL_LINE_STRIP, GL_LINE_LOOP (the closing segment takes the first vertex). */
#include "../common.h"

static const float colours[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};

static void star(GLenum mode)
{
    int i;
    glBegin(mode);
    for (i = 0; i < 6; i++) {
        double a = 2 * M_PI * i / 6 + 0.2;
        glColor3fv(colours[i]);
        glVertex2f(0.8f * (float)cos(a), 0.8f * (float)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 192, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glLineWidth(2);
    panel(0, 0, 3, 1);
    star(GL_LINES);
    panel(1, 0, 3, 1);
    star(GL_LINE_STRIP);
    panel(2, 0, 3, 1);
    star(GL_LINE_LOOP);
    return end_test();
}
