/* Display-list state and errors: names, modes, nesting of calls, what runs
 * at once while compiling, and errors raised when a list runs. */
#include "../common.h"

int main(void)
{
    GLuint a, b;
    GLint i;
    begin_state_test();
    a = glGenLists(2);
    printf("glGenLists(2).nonzero %d\n", a != 0);
    show_error("glGenLists(2)");
    printf("glIsList(reserved) %d\n", glIsList(a));
    glGenLists(-1);
    show_error("glGenLists(-1)");
    printf("glGenLists(0) %u\n", glGenLists(0));
    glNewList(0, GL_COMPILE);
    show_error("glNewList(0)");
    glNewList(a, 0x1234);
    show_error("glNewList(bad mode)");
    glEndList();
    show_error("glEndList(none)");

    glNewList(a, GL_COMPILE);
    SHOW_GET(GL_LIST_INDEX, 1);
    SHOW_GET(GL_LIST_MODE, 1);
    glNewList(a + 1, GL_COMPILE);
    show_error("glNewList(inside)");
    glColor3f(0.25f, 0.5f, 0.75f);        /* compiled, not run */
    glMatrixMode(GL_PROJECTION);          /* compiled */
    glPushMatrix();                       /* compiled */
    glPopMatrix();
    glPopMatrix();                        /* compiled: underflow when run */
    glMatrixMode(GL_MODELVIEW);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);  /* runs at once */
    glEndList();
    show_error("glEndList");
    SHOW_GET(GL_LIST_INDEX, 1);
    SHOW_GET(GL_CURRENT_COLOR, 4);
    SHOW_GET(GL_PACK_ALIGNMENT, 1);
    SHOW_GET(GL_MATRIX_MODE, 1);
    printf("glIsList(a) %d\n", glIsList(a));

    glCallList(a);
    show_error("glCallList(a) (underflow inside)");
    SHOW_GET(GL_CURRENT_COLOR, 4);
    SHOW_GET(GL_MATRIX_MODE, 1);
    glCallList(12345); /* no such list: nothing */
    show_error("glCallList(none)");

    /* A list that calls itself stops at the nesting limit. */
    b = a + 1;
    glNewList(b, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glCallList(b);
    glEndList();
    glLoadIdentity();
    glCallList(b);
    show_error("glCallList(recursive)");
    {
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        printf("recursion.translate_x %g\n", m[12]);
    }
    glLoadIdentity();
    SHOW_GET(GL_MAX_LIST_NESTING, 1);

    glCallLists(-1, GL_UNSIGNED_BYTE, &i);
    show_error("glCallLists(-1)");
    glCallLists(1, 0x1234, &i);
    show_error("glCallLists(bad type)");
    glListBase(7);
    SHOW_GET(GL_LIST_BASE, 1);
    glListBase(0);
    glDeleteLists(a, -1);
    show_error("glDeleteLists(-1)");
    glDeleteLists(a, 2);
    printf("glIsList(deleted) %d\n", glIsList(a));
    glBegin(GL_POINTS);
    glNewList(a, GL_COMPILE);
    glEnd();
    show_error("glNewList(inside begin)");
    return end_state_test();
}
