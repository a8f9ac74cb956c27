/* Three-dimensional textures: an 8×8×4 volume (each slice its own hue,
 * a checker within it; slice 2 partly replaced by glTexSubImage3D, given
 * with GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES) drawn as four
 * slices at r = 1/8 .. 7/8 (GL_NEAREST), the same with GL_LINEAR between
 * slices at r = 1/4 .. 1, and an oblique slice whose r runs from 0 to 1
 * across it under GL_REPEAT and GL_CLAMP_TO_EDGE in r. */
#include "../common.h"

static void slice(float x, float y, float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0);
    glVertex2f(x, y);
    glTexCoord3f(1, 0, r1);
    glVertex2f(x + 40, y);
    glTexCoord3f(1, 1, r1);
    glVertex2f(x + 40, y + 40);
    glTexCoord3f(0, 1, r0);
    glVertex2f(x, y + 40);
    glEnd();
}

int main(int argc, char **argv)
{
    static GLubyte vol[4][8][8][4];
    static GLubyte patch[3][6][2][4];
    static const GLubyte hue[4][3] = {{255, 40, 40}, {40, 255, 40}, {40, 80, 255}, {250, 220, 30}};
    GLuint tex;
    int x, y, z;
    for (z = 0; z < 4; z++)
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                int dark = (x + y) & 1;
                vol[z][y][x][0] = (GLubyte)(dark ? hue[z][0] / 3 : hue[z][0]);
                vol[z][y][x][1] = (GLubyte)(dark ? hue[z][1] / 3 : hue[z][1]);
                vol[z][y][x][2] = (GLubyte)(dark ? hue[z][2] / 3 : hue[z][2]);
                vol[z][y][x][3] = 255;
            }
    /* Three images of 6 rows (image height 6) of which the sub-image reads
     * rows 0..1 of the second. */
    for (z = 0; z < 3; z++)
        for (y = 0; y < 6; y++)
            for (x = 0; x < 2; x++) {
                patch[z][y][x][0] = (GLubyte)(z == 1 ? 255 : 0);
                patch[z][y][x][1] = (GLubyte)(z == 1 ? 255 : 0);
                patch[z][y][x][2] = (GLubyte)(z == 1 ? 255 : 0);
                patch[z][y][x][3] = 255;
            }
    begin_test(argc, argv, 184, 144);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 184, 0, 144, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 6);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 3, 2, 2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_3D);
    for (z = 0; z < 4; z++)
        slice(4 + 45 * z, 96, (2 * z + 1) / 8.0f, (2 * z + 1) / 8.0f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (z = 0; z < 4; z++)
        slice(4 + 45 * z, 50, (z + 1) / 4.0f, (z + 1) / 4.0f);
    slice(4, 4, 0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    slice(49, 4, 0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    slice(94, 4, -0.5f, 1.5f);
    return end_test();
}
