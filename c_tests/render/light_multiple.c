/* All eight lights at once, each a different colour and position (four
 * directional, four positional with attenuation), on one sphere; light 5 is
 * then disabled for a second sphere. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const GLfloat colours[8][4] = {{0.6f, 0, 0, 1}, {0, 0.6f, 0, 1}, {0, 0, 0.6f, 1}, {0.5f, 0.5f, 0, 1},
                                          {0, 0.5f, 0.5f, 1}, {0.5f, 0, 0.5f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.7f, 0.3f, 0.1f, 1}};
    static const GLfloat positions[8][4] = {{1, 0, 1, 0}, {-1, 0, 1, 0}, {0, 1, 1, 0}, {0, -1, 1, 0},
                                            {1.5f, 1.5f, 1.5f, 1}, {-1.5f, 1.5f, 1.5f, 1}, {1.5f, -1.5f, 1.5f, 1}, {-1.5f, -1.5f, 1.5f, 1}};
    GLfloat white[] = {1, 1, 1, 1};
    int i;
    begin_test(argc, argv, 128, 64);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60);
    camera(30, 1);
    for (i = 0; i < 8; i++) {
        glEnable(GL_LIGHT0 + i);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, colours[i]);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, colours[i]);
        glLightfv(GL_LIGHT0 + i, GL_POSITION, positions[i]);
        if (positions[i][3] != 0)
            glLightf(GL_LIGHT0 + i, GL_LINEAR_ATTENUATION, 0.2f);
    }
    panel(0, 0, 2, 1);
    draw_sphere(1, 32, 24);
    panel(1, 0, 2, 1);
    glDisable(GL_LIGHT5);
    draw_sphere(1, 32, 24);
    return end_test();
}
