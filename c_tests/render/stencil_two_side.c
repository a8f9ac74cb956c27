/* Two-sided stencil: one-pass depth-pass shadow volumes. A floor and a
 * box are drawn; then a tilted shadow volume (a closed prism) is drawn once
 * with colour and depth writes off, its front faces incrementing and its
 * back faces decrementing the stencil where they pass the depth test, so
 * the stencil is non-zero where the floor or the box lies inside the
 * volume; those pixels are then darkened. Left: GL_EXT_stencil_two_side
 * (glActiveStencilFaceEXT, GL_STENCIL_TEST_TWO_SIDE_EXT) with wrapping
 * operations; right: GL_ATI_separate_stencil (glStencilOpSeparateATI,
 * glStencilFuncSeparateATI) with saturating ones on a stencil cleared to
 * 128. Bottom: each stencil value of a strip of overlapping volumes as its
 * own colour. */
#include "../common.h"

#ifndef GL_INCR_WRAP
#define GL_INCR_WRAP 0x8507
#define GL_DECR_WRAP 0x8508
#endif
#define GL_STENCIL_TEST_TWO_SIDE_EXT 0x8910

static void (*StencilFuncSeparateATI)(GLenum, GLenum, GLint, GLuint);
static void (*StencilOpSeparateATI)(GLenum, GLenum, GLenum, GLenum);
static void (*ActiveStencilFaceEXT)(GLenum);

/* A box from (x0, y0, z0) to (x1, y1, z1), its faces wound outwards. */
static void box(float x0, float y0, float z0, float x1, float y1, float z1, int shade)
{
    static const int faces[6][4] = {
        {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5},
    };
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        if (shade)
            glColor3f(0.4f + 0.1f * f, 0.3f + 0.05f * f, 0.2f);
        for (k = 0; k < 4; k++) {
            int c = faces[f][k];
            glVertex3f(c & 1 ? x1 : x0, c & 2 ? y1 : y0, c & 4 ? z1 : z0);
        }
    }
    glEnd();
}

/* The shadow volume: a box sheared along x as it goes down, closed. */
static void volume(float dx)
{
    static const int faces[6][4] = {
        {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5},
    };
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        for (k = 0; k < 4; k++) {
            int c = faces[f][k];
            float y = c & 2 ? 0.9f : -1.2f;
            float x = (c & 1 ? 0.35f : -0.35f) + (c & 2 ? 0.0f : dx);
            glVertex3f(x, y, c & 4 ? 0.3f : -0.3f);
        }
    }
    glEnd();
}

static void scene(void)
{
    glColor3f(0.3f, 0.7f, 0.4f);
    glBegin(GL_QUADS);
    glVertex3f(-2, -0.5f, 1.5f);
    glVertex3f(2, -0.5f, 1.5f);
    glVertex3f(2, -0.5f, -2.5f);
    glVertex3f(-2, -0.5f, -2.5f);
    glEnd();
    box(0.1f, -0.5f, -0.6f, 0.7f, 0.0f, -0.1f, 1);
}

/* Darkens the pixels whose stencil is not `clear`. */
static void darken(int clear)
{
    glStencilFunc(GL_NOTEQUAL, clear, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.1f, 0.6f);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.2f, -3.2f);
    glRotatef(25, 1, 0, 0);
    glRotatef(-30, 0, 1, 0);
}

static void volumes_begin(void)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
}

static void volumes_end(void)
{
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

int main(int argc, char **argv)
{
    int v;
    begin_stencil_test(argc, argv, 160, 112);
    StencilFuncSeparateATI = (void (*)(GLenum, GLenum, GLint, GLuint))OSMesaGetProcAddress("glStencilFuncSeparateATI");
    StencilOpSeparateATI = (void (*)(GLenum, GLenum, GLenum, GLenum))OSMesaGetProcAddress("glStencilOpSeparateATI");
    ActiveStencilFaceEXT = (void (*)(GLenum))OSMesaGetProcAddress("glActiveStencilFaceEXT");
    if (!StencilFuncSeparateATI || !StencilOpSeparateATI || !ActiveStencilFaceEXT) {
        fprintf(stderr, "missing extension functions\n");
        return 1;
    }
    glClearColor(0.6f, 0.7f, 0.9f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Left: EXT_stencil_two_side, wrapping. */
    glViewport(0, 32, 80, 80);
    view();
    scene();
    volumes_begin();
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    ActiveStencilFaceEXT(GL_BACK);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    ActiveStencilFaceEXT(GL_FRONT);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    volume(-0.8f);
    volumes_end();
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    darken(0);

    /* Right: ATI_separate_stencil, saturating around 128. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(80, 32, 80, 80);
    glClearStencil(128);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glViewport(80, 32, 80, 80);
    view();
    scene();
    volumes_begin();
    StencilFuncSeparateATI(GL_ALWAYS, GL_ALWAYS, 0, 0xff);
    StencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR);
    StencilOpSeparateATI(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR);
    volume(0.8f);
    volumes_end();
    StencilOpSeparateATI(GL_FRONT_AND_BACK, GL_KEEP, GL_KEEP, GL_KEEP);
    darken(128);

    /* Bottom: three overlapping boxes counted with two-sided stencil and
     * per-face write masks: front faces increment the low nibble, back
     * faces invert the high one (their parity); each value as a colour. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 160, 32);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, 160, 32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.2, 0.2, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(35, 0, 1, 0);
    glDisable(GL_DEPTH_TEST);
    volumes_begin();
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    ActiveStencilFaceEXT(GL_BACK);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glStencilMask(0xf0);
    ActiveStencilFaceEXT(GL_FRONT);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilMask(0x0f);
    box(-1.5f, -0.3f, -0.4f, 0.2f, 0.3f, 0.4f, 0);
    box(-0.6f, -0.3f, -0.6f, 0.8f, 0.3f, 0.2f, 0);
    box(0.1f, -0.3f, -0.3f, 1.6f, 0.3f, 0.6f, 0);
    volumes_end();
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    glStencilMask(0xff);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (v = 0; v < 256; v++) {
        int fronts = v & 15, odd_backs = v >> 4 == 15;
        glStencilFunc(GL_EQUAL, v, 0xff);
        glColor3f(fronts / 4.0f, odd_backs ? 0.8f : 0.1f, v ? 0.3f : 0.0f);
        glRectf(-1, -1, 1, 1);
    }
    return end_test();
}
