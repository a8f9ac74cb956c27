/* Level-of-detail controls: a 64×64 texture whose seven levels are each
 * one colour (a darker cross marks each), drawn on 16×16 squares (λ = 2)
 * and on a receding strip, under GL_TEXTURE_BASE_LEVEL, _MAX_LEVEL,
 * _MIN_LOD, _MAX_LOD and the object's GL_TEXTURE_LOD_BIAS, with nearest
 * and linear mipmap filters; the incomplete cases (a level missing, a
 * base level beyond the images) draw untextured, and a GL_TEXTURE_MAX_LEVEL
 * below the missing level makes the texture complete again. */
#include "../common.h"

#ifndef GL_TEXTURE_LOD_BIAS
#define GL_TEXTURE_LOD_BIAS 0x8501
#endif

static const GLubyte level_color[7][3] = {{255, 0, 0}, {255, 140, 0}, {240, 240, 0}, {0, 200, 0},
                                          {0, 200, 230}, {40, 60, 255}, {200, 0, 220}};

static void load_levels(int skip)
{
    static GLubyte img[64 * 64 * 3];
    int level, size, x, y;
    for (level = 0, size = 64; level < 7; level++, size /= 2) {
        if (level == skip)
            continue;
        for (y = 0; y < size; y++)
            for (x = 0; x < size; x++) {
                int cross = x == size / 2 || y == size / 2;
                GLubyte *p = img + 3 * (y * size + x);
                p[0] = (GLubyte)(cross ? level_color[level][0] / 2 : level_color[level][0]);
                p[1] = (GLubyte)(cross ? level_color[level][1] / 2 : level_color[level][1]);
                p[2] = (GLubyte)(cross ? level_color[level][2] / 2 : level_color[level][2]);
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
}

static int slot;

static void square(void)
{
    float x = 4 + 20 * (slot % 8), y = 64 + 20 * (slot / 8);
    slot++;
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x, y);
    glTexCoord2f(1, 0);
    glVertex2f(x + 16, y);
    glTexCoord2f(1, 1);
    glVertex2f(x + 16, y + 16);
    glTexCoord2f(0, 1);
    glVertex2f(x, y + 16);
    glEnd();
}

static void param(GLenum pname, float v)
{
    glTexParameterf(GL_TEXTURE_2D, pname, v);
}

static void defaults(void)
{
    param(GL_TEXTURE_BASE_LEVEL, 0);
    param(GL_TEXTURE_MAX_LEVEL, 1000);
    param(GL_TEXTURE_MIN_LOD, -1000);
    param(GL_TEXTURE_MAX_LOD, 1000);
    param(GL_TEXTURE_LOD_BIAS, 0);
}

int main(int argc, char **argv)
{
    GLuint tex[2];
    begin_test(argc, argv, 164, 124);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 164, 0, 124, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    load_levels(-1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);

    /* Row 1: nearest mipmaps. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    square();                                  /* level 2 */
    param(GL_TEXTURE_BASE_LEVEL, 3); square(); /* magnified level 3 */
    defaults(); param(GL_TEXTURE_MAX_LEVEL, 1); square();
    defaults(); param(GL_TEXTURE_MIN_LOD, 3.2f); square();
    defaults(); param(GL_TEXTURE_MAX_LOD, 0.6f); square();
    defaults(); param(GL_TEXTURE_LOD_BIAS, -1.3f); square();
    defaults(); param(GL_TEXTURE_LOD_BIAS, 2.2f); square();
    defaults(); param(GL_TEXTURE_BASE_LEVEL, 9); square(); /* incomplete */

    /* Row 2: linear mipmaps (blends between levels). */
    defaults();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    square();
    param(GL_TEXTURE_MAX_LOD, 0.5f); square();
    defaults(); param(GL_TEXTURE_MIN_LOD, 2.75f); square();
    defaults(); param(GL_TEXTURE_LOD_BIAS, -0.25f); square();
    defaults(); param(GL_TEXTURE_BASE_LEVEL, 2); param(GL_TEXTURE_LOD_BIAS, 1.5f); square();
    defaults(); param(GL_TEXTURE_MAX_LEVEL, 3); param(GL_TEXTURE_LOD_BIAS, 4.0f); square();
    defaults();

    /* A texture with level 4 missing: incomplete, then complete up to 3. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    load_levels(4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glColor3f(0.2f, 0.9f, 0.5f);
    square();
    param(GL_TEXTURE_MAX_LEVEL, 3);
    square();

    /* A receding strip through the levels, clamped to 1 .. 4. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    param(GL_TEXTURE_MIN_LOD, 1.0f);
    param(GL_TEXTURE_MAX_LOD, 4.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.3, 0.3, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 164, 56);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(-1, -0.25f, -1);
    glTexCoord2f(1, 0);
    glVertex3f(1, -0.25f, -1);
    glTexCoord2f(1, 40);
    glVertex3f(1, -0.25f, -40);
    glTexCoord2f(0, 40);
    glVertex3f(-1, -0.25f, -40);
    glEnd();
    return end_test();
}
