/* Shared edges: every triangle of a fan is drawn alone and read back, and the
 * image shows how often each pixel was hit (black 0, green 1, red 2, yellow
 * 3 or more). A correct fill rule hits every pixel inside the fan exactly
 * once: no gaps, no double hits. Left: a fan of 16 around a pixel centre.
 * Right: a fan of 12 around a pixel corner with vertices on pixel centres,
 * so that many edges run exactly through pixel centres. */
#include "../common.h"

#define W 128
#define H 64

static unsigned char count[H][W];
static GLubyte pixels[H][W][4];

static void draw_alone(const float *v)
{
    int x, y;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(v[0], v[1]);
    glVertex2f(v[2], v[3]);
    glVertex2f(v[4], v[5]);
    glEnd();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            if (pixels[y][x][0] > 127 && count[y][x] < 255)
                count[y][x]++;
}

int main(int argc, char **argv)
{
    static GLubyte image[H][W][4];
    int i, x, y;
    begin_test(argc, argv, W, H);
    pixel_projection(W, H);
    glColor3f(1, 1, 1);
    for (i = 0; i < 16; i++) {
        double a0 = 2 * M_PI * i / 16 + 0.1, a1 = 2 * M_PI * (i + 1) / 16 + 0.1;
        float v[6];
        v[0] = 32.5f;
        v[1] = 32.5f;
        v[2] = 32.5f + 29 * (float)cos(a0);
        v[3] = 32.5f + 29 * (float)sin(a0);
        v[4] = 32.5f + 29 * (float)cos(a1);
        v[5] = 32.5f + 29 * (float)sin(a1);
        draw_alone(v);
    }
    for (i = 0; i < 12; i++) {
        /* Rim vertices on pixel centres of a 12-gon around (96, 32). */
        static const float rim[13][2] = {{28, 0}, {24, 14}, {14, 24}, {0, 28}, {-14, 24}, {-24, 14},
                                         {-28, 0}, {-24, -14}, {-14, -24}, {0, -28}, {14, -24}, {24, -14}, {28, 0}};
        float v[6];
        v[0] = 96.0f;
        v[1] = 32.0f;
        v[2] = 96.5f + rim[i][0];
        v[3] = 32.5f + rim[i][1];
        v[4] = 96.5f + rim[i + 1][0];
        v[5] = 32.5f + rim[i + 1][1];
        draw_alone(v);
    }
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            static const GLubyte colour[4][4] = {{0, 0, 0, 255}, {0, 200, 0, 255}, {255, 0, 0, 255}, {255, 255, 0, 255}};
            int c = count[y][x] > 3 ? 3 : count[y][x];
            memcpy(image[y][x], colour[c], 4);
        }
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        return 3;
    return write_pam(argv[1], W, H, &image[0][0][0]) ? 0 : 1;
}
