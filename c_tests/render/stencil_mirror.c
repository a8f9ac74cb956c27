/* A reflection through the stencil buffer: a floor quad is drawn into the
 * stencil buffer only (value 1), the scene mirrored in the floor plane is
 * drawn where the stencil is 1 (so the reflection stays inside the floor),
 * the floor is blended over it, and the scene is drawn above. The scene is
 * a lit, smooth-shaded pyramid and a flat-coloured bar that reaches past
 * the floor's edge in the mirror. */
#include "../common.h"

static void pyramid(void)
{
    static const float apex[3] = {0.0f, 1.2f, 0.0f};
    static const float base[4][3] = {{-0.6f, 0.2f, -0.6f}, {0.6f, 0.2f, -0.6f}, {0.6f, 0.2f, 0.6f}, {-0.6f, 0.2f, 0.6f}};
    static const float colors[4][3] = {{1, 0.3f, 0.2f}, {0.2f, 1, 0.3f}, {0.3f, 0.4f, 1}, {1, 1, 0.2f}};
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 4; i++) {
        const float *a = base[i], *b = base[(i + 1) % 4];
        glColor3fv(colors[i]);
        glVertex3fv(a);
        glColor3fv(colors[(i + 1) % 4]);
        glVertex3fv(b);
        glColor3f(1, 1, 1);
        glVertex3fv(apex);
    }
    glEnd();
    /* A bar sticking out over the floor's edge. */
    glColor3f(0.9f, 0.5f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(0.4f, 0.2f, 0.1f);
    glVertex3f(2.4f, 0.2f, 0.1f);
    glVertex3f(2.4f, 0.5f, 0.1f);
    glVertex3f(0.4f, 0.5f, 0.1f);
    glEnd();
}

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glVertex3f(-1.5f, 0, 1.5f);
    glVertex3f(1.5f, 0, 1.5f);
    glVertex3f(1.5f, 0, -1.5f);
    glVertex3f(-1.5f, 0, -1.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    begin_stencil_test(argc, argv, 160, 120);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, -0.6f, -4.0f);
    glRotatef(25, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);

    /* The floor into the stencil buffer only. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    floor_quad();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* The reflection, only on the floor. */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glScalef(1, -1, 1);
    glFrontFace(GL_CW);
    pyramid();
    glFrontFace(GL_CCW);
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);

    /* The floor, blended over the reflection. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.5f, 0.5f, 0.6f, 0.6f);
    floor_quad();
    glDisable(GL_BLEND);

    pyramid();
    return end_test();
}
