/* lit_sphere.c -- the lecture's lit sphere, for measuring against the
 * analytic picture.
 *
 * The tetrahedron subdivided DEPTH times (-d DEPTH, default 4: 4 * 4^DEPTH
 * triangles), the vertex as its own normal, smooth shaded, lit by a white-ish
 * directional light and a bluish positional light with attenuation, both
 * with specular, local viewer on, a material with shininess 40, in
 * perspective (45 degrees), 512x512. The sphere does not move: every frame
 * draws the same picture, in immediate mode, one glBegin(GL_TRIANGLES) per
 * tetrahedron face. The tessellation is tilted so that no edge lies along an
 * axis.
 *
 * The set-up prints every number the picture depends on as
 * "# param NAME VALUES..." lines (eye space: the lights are placed with an
 * identity modelview), so that softgl-bench can compute the exact picture of
 * the true sphere from the program's own numbers. Background: clear colour
 * (0, 0, 0, 0); every lit fragment has alpha 1 (the diffuse alpha), so alpha
 * tells which pixels the sphere covers.
 *
 * usage: lit_sphere [-d DEPTH] [-f FRAMES] [-o OUT.pam]
 */
#include "sphere.h"

#define SIZE 512
#define MAX_DEPTH 9

static int depth = 4;
static GLfloat *verts; /* 4 faces x 4^depth triangles x 3 vertices x xyz */
static size_t count, per_face;

static void param(const char *name, const GLfloat *v, int n)
{
    int i;
    printf("# param %s", name);
    for (i = 0; i < n; i++)
        printf(" %.9g", (double)v[i]);
    printf("\n");
}

/* the numbers of the picture */
static const double sphere_z = -3.2, near_plane = 1.0, far_plane = 10.0;
static GLfloat global_ambient[] = {0.1f, 0.1f, 0.12f, 1.0f};
static GLfloat mat_ambient[] = {0.3f, 0.25f, 0.2f, 1.0f};
static GLfloat mat_diffuse[] = {0.75f, 0.6f, 0.45f, 1.0f};
static GLfloat mat_specular[] = {0.7f, 0.7f, 0.7f, 1.0f};
static GLfloat mat_emission[] = {0.0f, 0.0f, 0.0f, 1.0f};
static GLfloat mat_shininess[] = {40.0f};
static GLfloat sun_position[] = {-1.0f, 1.0f, 1.5f, 0.0f};
static GLfloat sun_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
static GLfloat sun_diffuse[] = {0.55f, 0.5f, 0.45f, 1.0f};
static GLfloat sun_specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
static GLfloat sun_attenuation[] = {1.0f, 0.0f, 0.0f};
static GLfloat lamp_position[] = {2.5f, 2.0f, 1.0f, 1.0f};
static GLfloat lamp_ambient[] = {0.05f, 0.05f, 0.05f, 1.0f};
static GLfloat lamp_diffuse[] = {0.45f, 0.5f, 0.7f, 1.0f};
static GLfloat lamp_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
static GLfloat lamp_attenuation[] = {1.0f, 0.05f, 0.01f};

static void light(GLenum id, const char *name, const GLfloat *position, const GLfloat *ambient,
                  const GLfloat *diffuse, const GLfloat *specular, const GLfloat *attenuation)
{
    char key[64];
    glLightfv(id, GL_POSITION, position);
    glLightfv(id, GL_AMBIENT, ambient);
    glLightfv(id, GL_DIFFUSE, diffuse);
    glLightfv(id, GL_SPECULAR, specular);
    glLightf(id, GL_CONSTANT_ATTENUATION, attenuation[0]);
    glLightf(id, GL_LINEAR_ATTENUATION, attenuation[1]);
    glLightf(id, GL_QUADRATIC_ATTENUATION, attenuation[2]);
    glEnable(id);
    sprintf(key, "%s_position", name);
    param(key, position, 4);
    sprintf(key, "%s_ambient", name);
    param(key, ambient, 4);
    sprintf(key, "%s_diffuse", name);
    param(key, diffuse, 4);
    sprintf(key, "%s_specular", name);
    param(key, specular, 4);
    sprintf(key, "%s_attenuation", name);
    param(key, attenuation, 3);
}

static void setup(void)
{
    double top = near_plane * tan(M_PI / 8.0);

    per_face = (size_t)1 << (2 * depth);
    verts = malloc(sizeof(GLfloat) * 9 * 4 * per_face);
    if (!verts) {
        fprintf(stderr, "lit_sphere: out of memory\n");
        exit(1);
    }
    count = bench_sphere(verts, depth);
    printf("# depth %d\n# triangles %lu\n", depth, (unsigned long)(count / 3));

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, near_plane, far_plane);
    printf("# param frustum %.17g %.17g %.17g %.17g %.17g %.17g\n", -top, top, -top, top, near_plane, far_plane);
    printf("# param viewport 0 0 %d %d\n", SIZE, SIZE);
    printf("# param sphere 0 0 %.17g 1\n", sphere_z);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    param("global_ambient", global_ambient, 4);
    printf("# param local_viewer 1\n");
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_EMISSION, mat_emission);
    glMaterialf(GL_FRONT, GL_SHININESS, mat_shininess[0]);
    param("material_ambient", mat_ambient, 4);
    param("material_diffuse", mat_diffuse, 4);
    param("material_specular", mat_specular, 4);
    param("material_emission", mat_emission, 4);
    param("material_shininess", mat_shininess, 1);
    /* placed with the identity modelview: the positions are eye coordinates */
    light(GL_LIGHT0, "light0", sun_position, sun_ambient, sun_diffuse, sun_specular, sun_attenuation);
    light(GL_LIGHT1, "light1", lamp_position, lamp_ambient, lamp_diffuse, lamp_specular, lamp_attenuation);

    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
}

static void draw(int frame)
{
    size_t face, i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslated(0.0, 0.0, sphere_z);
    /* a rotation moves the facets, not the true sphere */
    glRotatef(27.0f, 0.3f, 1.0f, 0.2f);
    for (face = 0; face < 4; face++) {
        const GLfloat *v = verts + face * per_face * 9;
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 3 * per_face; i++) {
            glNormal3fv(v + 3 * i);
            glVertex3fv(v + 3 * i);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const struct scene s = {"lit_sphere", SIZE, SIZE, 10, setup, draw, NULL};
    char *rest[64];
    int i, n = 0;

    /* -d DEPTH is this scene's; the rest goes to bench_run */
    for (i = 0; i < argc && n < 63; i++) {
        if (i > 0 && !strcmp(argv[i], "-d") && i + 1 < argc) {
            char *end;
            long d = strtol(argv[++i], &end, 10);
            if (*end || d < 0 || d > MAX_DEPTH) {
                fprintf(stderr, "%s: -d needs a depth from 0 to %d\n", argv[0], MAX_DEPTH);
                return 2;
            }
            depth = (int)d;
        } else
            rest[n++] = argv[i];
    }
    rest[n] = NULL;
    return bench_run(&s, n, rest);
}
