/* Texture coordinate generation's state (§2.11.4): the defaults of each
 * coordinate's mode and planes, values set through every glTexGen variant
 * and read through glGetTexGen{ifd}v (an eye plane is stored transformed by
 * the inverse of the modelview current when it is set), the four
 * GL_TEXTURE_GEN_* capabilities, GL_TEXTURE_BIT and GL_ENABLE_BIT, display
 * lists, and the errors: a bad coordinate, name or mode, a sphere map for
 * r or q, the cube-map modes for q. A plane through the scalar calls sets
 * (param, 0, 0, 0), as Mesa has it. */
#include "../common.h"

static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};

static void show_gen(const char *when)
{
    int k;
    printf("-- %s\n", when);
    for (k = 0; k < 4; k++) {
        GLint mode = -1;
        GLfloat o[4] = {-9, -9, -9, -9};
        GLdouble e[4] = {-9, -9, -9, -9};
        GLint oi[4] = {-9, -9, -9, -9};
        glGetTexGeniv(coords[k], GL_TEXTURE_GEN_MODE, &mode);
        glGetTexGenfv(coords[k], GL_OBJECT_PLANE, o);
        glGetTexGendv(coords[k], GL_EYE_PLANE, e);
        glGetTexGeniv(coords[k], GL_OBJECT_PLANE, oi);
        printf("coord %d mode %#x enabled %d object %.4f %.4f %.4f %.4f (int %d %d %d %d)\n", k, mode,
               glIsEnabled(caps[k]), o[0], o[1], o[2], o[3], oi[0], oi[1], oi[2], oi[3]);
        printf("coord %d eye %.4f %.4f %.4f %.4f\n", k, e[0], e[1], e[2], e[3]);
    }
    show_error("reading");
}

int main(void)
{
    static const GLfloat fplane[4] = {1.0f, 2.0f, 3.0f, 4.0f};
    static const GLdouble dplane[4] = {0.5, -1.0, 0.0, 2.0};
    static const GLint iplane[4] = {0, 0, 1, -3};
    static const GLint imode = GL_REFLECTION_MAP;
    static const GLfloat fmode = (GLfloat)GL_NORMAL_MAP;
    begin_state_test();
    show_gen("defaults");

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, (GLfloat)GL_OBJECT_LINEAR);
    glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &imode);
    glTexGend(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, fplane);
    glTexGendv(GL_T, GL_OBJECT_PLANE, dplane);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glRotatef(90, 0, 0, 1);
    glTexGenfv(GL_S, GL_EYE_PLANE, fplane);
    glTexGeniv(GL_Q, GL_EYE_PLANE, iplane);
    glLoadIdentity();
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_R);
    show_gen("set");
    glTexGenfv(GL_T, GL_TEXTURE_GEN_MODE, &fmode);
    show_gen("t as GL_NORMAL_MAP");

    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    show_error("glTexGeni(GL_R, GL_SPHERE_MAP)");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    show_error("glTexGeni(GL_Q, GL_REFLECTION_MAP)");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    show_error("glTexGeni(GL_Q, GL_NORMAL_MAP)");
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
    show_error("glTexGeni(GL_S, GL_LINEAR)");
    glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    show_error("glTexGeni(GL_TEXTURE_2D, ...)");
    glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_EYE_LINEAR);
    show_error("glTexGeni(GL_S, GL_TEXTURE_ENV_MODE)");
    glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0f);
    show_error("glTexGenf(GL_S, GL_OBJECT_PLANE, 1)");
    {
        GLfloat f[4];
        glGetTexGenfv(GL_S, GL_TEXTURE_ENV_MODE, f);
        show_error("glGetTexGenfv(GL_S, GL_TEXTURE_ENV_MODE)");
    }
    show_gen("after the errors (unchanged but the s object plane)");

    glPushAttrib(GL_TEXTURE_BIT);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGendv(GL_S, GL_OBJECT_PLANE, dplane);
    glDisable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_Q);
    glPopAttrib();
    show_gen("GL_TEXTURE_BIT popped");
    glPushAttrib(GL_ENABLE_BIT);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glDisable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glPopAttrib();
    show_gen("GL_ENABLE_BIT popped (the mode stays changed)");

    glNewList(1, GL_COMPILE);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGenfv(GL_R, GL_EYE_PLANE, fplane);
    glEnable(GL_TEXTURE_GEN_Q);
    glEndList();
    show_gen("after compiling a list (nothing changed yet)");
    glTranslatef(0, 0, 5);
    glCallList(1);
    show_gen("after calling it under a translation");
    return end_state_test();
}
