/* The scene ambient (GL_LIGHT_MODEL_AMBIENT) times the material ambient, with
 * no light enabled: default 0.2 grey with the default material (0.2), and
 * coloured ambients. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const GLfloat scene[4][4] = {{0.2f, 0.2f, 0.2f, 1}, {1, 1, 1, 1}, {1, 0.5f, 0.25f, 1}, {0.5f, 1, 1, 1}};
    static const GLfloat ambient[4][4] = {{0.2f, 0.2f, 0.2f, 1}, {0.6f, 0.3f, 0.9f, 1}, {1, 1, 1, 1}, {0.8f, 0.2f, 0.5f, 1}};
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    camera(30, 1);
    for (i = 0; i < 4; i++) {
        panel(i % 2, i / 2, 2, 2);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene[i]);
        if (i > 0)
            glMaterialfv(GL_FRONT, GL_AMBIENT, ambient[i]);
        draw_sphere(1, 16, 12);
    }
    return end_test();
}
