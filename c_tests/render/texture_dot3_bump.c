/* DOT3 bump mapping (GL 1.3, ARB_texture_env_dot3) on one unit: a normal
 * map of hemispherical bumps (normals packed as n/2 + 1/2 in an RGB
 * texture, GL_LINEAR) dotted with a light vector carried, packed the same
 * way, in the primary colour, which varies across each quad. Left to
 * right: DOT3_RGB, DOT3_RGBA (the dot product is the alpha too) with
 * RGB_SCALE 2, and DOT3_RGB of the light against the constant colour
 * (COMBINE_RGB reading GL_CONSTANT and GL_PRIMARY_COLOR). */
#include "../common.h"
#include <math.h>

#define S 32

static void normal_map(void)
{
    static GLubyte texels[S][S][3];
    int i, j;
    for (j = 0; j < S; j++)
        for (i = 0; i < S; i++) {
            /* One bump per 16 x 16 texels. */
            float x = ((i % 16) - 7.5f) / 8.0f, y = ((j % 16) - 7.5f) / 8.0f;
            float r2 = x * x + y * y, nx = 0, ny = 0, nz = 1;
            if (r2 < 1.0f) {
                nx = x;
                ny = y;
                nz = sqrtf(1.0f - r2);
            }
            texels[j][i][0] = (GLubyte)(127.5f + 127.0f * nx);
            texels[j][i][1] = (GLubyte)(127.5f + 127.0f * ny);
            texels[j][i][2] = (GLubyte)(127.5f + 127.0f * nz);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, S, S, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

/* A light vector packed as a colour. */
static void light(float x, float y, float z)
{
    float len = sqrtf(x * x + y * y + z * z);
    glColor4f(0.5f + 0.5f * x / len, 0.5f + 0.5f * y / len, 0.5f + 0.5f * z / len, 0.8f);
}

static void quad(void)
{
    glBegin(GL_TRIANGLE_FAN);
    light(-1, -1, 0.6f);
    glTexCoord2f(0, 0);
    glVertex2f(-0.95f, -0.95f);
    light(1, -1, 0.6f);
    glTexCoord2f(2, 0);
    glVertex2f(0.95f, -0.95f);
    light(1, 1, 0.3f);
    glTexCoord2f(2, 2);
    glVertex2f(0.95f, 0.95f);
    light(-1, 1, 1.5f);
    glTexCoord2f(0, 2);
    glVertex2f(-0.95f, 0.95f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.85f, 0.5f, 0.85f, 1.0f};
    begin_test(argc, argv, 384, 128);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    normal_map();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);

    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    panel(0, 0, 3, 1);
    quad();
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    panel(1, 0, 3, 1);
    quad();
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT);
    panel(2, 0, 3, 1);
    quad();
    return end_test();
}
