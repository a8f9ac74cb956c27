/* The GL_COMBINE texture environment (GL 1.3, ARB_texture_env_combine):
 * a 4 x 4 grid of quads, each textured (an 8 x 8 RGBA texture of varying
 * colour and alpha, GL_NEAREST) under one combiner set-up, over smooth
 * primary colours and a constant colour. Row by row from the bottom:
 * each COMBINE_RGB function (REPLACE, MODULATE, ADD, ADD_SIGNED,
 * INTERPOLATE, SUBTRACT, DOT3_RGB, DOT3_RGBA); the operands
 * (ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA) with RGB_SCALE 2
 * and 4; the COMBINE_ALPHA functions with ALPHA_SCALE 2 (alpha is
 * compared too), the sources CONSTANT, PRIMARY_COLOR and GL_TEXTURE0 (the
 * crossbar name of the unit itself), and a luminance and an alpha texture
 * under COMBINE (their texels expand as table 3.21 says). */
#include "../common.h"

static void quad(void)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.9f, 0.2f, 0.3f, 1.0f);
    glTexCoord2f(0, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor4f(0.2f, 0.8f, 0.4f, 0.5f);
    glTexCoord2f(1, 0);
    glVertex2f(0.9f, -0.9f);
    glColor4f(0.3f, 0.3f, 0.9f, 0.25f);
    glTexCoord2f(1, 1);
    glVertex2f(0.9f, 0.9f);
    glColor4f(0.7f, 0.7f, 0.7f, 0.75f);
    glTexCoord2f(0, 1);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
}

static void set(GLenum pname, GLenum value)
{
    glTexEnvi(GL_TEXTURE_ENV, pname, (GLint)value);
}

/* Back to the defaults of every combiner parameter. */
static void reset(void)
{
    set(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set(GL_COMBINE_RGB, GL_MODULATE);
    set(GL_COMBINE_ALPHA, GL_MODULATE);
    set(GL_SOURCE0_RGB, GL_TEXTURE);
    set(GL_SOURCE1_RGB, GL_PREVIOUS);
    set(GL_SOURCE2_RGB, GL_CONSTANT);
    set(GL_SOURCE0_ALPHA, GL_TEXTURE);
    set(GL_SOURCE1_ALPHA, GL_PREVIOUS);
    set(GL_SOURCE2_ALPHA, GL_CONSTANT);
    set(GL_OPERAND0_RGB, GL_SRC_COLOR);
    set(GL_OPERAND1_RGB, GL_SRC_COLOR);
    set(GL_OPERAND2_RGB, GL_SRC_ALPHA);
    set(GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    set(GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    set(GL_OPERAND2_ALPHA, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
}

static GLuint make_textures(GLuint *lum, GLuint *alpha)
{
    GLubyte rgba[8][8][4], l[8][8];
    GLuint t[3];
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            rgba[j][i][0] = (GLubyte)(36 * i);
            rgba[j][i][1] = (GLubyte)(36 * j);
            rgba[j][i][2] = (GLubyte)(((i + j) & 1) ? 220 : 40);
            rgba[j][i][3] = (GLubyte)(255 - 30 * j);
            l[j][i] = (GLubyte)(((i ^ j) & 2) ? 230 : 60);
        }
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 8, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, l);
    for (i = 0; i < 3; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    *lum = t[1];
    *alpha = t[2];
    return t[0];
}

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.2f, 0.5f, 0.9f, 0.6f};
    static const GLenum functions[8] = {GL_REPLACE,     GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                                        GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    GLuint rgba, lum, alpha;
    int k;
    begin_test(argc, argv, 256, 256);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    rgba = make_textures(&lum, &alpha);
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);

    /* Rows 0 and 1: the RGB functions (INTERPOLATE weighs by the texture's
     * alpha; DOT3 takes the texture against the primary colour). */
    glBindTexture(GL_TEXTURE_2D, rgba);
    for (k = 0; k < 8; k++) {
        reset();
        set(GL_COMBINE_RGB, functions[k]);
        if (functions[k] == GL_INTERPOLATE) {
            set(GL_SOURCE2_RGB, GL_TEXTURE);
            set(GL_SOURCE1_RGB, GL_CONSTANT);
            set(GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
        }
        panel(k % 4, k / 4, 4, 4);
        quad();
    }

    /* Row 2: operands and scales, then the alpha functions. */
    reset();
    set(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    panel(0, 2, 4, 4);
    quad();
    reset();
    set(GL_OPERAND0_RGB, GL_SRC_ALPHA);
    set(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    panel(1, 2, 4, 4);
    quad();
    reset();
    set(GL_COMBINE_RGB, GL_REPLACE);
    set(GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    set(GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
    panel(2, 2, 4, 4);
    quad();
    reset();
    set(GL_COMBINE_RGB, GL_SUBTRACT);
    set(GL_SOURCE0_RGB, GL_CONSTANT);
    set(GL_SOURCE1_RGB, GL_TEXTURE0);
    set(GL_COMBINE_ALPHA, GL_INTERPOLATE);
    set(GL_SOURCE0_ALPHA, GL_CONSTANT);
    set(GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    set(GL_SOURCE2_ALPHA, GL_TEXTURE);
    panel(3, 2, 4, 4);
    quad();

    /* Row 3: luminance and alpha textures under the combiner, and the
     * plain environments for comparison. */
    glBindTexture(GL_TEXTURE_2D, lum);
    reset();
    set(GL_COMBINE_RGB, GL_ADD);
    set(GL_COMBINE_ALPHA, GL_REPLACE);
    panel(0, 3, 4, 4);
    quad();
    glBindTexture(GL_TEXTURE_2D, alpha);
    reset();
    set(GL_COMBINE_RGB, GL_INTERPOLATE);
    set(GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
    set(GL_SOURCE1_RGB, GL_CONSTANT);
    set(GL_SOURCE2_RGB, GL_TEXTURE);
    panel(1, 3, 4, 4);
    quad();
    glBindTexture(GL_TEXTURE_2D, rgba);
    set(GL_TEXTURE_ENV_MODE, GL_MODULATE);
    panel(2, 3, 4, 4);
    quad();
    set(GL_TEXTURE_ENV_MODE, GL_DECAL);
    panel(3, 3, 4, 4);
    quad();
    return end_test();
}
