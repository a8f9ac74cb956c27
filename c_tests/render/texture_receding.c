/* A 64×64 checkerboard of 8-texel squares, with a full mipmap chain built
 * level by level with glTexImage2D, on a floor receding under a
 * perspective projection: four bands, bottom to top, with the minification
 * filters GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR and
 * GL_NEAREST_MIPMAP_LINEAR (magnification GL_LINEAR, then GL_NEAREST in the
 * top band). The coordinates repeat 8 times across the floor, so the far
 * end needs the small levels; each level's squares are tinted so the level
 * chosen shows. GL_REPLACE. */
#include "../common.h"

static GLubyte image[64 * 64 * 4];

static void make_level(int size, int level)
{
    int x, y;
    static const GLubyte tint[7][3] = {
        {255, 255, 255}, {255, 200, 120}, {120, 255, 160}, {130, 170, 255},
        {255, 120, 220}, {240, 240, 90}, {90, 220, 230},
    };
    int square = size >= 8 ? size / 8 : 1;
    for (y = 0; y < size; y++) {
        for (x = 0; x < size; x++) {
            GLubyte *p = image + 4 * (y * size + x);
            int on = ((x / square) + (y / square)) & 1;
            p[0] = on ? tint[level][0] : 40;
            p[1] = on ? tint[level][1] : 40;
            p[2] = on ? tint[level][2] : 60;
            p[3] = 255;
        }
    }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

int main(int argc, char **argv)
{
    static const GLenum min[4] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR,
                                  GL_NEAREST_MIPMAP_LINEAR};
    GLuint tex;
    int k, size, level;
    begin_test(argc, argv, 160, 160);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (size = 64, level = 0; size >= 1; size /= 2, level++)
        make_level(size, level);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (k = 0; k < 4; k++) {
        glViewport(0, 40 * k, 160, 40);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -0.25, 0.25, 1, 40);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, k == 3 ? GL_NEAREST : GL_LINEAR);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex3f(-4, -1, -1);
        glTexCoord2f(8, 0);
        glVertex3f(4, -1, -1);
        glTexCoord2f(8, 8);
        glVertex3f(4, -1, -40);
        glTexCoord2f(0, 8);
        glVertex3f(-4, -1, -40);
        glEnd();
    }
    return end_test();
}
