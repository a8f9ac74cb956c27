/* fill_rate.c -- benchmark (c): fill rate.
 *
 * 32 full-screen quads, each smooth shaded with its own four corner colours,
 * depth tested (GL_LESS), drawn from far to near so that every fragment of
 * every quad passes and is written: 32 x 1920 x 1080 = 66 million fragments
 * a frame. 1920x1080.
 */
#include "bench.h"

#define QUADS 32

static void setup(void)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0, 0, 0, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* z grows towards the viewer: depth = (1 - z) / 2 */
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    printf("# quads %d\n", QUADS);
    printf("# fragments %ld\n", (long)QUADS * 1920 * 1080);
}

static void draw(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < QUADS; i++) {
        float z = -0.9f + 1.8f * i / (QUADS - 1);
        float t = (float)i / (QUADS - 1);
        glColor3f(t, 0.2f, 1.0f - t);
        glVertex3f(0.0f, 0.0f, z);
        glColor3f(1.0f, t, 0.3f);
        glVertex3f(1.0f, 0.0f, z);
        glColor3f(0.1f, 1.0f - t, t);
        glVertex3f(1.0f, 1.0f, z);
        glColor3f(1.0f - t, 1.0f, 0.5f);
        glVertex3f(0.0f, 1.0f, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const struct scene s = {"fill_rate", 1920, 1080, 10, setup, draw, NULL};
    return bench_run(&s, argc, argv);
}
