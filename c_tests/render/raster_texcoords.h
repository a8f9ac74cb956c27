/* What raster_texcoords_bitmap.c and raster_texcoords_drawpixels.c share:
 * the two units' 4x4 textures and the raster position of a panel. */
#ifndef SOFTGL_RASTER_TEXCOORDS_H
#define SOFTGL_RASTER_TEXCOORDS_H

/* Texture `name`: kind 0 a ramp with a checker in blue, kind 1 a dim
 * pattern to add; GL_NEAREST. */
static void make_texture(GLuint name, int kind)
{
    GLubyte data[4][4][4];
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            GLubyte *p = data[j][i];
            if (kind == 0) {
                p[0] = (GLubyte)(60 * i + 60);
                p[1] = (GLubyte)(60 * j + 60);
                p[2] = (GLubyte)((i ^ j) & 1 ? 200 : 80);
                p[3] = 255;
            } else {
                p[0] = (GLubyte)(j == 0 ? 40 : 10 * i);
                p[1] = (GLubyte)(i == 3 ? 50 : 0);
                p[2] = (GLubyte)(15 * (i + j));
                p[3] = 255;
            }
        }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* The raster position of panel (col, row), with unit 0's and unit 1's
 * current coordinates. */
static void at(int col, int row, const GLfloat *t0, const GLfloat *t1)
{
    glMultiTexCoord4fv(GL_TEXTURE0, t0);
    glMultiTexCoord4fv(GL_TEXTURE1, t1);
    glRasterPos3f(4.0f + 24.0f * col, 4.0f + 22.0f * row, -2.0f);
}

#endif
