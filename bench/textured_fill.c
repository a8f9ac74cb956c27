/* textured_fill.c -- benchmark (h): textured fill rate.
 *
 * Full-screen layers of a 256x256 RGB texture with all its mipmaps,
 * GL_LINEAR_MIPMAP_LINEAR and GL_MODULATE, depth tested (GL_LESS) and drawn
 * from far to near so that every fragment of every layer passes and is
 * written. The first layers are parallel planes receding from the viewer in
 * perspective (the level of detail changes from the bottom of the screen to
 * the top); the others face the viewer, each with its own texture scale.
 * 12 x 1920 x 1080 = 25 million fragments a frame. 1920x1080.
 *
 * With TEXFILL_NEAREST set in the environment the filters are
 * GL_NEAREST_MIPMAP_LINEAR and GL_NEAREST instead (to time nearest sampling).
 *
 * -p draws the receding planes only (the facing quads hide them), to check
 * their picture against another implementation; it is not timed by the
 * runner.
 *
 * The mipmaps are made here by averaging 2x2 texels and given with one
 * glTexImage2D per level (no GLU), in the untimed set-up.
 */
#include "bench.h"

#define TEX 256
#define RECEDING 6          /* planes in perspective, far to near */
#define FACING 6            /* screen-parallel quads in front of them */
#define ASPECT (1920.0 / 1080.0)
#define SLOPE 0.84f         /* the planes: z = -d - SLOPE * y (about 40 degrees) */

static GLubyte level_texels[TEX * TEX * 3];

/* level 0: a checker of 16-texel cells in two colours that change across
 * the texture, with a thin line at every 32 texels */
static void make_base(GLubyte *t)
{
    int x, y;
    for (y = 0; y < TEX; y++)
        for (x = 0; x < TEX; x++) {
            GLubyte *p = t + (y * TEX + x) * 3;
            int odd = ((x >> 4) ^ (y >> 4)) & 1;
            int line = (x & 31) == 0 || (y & 31) == 0;
            p[0] = line ? 20 : (GLubyte)(odd ? 255 - x / 2 : 60 + y / 2);
            p[1] = line ? 20 : (GLubyte)(odd ? 120 + y / 3 : 200 - x / 3);
            p[2] = line ? 20 : (GLubyte)(odd ? 40 + (x + y) / 4 : 230);
        }
}

/* the next level in place: each texel the rounded mean of a 2x2 block */
static void halve(GLubyte *t, int size)
{
    int half = size / 2, x, y, c;
    for (y = 0; y < half; y++)
        for (x = 0; x < half; x++)
            for (c = 0; c < 3; c++) {
                int sum = t[((2 * y) * size + 2 * x) * 3 + c] + t[((2 * y) * size + 2 * x + 1) * 3 + c] +
                          t[((2 * y + 1) * size + 2 * x) * 3 + c] + t[((2 * y + 1) * size + 2 * x + 1) * 3 + c];
                t[(y * half + x) * 3 + c] = (GLubyte)((sum + 2) / 4);
            }
}

static void setup(void)
{
    int size, level = 0;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0, 0, 0, 1);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_base(level_texels);
    for (size = TEX; size >= 1; size /= 2) {
        glTexImage2D(GL_TEXTURE_2D, level++, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level_texels);
        if (size > 1)
            halve(level_texels, size);
    }
    if (getenv("TEXFILL_NEAREST")) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    } else {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-ASPECT, ASPECT, -1.0, 1.0, 1.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    printf("# layers %d\n", RECEDING + FACING);
    printf("# levels %d\n", level);
    printf("# fragments %ld\n", (long)(RECEDING + FACING) * 1920 * 1080);
}

/* a plane z = -d - SLOPE * y, large enough to cover the screen: every view
 * ray meets it at a distance proportional to d, so a plane of smaller d is
 * in front of one of larger d at every pixel */
static void receding_plane(float d)
{
    float x0 = -12 * d, x1 = 12 * d, y0 = -d, y1 = 7 * d;
    float s = 1.0f / 4;   /* texture repeats per unit of x and y */
    glTexCoord2f(x0 * s, y0 * s);
    glVertex3f(x0, y0, -d - SLOPE * y0);
    glTexCoord2f(x1 * s, y0 * s);
    glVertex3f(x1, y0, -d - SLOPE * y0);
    glTexCoord2f(x1 * s, y1 * s);
    glVertex3f(x1, y1, -d - SLOPE * y1);
    glTexCoord2f(x0 * s, y1 * s);
    glVertex3f(x0, y1, -d - SLOPE * y1);
}

/* a screen-filling quad at depth z, the texture repeated `repeats` times
 * across the width */
static void facing_quad(float z, float repeats)
{
    float w = (float)ASPECT * z * 1.02f, h = z * 1.02f;
    float rs = repeats, rt = repeats / (float)ASPECT;
    glTexCoord2f(0, 0);
    glVertex3f(-w, -h, -z);
    glTexCoord2f(rs, 0);
    glVertex3f(w, -h, -z);
    glTexCoord2f(rs, rt);
    glVertex3f(w, h, -z);
    glTexCoord2f(0, rt);
    glVertex3f(-w, h, -z);
}

static void draw(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    /* the nearest plane's nearest point on screen is at z = -d / (1 + SLOPE) */
    for (i = 0; i < RECEDING; i++) {
        float t = (float)i / (RECEDING - 1);
        glColor3f(1.0f, 1.0f - 0.4f * t, 0.6f + 0.4f * t);
        receding_plane(16.0f - 12.0f * t);
    }
    /* from z = 2.1 (in front of the planes, which start at 4 / 1.84) to 1.1;
     * 2.5 to 40 repeats across 1920 pixels: from magnified (LOD < 0) to a
     * level of detail of about 2.4 */
    for (i = 0; i < FACING && !bench_option; i++) {
        float t = (float)i / (FACING - 1);
        glColor3f(0.6f + 0.4f * t, 1.0f, 1.0f - 0.3f * t);
        facing_quad(2.1f - 1.0f * t, 2.5f + 37.5f * t);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const struct scene s = {"textured_fill", 1920, 1080, 6, setup, draw, "-p"};
    return bench_run(&s, argc, argv);
}
