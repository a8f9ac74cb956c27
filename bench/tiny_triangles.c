/* tiny_triangles.c -- benchmark (e): one million tiny Gouraud triangles.
 *
 * A grid of 1000 x 500 cells over the whole window, each cell two
 * triangles with their own vertex colours: 1,000,000 triangles of about one
 * pixel each, no depth test, no lighting. One glBegin(GL_TRIANGLES) per row
 * of cells. 1024x1024.
 */
#include "bench.h"

#define COLS 1000
#define ROWS 500

static void setup(void)
{
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0, 0, 0, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, COLS, 0.0, ROWS, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    printf("# triangles %d\n", 2 * COLS * ROWS);
}

static void vertex(int x, int y, int frame)
{
    glColor3ub((GLubyte)(x * 7 + frame), (GLubyte)(y * 5), (GLubyte)((x + y) * 3));
    glVertex2i(x, y);
}

static void draw(int frame)
{
    int x, y;
    glClear(GL_COLOR_BUFFER_BIT);
    for (y = 0; y < ROWS; y++) {
        glBegin(GL_TRIANGLES);
        for (x = 0; x < COLS; x++) {
            vertex(x, y, frame);
            vertex(x + 1, y, frame);
            vertex(x + 1, y + 1, frame);
            vertex(x, y, frame);
            vertex(x + 1, y + 1, frame);
            vertex(x, y + 1, frame);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const struct scene s = {"tiny_triangles", 1024, 1024, 10, setup, draw, NULL};
    return bench_run(&s, argc, argv);
}
