/* GL_ARB_depth_clamp in perspective: with clamping a floor running from
 * behind the eye to beyond the far plane, a triangle piercing the near
 * plane and a wall beyond the far plane are kept whole (the near and far
 * planes do not clip; behind the eye still goes), their depths clamped to
 * the depth range, so that the depth test orders them by clamped depth:
 * the wall (all at the far depth) passes GL_LEQUAL over a far-clamped
 * floor where drawn after it. The right half repeats the scene without
 * clamping, and with a depth range of [0.2, 0.8] in the lower half. */
#include "../common.h"

#ifndef GL_DEPTH_CLAMP
#define GL_DEPTH_CLAMP 0x864F
#endif

static void scene(void)
{
    /* Floor from z = +3 (behind the eye) to z = -30 (beyond far). */
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-3, -1, 3);
    glColor3f(1, 1, 0);
    glVertex3f(3, -1, 3);
    glColor3f(0, 0, 1);
    glVertex3f(3, -1, -30);
    glColor3f(0, 1, 0);
    glVertex3f(-3, -1, -30);
    glEnd();
    /* A triangle with one corner in front of the near plane. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex3f(0.1f, 0.05f, -0.5f);
    glColor3f(1, 0, 1);
    glVertex3f(1.5f, 0.8f, -4);
    glColor3f(0, 1, 1);
    glVertex3f(-0.5f, 1.2f, -3);
    glEnd();
    /* A wall beyond the far plane, drawn last: at the far depth where
     * clamped, it shows over the floor's far-clamped part (GL_LEQUAL). */
    glBegin(GL_QUADS);
    glColor3f(0.6f, 0.3f, 0.1f);
    glVertex3f(-40, -12, -40);
    glVertex3f(0, -12, -40);
    glColor3f(0.9f, 0.8f, 0.2f);
    glVertex3f(0, 30, -40);
    glVertex3f(-40, 30, -40);
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 128, 128);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.2, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 4; i++) {
        int clamp = i % 2 == 0;
        glViewport(clamp ? 0 : 64, i < 2 ? 64 : 0, 64, 64);
        if (i < 2)
            glDepthRange(0.0, 1.0);
        else
            glDepthRange(0.2, 0.8);
        if (clamp)
            glEnable(GL_DEPTH_CLAMP);
        else
            glDisable(GL_DEPTH_CLAMP);
        scene();
    }
    glDisable(GL_DEPTH_CLAMP);
    glDepthRange(0.0, 1.0);
    return end_test();
}
