/* The wrap modes at the seams: a 4×4 texture of distinct colours (alpha
 * varying too) on five squares with coordinates from -0.75 to 1.75, left to
 * right GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER and
 * GL_MIRRORED_REPEAT, a yellow border colour; GL_LINEAR in the bottom row
 * (magnified, so the blends across the seams and with the border show),
 * GL_NEAREST in the top row. GL_REPLACE, drawn with GL_UNPACK_ALIGNMENT 1
 * and the image given as GL_RGBA bytes. */
#include "../common.h"

int main(int argc, char **argv)
{
    static const GLenum wrap[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const GLfloat border[4] = {1.0f, 0.9f, 0.1f, 1.0f};
    GLubyte image[4 * 4 * 4];
    GLuint tex;
    int i, row;
    for (i = 0; i < 16; i++) {
        image[4 * i + 0] = (GLubyte)(i * 17);
        image[4 * i + 1] = (GLubyte)((i * 97) & 255);
        image[4 * i + 2] = (GLubyte)(255 - i * 13);
        image[4 * i + 3] = (GLubyte)(128 + i * 8);
    }
    begin_test(argc, argv, 200, 80);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 80, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (row = 0; row < 2; row++) {
        GLenum filter = row == 0 ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        for (i = 0; i < 5; i++) {
            float x = 2.0f + 40.0f * i, y = 2.0f + 40.0f * row;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap[i]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap[i]);
            glBegin(GL_QUADS);
            glTexCoord2f(-0.75f, -0.75f);
            glVertex2f(x, y);
            glTexCoord2f(1.75f, -0.75f);
            glVertex2f(x + 36, y);
            glTexCoord2f(1.75f, 1.75f);
            glVertex2f(x + 36, y + 36);
            glTexCoord2f(-0.75f, 1.75f);
            glVertex2f(x, y + 36);
            glEnd();
        }
    }
    return end_test();
}
