/* glSecondaryColor (GL 1.4, EXT_secondary_color) with lighting off: under
 * GL_COLOR_SUM the current secondary colour is added to the primary one
 * (§3.9), after texturing. The "quads" are triangle fans (softpipe and
 * Mesa's display lists split GL_QUADS along the other diagonal). Top row,
 * left to right: smooth quads whose four
 * vertices have their own primary and secondary colours; flat-shaded
 * triangles (the provoking vertex's secondary colour); the quads again
 * through glSecondaryColorPointer and glDrawArrays, in a display list.
 * Bottom row: the same quads with GL_COLOR_SUM off (no secondary colour);
 * a textured quad (GL_MODULATE) with a secondary colour added after the
 * environment; lines and points with secondary colours; a lit quad (color
 * sum is then always on, and the secondary colour is the separate
 * specular term: zero here, glSecondaryColor has no effect). */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

static const GLfloat quad_v[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
static const GLfloat quad_c[4][3] = {{0.5f, 0.1f, 0.1f}, {0.1f, 0.4f, 0.1f}, {0.1f, 0.1f, 0.6f}, {0.3f, 0.3f, 0.3f}};
static const GLubyte quad_s[4][3] = {{0, 128, 255}, {200, 0, 64}, {100, 255, 0}, {0, 0, 0}};

static void quad_immediate(void)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < 4; i++) {
        glColor3fv(quad_c[i]);
        glSecondaryColor3ubv(quad_s[i]);
        glVertex2fv(quad_v[i]);
    }
    glEnd();
}

static void quad_arrays(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad_v);
    glColorPointer(3, GL_FLOAT, 0, quad_c);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, quad_s);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void flat_triangles(void)
{
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.2f, 0.2f);
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glVertex2f(-0.9f, -0.9f);
    glSecondaryColor3f(0.7f, 0.0f, 0.0f);
    glVertex2f(0.9f, -0.9f);
    glColor3f(0.0f, 0.5f, 0.0f);
    glSecondaryColor3f(0.0f, 0.0f, 0.7f); /* provoking */
    glVertex2f(0.0f, 0.0f);
    glColor3f(0.4f, 0.1f, 0.1f);
    glSecondaryColor3f(0.0f, 0.6f, 0.6f);
    glVertex2f(-0.9f, 0.1f);
    glVertex2f(0.9f, 0.1f);
    glSecondaryColor3f(0.5f, 0.5f, 0.0f);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    glShadeModel(GL_SMOOTH);
}

static void textured_quad(void)
{
    GLubyte tex[8][8][4];
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte v = ((i ^ j) & 1) ? 255 : 64;
            tex[j][i][0] = v;
            tex[j][i][1] = v;
            tex[j][i][2] = (GLubyte)(32 * i);
            tex[j][i][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(0.8f, 0.8f, 0.8f);
    glSecondaryColor3f(0.0f, 0.0f, 0.5f);
    glTexCoord2f(0, 0);
    glVertex2f(-0.9f, -0.9f);
    glTexCoord2f(1, 0);
    glVertex2f(0.9f, -0.9f);
    glSecondaryColor3f(0.5f, 0.0f, 0.0f);
    glTexCoord2f(1, 1);
    glVertex2f(0.9f, 0.9f);
    glTexCoord2f(0, 1);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void lines_and_points(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        float y = -0.8f + 0.3f * i;
        glColor3f(0.2f, 0.2f, 0.2f);
        glSecondaryColor3f(0.15f * i, 0.0f, 0.5f);
        glVertex2f(-0.9f, y);
        glSecondaryColor3f(0.0f, 0.15f * i, 0.0f);
        glVertex2f(0.9f, y + 0.1f);
    }
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        glSecondaryColor3f(0.8f, 0.16f * i, 0.0f);
        glVertex2f(-0.75f + 0.3f * i, 0.85f);
    }
    glEnd();
}

static void lit_quad(void)
{
    static const GLfloat white[4] = {1, 1, 1, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glNormal3f(0, 0, 1);
    quad_immediate();
    glDisable(GL_LIGHTING);
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 256, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(1, GL_COMPILE);
    quad_arrays();
    glEndList();
    glEnable(GL_COLOR_SUM);
    panel(0, 1, 4, 2);
    quad_immediate();
    panel(1, 1, 4, 2);
    flat_triangles();
    panel(2, 1, 4, 2);
    quad_arrays();
    panel(3, 1, 4, 2);
    glCallList(1);
    panel(0, 0, 4, 2);
    glDisable(GL_COLOR_SUM);
    quad_immediate();
    glEnable(GL_COLOR_SUM);
    panel(1, 0, 4, 2);
    textured_quad();
    panel(2, 0, 4, 2);
    lines_and_points();
    panel(3, 0, 4, 2);
    lit_quad();
    return end_test();
}
