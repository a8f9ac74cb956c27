/* oldstyle.c -- a lit scene, written the way course handouts of the early
 * 1990s were written.
 *
 * Lecture 19, "Computer Viewing" and "Shading in OpenGL", in the dialect of
 * the old handouts: no prototypes for the program's own functions, K&R
 * function definitions, `double sqrt(), sin(), cos();` instead of <math.h>,
 * implicit int, `register`, globals and `void main`. The compiler's default
 * standard takes all of it up to GCC 13 (with warnings); softgl retries with
 * -std=gnu89 where a newer default rejects it. The GLUT callbacks with an
 * unsigned char parameter keep their prototype, as such code had to.
 *
 * The scene: a floor, a ball made by subdividing an octahedron (its normals
 * are the unit vertex positions) and a box with one normal per face. A white
 * point light above the scene (the small yellow block marks it, drawn with
 * lighting off) and a dim blue directional fill light from the front left.
 * The camera circles the y axis, looking at (0, 1, 0) with gluLookAt; the
 * lens is gluPerspective, chosen in the reshape callback so that the
 * window's aspect ratio is kept.
 *
 *   a / d        orbit the camera left / right by 15 degrees
 *   w / s        raise / lower the camera
 *   f            flat / smooth shading
 *   left click   switch the fill light off / on
 *   (idle)       the box turns 2 degrees a step
 *
 * softgl-demo: --size 640x480
 * softgl-demo orbit: --size 640x480 --events "keys:dddww"
 * softgl-demo flat: --size 640x480 --events "key:f click:left:320,240 idle:20"
 */

#include <GL/glut.h>

double sqrt(), sin(), cos();

#define PI 3.14159265358979
#define RADIUS 7.0          /* of the camera's circle */
#define LEVELS 3            /* octahedron subdivisions: 8 * 4^3 triangles */

static orbit = 60, height = 3;      /* camera: degrees round the circle, y */
static flat, fill = 1;              /* shading mode, fill light on */
float box_angle = 35.0;
int win_w = 640, win_h = 480;

GLfloat lamp_pos[] = {1.5, 3.2, 2.0, 1.0};
GLfloat fill_dir[] = {-1.0, 0.5, 1.0, 0.0};

/* scale v to unit length; returns 0 for the zero vector (implicit int) */
unit(v)
float v[3];
{
    double d = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);

    if (d == 0.0)
        return 0;
    v[0] /= d;
    v[1] /= d;
    v[2] /= d;
    return 1;
}

/* one triangle of the unit ball, normals = positions */
void tri(a, b, c)
float *a, *b, *c;
{
    glBegin(GL_TRIANGLES);
    glNormal3fv(a);
    glVertex3fv(a);
    glNormal3fv(b);
    glVertex3fv(b);
    glNormal3fv(c);
    glVertex3fv(c);
    glEnd();
}

/* split a spherical triangle in four, pushing the new vertices out onto the
 * sphere; returns the number of triangles drawn */
subdivide(a, b, c, depth)
float *a, *b, *c;
int depth;
{
    float ab[3], bc[3], ca[3];
    register int i;

    if (depth == 0) {
        tri(a, b, c);
        return 1;
    }
    for (i = 0; i < 3; i++) {
        ab[i] = a[i] + b[i];
        bc[i] = b[i] + c[i];
        ca[i] = c[i] + a[i];
    }
    unit(ab);
    unit(bc);
    unit(ca);
    return subdivide(a, ab, ca, depth - 1) + subdivide(ab, b, bc, depth - 1)
         + subdivide(ca, bc, c, depth - 1) + subdivide(ab, bc, ca, depth - 1);
}

float oct[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
int oct_faces[8][3] = {{0, 2, 4}, {4, 2, 1}, {1, 2, 5}, {5, 2, 0},
                       {4, 3, 0}, {1, 3, 4}, {5, 3, 1}, {0, 3, 5}};

void ball()
{
    register int f;

    for (f = 0; f < 8; f++)
        subdivide(oct[oct_faces[f][0]], oct[oct_faces[f][1]], oct[oct_faces[f][2]], LEVELS);
}

/* an axis-aligned box of half-sizes (hx, hy, hz), one normal per face;
 * float parameters in a K&R definition arrive as doubles */
void box(hx, hy, hz)
float hx, hy, hz;
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-hx, -hy, hz); glVertex3f(hx, -hy, hz); glVertex3f(hx, hy, hz); glVertex3f(-hx, hy, hz);
    glNormal3f(0, 0, -1);
    glVertex3f(hx, -hy, -hz); glVertex3f(-hx, -hy, -hz); glVertex3f(-hx, hy, -hz); glVertex3f(hx, hy, -hz);
    glNormal3f(1, 0, 0);
    glVertex3f(hx, -hy, hz); glVertex3f(hx, -hy, -hz); glVertex3f(hx, hy, -hz); glVertex3f(hx, hy, hz);
    glNormal3f(-1, 0, 0);
    glVertex3f(-hx, -hy, -hz); glVertex3f(-hx, -hy, hz); glVertex3f(-hx, hy, hz); glVertex3f(-hx, hy, -hz);
    glNormal3f(0, 1, 0);
    glVertex3f(-hx, hy, hz); glVertex3f(hx, hy, hz); glVertex3f(hx, hy, -hz); glVertex3f(-hx, hy, -hz);
    glNormal3f(0, -1, 0);
    glVertex3f(-hx, -hy, -hz); glVertex3f(hx, -hy, -hz); glVertex3f(hx, -hy, hz); glVertex3f(-hx, -hy, hz);
    glEnd();
}

/* the floor: 16 x 16 quads from -4 to 4 in x and z, so that the point light's
 * falloff across it is sampled at many vertices */
void floor_grid()
{
    register int i, j;
    float x0, x1, z;

    glNormal3f(0, 1, 0);
    for (i = 0; i < 16; i++) {
        x0 = -4.0 + i * 0.5;
        x1 = x0 + 0.5;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            z = -4.0 + j * 0.5;
            glVertex3f(x0, 0.0, z);
            glVertex3f(x1, 0.0, z);
        }
        glEnd();
    }
}

void material(r, g, b, spec, shine)
float r, g, b, spec, shine;
{
    GLfloat diffuse[4], specular[4], ambient[4];

    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0;
    ambient[0] = 0.3 * r; ambient[1] = 0.3 * g; ambient[2] = 0.3 * b; ambient[3] = 1.0;
    specular[0] = specular[1] = specular[2] = spec; specular[3] = 1.0;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shine);
}

void display()
{
    double a = orbit * PI / 180.0;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glLoadIdentity();
    gluLookAt(RADIUS * cos(a), (double) height, RADIUS * sin(a), 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);

    /* lights are placed in world coordinates: after the viewing transformation */
    glLightfv(GL_LIGHT0, GL_POSITION, lamp_pos);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
    if (fill)
        glEnable(GL_LIGHT1);
    else
        glDisable(GL_LIGHT1);

    glEnable(GL_LIGHTING);
    material(0.45, 0.5, 0.4, 0.0, 1.0);
    floor_grid();

    glPushMatrix();
    glTranslatef(-1.2, 1.0, -0.3);
    material(0.8, 0.12, 0.1, 0.7, 40.0);
    ball();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.5, 0.6, 0.6);
    glRotatef(box_angle, 0.0, 1.0, 0.0);
    material(0.2, 0.4, 0.9, 0.3, 10.0);
    box(0.6, 0.6, 0.6);
    glPopMatrix();

    /* the lamp itself, unlit */
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 0.9, 0.2);
    glPushMatrix();
    glTranslatef(lamp_pos[0], lamp_pos[1], lamp_pos[2]);
    box(0.1, 0.1, 0.1);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(w, h)
int w, h;
{
    win_w = w;
    win_h = h > 0 ? h : 1;
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double) win_w / win_h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

void keys(unsigned char key, int x, int y)
{
    switch (key) {
    case 'a': orbit -= 15; break;
    case 'd': orbit += 15; break;
    case 'w': if (height < 8) height++; break;
    case 's': if (height > 1) height--; break;
    case 'f': flat = !flat; break;
    case 27: exit(0);
    }
    glutPostRedisplay();
}

void mouse(btn, state, x, y)
int btn, state, x, y;
{
    if (btn == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        fill = !fill;
        glutPostRedisplay();
    }
}

void spin()
{
    box_angle += 2.0;
    if (box_angle > 360.0)
        box_angle -= 360.0;
    glutPostRedisplay();
}

void myinit()
{
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat blue[] = {0.15, 0.2, 0.45, 1.0};
    GLfloat ambient[] = {0.15, 0.15, 0.15, 1.0};

    glClearColor(0.1, 0.12, 0.18, 1.0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.08);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
}

void main(argc, argv)
int argc;
char **argv;
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(win_w, win_h);
    glutCreateWindow("oldstyle");
    myinit();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keys);
    glutMouseFunc(mouse);
    glutIdleFunc(spin);
    glutMainLoop();
}
