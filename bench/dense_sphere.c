/* dense_sphere.c -- benchmark (b): a dense lit sphere.
 *
 * The tetrahedron subdivided 8 times: 262,144 smooth-shaded triangles, the
 * vertex as its own normal, two lights (a white directional one and a warm
 * positional one with a specular highlight), in perspective, turning 3
 * degrees a frame. The vertices are computed once; every frame sends them
 * in immediate mode, in one glBegin(GL_TRIANGLES) per tetrahedron face.
 * 1920x1080.
 */
#include "sphere.h"

#define DEPTH 8
#define PER_FACE (1 << (2 * DEPTH)) /* triangles per tetrahedron face */

static GLfloat *verts; /* 4 faces x PER_FACE triangles x 3 vertices x xyz */
static size_t count;

static void setup(void)
{
    GLfloat mat_diffuse[] = {0.7f, 0.7f, 0.75f, 1.0f};
    GLfloat mat_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat blueish[] = {0.5f, 0.6f, 0.9f, 1.0f};
    GLfloat warm[] = {1.0f, 0.7f, 0.4f, 1.0f};
    double aspect = 1920.0 / 1080.0, near = 1.0, top = near * tan(M_PI / 8.0);

    verts = malloc(sizeof(GLfloat) * 9 * 4 * (size_t)PER_FACE);
    if (!verts) {
        fprintf(stderr, "dense_sphere: out of memory\n");
        exit(1);
    }
    count = bench_sphere(verts, DEPTH);

    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, blueish);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, near, 10.0);
    glMatrixMode(GL_MODELVIEW);
    printf("# triangles %lu\n", (unsigned long)(count / 3));
}

static void draw(int frame)
{
    GLfloat sun[] = {-1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat lamp[] = {2.0f, -1.0f, 2.0f, 1.0f};
    size_t face, i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(3.0f * frame, 0.2f, 1.0f, 0.0f);
    for (face = 0; face < 4; face++) {
        const GLfloat *v = verts + face * (size_t)PER_FACE * 9;
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 3 * (size_t)PER_FACE; i++) {
            glNormal3fv(v + 3 * i);
            glVertex3fv(v + 3 * i);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const struct scene s = {"dense_sphere", 1920, 1080, 8, setup, draw, NULL};
    return bench_run(&s, argc, argv);
}
