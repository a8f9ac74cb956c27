/*
 * receding_quad.c - a floor quad going away from the viewer, black at the
 * near edge and red at the far edge, for the fast quality mode
 * (tests/options.rs).
 *
 * 64x64, gluPerspective(60, 1, 0.5, 20), the quad from z = -1 (near,
 * colour 0) to z = -10 (far, colour 1) at y = -1, x in [-4, 4]. Affine
 * interpolation (the fast mode) makes the red channel linear in the window
 * row between the two edges; perspective correction (the default) does not.
 * Prints the window rows of the near and far edges, then the red channel of
 * column 32, bottom row first.
 */
#include "../common.h"

int main(void)
{
    static GLubyte pixels[64 * 64 * 4];
    GLdouble mv[16], pr[16], wx, wy, wz;
    GLint vp[4];
    int y;

    begin_state_test();
    OSMesaMakeCurrent(test_ctx, test_buffer = realloc(test_buffer, 64 * 64 * 4), GL_UNSIGNED_BYTE, 64, 64);
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(60, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 0);
    glVertex3f(-4, -1, -1);
    glVertex3f(4, -1, -1);
    glColor3f(1, 0, 0);
    glVertex3f(4, -1, -10);
    glVertex3f(4, -1, -10);
    glVertex3f(-4, -1, -10);
    glColor3f(0, 0, 0);
    glVertex3f(-4, -1, -1);
    glEnd();
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    glGetIntegerv(GL_VIEWPORT, vp);
    gluProject(0, -1, -1, mv, pr, vp, &wx, &wy, &wz);
    printf("near %.6f\n", wy);
    gluProject(0, -1, -10, mv, pr, vp, &wx, &wy, &wz);
    printf("far %.6f\n", wy);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (y = 0; y < 64; y++)
        printf("row%d %d\n", y, pixels[(y * 64 + 32) * 4]);
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
