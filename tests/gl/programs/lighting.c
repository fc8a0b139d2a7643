/* GL test: tessellated spheres and a floor lit by a directional, a positional and a spot light. */
#include "gltest.h"
#include <math.h>

/* A sphere of radius 1 as quad strips of latitude bands, normals unnormalised (scaled by 2). */
static void sphere(int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    float a0 = 3.1415926f * ((float)i / stacks - 0.5f), a1 = 3.1415926f * ((float)(i + 1) / stacks - 0.5f);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      float b = 6.2831853f * (float)j / slices;
      float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
      float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
      glNormal3f(2 * x1, 2 * y1, 2 * z1), glVertex3f(x1, y1, z1);
      glNormal3f(2 * x0, 2 * y0, 2 * z0), glVertex3f(x0, y0, z0);
    }
    glEnd();
  }
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.3f, -7.0f);
  glRotatef(15.0f, 1.0f, 0.0f, 0.0f);

  static const float ambient[4] = {0.1f, 0.1f, 0.12f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  /* Light 0: directional, white-ish, from the upper left. */
  static const float d_pos[4] = {-0.5f, 1.0f, 0.6f, 0.0f}, d_col[4] = {0.6f, 0.6f, 0.55f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, d_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, d_col);
  glLightfv(GL_LIGHT0, GL_SPECULAR, d_col);
  /* Light 1: positional, orange, attenuated, near the right sphere. */
  static const float p_pos[4] = {2.2f, 0.8f, 1.5f, 1.0f}, p_col[4] = {1.0f, 0.6f, 0.2f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, p_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, p_col);
  glLightfv(GL_LIGHT1, GL_SPECULAR, p_col);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
  /* Light 2: a blue spot from above pointing down at the floor's centre. */
  static const float s_pos[4] = {0.0f, 3.0f, 0.5f, 1.0f}, s_dir[3] = {0.0f, -1.0f, -0.1f};
  static const float s_col[4] = {0.3f, 0.5f, 1.0f, 1.0f};
  glLightfv(GL_LIGHT2, GL_POSITION, s_pos);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, s_dir);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, s_col);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0), glEnable(GL_LIGHT1), glEnable(GL_LIGHT2);
  glEnable(GL_NORMALIZE);

  /* Shiny material on the left sphere, set through glMaterial. */
  static const float white[4] = {0.9f, 0.9f, 0.9f, 1.0f}, red[4] = {0.8f, 0.15f, 0.1f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glPushMatrix();
  glTranslatef(-1.4f, 0.0f, 0.0f);
  sphere(32, 16);
  glPopMatrix();

  /* The right sphere: colour through GL_COLOR_MATERIAL, duller, scaled (GL_NORMALIZE matters). */
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
  glColor3f(0.2f, 0.7f, 0.3f);
  glPushMatrix();
  glTranslatef(1.2f, -0.2f, 0.3f);
  glScalef(0.8f, 0.8f, 0.8f);
  sphere(24, 12);
  glPopMatrix();

  /* A floor of 16x16 quads so that the spot and the positional light show across it. */
  static const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glMaterialfv(GL_FRONT, GL_SPECULAR, black);
  glColor3f(0.7f, 0.7f, 0.7f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (int i = 0; i < 16; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= 16; ++j) {
      glVertex3f(-4.0f + 0.5f * j, -1.0f, -4.0f + 0.5f * i);
      glVertex3f(-4.0f + 0.5f * j, -1.0f, -3.5f + 0.5f * i);
    }
    glEnd();
  }
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  gltest_check("lighting");
  return gltest_close(&t, out);
}
