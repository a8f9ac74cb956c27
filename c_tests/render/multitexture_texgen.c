/* Texture coordinate generation and the texture matrix per unit: unit 0
 * takes its coordinates from glMultiTexCoord with an identity matrix;
 * unit 1 generates s and t (object-linear on the left, eye-linear with a
 * rotated and scaled texture matrix on the right, sphere map on a lit
 * sphere below), unit 0's texgen staying off. Unit 0's state is set after
 * unit 1's, so a mix-up of units shows. */
#include "../common.h"

static GLuint make_texture(int kind)
{
    GLubyte data[16][16][3];
    GLuint t;
    int i, j;
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            GLubyte *p = data[j][i];
            if (kind == 0) {
                p[0] = (GLubyte)(120 + 8 * i);
                p[1] = (GLubyte)(120 + 8 * j);
                p[2] = 200;
            } else {
                int on = ((i / 2) ^ (j / 2)) & 1;
                p[0] = on ? 255 : 40;
                p[1] = on ? 160 : 40;
                p[2] = on ? 40 : 120;
            }
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    return t;
}

static void quad(void)
{
    static const float xy[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {0.8f, 0.8f}, {-0.8f, 0.8f}};
    static const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int k;
    glBegin(GL_TRIANGLE_FAN);
    for (k = 0; k < 4; k++) {
        glMultiTexCoord2f(GL_TEXTURE0, st[k][0], st[k][1]);
        /* Replaced by texgen on unit 1. */
        glMultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.5f);
        glVertex2fv(xy[k]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat splane[4] = {0.8f, 0.3f, 0.0f, 0.5f};
    static const GLfloat tplane[4] = {-0.2f, 0.9f, 0.0f, 0.5f};
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLUquadric *q;
    begin_test(argc, argv, 256, 256);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);

    glActiveTexture(GL_TEXTURE1);
    make_texture(1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, tplane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE0);
    make_texture(0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Object-linear on unit 1. */
    glViewport(0, 128, 128, 128);
    glRotatef(20, 0, 0, 1);
    quad();

    /* Eye-linear through a texture matrix on unit 1. */
    glActiveTexture(GL_TEXTURE1);
    glLoadIdentity();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, splane);
    glTexGenfv(GL_T, GL_EYE_PLANE, tplane);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.5f, 0);
    glRotatef(30, 0, 0, 1);
    glScalef(2, 1.5f, 1);
    glMatrixMode(GL_MODELVIEW);
    glViewport(128, 128, 128, 128);
    glRotatef(-15, 0, 0, 1);
    quad();

    /* A sphere map on unit 1 over a lit sphere, unit 0 modulating. */
    glLoadIdentity();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_DEPTH_TEST);
    glViewport(64, 0, 128, 128);
    q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);
    gluSphere(q, 0.8, 24, 16);
    gluDeleteQuadric(q);
    return end_test();
}
