/* A planar shadow without double blending: the floor is drawn with stencil
 * value 1; the object squashed onto the floor by a shadow matrix is drawn
 * in translucent black where the stencil is 1, and each shadow fragment
 * zeroes the stencil, so where the object's faces overlap in the shadow the
 * floor is darkened once. The right half draws the same shadow without the
 * stencil test, for contrast (overlaps darken twice). */
#include "../common.h"

static void object(void)
{
    /* Two crossing slabs: their shadows overlap. */
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.3f, 0.2f);
    glVertex3f(-0.6f, 0.3f, -0.1f);
    glVertex3f(0.6f, 0.3f, -0.1f);
    glVertex3f(0.6f, 1.0f, 0.1f);
    glVertex3f(-0.6f, 1.0f, 0.1f);
    glColor3f(0.2f, 0.5f, 0.9f);
    glVertex3f(-0.1f, 0.4f, -0.6f);
    glVertex3f(0.1f, 0.4f, 0.6f);
    glVertex3f(0.1f, 1.1f, 0.6f);
    glVertex3f(-0.1f, 1.1f, -0.6f);
    glEnd();
}

static void floor_quad(void)
{
    glColor3f(0.6f, 0.7f, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(-1.4f, 0, 1.4f);
    glVertex3f(1.4f, 0, 1.4f);
    glVertex3f(1.4f, 0, -1.4f);
    glVertex3f(-1.4f, 0, -1.4f);
    glEnd();
}

/* Projects onto y = 0 from the directional light (lx, ly, lz). */
static void shadow_matrix(float lx, float ly, float lz)
{
    GLfloat m[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[4] = -lx / ly;
    m[6] = -lz / ly;
    glMultMatrixf(m);
}

static void scene(int use_stencil)
{
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    floor_quad();
    if (!use_stencil)
        glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPushMatrix();
    shadow_matrix(0.6f, 1.0f, 0.3f);
    glColor4f(0, 0, 0, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(-0.6f, 0.3f, -0.1f);
    glVertex3f(0.6f, 0.3f, -0.1f);
    glVertex3f(0.6f, 1.0f, 0.1f);
    glVertex3f(-0.6f, 1.0f, 0.1f);
    glVertex3f(-0.1f, 0.4f, -0.6f);
    glVertex3f(0.1f, 0.4f, 0.6f);
    glVertex3f(0.1f, 1.1f, 0.6f);
    glVertex3f(-0.1f, 1.1f, -0.6f);
    glEnd();
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    object();
}

int main(int argc, char **argv)
{
    begin_stencil_test(argc, argv, 200, 100);
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 100, 100);
    glLoadIdentity();
    glTranslatef(0, -0.5f, -3.5f);
    glRotatef(30, 1, 0, 0);
    scene(1);
    glViewport(100, 0, 100, 100);
    scene(0);
    return end_test();
}
