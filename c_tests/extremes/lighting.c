/* The lighting equation at its edges. One directional or positional light,
 * a quad facing the viewer filling an 8x8 viewport; the centre pixel's
 * colour is printed as "light CASE R G B". The material and light colours
 * are chosen so each term shows in its own channel: emission in blue 0.1,
 * global ambient 0, diffuse in red, specular in green. */
#include "extremes.h"

static void reset(void)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat emission[4] = {0, 0, 0.1f, 1};
    static const GLfloat red[4] = {0.5f, 0, 0, 1};
    static const GLfloat green[4] = {0, 0.8f, 0, 1};
    static const GLfloat dir[4] = {0, 0, 1, 0};
    static const GLfloat axis[3] = {0, 0, -1};
    int i;
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, axis);
    for (i = 0; i < 3; i++)
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION + i, i == 0 ? 1 : 0);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, green);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
}

/* The quad at z = 0 with normal n (not normalised by this program). */
static void quad(float nx, float ny, float nz)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glNormal3f(nx, ny, nz);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 0);
    glVertex3f(1, -1, 0);
    glVertex3f(1, 1, 0);
    glVertex3f(-1, 1, 0);
    glEnd();
}

static void show(const char *name)
{
    const GLubyte *p = ex_pixel(4, 4);
    printf("light %s %d %d %d\n", name, p[0], p[1], p[2]);
}

int main(void)
{
    GLfloat pos[4];
    ex_begin(8, 8);
    glClearColor(0, 0, 0, 1);

    reset(); quad(0, 0, 1); show("unit");
    reset(); quad(0, 0, 0); show("zero");
    reset(); glEnable(GL_NORMALIZE); quad(0, 0, 0); show("zero_normalize");
    reset(); glEnable(GL_RESCALE_NORMAL); quad(0, 0, 0); show("zero_rescale");
    reset(); quad(0, 0, 0.5f); show("half");
    reset(); quad(0, 0, 2); show("double");
    reset(); glEnable(GL_NORMALIZE); quad(0, 0, 0.5f); show("half_normalize");
    reset(); glEnable(GL_NORMALIZE); quad(0, 0, 2); show("double_normalize");
    reset(); glEnable(GL_RESCALE_NORMAL); quad(0, 0, 0.5f); show("half_rescale");
    /* A uniform scale of the modelview by 2 (the quad is scaled back by the
     * projection): unit normals shrink to 1/2 unless rescaled. */
    reset(); glMatrixMode(GL_PROJECTION); glScalef(0.5f, 0.5f, 0.5f); glMatrixMode(GL_MODELVIEW);
    glScalef(2, 2, 2); quad(0, 0, 1); show("scaled");
    reset(); glMatrixMode(GL_PROJECTION); glScalef(0.5f, 0.5f, 0.5f); glMatrixMode(GL_MODELVIEW);
    glScalef(2, 2, 2); glEnable(GL_NORMALIZE); quad(0, 0, 1); show("scaled_normalize");
    reset(); glMatrixMode(GL_PROJECTION); glScalef(0.5f, 0.5f, 0.5f); glMatrixMode(GL_MODELVIEW);
    glScalef(2, 2, 2); glEnable(GL_RESCALE_NORMAL); quad(0, 0, 1); show("scaled_rescale");
    /* Light at 60 degrees from the normal: n.l = 0.5, n.h = cos 30. */
    pos[0] = 0; pos[1] = (GLfloat)sin(M_PI / 3); pos[2] = (GLfloat)cos(M_PI / 3); pos[3] = 0;
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glMaterialf(GL_FRONT, GL_SHININESS, 0); quad(0, 0, 1);
    show("shininess0");
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glMaterialf(GL_FRONT, GL_SHININESS, 128); quad(0, 0, 1);
    show("shininess128");
    /* Light from behind: no diffuse, no specular even at shininess 0. */
    pos[0] = 0; pos[1] = 0; pos[2] = -1; pos[3] = 0;
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glMaterialf(GL_FRONT, GL_SHININESS, 0); quad(0, 0, 1);
    show("shininess0_behind");
    /* A positional spotlight 1 above the centre, pointing down its axis. */
    pos[0] = 0; pos[1] = 0; pos[2] = 1; pos[3] = 1;
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0); quad(0, 0, 1);
    show("spot0_axis");
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90); quad(0, 0, 1);
    show("spot90");
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180); quad(0, 0, 1);
    show("spot180");
    {
        static const GLfloat up[3] = {0, 0, 1};
        reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, up); quad(0, 0, 1); show("spot90_away");
    }
    /* Attenuation 1/(kc + kl d + kq d^2) with every k zero, or tiny. */
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0); quad(0, 0, 1);
    show("attenuation_zero");
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e-30f);
    quad(0, 0, 1); show("attenuation_tiny");
    reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e30f);
    quad(0, 0, 1); show("attenuation_huge");
    {
        static const GLfloat pos_behind[4] = {0, 0, -1, 1};
        reset(); glLightfv(GL_LIGHT0, GL_POSITION, pos_behind); glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);
        quad(0, 0, 1); show("attenuation_zero_behind");
    }
    return ex_end();
}
