/* twoside.c -- two-sided lighting on an open tube.
 *
 * Lecture 19, "Enabling Shading": GL_LIGHT_MODEL_TWO_SIDE shades both sides
 * of polygons independently. A tube without caps is tilted towards the
 * viewer so that its inside shows. Its normals point outwards; the outside
 * material is blue, the back material (GL_BACK) is yellow.
 *   left:   one-sided lighting: the inside is lit with the outside's
 *           normals, which point away from the light -- it stays dark,
 *           only the ambient term reaches it, and GL_BACK is not used
 *   middle: two-sided lighting: back faces use the back material and the
 *           reversed normal, so the inside is lit yellow
 *   right:  two-sided, with glCullFace(GL_FRONT): the front faces (the
 *           outside) are culled away and only the inside is drawn
 *
 *   t   tip the tube further towards the viewer
 *
 * softgl-demo: --size 900x300
 * softgl-demo tipped: --size 900x300 --events "key:t key:t"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat tilt = 35.0;
int win_w = 900, win_h = 300;

/* a tube of radius 1 from y = -1 to y = 1, counter-clockwise seen from outside */
void tube(int slices, int stacks)
{
    int i, j;
    double p, y0, y1;

    for (i = 0; i < stacks; i++) {
        y0 = -1.0 + 2.0 * i / stacks;
        y1 = -1.0 + 2.0 * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            p = 2.0 * PI * j / slices;
            glNormal3f(cos(p), 0.0, sin(p));
            glVertex3f(cos(p), y0, sin(p));
            glVertex3f(cos(p), y1, sin(p));
        }
        glEnd();
    }
}

void display(void)
{
    int k, w = win_w / 3;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) win_h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);

    for (k = 0; k < 3; k++) {
        glViewport(k * w, 0, w, win_h);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, k == 0 ? GL_FALSE : GL_TRUE);
        if (k == 2) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glLoadIdentity();
        gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        glRotatef(tilt, 1.0, 0.0, 0.0);
        glRotatef(20.0, 0.0, 1.0, 0.0);
        tube(48, 12);
    }
    glutSwapBuffers();
}

void keys(unsigned char key, int x, int y)
{
    if (key == 't' && tilt < 90.0)
        tilt += 15.0;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    /* in eye coordinates (the modelview is still the identity): a lamp
       above and behind the viewer's right shoulder */
    GLfloat light_pos[] = {2.0, 3.0, 4.0, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat front_color[] = {0.2, 0.4, 0.9, 1.0};
    GLfloat back_color[] = {0.9, 0.8, 0.1, 1.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(900, 300);
    glutCreateWindow("two-sided lighting");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keys);

    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_color);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_color);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15, 0.15, 0.15, 1.0);
    glutMainLoop();
    return 0;
}
