/* Four texture units at once, each with its own texture, filter and
 * environment, on a receding (perspective) quad and a flat one: unit 0 a
 * mipmapped checker under GL_MODULATE (its level of detail from its own
 * coordinates, repeated 8 times), unit 1 a 1D ramp under GL_ADD, unit 2 a
 * luminance-alpha texture under GL_BLEND, unit 3 an RGBA decal with
 * alpha. Each unit has its own texture matrix scaling its coordinates. */
#include "../common.h"

static GLuint texture_2d(int size, int kind, GLenum format)
{
    GLubyte data[32 * 32 * 4];
    GLuint t;
    int i, j;
    for (j = 0; j < size; j++)
        for (i = 0; i < size; i++) {
            GLubyte *p = &data[4 * (j * size + i)];
            if (kind == 0) {
                int on = ((i / 4) ^ (j / 4)) & 1;
                p[0] = on ? 250 : 30;
                p[1] = on ? 240 : 60;
                p[2] = on ? 80 : 200;
                p[3] = 255;
            } else if (kind == 1) {
                p[0] = p[1] = p[2] = (GLubyte)(((i + j) & 3) * 70);
                p[3] = (GLubyte)(255 - 8 * j);
            } else {
                p[0] = (GLubyte)(20 * i);
                p[1] = 40;
                p[2] = (GLubyte)(20 * j);
                p[3] = (GLubyte)((i > 3 && i < 12 && j > 3 && j < 12) ? 200 : 0);
            }
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (kind == 0) {
        gluBuild2DMipmaps(GL_TEXTURE_2D, (GLint)format, size, size, GL_RGBA, GL_UNSIGNED_BYTE, data);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

static void quad(void)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.9f, 0.6f, 0.4f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord1f(GL_TEXTURE1, 0);
    glMultiTexCoord2f(GL_TEXTURE2, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE3, 0, 0);
    glVertex3f(-1, -1, 0);
    glColor3f(0.4f, 0.9f, 0.6f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord1f(GL_TEXTURE1, 1);
    glMultiTexCoord2f(GL_TEXTURE2, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE3, 1, 0);
    glVertex3f(1, -1, 0);
    glColor3f(0.6f, 0.4f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
    glMultiTexCoord1f(GL_TEXTURE1, 1);
    glMultiTexCoord2f(GL_TEXTURE2, 1, 1);
    glMultiTexCoord2f(GL_TEXTURE3, 1, 1);
    glVertex3f(1, 1, 0);
    glColor3f(0.9f, 0.9f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
    glMultiTexCoord1f(GL_TEXTURE1, 0);
    glMultiTexCoord2f(GL_TEXTURE2, 0, 1);
    glMultiTexCoord2f(GL_TEXTURE3, 0, 1);
    glVertex3f(-1, 1, 0);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat blend_color[4] = {0.9f, 0.2f, 0.6f, 0.5f};
    static const GLubyte ramp[8][4] = {{0, 0, 0, 255},    {40, 10, 0, 255},  {80, 20, 0, 255},
                                       {120, 30, 0, 255}, {160, 40, 0, 255}, {200, 50, 0, 255},
                                       {240, 60, 0, 255}, {255, 70, 0, 255}};
    GLuint t1d;
    begin_test(argc, argv, 256, 256);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glActiveTexture(GL_TEXTURE0);
    texture_2d(32, 0, GL_RGB);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_TEXTURE);
    glScalef(8, 8, 1);

    glActiveTexture(GL_TEXTURE1);
    glGenTextures(1, &t1d);
    glBindTexture(GL_TEXTURE_1D, t1d);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glScalef(2, 1, 1);

    glActiveTexture(GL_TEXTURE2);
    texture_2d(8, 1, GL_LUMINANCE_ALPHA);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, blend_color);
    glTranslatef(0.25f, 0, 0);
    glScalef(3, 3, 1);

    glActiveTexture(GL_TEXTURE3);
    texture_2d(16, 2, GL_RGBA);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    /* Flat, at the bottom. */
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 256, 96);
    quad();

    /* Receding, above. */
    glViewport(0, 96, 256, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.4, 0.4, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -0.3f, -3);
    glRotatef(-72, 1, 0, 0);
    glScalef(2.5f, 4, 1);
    quad();
    return end_test();
}
