/* Two texture units (GL 1.3 multitexture): each unit's environment takes
 * the previous unit's colour as its fragment colour. A 2 x 2 grid, from
 * the bottom left: an RGB checker under GL_MODULATE over smooth colours
 * with an RGBA decal (alpha varying) on unit 1; a base texture with a
 * luminance light map (GL_LINEAR, magnified) modulated on top, coordinates
 * given per unit with glMultiTexCoord; unit 1 under GL_ADD and GL_BLEND
 * with its own environment colour; and unit 1 alone (unit 0 disabled), its
 * coordinates still from GL_TEXTURE1, on a perspective quad. */
#include "../common.h"

static GLuint make_texture(GLenum format, int size, int kind)
{
    GLubyte data[16 * 16 * 4];
    GLuint t;
    int i, j;
    for (j = 0; j < size; j++)
        for (i = 0; i < size; i++) {
            GLubyte *p = &data[4 * (j * size + i)];
            switch (kind) {
            case 0: /* a checker */
                p[0] = ((i ^ j) & 1) ? 230 : 40;
                p[1] = ((i ^ j) & 1) ? 200 : 90;
                p[2] = ((i ^ j) & 1) ? 60 : 180;
                p[3] = 255;
                break;
            case 1: /* a decal: a cross of varying alpha */
                p[0] = (GLubyte)(255 - 16 * i);
                p[1] = (GLubyte)(16 * j);
                p[2] = 128;
                p[3] = (GLubyte)((i == size / 2 || j == size / 2) ? 255 : 12 * (i + j));
                break;
            default: /* a light map: a bright spot */
            {
                int di = i - size / 2, dj = j - size / 2;
                int v = 255 - 40 * (di * di + dj * dj);
                p[0] = p[1] = p[2] = p[3] = (GLubyte)(v < 30 ? 30 : v);
            }
            }
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, kind == 2 ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, kind == 2 ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

/* A quad with unit 0 coordinates over [0,1]^2 and unit 1 over [0,s]^2. */
static void quad(float s)
{
    static const float xy[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const float rgb[4][3] = {{1, 0.3f, 0.3f}, {0.3f, 1, 0.3f}, {0.3f, 0.3f, 1}, {1, 1, 1}};
    int k;
    glBegin(GL_TRIANGLE_FAN);
    for (k = 0; k < 4; k++) {
        glColor3fv(rgb[k]);
        glMultiTexCoord2f(GL_TEXTURE0, st[k][0], st[k][1]);
        glMultiTexCoord2f(GL_TEXTURE1, st[k][0] * s, st[k][1] * s);
        glVertex2fv(xy[k]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat env1[4] = {0.1f, 0.9f, 0.4f, 1.0f};
    GLuint checker, decal, light;
    begin_test(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    checker = make_texture(GL_RGB, 8, 0);
    decal = make_texture(GL_RGBA, 16, 1);
    light = make_texture(GL_LUMINANCE, 4, 2);

    /* Modulate x decal. */
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, checker);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, decal);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    panel(0, 0, 2, 2);
    quad(1.0f);

    /* A light map over a base texture. */
    glBindTexture(GL_TEXTURE_2D, light);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    panel(1, 0, 2, 2);
    quad(1.0f);

    /* Unit 1 adds the light map (repeated twice), then blends towards its
     * environment colour by the decal. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    panel(0, 1, 2, 2);
    glViewport(0, 128, 128, 64);
    quad(2.0f);
    glBindTexture(GL_TEXTURE_2D, decal);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env1);
    glViewport(0, 192, 128, 64);
    quad(1.0f);

    /* Unit 1 alone, on a receding quad. */
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    panel(1, 1, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -2.5f);
    glRotatef(-60, 1, 0, 0);
    quad(1.0f);
    return end_test();
}
