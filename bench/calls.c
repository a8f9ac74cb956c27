/*
 * calls.c - what a GL call costs: one million vertices a frame, each a
 * glColor3f and a glVertex3f (two million calls), drawn as points that all
 * lie outside the view volume, so that nothing is rasterized and the frame
 * time is the calls, the transform and the clip test. With -l the same
 * calls are compiled into a display list once and the frame is one
 * glCallList: the difference is what crossing the C boundary costs, the
 * part of immediate mode a display list saves.
 */
#include "bench.h"

#define VERTICES 1000000

static GLuint list;

static void vertices(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < VERTICES; i++) {
        float t = (float)(i % 1000) * 0.001f;
        glColor3f(t, 1.0f - t, 0.5f);
        glVertex3f(2.0f + t, t, 0.0f); /* x > 1: outside the unit volume */
    }
    glEnd();
}

static void setup(void)
{
    printf("# calls_per_frame %d\n", 2 * VERTICES);
    if (bench_option) {
        list = glGenLists(1);
        if (list) {
            glNewList(list, GL_COMPILE);
            vertices();
            glEndList();
            printf("# mode lists\n");
        } else {
            printf("# mode immediate (glGenLists returned 0)\n");
        }
    } else {
        printf("# mode immediate\n");
    }
}

static void draw(int frame)
{
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT);
    if (list)
        glCallList(list);
    else
        vertices();
}

int main(int argc, char **argv)
{
    static const struct scene s = {"calls", 64, 64, 20, setup, draw, "-l"};
    return bench_run(&s, argc, argv);
}
