/* Colour material as glGetMaterial sees it (OpenGL 1.5 §2.14.3): while
 * GL_COLOR_MATERIAL is on, glColor sets the tracked properties of the
 * tracked faces; they keep the last colour after glDisable; glColorMaterial
 * and glEnable apply the current colour at once; glMaterial leaves tracked
 * properties alone; a glColor between glBegin and glEnd, in a display list
 * or from an array element tracks too, and glDrawArrays leaves the
 * materials as they were before the draw (as in Mesa: the values of the
 * enabled arrays are indeterminate after it, §2.8). */
#include "../common.h"

static void show_material(const char *what, GLenum face, GLenum pname)
{
    GLfloat m[4] = {-9.0f, -9.0f, -9.0f, -9.0f};
    glGetMaterialfv(face, pname, m);
    printf("%s.%s.%s", what, face == GL_FRONT ? "front" : "back",
           pname == GL_AMBIENT    ? "ambient"
           : pname == GL_DIFFUSE  ? "diffuse"
           : pname == GL_SPECULAR ? "specular"
                                  : "emission");
    print_float(m[0]);
    print_float(m[1]);
    print_float(m[2]);
    print_float(m[3]);
    printf("\n");
}

static void show_all(const char *what)
{
    static const GLenum props[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
    int i;
    for (i = 0; i < 4; i++) {
        show_material(what, GL_FRONT, props[i]);
        show_material(what, GL_BACK, props[i]);
    }
}

int main(void)
{
    static const GLfloat colors[] = {0.9f, 0.8f, 0.7f, 1.0f, 0.6f, 0.5f, 0.4f, 0.3f};
    static const GLfloat points[] = {0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.0f};
    static const GLfloat green[] = {0.0f, 1.0f, 0.0f, 1.0f};
    GLuint list;

    begin_state_test();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    /* Off: glColor leaves the materials. */
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    show_all("off");

    /* glEnable applies the current colour (ambient and diffuse, both faces). */
    glEnable(GL_COLOR_MATERIAL);
    show_all("enabled");
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    show_all("color");

    /* A tracked property ignores glMaterial; the others take it. */
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, green);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, green);
    show_all("material");

    /* Disabled: the last colour stays, a new one does not track. */
    glDisable(GL_COLOR_MATERIAL);
    show_all("disabled");
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    show_all("disabled_color");
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, green);
    show_all("disabled_material");

    /* Another property and face: glColorMaterial applies the colour at once
     * while enabled. */
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_BACK, GL_EMISSION);
    show_all("back_emission");
    glColor4f(0.0f, 0.0f, 1.0f, 0.5f);
    show_all("back_emission_color");
    glColorMaterial(GL_FRONT, GL_SPECULAR);
    show_all("front_specular");

    /* Between glBegin and glEnd. */
    glBegin(GL_POINTS);
    glColor4f(0.125f, 0.25f, 0.375f, 0.5f);
    glVertex2f(0.0f, 0.0f);
    glColor4f(0.5f, 0.375f, 0.25f, 0.125f);
    glVertex2f(0.1f, 0.1f);
    glEnd();
    show_all("begin_end");

    /* From a display list, executed. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor4f(0.75f, 0.5f, 0.25f, 1.0f);
    glEndList();
    show_all("list_compiled");
    glCallList(list);
    show_all("list_called");

    /* An array element sets the colour as glColor does; glDrawArrays
     * leaves the materials as they were. */
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors);
    glVertexPointer(3, GL_FLOAT, 0, points);
    glDrawArrays(GL_POINTS, 0, 2);
    show_all("draw_arrays");
    glBegin(GL_POINTS);
    glArrayElement(1);
    glEnd();
    show_all("array_element");
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    show_all("end");

    return end_state_test();
}
