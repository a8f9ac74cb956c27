/* gears.c -- benchmark (d): three lit spur gears.
 *
 * Each gear is built from quad strips: the front and back annulus between
 * the hole and the tooth roots, the trapezoid faces of the teeth, the
 * outline of the teeth (flat shaded, one outward normal per facet) and the
 * hole's cylinder (smooth). One directional light, a different material per
 * gear, perspective view from above, turning 2 degrees a frame.
 * 1024x1024.
 *
 * Immediate mode by default. With -l the gears are compiled once into
 * display lists when glGenLists returns a list (softgl returns 0 while it
 * has no display lists; then the program says so and stays immediate).
 */
#include "bench.h"

struct gear {
    float hole, radius, width, depth; /* hole radius, pitch radius, thickness, tooth depth */
    int teeth;
    float x, y, phase, speed;         /* position, start angle, degrees per frame */
    GLfloat colour[4];
};

static struct gear gears[3] = {
    {1.0f, 4.0f, 1.2f, 0.8f, 24, -3.0f, -2.0f, 0.0f, 2.0f, {0.8f, 0.15f, 0.1f, 1.0f}},
    {0.6f, 2.0f, 2.0f, 0.8f, 12, 3.1f, -2.0f, 8.0f, -4.0f, {0.1f, 0.75f, 0.25f, 1.0f}},
    {1.2f, 2.0f, 0.6f, 0.8f, 12, -3.1f, 4.2f, 3.0f, -4.0f, {0.2f, 0.3f, 0.9f, 1.0f}},
};

static GLuint lists; /* first display list, 0 = immediate mode */

static void at(float r, float a, float z)
{
    glVertex3f(r * (float)cos(a), r * (float)sin(a), z);
}

/* one face (z = front ? +w/2 : -w/2): annulus and tooth faces */
static void face(const struct gear *g, int front)
{
    float root = g->radius - g->depth / 2, tip = g->radius + g->depth / 2;
    float z = front ? g->width / 2 : -g->width / 2;
    float q = (float)(2.0 * M_PI / g->teeth / 4.0); /* a quarter of a tooth's angle */
    int k, n = 4 * g->teeth;

    glNormal3f(0.0f, 0.0f, front ? 1.0f : -1.0f);
    glBegin(GL_QUAD_STRIP);
    for (k = 0; k <= n; k++) {
        float a = k * q;
        /* counter-clockwise seen from the side the face looks to */
        if (front) {
            at(g->hole, a, z);
            at(root, a, z);
        } else {
            at(root, a, z);
            at(g->hole, a, z);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (k = 0; k < g->teeth; k++) {
        float a = 4 * k * q;
        if (front) {
            at(root, a, z);
            at(tip, a + q, z);
            at(tip, a + 2 * q, z);
            at(root, a + 3 * q, z);
        } else {
            at(root, a + 3 * q, z);
            at(tip, a + 2 * q, z);
            at(tip, a + q, z);
            at(root, a, z);
        }
    }
    glEnd();
}

/* the teeth's outline: one quad strip around the gear, flat shaded, the
 * normal given with the second pair of each quad (the provoking vertex) */
static void outline(const struct gear *g)
{
    float root = g->radius - g->depth / 2, tip = g->radius + g->depth / 2;
    float q = (float)(2.0 * M_PI / g->teeth / 4.0);
    float hw = g->width / 2, px = root, py = 0.0f;
    int k;

    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    glNormal3f(1.0f, 0.0f, 0.0f);
    glVertex3f(px, py, hw);
    glVertex3f(px, py, -hw);
    for (k = 1; k <= 4 * g->teeth; k++) {
        /* outline points: root, tip, tip, root per tooth */
        int quarter = k % 4;
        float r = (quarter == 1 || quarter == 2) ? tip : root;
        float a = k * q;
        float x = r * (float)cos(a), y = r * (float)sin(a);
        float nx = y - py, ny = px - x, len = (float)sqrt(nx * nx + ny * ny);
        if (len > 0.0f)
            glNormal3f(nx / len, ny / len, 0.0f);
        glVertex3f(x, y, hw);
        glVertex3f(x, y, -hw);
        px = x;
        py = y;
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
}

/* the hole: a smooth cylinder, normals pointing to the axis */
static void hole(const struct gear *g)
{
    float q = (float)(2.0 * M_PI / g->teeth / 4.0), hw = g->width / 2;
    int k;
    glBegin(GL_QUAD_STRIP);
    for (k = 0; k <= 4 * g->teeth; k++) {
        float a = k * q;
        glNormal3f(-(float)cos(a), -(float)sin(a), 0.0f);
        at(g->hole, a, -hw);
        at(g->hole, a, hw);
    }
    glEnd();
}

static void gear(const struct gear *g)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, g->colour);
    face(g, 1);
    face(g, 0);
    outline(g);
    hole(g);
}

static void setup(void)
{
    GLfloat light_pos[] = {4.0f, 6.0f, 10.0f, 0.0f};
    int i;

    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0, 0, 0, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);

    if (bench_option) {
        lists = glGenLists(3);
        if (lists) {
            for (i = 0; i < 3; i++) {
                glNewList(lists + i, GL_COMPILE);
                gear(&gears[i]);
                glEndList();
            }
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
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -38.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    for (i = 0; i < 3; i++) {
        const struct gear *g = &gears[i];
        glPushMatrix();
        glTranslatef(g->x, g->y, 0.0f);
        glRotatef(g->phase + g->speed * frame, 0.0f, 0.0f, 1.0f);
        if (lists)
            glCallList(lists + i);
        else
            gear(g);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    static const struct scene s = {"gears", 1024, 1024, 60, setup, draw, "-l"};
    return bench_run(&s, argc, argv);
}
