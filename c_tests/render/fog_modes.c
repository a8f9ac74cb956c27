/* glFog: three bands, bottom to top GL_LINEAR (start 1, end 20), GL_EXP
 * (density 0.12) and GL_EXP2 (density 0.08). In each, a white floor of
 * large quads recedes from the eye to 30 units away under a wide
 * perspective (so the fog coordinate's kind shows: Mesa uses |z| in eye
 * space, not the distance to the eye), with a row of colour cubes at
 * increasing depth, flat-shaded, over it. The fog colour is a grey blue;
 * fog changes RGB, not alpha (the floor's alpha is 0.6). */
#include "../common.h"
#include "../shapes.h"

static void floor_quads(void)
{
    int i, j;
    glColor4f(1, 1, 1, 0.6f);
    glBegin(GL_QUADS);
    for (j = 0; j < 8; j++) {
        for (i = -4; i < 4; i++) {
            float x0 = 6.0f * i, x1 = x0 + 6.0f, z0 = -4.0f * j, z1 = z0 - 4.0f;
            glVertex3f(x0, -1, z0);
            glVertex3f(x1, -1, z0);
            glVertex3f(x1, -1, z1);
            glVertex3f(x0, -1, z1);
        }
    }
    glEnd();
}

static void cubes(void)
{
    int i;
    glShadeModel(GL_FLAT);
    for (i = 0; i < 7; i++) {
        glPushMatrix();
        glTranslatef(-4.5f + 1.5f * i, -0.3f, -1.5f - 3.5f * i);
        glRotatef(30, 0, 1, 0);
        glRotatef(20, 1, 0, 0);
        draw_cube(0.6f);
        glPopMatrix();
    }
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    static const float density[3] = {1.0f, 0.12f, 0.08f};
    int k;
    begin_test(argc, argv, 192, 192);
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 20.0f);
    for (k = 0; k < 3; k++) {
        glViewport(0, 64 * k, 192, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50, 3.0, 0.5, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0, 0.6, 2, 0, 0, -10, 0, 1, 0);
        glFogi(GL_FOG_MODE, modes[k]);
        glFogf(GL_FOG_DENSITY, density[k]);
        floor_quads();
        cubes();
    }
    return end_test();
}
