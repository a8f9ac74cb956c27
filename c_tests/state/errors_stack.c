/* Matrix stack limits: pushing past the maximum depth (32 modelview, 32
 * projection, 10 texture in softgl and Mesa) raises GL_STACK_OVERFLOW and
 * leaves the stack as it was; popping the last matrix raises
 * GL_STACK_UNDERFLOW. */
#include "../common.h"

static void fill(GLenum mode, const char *name)
{
    GLint max = 0, depth = 0, i;
    char what[64];
    GLenum max_pname = mode == GL_MODELVIEW ? GL_MAX_MODELVIEW_STACK_DEPTH
                       : mode == GL_PROJECTION ? GL_MAX_PROJECTION_STACK_DEPTH
                                               : GL_MAX_TEXTURE_STACK_DEPTH;
    GLenum depth_pname = mode == GL_MODELVIEW ? GL_MODELVIEW_STACK_DEPTH
                         : mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                                                 : GL_TEXTURE_STACK_DEPTH;
    glMatrixMode(mode);
    glGetIntegerv(max_pname, &max);
    printf("%s.max %d\n", name, max);
    glPopMatrix();
    sprintf(what, "%s.pop_at_1", name);
    show_error(what);
    for (i = 1; i < max; i++)
        glPushMatrix();
    sprintf(what, "%s.push_to_max", name);
    show_error(what);
    glTranslatef(1, 2, 3);
    glPushMatrix();
    sprintf(what, "%s.push_past_max", name);
    show_error(what);
    glGetIntegerv(depth_pname, &depth);
    printf("%s.depth_after_overflow %d\n", name, depth);
    {
        GLfloat m[16];
        glGetFloatv(mode == GL_MODELVIEW ? GL_MODELVIEW_MATRIX
                    : mode == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_TEXTURE_MATRIX, m);
        printf("%s.top_translation %g %g %g\n", name, m[12], m[13], m[14]);
    }
    for (i = 1; i < max; i++)
        glPopMatrix();
    sprintf(what, "%s.pop_to_1", name);
    show_error(what);
    glPopMatrix();
    sprintf(what, "%s.pop_past_1", name);
    show_error(what);
    glGetIntegerv(depth_pname, &depth);
    printf("%s.depth_after_underflow %d\n", name, depth);
}

int main(void)
{
    begin_state_test();
    fill(GL_MODELVIEW, "modelview");
    fill(GL_PROJECTION, "projection");
    fill(GL_TEXTURE, "texture");
    return end_state_test();
}
