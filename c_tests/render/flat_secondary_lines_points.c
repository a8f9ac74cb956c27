/* Lines and points with a secondary colour and a texture: the secondary
 * colour is added after texturing (§3.9), as for polygons
 * (flat_secondary_texture.c): fragments are (primary × texel) + secondary
 * under GL_MODULATE. Unlit, GL_COLOR_SUM with glSecondaryColor: top row
 * flat-shaded lines of widths 1 and 3 (the last vertex provokes), middle
 * row smooth-shaded lines, bottom row points of sizes 1 and 5. Each
 * primitive samples a NEAREST checker texture away from texel edges. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"
#include <GL/glext.h>

static const GLfloat primary[4][3] = {
    {0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.6f, 0.7f, 0.8f}, {0.5f, 0.4f, 0.9f}};
static const GLfloat secondary[4][3] = {
    {0.5f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.1f, 0.3f, 0.0f}, {0.0f, 0.2f, 0.35f}};

/* Lines in one row (y in [-1, 1] of the row's panel), each with its own
 * colours at each end, the texture coordinate at a texel's centre. */
static void lines(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float x = -0.9f + 0.24f * (float)i + 0.013f;
        int c = i % 4, d = (i + 1) % 4;
        glColor3fv(primary[c]);
        glSecondaryColor3fv(secondary[c]);
        glTexCoord2f((0.5f + (float)(i % 8)) / 8.0f, 0.5f / 8.0f);
        glVertex2f(x, -0.8f);
        glColor3fv(primary[d]);
        glSecondaryColor3fv(secondary[d]);
        glTexCoord2f((0.5f + (float)(i % 8)) / 8.0f, 7.5f / 8.0f);
        glVertex2f(x + 0.05f, 0.8f);
    }
    glEnd();
}

static void points(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < 16; i++) {
        int c = i % 4;
        glColor3fv(primary[c]);
        glSecondaryColor3fv(secondary[c]);
        glTexCoord2f((0.5f + (float)(i % 8)) / 8.0f, (0.5f + (float)(i / 8) * 3.0f) / 8.0f);
        glVertex2f(-0.85f + 0.11f * (float)i + 0.003f, (i & 1) ? 0.4f : -0.4f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    begin_test(argc, argv, 256, 192);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    modulated_checker_texture();
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_COLOR_SUM);

    glShadeModel(GL_FLAT);
    panel(0, 2, 2, 3);
    glLineWidth(1.0f);
    lines();
    panel(1, 2, 2, 3);
    glLineWidth(3.0f);
    lines();

    glShadeModel(GL_SMOOTH);
    panel(0, 1, 2, 3);
    glLineWidth(1.0f);
    lines();
    panel(1, 1, 2, 3);
    glLineWidth(3.0f);
    lines();

    panel(0, 0, 2, 3);
    glPointSize(1.0f);
    points();
    panel(1, 0, 2, 3);
    glPointSize(5.0f);
    points();
    return end_test();
}
