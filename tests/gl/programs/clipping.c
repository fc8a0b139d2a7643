/* GL test: walls that pass through the near plane and behind the eye (w < 0), and user clip planes. */
#include "gltest.h"
#include <math.h>

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 24);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.375, 0.375, 0.5, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* A corridor: left and right walls from 5 units behind the eye to 30 in front, a floor too.
   * Their vertices behind the eye have w < 0; the near plane cuts every one. */
  glBegin(GL_QUADS);
  glColor3f(0.8f, 0.3f, 0.2f), glVertex3f(-1.5f, -1.0f, 5.0f);
  glColor3f(0.3f, 0.1f, 0.1f), glVertex3f(-1.5f, -1.0f, -30.0f);
  glColor3f(0.3f, 0.1f, 0.1f), glVertex3f(-1.5f, 1.5f, -30.0f);
  glColor3f(0.9f, 0.6f, 0.2f), glVertex3f(-1.5f, 1.5f, 5.0f);
  glColor3f(0.2f, 0.3f, 0.8f), glVertex3f(1.5f, -1.0f, -30.0f);
  glColor3f(0.1f, 0.6f, 0.9f), glVertex3f(1.5f, -1.0f, 5.0f);
  glColor3f(0.5f, 0.9f, 0.9f), glVertex3f(1.5f, 1.5f, 5.0f);
  glColor3f(0.1f, 0.1f, 0.3f), glVertex3f(1.5f, 1.5f, -30.0f);
  glEnd();
  /* The floor as one triangle with a vertex well behind the eye. */
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.9f, 0.9f), glVertex3f(0.0f, -1.0f, 20.0f);
  glColor3f(0.2f, 0.5f, 0.2f), glVertex3f(-1.5f, -1.0f, -30.0f);
  glColor3f(0.5f, 0.2f, 0.5f), glVertex3f(1.5f, -1.0f, -30.0f);
  glEnd();
  /* A beam across the corridor that touches the near plane. */
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(1.0f, 1.0f, 0.3f), glVertex3f(-1.5f, 0.2f, -0.3f);
  glColor3f(1.0f, 1.0f, 0.3f), glVertex3f(-1.5f, 0.5f, -0.3f);
  glColor3f(0.4f, 0.4f, 0.1f), glVertex3f(1.5f, 0.2f, -3.0f);
  glColor3f(0.4f, 0.4f, 0.1f), glVertex3f(1.5f, 0.5f, -3.0f);
  glEnd();

  /* A sphere-like ball down the corridor, cut by two user clip planes (given in its own space). */
  glPushMatrix();
  glTranslatef(0.0f, -0.1f, -4.5f);
  static const double plane_a[4] = {1.0, 0.3, 0.0, 0.2}; /* keeps x + 0.3y >= -0.2 */
  static const double plane_b[4] = {0.0, -1.0, 0.4, 0.5}; /* keeps y <= 0.4z + 0.5 */
  glClipPlane(GL_CLIP_PLANE0, plane_a);
  glClipPlane(GL_CLIP_PLANE1, plane_b);
  glEnable(GL_CLIP_PLANE0), glEnable(GL_CLIP_PLANE1);
  for (int i = 0; i < 12; ++i) {
    float a0 = 3.1415926f * ((float)i / 12 - 0.5f), a1 = 3.1415926f * ((float)(i + 1) / 12 - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= 24; ++j) {
      float b = 6.2831853f * (float)j / 24;
      glColor3f(0.5f + 0.5f * cosf(b), 0.5f + 0.5f * sinf(a1), 0.6f);
      glVertex3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glColor3f(0.5f + 0.5f * cosf(b), 0.5f + 0.5f * sinf(a0), 0.6f);
      glVertex3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
    }
    glEnd();
  }
  glDisable(GL_CLIP_PLANE0), glDisable(GL_CLIP_PLANE1);
  glPopMatrix();
  gltest_check("clipping");
  return gltest_close(&t, out);
}
