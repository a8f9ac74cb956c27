/* GL_QUADS split under a user clip plane. How a quad becomes two triangles
 * shows in its smooth shading and is up to the implementation; llvmpipe
 * splits a batch of quads along the other diagonal (as softpipe always
 * does) once some vertex needs clipping, and a vertex outside an enabled
 * user clip plane counts. Left quad: wholly inside; right quad: crosses the
 * plane x <= 0.9 only, inside the view volume. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLdouble keep_left[4] = {-1, 0, 0, 0.9};
    begin_test(argc, argv, 128, 128);
    glClear(GL_COLOR_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE0, keep_left);
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 0, 0);
    glVertex2f(0.0f, -0.9f);
    glColor3f(1, 0, 0);
    glVertex2f(0.0f, 0.0f);
    glColor3f(0, 0, 0);
    glVertex2f(-0.9f, 0.0f);

    glColor3f(0, 1, 0);
    glVertex2f(0.5f, 0.2f);
    glColor3f(0, 0, 1);
    glVertex2f(0.98f, 0.2f);
    glColor3f(0, 1, 0);
    glVertex2f(0.98f, 0.9f);
    glColor3f(0, 0, 1);
    glVertex2f(0.5f, 0.9f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    return end_test();
}
