/* GL_COMBINE across texture units: GL_PREVIOUS is the previous unit's
 * result while GL_PRIMARY_COLOR stays the fragment's colour, and the
 * crossbar (ARB_texture_env_crossbar, core in GL 1.4) names another unit's
 * texel as GL_TEXTUREn. A 2 x 2 grid over smooth colours: unit 1
 * interpolating between GL_TEXTURE0 and its own texel by the primary
 * colour's alpha; unit 0 reading unit 1's texel (GL_TEXTURE1) while unit 1
 * adds PRIMARY_COLOR to PREVIOUS; a DOT3 of GL_TEXTURE0 and GL_TEXTURE1 on
 * unit 1 with unit 0 modulating; three units where unit 2 subtracts
 * GL_TEXTURE0 from PREVIOUS with RGB_SCALE 2. */
#include "../common.h"

static GLuint make_texture(int kind)
{
    GLubyte data[8][8][4];
    GLuint t;
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = data[j][i];
            if (kind == 0) {
                p[0] = (GLubyte)(32 * i);
                p[1] = (GLubyte)(255 - 32 * j);
                p[2] = ((i + j) & 1) ? 200 : 60;
                p[3] = (GLubyte)(30 * j + 20);
            } else if (kind == 1) {
                p[0] = (GLubyte)(128 + 14 * (i - 4));
                p[1] = (GLubyte)(128 + 14 * (j - 4));
                p[2] = 220;
                p[3] = (GLubyte)(255 - 25 * i);
            } else {
                p[0] = p[1] = p[2] = (GLubyte)(((i / 2 + j / 2) & 1) ? 90 : 20);
                p[3] = 255;
            }
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    return t;
}

static void set(GLenum pname, GLenum value)
{
    glTexEnvi(GL_TEXTURE_ENV, pname, (GLint)value);
}

static void unit(int u)
{
    glActiveTexture(GL_TEXTURE0 + u);
}

static void quad(void)
{
    static const float xy[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const float rgba[4][4] = {{0.9f, 0.2f, 0.3f, 1.0f}, {0.2f, 0.8f, 0.4f, 0.6f},
                                     {0.3f, 0.3f, 0.9f, 0.2f}, {0.7f, 0.7f, 0.2f, 0.8f}};
    int k;
    glBegin(GL_TRIANGLE_FAN);
    for (k = 0; k < 4; k++) {
        glColor4fv(rgba[k]);
        glMultiTexCoord2f(GL_TEXTURE0, st[k][0], st[k][1]);
        /* Unit 1 mirrored, unit 2 rotated. */
        glMultiTexCoord2f(GL_TEXTURE1, 1 - st[k][0], st[k][1]);
        glMultiTexCoord2f(GL_TEXTURE2, st[k][1], 1 - st[k][0]);
        glVertex2fv(xy[k]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.3f, 0.6f, 0.2f, 0.5f};
    begin_test(argc, argv, 256, 256);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unit(0);
    make_texture(0);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    unit(1);
    make_texture(1);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    unit(2);
    make_texture(2);
    glDisable(GL_TEXTURE_2D);

    /* Unit 0 replaces; unit 1 interpolates TEXTURE0 and its own texel by
     * the primary alpha, the alpha from PREVIOUS times PRIMARY. */
    unit(0);
    set(GL_TEXTURE_ENV_MODE, GL_REPLACE);
    unit(1);
    set(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set(GL_COMBINE_RGB, GL_INTERPOLATE);
    set(GL_SOURCE0_RGB, GL_TEXTURE0);
    set(GL_SOURCE1_RGB, GL_TEXTURE);
    set(GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
    set(GL_OPERAND2_RGB, GL_SRC_ALPHA);
    set(GL_COMBINE_ALPHA, GL_MODULATE);
    set(GL_SOURCE0_ALPHA, GL_PREVIOUS);
    set(GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    panel(0, 0, 2, 2);
    quad();

    /* Unit 0 reads unit 1's texel (modulated by the primary colour);
     * unit 1 adds the primary colour to that. */
    unit(0);
    set(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set(GL_COMBINE_RGB, GL_MODULATE);
    set(GL_SOURCE0_RGB, GL_TEXTURE1);
    set(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    set(GL_COMBINE_ALPHA, GL_REPLACE);
    set(GL_SOURCE0_ALPHA, GL_TEXTURE1);
    unit(1);
    set(GL_COMBINE_RGB, GL_ADD);
    set(GL_SOURCE0_RGB, GL_PREVIOUS);
    set(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    set(GL_OPERAND1_RGB, GL_SRC_COLOR);
    set(GL_COMBINE_ALPHA, GL_REPLACE);
    set(GL_SOURCE0_ALPHA, GL_PREVIOUS);
    panel(1, 0, 2, 2);
    quad();

    /* DOT3 of the two units' texels on unit 1 over a modulating unit 0. */
    unit(0);
    set(GL_TEXTURE_ENV_MODE, GL_MODULATE);
    unit(1);
    set(GL_COMBINE_RGB, GL_DOT3_RGB);
    set(GL_SOURCE0_RGB, GL_TEXTURE0);
    set(GL_SOURCE1_RGB, GL_TEXTURE1);
    set(GL_OPERAND1_RGB, GL_SRC_COLOR);
    set(GL_COMBINE_ALPHA, GL_MODULATE);
    set(GL_SOURCE0_ALPHA, GL_PREVIOUS);
    set(GL_SOURCE1_ALPHA, GL_TEXTURE);
    panel(0, 1, 2, 2);
    quad();

    /* Three units: unit 2 subtracts unit 0's texel from PREVIOUS, scaled. */
    set(GL_COMBINE_RGB, GL_MODULATE);
    set(GL_SOURCE0_RGB, GL_TEXTURE);
    set(GL_SOURCE1_RGB, GL_PREVIOUS);
    unit(2);
    glEnable(GL_TEXTURE_2D);
    set(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set(GL_COMBINE_RGB, GL_SUBTRACT);
    set(GL_SOURCE0_RGB, GL_PREVIOUS);
    set(GL_SOURCE1_RGB, GL_TEXTURE0);
    set(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    set(GL_COMBINE_ALPHA, GL_ADD);
    set(GL_SOURCE0_ALPHA, GL_PREVIOUS);
    set(GL_SOURCE1_ALPHA, GL_TEXTURE);
    panel(1, 1, 2, 2);
    quad();
    return end_test();
}
