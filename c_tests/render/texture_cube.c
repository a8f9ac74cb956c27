/* Cube maps: six 8×8 faces, each a checker of its own colour with a
 * marker texel in one corner (so a flipped face shows), a sphere whose
 * texture coordinates are its normals given with glTexCoord3f (a
 * reflective-looking ball under GL_LINEAR and GL_REPLACE), and six small
 * quads that look straight down each axis (GL_NEAREST), one per face. The
 * cube map takes precedence over an enabled 2D texture. */
#include "../common.h"

static void sphere(float cx, float cy, float radius)
{
    int i, j;
    const int stacks = 16, slices = 24;
    for (i = 0; i < stacks; i++) {
        double a0 = M_PI * i / stacks, a1 = M_PI * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double b = 2 * M_PI * j / slices;
            float n0[3] = {(float)(sin(a0) * cos(b)), (float)cos(a0), (float)(sin(a0) * sin(b))};
            float n1[3] = {(float)(sin(a1) * cos(b)), (float)cos(a1), (float)(sin(a1) * sin(b))};
            glTexCoord3f(n0[0], n0[1], n0[2]);
            glVertex3f(cx + radius * n0[0], cy + radius * n0[1], radius * n0[2]);
            glTexCoord3f(n1[0], n1[1], n1[2]);
            glVertex3f(cx + radius * n1[0], cy + radius * n1[1], radius * n1[2]);
        }
        glEnd();
    }
}

static void face_quad(float x, float y, const float dir[3], const float u[3], const float v[3])
{
    static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int k;
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        float a = 0.9f * corner[k][0], b = 0.9f * corner[k][1];
        glTexCoord3f(dir[0] + a * u[0] + b * v[0], dir[1] + a * u[1] + b * v[1], dir[2] + a * u[2] + b * v[2]);
        glVertex2f(x + 12 * (corner[k][0] + 1), y + 12 * (corner[k][1] + 1));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLubyte color[6][3] = {{230, 50, 50}, {60, 220, 60}, {60, 90, 240},
                                        {240, 220, 40}, {230, 60, 230}, {40, 220, 220}};
    static const float dir[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    /* For each face, two directions across it. */
    static const float u[6][3] = {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    static const float v[6][3] = {{0, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
    static GLubyte img[8][8][3];
    GLubyte white[3] = {255, 255, 255};
    GLuint tex[2];
    int f, x, y;
    begin_test(argc, argv, 200, 140);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 140, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (f = 0; f < 6; f++) {
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                int dark = ((x >> 1) + (y >> 1)) & 1;
                img[y][x][0] = (GLubyte)(dark ? color[f][0] / 2 : color[f][0]);
                img[y][x][1] = (GLubyte)(dark ? color[f][1] / 2 : color[f][1]);
                img[y][x][2] = (GLubyte)(dark ? color[f][2] / 2 : color[f][2]);
            }
        img[0][0][0] = img[0][0][1] = img[0][0][2] = 255;
        img[0][1][0] = img[0][1][1] = img[0][1][2] = 0;
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_DEPTH_TEST);
    sphere(60, 70, 52);
    glDisable(GL_DEPTH_TEST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (f = 0; f < 6; f++)
        face_quad(124 + 38 * (f % 2), 10 + 42 * (f / 2), dir[f], u[f], v[f]);
    return end_test();
}
