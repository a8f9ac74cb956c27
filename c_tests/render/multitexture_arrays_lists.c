/* Multitexture through vertex arrays and display lists: a triangle strip
 * drawn by glDrawElements with two client texture coordinate arrays
 * (glClientActiveTexture selects which glTexCoordPointer sets), one in a
 * buffer-free interleaved layout through glInterleavedArrays on unit 1;
 * glArrayElement; a display list recording glActiveTexture and
 * glMultiTexCoord (replayed twice, the second time after the active unit
 * changed); lines and points textured by both units; and a triangle
 * clipped by the near plane, so clipping interpolates both units. */
#include "../common.h"

static GLuint make_texture(int kind)
{
    GLubyte data[8][8][3];
    GLuint t;
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = data[j][i];
            if (kind == 0) {
                int on = (i ^ j) & 1;
                p[0] = on ? 240 : 50;
                p[1] = on ? 220 : 60;
                p[2] = on ? 90 : 200;
            } else {
                p[0] = (GLubyte)(100 + 20 * i);
                p[1] = (GLubyte)(255 - 20 * j);
                p[2] = (GLubyte)(100 + 18 * j);
            }
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    return t;
}

int main(int argc, char **argv)
{
    static const GLfloat pos[8][2] = {{-0.9f, -0.9f}, {-0.9f, 0.9f}, {-0.3f, -0.9f}, {-0.3f, 0.9f},
                                      {0.3f, -0.9f},  {0.3f, 0.9f},  {0.9f, -0.9f},  {0.9f, 0.9f}};
    static const GLfloat tc0[8][2] = {{0, 0}, {0, 1}, {0.33f, 0}, {0.33f, 1},
                                      {0.67f, 0}, {0.67f, 1}, {1, 0}, {1, 1}};
    /* Unit 1: T2F_V3F, the coordinates running the other way. */
    static const GLfloat inter[8][5] = {{1, 1, -0.9f, -0.9f, 0},   {1, 0, -0.9f, 0.9f, 0},
                                        {0.67f, 1, -0.3f, -0.9f, 0}, {0.67f, 0, -0.3f, 0.9f, 0},
                                        {0.33f, 1, 0.3f, -0.9f, 0},  {0.33f, 0, 0.3f, 0.9f, 0},
                                        {0, 1, 0.9f, -0.9f, 0},     {0, 0, 0.9f, 0.9f, 0}};
    static const GLushort strip[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    GLuint list;
    int k;
    begin_test(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glActiveTexture(GL_TEXTURE0);
    make_texture(0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    make_texture(1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* glDrawElements with two texture coordinate arrays. */
    glClientActiveTexture(GL_TEXTURE1);
    glInterleavedArrays(GL_T2F_V3F, 0, inter);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, tc0);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    panel(0, 0, 2, 2);
    glDrawElements(GL_TRIANGLE_STRIP, 8, GL_UNSIGNED_SHORT, strip);

    /* glArrayElement, unit 1's array disabled: its current coordinates
     * (set before) apply. */
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiTexCoord2f(GL_TEXTURE1, 0.9f, 0.1f);
    panel(1, 0, 2, 2);
    glBegin(GL_TRIANGLE_STRIP);
    for (k = 0; k < 6; k++)
        glArrayElement(k);
    glEnd();
    glDisableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    /* A display list: its glActiveTexture and glMultiTexCoord calls are
     * recorded; it is called with unit 0 and then unit 1 active. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glBegin(GL_TRIANGLES);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glVertex2f(-0.9f, -0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex2f(0.9f, -0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.5f, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.5f);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    glEndList();
    glActiveTexture(GL_TEXTURE0);
    glViewport(0, 128, 64, 128);
    glCallList(list);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glViewport(64, 128, 64, 128);
    glCallList(list);

    /* Lines and points, both units textured. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    panel(2, 2, 4, 4);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    for (k = 0; k < 6; k++) {
        float y = -0.8f + 0.32f * (float)k;
        glMultiTexCoord2f(GL_TEXTURE0, 0, 0.16f * (float)k);
        glMultiTexCoord2f(GL_TEXTURE1, 0.1f, 0.9f);
        glVertex2f(-0.9f, y);
        glMultiTexCoord2f(GL_TEXTURE0, 1, 0.16f * (float)k);
        glMultiTexCoord2f(GL_TEXTURE1, 0.9f, 0.1f);
        glVertex2f(0.9f, y + 0.1f);
    }
    glEnd();
    panel(3, 2, 4, 4);
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (k = 0; k < 16; k++) {
        glMultiTexCoord2f(GL_TEXTURE0, (float)(k % 4) / 4.0f + 0.1f, (float)(k / 4) / 4.0f + 0.1f);
        glMultiTexCoord2f(GL_TEXTURE1, (float)(k / 4) / 4.0f + 0.1f, (float)(k % 4) / 4.0f + 0.1f);
        glVertex2f(-0.75f + 0.5f * (float)(k % 4), -0.75f + 0.5f * (float)(k / 4));
    }
    glEnd();

    /* A triangle through the near plane. */
    panel(1, 3, 2, 4);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex3f(-2, -1, -0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glVertex3f(2, -1, -0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.5f, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 0.5f, 0);
    glVertex3f(0, 1, -6);
    glEnd();
    return end_test();
}
