/* glRect in every argument type, with reversed corners; a rectangle whose
 * corners run clockwise is back-facing, so culling back faces removes it. */
#include "../common.h"

int main(int argc, char **argv)
{
    GLfloat a[2] = {70.5f, 10.25f}, b[2] = {120.0f, 30.75f};
    GLint ia[2] = {70, 40}, ib[2] = {120, 60};
    begin_test(argc, argv, 128, 128);
    pixel_projection(128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glRectf(4.5f, 4.5f, 60.5f, 30.5f);
    glColor3f(0, 1, 0);
    glRecti(4, 40, 60, 60);
    glColor3f(0, 0, 1);
    glRectd(60.25, 90.75, 4.25, 70.25); /* reversed x: clockwise */
    glColor3f(1, 1, 0);
    glRects(4, 100, 60, 124);
    glColor3f(0, 1, 1);
    glRectfv(a, b);
    glColor3f(1, 0, 1);
    glRectiv(ia, ib);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor3f(1, 1, 1);
    glRectf(70, 70, 120, 90);  /* counter-clockwise: drawn */
    glRectf(120, 100, 70, 124); /* clockwise: culled */
    glDisable(GL_CULL_FACE);
    return end_test();
}
