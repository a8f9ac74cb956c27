/* The ARB_imaging subset (colour tables, convolution, histogram, minmax,
 * the colour matrix): whether GL_EXTENSIONS lists it, what each entry
 * point does with valid arguments (the GL error it raises, what the
 * queries write), and the capabilities, matrix mode and glGet names it
 * would add. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common.h"
#include <GL/glext.h>

static const GLubyte table[4 * 16] = {0};
static GLfloat out[64];

static void show_out(const char *name, int n)
{
    int i;
    printf("%s", name);
    for (i = 0; i < n; i++) {
        printf(" ");
        print_float(out[i]);
    }
    printf("\n");
}

static void fill(void)
{
    int i;
    for (i = 0; i < 64; i++)
        out[i] = -7.0f;
}

#define CALL(name, call) \
    do {                 \
        fill();          \
        call;            \
        show_error(name); \
    } while (0)

static void show_cap(const char *name, GLenum cap)
{
    char label[96];
    GLboolean b = glIsEnabled(cap);
    sprintf(label, "%s.isenabled", name);
    show_error(label);
    printf("%s.value %d\n", label, b);
    glEnable(cap);
    sprintf(label, "%s.enable", name);
    show_error(label);
    glDisable(cap);
    sprintf(label, "%s.disable", name);
    show_error(label);
    fill();
    glGetFloatv(cap, out);
    sprintf(label, "%s.get", name);
    show_error(label);
    show_out(label, 1);
}

int main(void)
{
    const char *ext;
    GLint depth = -7;
    begin_state_test();
    ext = (const char *)glGetString(GL_EXTENSIONS);
    printf("GL_ARB_imaging %d\n", ext && strstr(ext, "GL_ARB_imaging ") != NULL);
    printf("GL_EXT_color_table %d\n", ext && strstr(ext, "GL_EXT_color_table") != NULL);
    printf("GL_EXT_convolution %d\n", ext && strstr(ext, "GL_EXT_convolution") != NULL);
    printf("GL_EXT_histogram %d\n", ext && strstr(ext, "GL_EXT_histogram") != NULL);
    printf("GL_SGI_color_matrix %d\n", ext && strstr(ext, "GL_SGI_color_matrix") != NULL);

    CALL("glColorTable", glColorTable(GL_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, table));
    CALL("glColorSubTable", glColorSubTable(GL_COLOR_TABLE, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, table));
    CALL("glCopyColorTable", glCopyColorTable(GL_COLOR_TABLE, GL_RGBA, 0, 0, 4));
    CALL("glCopyColorSubTable", glCopyColorSubTable(GL_COLOR_TABLE, 0, 0, 0, 4));
    CALL("glColorTableParameterfv", glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, out));
    CALL("glGetColorTable", glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, out));
    show_out("glGetColorTable.out", 4);
    CALL("glGetColorTableParameteriv", glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, (GLint *)out));
    CALL("glGetColorTableParameterfv", glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, out));
    show_out("glGetColorTableParameterfv.out", 4);

    CALL("glConvolutionFilter1D", glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 3, GL_RGBA, GL_UNSIGNED_BYTE, table));
    CALL("glConvolutionFilter2D", glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, table));
    CALL("glSeparableFilter2D", glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, table, table));
    CALL("glCopyConvolutionFilter1D", glCopyConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 0, 0, 3));
    CALL("glCopyConvolutionFilter2D", glCopyConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 0, 0, 3, 3));
    CALL("glConvolutionParameteri", glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE));
    CALL("glConvolutionParameterf", glConvolutionParameterf(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, (GLfloat)GL_REDUCE));
    CALL("glConvolutionParameterfv", glConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, out));
    CALL("glConvolutionParameteriv", glConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, (GLint *)out));
    CALL("glGetConvolutionFilter", glGetConvolutionFilter(GL_CONVOLUTION_2D, GL_RGBA, GL_FLOAT, out));
    CALL("glGetConvolutionParameteriv", glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, (GLint *)out));
    CALL("glGetConvolutionParameterfv", glGetConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, out));
    show_out("glGetConvolutionParameterfv.out", 4);
    CALL("glGetSeparableFilter", glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_FLOAT, out, out + 16, NULL));

    CALL("glHistogram", glHistogram(GL_HISTOGRAM, 16, GL_RGBA, GL_FALSE));
    CALL("glResetHistogram", glResetHistogram(GL_HISTOGRAM));
    CALL("glGetHistogram", glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_RGBA, GL_FLOAT, out));
    CALL("glGetHistogramParameteriv", glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, (GLint *)out));
    CALL("glGetHistogramParameterfv", glGetHistogramParameterfv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, out));
    show_out("glGetHistogramParameterfv.out", 1);
    CALL("glMinmax", glMinmax(GL_MINMAX, GL_RGBA, GL_FALSE));
    CALL("glResetMinmax", glResetMinmax(GL_MINMAX));
    CALL("glGetMinmax", glGetMinmax(GL_MINMAX, GL_FALSE, GL_RGBA, GL_FLOAT, out));
    CALL("glGetMinmaxParameteriv", glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_FORMAT, (GLint *)out));
    CALL("glGetMinmaxParameterfv", glGetMinmaxParameterfv(GL_MINMAX, GL_MINMAX_FORMAT, out));
    show_out("glGetMinmaxParameterfv.out", 1);

    /* Bad enums, and a call between glBegin and glEnd (its error shows
     * after glEnd). */
    CALL("glColorTable.bad_target", glColorTable(GL_TEXTURE_2D, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, table));
    CALL("glHistogram.bad_target", glHistogram(GL_TEXTURE_2D, 16, GL_RGBA, GL_FALSE));
    CALL("glHistogram.negative_width", glHistogram(GL_HISTOGRAM, -1, GL_RGBA, GL_FALSE));
    glBegin(GL_POINTS);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, table);
    glEnd();
    show_error("glColorTable.begin_end");

    show_cap("GL_COLOR_TABLE", GL_COLOR_TABLE);
    show_cap("GL_POST_CONVOLUTION_COLOR_TABLE", GL_POST_CONVOLUTION_COLOR_TABLE);
    show_cap("GL_POST_COLOR_MATRIX_COLOR_TABLE", GL_POST_COLOR_MATRIX_COLOR_TABLE);
    show_cap("GL_CONVOLUTION_1D", GL_CONVOLUTION_1D);
    show_cap("GL_CONVOLUTION_2D", GL_CONVOLUTION_2D);
    show_cap("GL_SEPARABLE_2D", GL_SEPARABLE_2D);
    show_cap("GL_HISTOGRAM", GL_HISTOGRAM);
    show_cap("GL_MINMAX", GL_MINMAX);

    glMatrixMode(GL_COLOR);
    show_error("glMatrixMode(GL_COLOR)");
    glMatrixMode(GL_MODELVIEW);
    CALL("GL_COLOR_MATRIX.get", glGetFloatv(GL_COLOR_MATRIX, out));
    show_out("GL_COLOR_MATRIX.out", 1);
    glGetIntegerv(GL_COLOR_MATRIX_STACK_DEPTH, &depth);
    show_error("GL_COLOR_MATRIX_STACK_DEPTH.get");
    printf("GL_COLOR_MATRIX_STACK_DEPTH.value %d\n", depth);
    CALL("GL_POST_COLOR_MATRIX_RED_SCALE.transfer", glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, 2.0f));
    CALL("GL_POST_CONVOLUTION_RED_SCALE.transfer", glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, 2.0f));
    CALL("GL_POST_COLOR_MATRIX_RED_SCALE.get", glGetFloatv(GL_POST_COLOR_MATRIX_RED_SCALE, out));
    show_out("GL_POST_COLOR_MATRIX_RED_SCALE.out", 1);
    CALL("GL_POST_CONVOLUTION_RED_SCALE.get", glGetFloatv(GL_POST_CONVOLUTION_RED_SCALE, out));
    show_out("GL_POST_CONVOLUTION_RED_SCALE.out", 1);
    CALL("GL_MAX_COLOR_MATRIX_STACK_DEPTH.get", glGetFloatv(GL_MAX_COLOR_MATRIX_STACK_DEPTH, out));
    show_out("GL_MAX_COLOR_MATRIX_STACK_DEPTH.out", 1);
    CALL("GL_MAX_CONVOLUTION_WIDTH.get", glGetFloatv(GL_MAX_CONVOLUTION_WIDTH, out));
    show_out("GL_MAX_CONVOLUTION_WIDTH.out", 1);
    /* The parts of the subset that are GL 1.4 core. */
    CALL("glBlendColor", glBlendColor(0.1f, 0.2f, 0.3f, 0.4f));
    CALL("glBlendEquation", glBlendEquation(GL_FUNC_SUBTRACT));
    return 0;
}
