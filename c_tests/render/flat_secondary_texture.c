/* Flat shading with a secondary colour and a texture: the secondary colour
 * is added after texturing (§3.9), so a flat primitive's fragments are
 * (primary × texel) + secondary under GL_MODULATE, not
 * (primary + secondary) × texel. Left: lit, GL_SEPARATE_SPECULAR_COLOR
 * (the specular term is the secondary colour). Right: unlit, GL_COLOR_SUM
 * with glSecondaryColor. Each panel holds two flat triangles whose
 * provoking (last) vertices differ, over a dark/light checker texture
 * (their shared edge passes through no pixel centre). */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

/* Two triangles covering the panel; each vertex may set its colours
 * first through `colors` (the last vertex provokes). */
static void triangles(void (*colors)(int))
{
    static const GLfloat v[6][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {-0.9f, 0.83f},
                                    {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.83f}};
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        colors(i);
        glTexCoord2f(0.5f * (v[i][0] + 1.0f), 0.5f * (v[i][1] + 1.0f));
        glVertex2fv(v[i]);
    }
    glEnd();
}

static void lit_colors(int i)
{
    /* The normal tilts the specular term per provoking vertex. */
    glNormal3f(0.15f * (float)(i % 3) - 0.1f, 0.2f * (float)(i / 3), 1.0f);
}

static void unlit_colors(int i)
{
    static const GLfloat primary[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.6f, 0.7f, 0.8f},
                                          {0.2f, 0.2f, 0.9f}, {0.9f, 0.9f, 0.2f}, {0.5f, 0.4f, 0.9f}};
    static const GLfloat secondary[6][3] = {{0.5f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.1f, 0.3f, 0.0f},
                                            {0.0f, 0.0f, 0.5f}, {0.4f, 0.4f, 0.0f}, {0.0f, 0.2f, 0.35f}};
    glColor3fv(primary[i]);
    glSecondaryColor3fv(secondary[i]);
}

int main(int argc, char **argv)
{
    static const GLfloat diffuse[4] = {0.7f, 0.6f, 0.9f, 1.0f};
    static const GLfloat specular[4] = {0.5f, 0.4f, 0.3f, 1.0f};
    static const GLfloat light_pos[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    begin_test(argc, argv, 256, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    modulated_checker_texture();
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);

    panel(0, 0, 2, 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 4.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    triangles(lit_colors);
    glDisable(GL_LIGHTING);

    panel(1, 0, 2, 1);
    glEnable(GL_COLOR_SUM);
    triangles(unlit_colors);
    return end_test();
}
