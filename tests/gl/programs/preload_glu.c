/* GL test: a GLU program (gluPerspective, gluLookAt, quadrics) that links the system libGL and
 * libGLU beside libOSMesa, for the LD_PRELOAD test: every gl* call, GLU's too, must reach OSMesa. */
#include "gltest.h"
#include <GL/glu.h>

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 320.0 / 240.0, 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(4.0, 3.0, 6.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);

  static const float light[4] = {0.4f, 1.0f, 0.7f, 0.0f}, spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHTING), glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

  GLUquadric *q = gluNewQuadric();
  gluQuadricNormals(q, GLU_SMOOTH);
  glColor3f(0.4f, 0.4f, 0.45f); /* a disk as the ground */
  glPushMatrix();
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  gluDisk(q, 0.0, 3.0, 40, 4);
  glPopMatrix();
  glColor3f(0.8f, 0.25f, 0.2f); /* a sphere */
  glPushMatrix();
  glTranslatef(-1.0f, 0.8f, 0.0f);
  gluSphere(q, 0.8, 32, 16);
  glPopMatrix();
  glColor3f(0.2f, 0.6f, 0.85f); /* a standing cylinder with a cone on it */
  glPushMatrix();
  glTranslatef(1.2f, 0.0f, -0.5f);
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(q, 0.5, 0.5, 1.2, 24, 3);
  glTranslatef(0.0f, 0.0f, 1.2f);
  glColor3f(0.9f, 0.8f, 0.2f);
  gluCylinder(q, 0.6, 0.0, 0.8, 24, 2);
  glPopMatrix();
  gluDeleteQuadric(q);
  gltest_check("preload_glu");
  return gltest_close(&t, out);
}
