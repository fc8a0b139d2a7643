/* GL test: three interlocking triangles (no painter's order exists) and a tilted plane, depth LESS. */
#include "gltest.h"

static void triangle(const float c[3], const float a[3], const float b[3], const float d[3]) {
  glColor3fv(c);
  glVertex3fv(a);
  glColor3f(c[0] * 0.5f, c[1] * 0.5f, c[2] * 0.5f);
  glVertex3fv(b);
  glColor3f(1.0f - c[0] * 0.5f, 1.0f - c[1] * 0.5f, 1.0f - c[2] * 0.5f);
  glVertex3fv(d);
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 1.0f, 0.0f);

  /* A floor plane that the triangles pierce. */
  glBegin(GL_QUADS);
  glColor3f(0.3f, 0.3f, 0.3f);
  glVertex3f(-3.0f, -1.1f, -3.0f);
  glColor3f(0.5f, 0.5f, 0.5f);
  glVertex3f(-3.0f, -1.1f, 3.0f);
  glColor3f(0.3f, 0.3f, 0.3f);
  glVertex3f(3.0f, -1.1f, 3.0f);
  glColor3f(0.5f, 0.5f, 0.5f);
  glVertex3f(3.0f, -1.1f, -3.0f);
  glEnd();

  /* Each triangle passes through the next: one edge in front, the other behind. */
  static const float red[3] = {0.9f, 0.2f, 0.2f}, green[3] = {0.2f, 0.9f, 0.3f}, blue[3] = {0.2f, 0.4f, 0.95f};
  static const float r0[3] = {-1.6f, -1.0f, 0.8f}, r1[3] = {1.4f, -0.6f, -0.8f}, r2[3] = {-0.2f, 1.5f, 0.0f};
  static const float g0[3] = {1.6f, -1.0f, 0.6f}, g1[3] = {-0.3f, 1.2f, -0.9f}, g2[3] = {-1.2f, -0.3f, 0.3f};
  static const float b0[3] = {0.0f, 1.4f, 0.9f}, b1[3] = {-1.3f, -0.9f, -0.6f}, b2[3] = {1.5f, 0.2f, -0.4f};
  glBegin(GL_TRIANGLES);
  triangle(red, r0, r1, r2);
  triangle(green, g0, g1, g2);
  triangle(blue, b0, b1, b2);
  glEnd();

  gltest_check("depth");
  return gltest_close(&t, out);
}
