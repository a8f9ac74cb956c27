/* Which pixel centres on an edge belong to a polygon: squares, triangles and
 * quads whose edges run exactly through pixel centres, in both windings.
 * Each shape has its own colour, so the image shows who owns every centre. */
#include "../common.h"

static void square(float x, float y, float s, int clockwise)
{
    glBegin(GL_TRIANGLES);
    if (!clockwise) {
        glVertex2f(x, y); glVertex2f(x + s, y); glVertex2f(x + s, y + s);
        glVertex2f(x, y); glVertex2f(x + s, y + s); glVertex2f(x, y + s);
    } else {
        glVertex2f(x, y); glVertex2f(x + s, y + s); glVertex2f(x + s, y);
        glVertex2f(x, y); glVertex2f(x, y + s); glVertex2f(x + s, y + s);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    begin_test(argc, argv, 96, 96);
    pixel_projection(96, 96);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A checkerboard of 8x8 squares on pixel centres: every inner edge is shared. */
    for (i = 0; i < 16; i++) {
        int cx = i % 4, cy = i / 4;
        glColor3f((cx + cy) % 2 ? 1.0f : 0.3f, cx / 3.0f, cy / 3.0f);
        square(4.5f + 8 * cx, 4.5f + 8 * cy, 8, i % 3 == 0);
    }
    /* Right triangles whose hypotenuse runs through pixel centres, in four
     * orientations, each next to its complement. */
    for (i = 0; i < 4; i++) {
        float x = 44.5f + 12 * i, y = 4.5f;
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0.5f, 0);
        glVertex2f(x, y); glVertex2f(x + 10, y); glVertex2f(i % 2 ? x + 10 : x, y + 10);
        glColor3f(0, 0.5f, 1);
        glVertex2f(i % 2 ? x : x + 10, y); glVertex2f(x + 10, y + 10); glVertex2f(x, y + 10);
        glEnd();
    }
    /* Quads and polygons with half-pixel corners, one next to the other. */
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0);
    glVertex2f(44.5f, 20.5f); glVertex2f(60.5f, 20.5f); glVertex2f(60.5f, 36.5f); glVertex2f(44.5f, 36.5f);
    glColor3f(0, 1, 1);
    glVertex2f(60.5f, 20.5f); glVertex2f(60.5f, 36.5f); glVertex2f(76.5f, 36.5f); glVertex2f(76.5f, 20.5f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 1);
    glVertex2f(44.5f, 36.5f); glVertex2f(76.5f, 36.5f); glVertex2f(60.5f, 44.5f);
    glEnd();
    /* Diagonal edges of slope 1/2 and 2 through pixel centres. */
    glBegin(GL_TRIANGLES);
    glColor3f(0.6f, 1, 0.6f);
    glVertex2f(44.5f, 50.5f); glVertex2f(84.5f, 50.5f); glVertex2f(84.5f, 70.5f);
    glColor3f(0.6f, 0.6f, 1);
    glVertex2f(44.5f, 50.5f); glVertex2f(84.5f, 70.5f); glVertex2f(44.5f, 70.5f);
    glColor3f(1, 0.6f, 0.6f);
    glVertex2f(10.5f, 50.5f); glVertex2f(30.5f, 90.5f); glVertex2f(10.5f, 90.5f);
    glColor3f(1, 1, 0.6f);
    glVertex2f(10.5f, 50.5f); glVertex2f(30.5f, 50.5f); glVertex2f(30.5f, 90.5f);
    glEnd();
    return end_test();
}
