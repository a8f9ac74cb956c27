/* glColorMaterial: glColor drives one material property. Panels (top left
 * first): GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR and
 * GL_AMBIENT_AND_DIFFUSE, each on a sphere whose colour changes per stack.
 * (GL_BACK is in color_material_back.) */
#include "../common.h"
#include "../shapes.h"

static void coloured_sphere(void)
{
    /* draw_sphere with a glColor per strip. */
    int i, j;
    for (i = 0; i < 12; i++) {
        float t0 = (float)(M_PI * i / 12 - M_PI / 2), t1 = (float)(M_PI * (i + 1) / 12 - M_PI / 2);
        glColor3f((float)i / 11, 1 - (float)i / 11, 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            float p = (float)(2 * M_PI * j / 16);
            glNormal3f(cosf(t1) * cosf(p), sinf(t1), cosf(t1) * sinf(p));
            glVertex3f(cosf(t1) * cosf(p), sinf(t1), cosf(t1) * sinf(p));
            glNormal3f(cosf(t0) * cosf(p), sinf(t0), cosf(t0) * sinf(p));
            glVertex3f(cosf(t0) * cosf(p), sinf(t0), cosf(t0) * sinf(p));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    GLfloat grey[] = {0.3f, 0.3f, 0.3f, 1}, black[] = {0, 0, 0, 1}, p[] = {1, 1, 2, 0}, amb[] = {0.5f, 0.5f, 0.5f, 1};
    int i;
    begin_test(argc, argv, 192, 128);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    camera(30, 1);
    for (i = 0; i < 5; i++) {
        panel(i % 3, 1 - i / 3, 3, 2);
        /* Reset the material, then let glColor drive one property. */
        glDisable(GL_COLOR_MATERIAL);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, grey);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, grey);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
        glColorMaterial(GL_FRONT, modes[i]);
        glEnable(GL_COLOR_MATERIAL);
        coloured_sphere();
    }
    glDisable(GL_COLOR_MATERIAL);
    return end_test();
}
