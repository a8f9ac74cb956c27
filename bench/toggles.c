/* toggles.c -- one scene with its features switched on and off one at a
 * time, to show what each costs.
 *
 * Nine spheres in a 3x3 grid, each the tetrahedron subdivided 6 times
 * (16,384 triangles; 147,456 in all), in perspective, 1024x1024, drawn in
 * immediate mode with glNormal3fv/glColor3fv/glVertex3fv per vertex. The
 * base state: lighting on with one white directional light, infinite
 * viewer, a white specular material (shininess 30), depth test on, back
 * faces culled, smooth shading, GL_NORMALIZE off. Each switch changes one
 * thing:
 *
 *   -no-lighting     lighting off: the vertex colours are drawn
 *   -no-depth        depth test off (no depth reads or writes)
 *   -lights 8        eight directional lights instead of one (1 to 8)
 *   -no-specular     the material's specular colour black (GL's default)
 *   -flat            glShadeModel(GL_FLAT)
 *   -normalize       glEnable(GL_NORMALIZE)
 *   -positional      the light positional (with attenuation), not directional
 *   -local-viewer    GL_LIGHT_MODEL_LOCAL_VIEWER on
 *
 * and -arrays sends the same vertices with glDrawArrays from vertex arrays
 * (colour, normal, vertex) instead of one call per attribute, so that the
 * cost of the calls does not hide the cost of the state.
 *
 * usage: toggles [switches] [-arrays] [-f FRAMES] [-o OUT.pam]
 */
#include "sphere.h"

#define DEPTH 6
#define PER_FACE (1 << (2 * DEPTH))
#define GRID 3

static int lighting = 1, depth_test = 1, lights = 1, specular = 1, flat = 0, normalize = 0, positional = 0,
           local_viewer = 0, arrays = 0;
static GLfloat *verts;   /* one sphere: 4 faces x PER_FACE triangles x 3 vertices x xyz */
static GLfloat *colours; /* a colour per vertex, from its normal */
static size_t count;

static void setup(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f}, black[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse[] = {0.7f, 0.6f, 0.5f, 1.0f};
    double top = tan(M_PI / 8.0);
    int i;

    verts = malloc(sizeof(GLfloat) * 9 * 4 * (size_t)PER_FACE);
    if (!verts) {
        fprintf(stderr, "toggles: out of memory\n");
        exit(1);
    }
    count = bench_sphere(verts, DEPTH);
    colours = malloc(sizeof(GLfloat) * 3 * count);
    if (!colours) {
        fprintf(stderr, "toggles: out of memory\n");
        exit(1);
    }
    for (i = 0; i < (int)(3 * count); i++)
        colours[i] = 0.5f + 0.5f * verts[i];
    if (arrays) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, verts);
        glNormalPointer(GL_FLOAT, 0, verts);
        glColorPointer(3, GL_FLOAT, 0, colours);
    }
    printf("# triangles %lu\n", (unsigned long)(GRID * GRID * count / 3));
    printf("# state lighting %d depth %d lights %d specular %d flat %d normalize %d positional %d local_viewer %d "
           "arrays %d\n",
           lighting, depth_test, lights, specular, flat, normalize, positional, local_viewer, arrays);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular ? white : black);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer ? GL_TRUE : GL_FALSE);
    for (i = 0; i < lights; i++) {
        /* directions spread around the view axis; dimmer with more lights */
        double a = 2.0 * M_PI * i / lights;
        GLfloat dir[] = {(GLfloat)(0.8 * cos(a) - 0.3), (GLfloat)(0.8 * sin(a) + 0.5), 1.0f, 0.0f};
        GLfloat colour[] = {0.8f / lights, 0.8f / lights, 0.8f / lights, 1.0f};
        GLfloat lamp[] = {-3.0f, 4.0f, 2.0f, 1.0f};
        glLightfv(GL_LIGHT0 + i, GL_POSITION, positional && i == 0 ? lamp : dir);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, colour);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, colour);
        if (positional && i == 0)
            glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
        glEnable(GL_LIGHT0 + i);
    }
    if (lighting)
        glEnable(GL_LIGHTING);
    if (depth_test)
        glEnable(GL_DEPTH_TEST);
    if (normalize)
        glEnable(GL_NORMALIZE);
    glEnable(GL_CULL_FACE);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
}

static void draw(int frame)
{
    int gx, gy;
    size_t i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (gy = 0; gy < GRID; gy++) {
        for (gx = 0; gx < GRID; gx++) {
            glLoadIdentity();
            glTranslatef(1.7f * (gx - 1), 1.7f * (gy - 1), -6.5f);
            glRotatef(20.0f * (gx + GRID * gy), 0.3f, 1.0f, 0.1f);
            if (arrays) {
                glDrawArrays(GL_TRIANGLES, 0, (GLsizei)count);
                continue;
            }
            glBegin(GL_TRIANGLES);
            for (i = 0; i < count; i++) {
                /* a colour from the normal, for the unlit picture */
                glColor3fv(colours + 3 * i);
                glNormal3fv(verts + 3 * i);
                glVertex3fv(verts + 3 * i);
            }
            glEnd();
        }
    }
}

int main(int argc, char **argv)
{
    static const struct scene s = {"toggles", 1024, 1024, 10, setup, draw, NULL};
    char *rest[64];
    int i, n = 0;

    /* the switches are this scene's; the rest goes to bench_run */
    for (i = 0; i < argc && n < 63; i++) {
        const char *a = argv[i];
        if (i == 0)
            rest[n++] = argv[i];
        else if (!strcmp(a, "-no-lighting"))
            lighting = 0;
        else if (!strcmp(a, "-no-depth"))
            depth_test = 0;
        else if (!strcmp(a, "-no-specular"))
            specular = 0;
        else if (!strcmp(a, "-flat"))
            flat = 1;
        else if (!strcmp(a, "-normalize"))
            normalize = 1;
        else if (!strcmp(a, "-positional"))
            positional = 1;
        else if (!strcmp(a, "-local-viewer"))
            local_viewer = 1;
        else if (!strcmp(a, "-arrays"))
            arrays = 1;
        else if (!strcmp(a, "-lights") && i + 1 < argc) {
            lights = atoi(argv[++i]);
            if (lights < 1 || lights > 8) {
                fprintf(stderr, "%s: -lights needs 1 to 8\n", argv[0]);
                return 2;
            }
        } else
            rest[n++] = argv[i];
    }
    rest[n] = NULL;
    return bench_run(&s, n, rest);
}
