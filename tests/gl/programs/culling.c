/* GL test: cubes culled back (CCW and CW fronts), culled front (their insides), and front-and-back. */
#include "gltest.h"

/* A unit cube, faces counter-clockwise seen from outside; reversed makes them clockwise. */
static void cube(int reversed) {
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int f[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
  static const float c[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.2f, 0.3f, 0.9f},
                                {0.9f, 0.9f, 0.2f}, {0.9f, 0.3f, 0.9f}, {0.2f, 0.9f, 0.9f}};
  glBegin(GL_QUADS);
  for (int i = 0; i < 6; ++i) {
    glColor3fv(c[i]);
    for (int k = 0; k < 4; ++k) {
      glColor3f(c[i][0] * (0.6f + 0.1f * k), c[i][1] * (0.6f + 0.1f * k), c[i][2] * (0.6f + 0.1f * k));
      glVertex3fv(v[f[i][reversed ? 3 - k : k]]);
    }
  }
  glEnd();
}

static void place(float x, float y, float spin) {
  glLoadIdentity();
  glTranslatef(x, y, -8.0f);
  glRotatef(spin, 0.3f, 1.0f, 0.2f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_CULL_FACE); /* no depth test: culling alone must hide the far faces */

  glCullFace(GL_BACK), glFrontFace(GL_CCW); /* the outside, wound CCW */
  place(-1.6f, 1.0f, 30.0f), cube(0);
  glFrontFace(GL_CW); /* the outside, wound CW and declared so */
  place(1.6f, 1.0f, -40.0f), cube(1);
  glCullFace(GL_FRONT), glFrontFace(GL_CCW); /* the inside: only the far faces */
  place(-1.6f, -1.0f, 50.0f), cube(0);
  glFrontFace(GL_CW); /* CW faces culled: the outside of a CCW cube again */
  place(1.6f, -1.0f, 15.0f), cube(0);
  glCullFace(GL_FRONT_AND_BACK); /* nothing at all */
  place(0.0f, 0.0f, 0.0f), cube(0);
  gltest_check("culling");
  return gltest_close(&t, out);
}
