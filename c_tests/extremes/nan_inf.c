/* NaN and infinity in vertices, normals, matrices and colours. A 4x4 grid
 * of small triangles, one per 16x16 cell of a 64x64 buffer; the poison goes
 * into triangle K only. Prints "poison CASE INSIDE OUTSIDE R,G,B ERROR":
 * pixels that differ from the clean picture inside triangle K's cell and
 * outside it (what is drawn must stay local: OUTSIDE 0), the colour at the
 * triangle's centroid and the GL error. With argument "lit" the triangles
 * are lit (colour material), so poisoned normals show. */
#include "extremes.h"

#define W 64
#define K 5
static GLubyte clean[W * W * 4];
static const float inf_ = 1.0f / 0.0f;

enum what { NONE, VERTEX_NAN, VERTEX_INF, VERTEX_W_NAN, VERTEX_W_INF, VERTEX_ALL_INF, NORMAL_NAN, NORMAL_INF,
            COLOR_NAN, COLOR_INF, MATRIX_NAN, MATRIX_INF, TEXCOORD_NAN };

static void grid(enum what w)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 16; i++) {
        float x = (i % 4) * 16 + 2, y = (i / 4) * 16 + 2;
        float nan_ = nanf("");
        float bad = (w == VERTEX_INF || w == NORMAL_INF || w == COLOR_INF || w == MATRIX_INF ||
                     w == VERTEX_W_INF || w == VERTEX_ALL_INF) ? inf_ : nan_;
        glPushMatrix();
        if (i == K && (w == MATRIX_NAN || w == MATRIX_INF))
            glScalef(bad, 1, 1);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glColor3f(0.2f + i * 0.05f, 1, 0.5f);
        if (i == K && (w == NORMAL_NAN || w == NORMAL_INF))
            glNormal3f(bad, 0, 1);
        if (i == K && (w == COLOR_NAN || w == COLOR_INF))
            glColor3f(bad, bad, 0.5f);
        if (i == K && w == TEXCOORD_NAN)
            glTexCoord2f(bad, bad);
        glVertex2f(x, y);
        glVertex2f(x + 12, y + 1);
        if (i == K && (w == VERTEX_NAN || w == VERTEX_INF))
            glVertex2f(bad, y + 12);
        else if (i == K && (w == VERTEX_W_NAN || w == VERTEX_W_INF))
            glVertex4f(x + 5, y + 12, 0, bad);
        else if (i == K && w == VERTEX_ALL_INF)
            glVertex4f(bad, bad, bad, bad);
        else
            glVertex2f(x + 5, y + 12);
        glEnd();
        glPopMatrix();
    }
    glFinish();
}

static void report(const char *name, enum what w)
{
    int in = 0, out = 0, i;
    grid(w);
    for (i = 0; i < W * W; i++) {
        int x = i % W, y = i / W;
        int cell = (y / 16) * 4 + x / 16;
        if (memcmp(ex_buf + i * 4, clean + i * 4, 3) != 0) {
            if (cell == K)
                in++;
            else
                out++;
        }
    }
    {
        /* The colour at the clean triangle's centroid. */
        int cx = (K % 4) * 16 + 2 + 6, cy = (K / 4) * 16 + 2 + 4;
        const GLubyte *p = ex_buf + ((size_t)cy * W + cx) * 4;
        printf("poison %s %d %d %d,%d,%d 0x%04x\n", name, in, out, p[0], p[1], p[2], glGetError());
    }
}

int main(int argc, char **argv)
{
    int lit = argc > 1 && strcmp(argv[1], "lit") == 0;
    ex_begin(W, W);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, W, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
    }
    grid(NONE);
    memcpy(clean, ex_buf, sizeof clean);
    report("none", NONE);
    report("vertex_nan", VERTEX_NAN);
    report("vertex_inf", VERTEX_INF);
    report("vertex_w_nan", VERTEX_W_NAN);
    report("vertex_w_inf", VERTEX_W_INF);
    report("vertex_all_inf", VERTEX_ALL_INF);
    report("normal_nan", NORMAL_NAN);
    report("normal_inf", NORMAL_INF);
    report("color_nan", COLOR_NAN);
    report("color_inf", COLOR_INF);
    report("matrix_nan", MATRIX_NAN);
    report("matrix_inf", MATRIX_INF);
    report("texcoord_nan", TEXCOORD_NAN);
    return ex_end();
}
