/* Texture coordinate generation (§2.11.4) on a checker texture (GL_NEAREST,
 * GL_REPEAT). Left: GL_OBJECT_LINEAR s and t on a rotated, perspective
 * quad strip (the planes follow the object). Middle: GL_EYE_LINEAR, the
 * planes given under a rotated modelview (so they are stored transformed
 * by its inverse), then the object drawn under another one (the planes
 * stay fixed in the eye). Right: GL_SPHERE_MAP on a smooth, lit sphere of
 * quads (normals per vertex, GL_LINEAR filtering), with the texture
 * matrix scaling the generated coordinates. */
#include "../common.h"
#include <math.h>

static void checker(void)
{
    GLubyte t[16][16][4];
    int i, j;
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            int on = ((i / 2) ^ (j / 2)) & 1;
            t[j][i][0] = on ? 240 : (GLubyte)(16 * i);
            t[j][i][1] = on ? 200 : 40;
            t[j][i][2] = on ? 40 : (GLubyte)(16 * j);
            t[j][i][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void strip(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 6; i++) {
        float x = -1.0f + i / 3.0f;
        glNormal3f(0, 0, 1);
        glVertex3f(x, -1.0f, 0.2f * x);
        glVertex3f(x, 1.0f, 0.2f * x);
    }
    glEnd();
}

static void sphere(void)
{
    int i, j;
    const int n = 16;
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            int k;
            for (k = 1; k >= 0; k--) {
                float th = 3.14159265f * (j + k) / n, ph = 2.0f * 3.14159265f * i / n;
                float x = sinf(th) * cosf(ph), y = cosf(th), z = sinf(th) * sinf(ph);
                glNormal3f(x, y, z);
                glVertex3f(0.9f * x, 0.9f * y, 0.9f * z);
            }
        }
        glEnd();
    }
}

static void view(int col)
{
    panel(col, 0, 3, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
}

int main(int argc, char **argv)
{
    static const GLfloat s_plane[4] = {1.5f, 0.0f, 0.3f, 0.25f};
    static const GLfloat t_plane[4] = {0.2f, 1.25f, 0.0f, 0.0f};
    static const GLdouble s_eye[4] = {1.0, 0.5, 0.0, 0.1};
    static const GLint t_eye[4] = {0, 2, 1, 0};
    static const GLfloat white[4] = {1, 1, 1, 1};
    begin_test(argc, argv, 288, 96);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    checker();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);

    /* Object linear. */
    view(0);
    glRotatef(35, 0, 1, 0);
    glRotatef(20, 1, 0, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    strip();

    /* Eye linear: planes set under one modelview, drawn under another. */
    view(1);
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    glRotatef(-25, 0, 1, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGend(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGendv(GL_S, GL_EYE_PLANE, s_eye);
    glTexGeniv(GL_T, GL_EYE_PLANE, t_eye);
    glPopMatrix();
    glRotatef(-40, 0, 1, 0);
    strip();

    /* Sphere map on a lit sphere, the texture matrix scaling s and t. */
    view(2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 2.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(20, 1, 0, 0);
    sphere();
    return end_test();
}
