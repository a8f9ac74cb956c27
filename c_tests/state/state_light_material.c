/* glGetLight and glGetMaterial: defaults of lights 0 and 1 (light 0 alone
 * is white), values after glLight and glMaterial in every form, positions and
 * spot directions as transformed by the modelview matrix at glLight time,
 * integer conversions (colours map to the integer range; scalars use values
 * where rounding and Mesa's truncation agree),
 * and front/back materials. */
#include "../common.h"

/* The light or face being printed, as the first part of each name. */
static const char *prefix;

static void show_light(const char *pname_name, GLenum light, GLenum pname, int n)
{
    char name[96];
    GLfloat f[4];
    GLint iv[4];
    int i;
    sprintf(name, "%s.%s", prefix, pname_name);
    glGetLightfv(light, pname, f);
    glGetLightiv(light, pname, iv);
    printf("%s.f", name);
    for (i = 0; i < n; i++)
        print_approx(f[i]);
    printf("\n%s.i", name);
    for (i = 0; i < n; i++)
        printf(" %d", iv[i]);
    printf("\n");
}

static void show_material(const char *pname_name, GLenum face, GLenum pname, int n)
{
    char name[96];
    GLfloat f[4];
    GLint iv[4];
    int i;
    sprintf(name, "%s.%s", prefix, pname_name);
    glGetMaterialfv(face, pname, f);
    glGetMaterialiv(face, pname, iv);
    printf("%s.f", name);
    for (i = 0; i < n; i++)
        print_float(f[i]);
    printf("\n%s.i", name);
    for (i = 0; i < n; i++)
        printf(" %d", iv[i]);
    printf("\n");
}

#define LIGHT(l, p, n) show_light(#p, l, p, n)
#define MATERIAL(f, p, n) show_material(#p, f, p, n)

static void all_light(GLenum l, const char *name)
{
    prefix = name;
    LIGHT(l, GL_AMBIENT, 4);
    LIGHT(l, GL_DIFFUSE, 4);
    LIGHT(l, GL_SPECULAR, 4);
    LIGHT(l, GL_POSITION, 4);
    LIGHT(l, GL_SPOT_DIRECTION, 3);
    LIGHT(l, GL_SPOT_EXPONENT, 1);
    LIGHT(l, GL_SPOT_CUTOFF, 1);
    LIGHT(l, GL_CONSTANT_ATTENUATION, 1);
    LIGHT(l, GL_LINEAR_ATTENUATION, 1);
    LIGHT(l, GL_QUADRATIC_ATTENUATION, 1);
}

static void all_material(GLenum f, const char *name)
{
    prefix = name;
    MATERIAL(f, GL_AMBIENT, 4);
    MATERIAL(f, GL_DIFFUSE, 4);
    MATERIAL(f, GL_SPECULAR, 4);
    MATERIAL(f, GL_EMISSION, 4);
    MATERIAL(f, GL_SHININESS, 1);
}

int main(void)
{
    GLfloat c[4] = {0.25f, -0.5f, 1.0f, 0.75f}, p[4] = {1, 2, 3, 1}, d[3] = {0, 0, -2};
    GLint ic[4] = {0x40000000, 0, -0x40000000, 0x7fffffff};
    begin_state_test();
    all_light(GL_LIGHT0, "light0_default");
    all_light(GL_LIGHT1, "light1_default");
    all_material(GL_FRONT, "front_default");
    all_material(GL_BACK, "back_default");

    glLightfv(GL_LIGHT1, GL_AMBIENT, c);
    glLightiv(GL_LIGHT1, GL_DIFFUSE, ic);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.25f);
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 2.25f);
    /* Position and direction go through the modelview matrix now. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(10, 0, 0);
    glRotatef(90, 0, 1, 0);
    glLightfv(GL_LIGHT1, GL_POSITION, p);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
    glLoadIdentity();
    all_light(GL_LIGHT1, "light1_set");
    /* A directional light: w = 0 survives, translation does not apply. */
    {
        GLfloat q[4] = {0, 0, 2, 0};
        glTranslatef(5, 5, 5);
        glScalef(2, 2, 2);
        glLightfv(GL_LIGHT2, GL_POSITION, q);
        glLoadIdentity();
        prefix = "light2_directional";
        LIGHT(GL_LIGHT2, GL_POSITION, 4);
    }

    glMaterialfv(GL_FRONT, GL_AMBIENT, c);
    glMaterialiv(GL_BACK, GL_DIFFUSE, ic);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 64.4f);
    glMateriali(GL_BACK, GL_SHININESS, 3);
    {
        GLfloat e[4] = {0.1f, 0.2f, 0.3f, 0.4f};
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, e);
        glMaterialfv(GL_FRONT, GL_SPECULAR, c);
    }
    all_material(GL_FRONT, "front_set");
    all_material(GL_BACK, "back_set");
    show_error("end");
    return end_state_test();
}
