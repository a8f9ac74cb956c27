/* Lighting with emission only: no light enabled and no scene ambient, so each
 * sphere is a flat disc of its material's emission colour (clamped to 1). */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    static const GLfloat emission[4][4] = {{1, 0, 0, 1}, {0, 0.5f, 0, 1}, {0.2f, 0.4f, 0.8f, 1}, {2, 1.5f, -0.5f, 1}};
    GLfloat zero[] = {0, 0, 0, 1};
    int i;
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    camera(30, 1);
    for (i = 0; i < 4; i++) {
        panel(i % 2, i / 2, 2, 2);
        glMaterialfv(GL_FRONT, GL_EMISSION, emission[i]);
        draw_sphere(1, 16, 12);
    }
    return end_test();
}
