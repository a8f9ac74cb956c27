/* projections.c -- one scene through three lenses, side by side.
 *
 * Lecture 19, "Selecting a lens and clipping": the projection matrix is
 * chosen with glOrtho, glFrustum or gluPerspective. Two rows of cubes run
 * away from the camera along a floor grid; the camera (gluLookAt) is the
 * same in all three viewports:
 *   left:   glOrtho(-9, 9, -9, 9, 1, 40): parallel projection, far cubes are
 *           as big as near ones and the floor lines stay parallel
 *   middle: glFrustum(-0.3, 0.7, -0.5, 0.5, 1, 40): perspective with an
 *           off-centre (asymmetric) view volume
 *   right:  gluPerspective(fovy, 1, 1, 40): a symmetric perspective given
 *           by its field of view (fovy starts at 60)
 *
 *   f / F   narrower / wider field of view on the right
 *
 * softgl-demo: --size 900x300
 * softgl-demo narrow: --size 900x300 --events "key:f key:f key:f"
 */

#include <GL/glut.h>

GLdouble fovy = 60.0;
int win_w = 900, win_h = 300;

GLfloat face_colors[6][3] = {
    {0.9, 0.2, 0.2}, {0.2, 0.8, 0.2}, {0.2, 0.3, 0.9},
    {0.9, 0.9, 0.2}, {0.2, 0.9, 0.9}, {0.9, 0.2, 0.9}
};

/* unit cube centred on the origin, one flat colour per face */
void cube(void)
{
    static GLfloat p[8][3] = {
        {-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5},
        {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}
    };
    static int f[6][4] = {
        {0, 3, 2, 1}, {2, 3, 7, 6}, {0, 4, 7, 3},
        {1, 2, 6, 5}, {4, 5, 6, 7}, {0, 1, 5, 4}
    };
    int i, j;

    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glColor3fv(face_colors[i]);
        for (j = 0; j < 4; j++)
            glVertex3fv(p[f[i][j]]);
    }
    glEnd();
}

void scene(void)
{
    int i;

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.0, 5.0, 7.0, 0.0, 0.0, -7.0, 0.0, 1.0, 0.0);

    glColor3f(0.6, 0.6, 0.6);
    glBegin(GL_LINES);
    for (i = -4; i <= 4; i++) {
        glVertex3f(i, 0.0, 4.0);
        glVertex3f(i, 0.0, -24.0);
    }
    for (i = -24; i <= 4; i += 2) {
        glVertex3f(-4.0, 0.0, i);
        glVertex3f(4.0, 0.0, i);
    }
    glEnd();

    for (i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(-2.0, 0.5, 2.0 - 5.0 * i);
        cube();
        glTranslatef(4.0, 0.0, 0.0);
        glRotatef(30.0, 0.0, 1.0, 0.0);
        cube();
        glPopMatrix();
    }
}

void display(void)
{
    int w = win_w / 3;
    GLdouble a = (GLdouble) w / (GLdouble) win_h;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(0, 0, w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-9.0 * a, 9.0 * a, -9.0, 9.0, 1.0, 40.0);
    scene();

    glViewport(w, 0, w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.3 * a, 0.7 * a, -0.5, 0.5, 1.0, 40.0);
    scene();

    glViewport(2 * w, 0, w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, a, 1.0, 40.0);
    scene();

    glutSwapBuffers();
}

void keys(unsigned char key, int x, int y)
{
    if (key == 'f' && fovy > 15.0) fovy -= 10.0;
    if (key == 'F' && fovy < 150.0) fovy += 10.0;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(900, 300);
    glutCreateWindow("glOrtho, glFrustum, gluPerspective");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keys);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glutMainLoop();
    return 0;
}
