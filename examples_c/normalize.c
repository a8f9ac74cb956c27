/* normalize.c -- normals under a scaling modelview: GL_NORMALIZE.
 *
 * Lecture 19, "Normals": lighting needs unit normals, but normals go through
 * the inverse transpose of the modelview, and scaling does not preserve
 * their length. glEnable(GL_NORMALIZE) makes them unit length again after
 * the transformation; GL_RESCALE_NORMAL (OpenGL 1.2) only undoes a uniform
 * scale.
 *   columns: nothing enabled | GL_RESCALE_NORMAL | GL_NORMALIZE
 *   top row:    a sphere of radius 2 drawn with glScalef(0.5, 0.5, 0.5): its
 *               normals come out twice as long, so without help the ball is
 *               washed out; both remedies fix it
 *   bottom row: a unit sphere squashed by glScalef(1, 0.5, 1): the normals
 *               are stretched unevenly; only GL_NORMALIZE gets it right
 *
 *   s   squash the bottom row further
 *
 * softgl-demo: --size 600x400
 * softgl-demo squashed: --size 600x400 --events "key:s key:s"
 */

#include <math.h>
#include <GL/glut.h>

#define PI 3.14159265358979

GLfloat squash = 0.5;
int win_w = 600, win_h = 400;

/* the normals stay unit vectors whatever the radius */
void ball(GLfloat r, int slices, int stacks)
{
    int i, j;
    double t0, t1, p;

    for (i = 0; i < stacks; i++) {
        t0 = PI * (-0.5 + (double) i / stacks);
        t1 = PI * (-0.5 + (double) (i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            p = 2.0 * PI * j / slices;
            glNormal3f(cos(t0) * cos(p), sin(t0), cos(t0) * sin(p));
            glVertex3f(r * cos(t0) * cos(p), r * sin(t0), r * cos(t0) * sin(p));
            glNormal3f(cos(t1) * cos(p), sin(t1), cos(t1) * sin(p));
            glVertex3f(r * cos(t1) * cos(p), r * sin(t1), r * cos(t1) * sin(p));
        }
        glEnd();
    }
}

void display(void)
{
    int row, col, w = win_w / 3, h = win_h / 2;
    GLfloat a = (GLfloat) w / (GLfloat) h;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.3 * a, 1.3 * a, -1.3, 1.3, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);

    for (row = 0; row < 2; row++)
        for (col = 0; col < 3; col++) {
            glViewport(col * w, (1 - row) * h, w, h);
            glDisable(GL_RESCALE_NORMAL);
            glDisable(GL_NORMALIZE);
            if (col == 1) glEnable(GL_RESCALE_NORMAL);
            if (col == 2) glEnable(GL_NORMALIZE);
            glLoadIdentity();
            if (row == 0) {
                glScalef(0.5, 0.5, 0.5);
                ball(2.0, 40, 20);
            } else {
                glScalef(1.0, squash, 1.0);
                ball(1.0, 40, 20);
            }
        }
    glutSwapBuffers();
}

void keys(unsigned char key, int x, int y)
{
    if (key == 's' && squash > 0.2)
        squash -= 0.15;
    glutPostRedisplay();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    GLfloat light_pos[] = {-1.0, 1.0, 1.0, 0.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat color[] = {0.3, 0.6, 0.5, 1.0};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 400);
    glutCreateWindow("GL_NORMALIZE");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keys);

    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glutMainLoop();
    return 0;
}
