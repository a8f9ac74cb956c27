/* Render-mode state and errors: glRenderMode, glSelectBuffer,
 * glFeedbackBuffer and the name stack, with the queries that report them. */
#include "feedback.h"

static GLuint sel[64];
static GLfloat fb[64];

static void show_mode_state(const char *what)
{
    char name[64];
    sprintf(name, "%s.GL_RENDER_MODE", what);
    show_get(name, GL_RENDER_MODE, 1);
    sprintf(name, "%s.GL_NAME_STACK_DEPTH", what);
    show_get(name, GL_NAME_STACK_DEPTH, 1);
    sprintf(name, "%s.GL_SELECTION_BUFFER_SIZE", what);
    show_get(name, GL_SELECTION_BUFFER_SIZE, 1);
    sprintf(name, "%s.GL_FEEDBACK_BUFFER_SIZE", what);
    show_get(name, GL_FEEDBACK_BUFFER_SIZE, 1);
    sprintf(name, "%s.GL_FEEDBACK_BUFFER_TYPE", what);
    show_get(name, GL_FEEDBACK_BUFFER_TYPE, 1);
}

static void show_pointer(const char *what, GLenum pname, const void *expected)
{
    void *p = (void *)1;
    glGetPointerv(pname, &p);
    printf("%s %s", what, p == expected ? "the buffer" : p == NULL ? "null" : "other");
    printf(" %s\n", error_name(glGetError()));
}

int main(void)
{
    GLint r, i;
    begin_state_test();
    show_get("GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH, 1);
    show_mode_state("default");
    show_pointer("default.GL_SELECTION_BUFFER_POINTER", GL_SELECTION_BUFFER_POINTER, NULL);
    show_pointer("default.GL_FEEDBACK_BUFFER_POINTER", GL_FEEDBACK_BUFFER_POINTER, NULL);

    /* Outside selection the name stack commands do nothing. */
    glPushName(3);
    show_error("render.glPushName");
    glLoadName(3);
    show_error("render.glLoadName");
    glPopName();
    show_error("render.glPopName");
    glInitNames();
    show_error("render.glInitNames");
    glPassThrough(1);
    show_error("render.glPassThrough");
    show_get("render.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);

    /* Entering a mode without a buffer. */
    r = glRenderMode(GL_SELECT);
    printf("select_without_buffer %d %s\n", r, error_name(glGetError()));
    show_get("select_without_buffer.GL_RENDER_MODE", GL_RENDER_MODE, 1);
    r = glRenderMode(GL_RENDER);
    printf("select_without_buffer.back %d %s\n", r, error_name(glGetError()));
    r = glRenderMode(GL_FEEDBACK);
    printf("feedback_without_buffer %d %s\n", r, error_name(glGetError()));
    show_get("feedback_without_buffer.GL_RENDER_MODE", GL_RENDER_MODE, 1);
    r = glRenderMode(GL_RENDER);
    printf("feedback_without_buffer.back %d %s\n", r, error_name(glGetError()));
    r = glRenderMode(GL_POINT);
    printf("glRenderMode(GL_POINT) %d %s\n", r, error_name(glGetError()));
    r = glRenderMode(GL_RENDER);
    printf("glRenderMode(GL_RENDER) %d %s\n", r, error_name(glGetError()));

    /* glSelectBuffer and glFeedbackBuffer arguments. */
    glSelectBuffer(-1, sel);
    show_error("glSelectBuffer(-1)");
    glFeedbackBuffer(-1, GL_3D, fb);
    show_error("glFeedbackBuffer(-1)");
    glFeedbackBuffer(64, GL_RGBA, fb);
    show_error("glFeedbackBuffer(GL_RGBA)");
    glFeedbackBuffer(64, GL_3D, NULL);
    show_error("glFeedbackBuffer(NULL)");
    glFeedbackBuffer(0, GL_3D, NULL);
    show_error("glFeedbackBuffer(0, NULL)");
    show_mode_state("after_bad_buffers");
    glSelectBuffer(64, sel);
    show_error("glSelectBuffer(64)");
    glFeedbackBuffer(64, GL_3D_COLOR, fb);
    show_error("glFeedbackBuffer(64)");
    show_mode_state("buffers");
    show_pointer("buffers.GL_SELECTION_BUFFER_POINTER", GL_SELECTION_BUFFER_POINTER, sel);
    show_pointer("buffers.GL_FEEDBACK_BUFFER_POINTER", GL_FEEDBACK_BUFFER_POINTER, fb);

    /* The name stack in selection mode. */
    r = glRenderMode(GL_SELECT);
    printf("enter_select %d %s\n", r, error_name(glGetError()));
    show_mode_state("select");
    glSelectBuffer(32, sel);
    show_error("select.glSelectBuffer");
    glFeedbackBuffer(32, GL_2D, fb);
    show_error("select.glFeedbackBuffer");
    glLoadName(5);
    show_error("select.glLoadName(empty)");
    glPopName();
    show_error("select.glPopName(empty)");
    for (i = 0; i < 64; i++)
        glPushName(i);
    show_error("select.glPushName x64");
    show_get("select.full.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    glPushName(99);
    show_error("select.glPushName(overflow)");
    show_get("select.overflow.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    glPopName();
    glLoadName(7);
    show_error("select.glLoadName");
    show_get("select.pop.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    glInitNames();
    show_get("select.init.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    show_error("select.glPushName(in begin)");
    show_get("select.in_begin.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    r = glRenderMode(GL_FEEDBACK);
    printf("select_to_feedback %d %s\n", r, error_name(glGetError()));
    show_mode_state("feedback");
    glFeedbackBuffer(32, GL_2D, fb);
    show_error("feedback.glFeedbackBuffer");
    glSelectBuffer(32, sel);
    show_error("feedback.glSelectBuffer");
    glPushName(1);
    show_error("feedback.glPushName");
    glBegin(GL_POINTS);
    r = glRenderMode(GL_RENDER);
    glEnd();
    printf("glRenderMode(in begin) %d %s\n", r, error_name(glGetError()));
    show_get("in_begin.GL_RENDER_MODE", GL_RENDER_MODE, 1);
    r = glRenderMode(GL_RENDER);
    printf("feedback_to_render %d %s\n", r, error_name(glGetError()));
    show_mode_state("render");
    show_pointer("render.GL_SELECTION_BUFFER_POINTER", GL_SELECTION_BUFFER_POINTER, sel);
    /* The name stack is emptied by leaving selection. */
    r = glRenderMode(GL_SELECT);
    show_get("reenter.GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    r = glRenderMode(GL_RENDER);
    printf("reenter.back %d %s\n", r, error_name(glGetError()));
    return 0;
}
