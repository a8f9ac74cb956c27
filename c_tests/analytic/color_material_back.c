/* Two-sided lighting with glColorMaterial(GL_BACK, GL_DIFFUSE), the colour
 * set between glBegin and glEnd. A clockwise (back-facing) triangle with
 * normal +z, lit by a directional light from -z: the back face uses the back
 * material and the negated normal (n.l = 1), so
 *   colour = scene ambient 0.5 x ambient 0.3 + 1 x tracked diffuse x light 1
 * = (0.15, 0.15, 0.15) + diffuse, clamped. Prints the centre pixel of two
 * passes: diffuse red (set before glBegin) and blue (set inside).
 * Both Mesa drivers get the second pass wrong (llvmpipe 38,255,255;
 * softpipe 38,76,76), so this is checked against the equation instead. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];

int main(void)
{
    GLfloat grey[] = {0.3f, 0.3f, 0.3f, 1}, black[] = {0, 0, 0, 1};
    GLfloat amb[] = {0.5f, 0.5f, 0.5f, 1}, dir[] = {0, 0, -1, 0};
    int pass;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    for (pass = 0; pass < 2; pass++) {
        unsigned char *p = buf + 4 * (4 * W + 4);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1, 0, 0);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        if (pass)
            glColor3f(0, 0, 1);
        glVertex2f(-1, -1);
        glVertex2f(-1, 1);
        glVertex2f(1, -1);
        glEnd();
        glFinish();
        printf("pass%d %d %d %d\n", pass, p[0], p[1], p[2]);
    }
    OSMesaDestroyContext(c);
    return glGetError() == GL_NO_ERROR ? 0 : 3;
}
