/* No specular light on a surface facing away from the light (n.l <= 0), even
 * where the half vector still faces the surface: a plane facing the viewer
 * lit from above and slightly behind, with shininess 0 (specular factor 1
 * wherever n.l > 0) and 10, next to the same light from slightly in front. */
#include "../common.h"
#include "../shapes.h"

int main(int argc, char **argv)
{
    GLfloat zero[] = {0, 0, 0, 1}, spec[] = {1, 1, 1, 1}, grey[] = {0.3f, 0.3f, 0.3f, 1};
    GLfloat behind[] = {0, 1, -0.2f, 0}, front[] = {0, 1, 0.2f, 0};
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    camera(30, 1);
    panel(0, 1, 2, 2);
    glLightfv(GL_LIGHT0, GL_POSITION, behind);
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    draw_grid(1.2f, 4);
    panel(1, 1, 2, 2);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    draw_grid(1.2f, 4);
    panel(0, 0, 2, 2);
    glLightfv(GL_LIGHT0, GL_POSITION, front);
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    draw_grid(1.2f, 4);
    panel(1, 0, 2, 2);
    /* A sphere lit from behind: the terminator is where n.l = 0. */
    glLightfv(GL_LIGHT0, GL_POSITION, behind);
    draw_sphere(1, 32, 24);
    return end_test();
}
