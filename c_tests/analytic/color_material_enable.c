/* Enabling GL_COLOR_MATERIAL makes the tracked material properties follow
 * the current colour at once (OpenGL 1.5 §2.14.3: they "continuously track"
 * it; the man page: "at all times"), without a later glColor.
 * The front diffuse material is set to 0.5 grey, the current colour stays
 * the default white, then glColorMaterial(GL_FRONT, GL_DIFFUSE) and
 * glEnable(GL_COLOR_MATERIAL). A quad facing a directional light head-on,
 * no ambient: red = 255 x diffuse. Prints the diffuse material after the
 * enable and the quad's red channel (glBegin/glEnd, then glDrawArrays), then
 * the same after glColor3f(0.25, 0.25, 0.25).
 * Expected: 1.000, 255, 255, then 0.250, 64, 64. Mesa 22.3 (both drivers)
 * keeps 0.5 until a glColor that changes the colour: 0.500, 128, 128. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];

static void quad_begin(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
}

static void quad_arrays(void)
{
    static const GLfloat v[] = {-1, -1, 1, -1, 1, 1, -1, 1};
    static const GLfloat n[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, n);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void report(const char *when)
{
    GLfloat got[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    printf("%s diffuse %.3f", when, got[0]);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_begin();
    glFinish();
    printf(" begin %d", buf[(H / 2 * W + W / 2) * 4]);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_arrays();
    glFinish();
    printf(" arrays %d\n", buf[(H / 2 * W + W / 2) * 4]);
}

int main(void)
{
    GLfloat half[] = {0.5f, 0.5f, 0.5f, 1}, zero[] = {0, 0, 0, 1}, pos[] = {0, 0, 1, 0};
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, half);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("enabled");
    glColor3f(0.25f, 0.25f, 0.25f);
    report("coloured");
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
