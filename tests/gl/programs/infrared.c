/* GL test: an infrared-like view at the ir configuration's 128x128, as a sensor simulation
 * would draw it: terrain in a grid of tiles modulated by a smooth luminance texture, lit
 * spheres and a box above it, a depth test and smooth shading, under 1,000 triangles a frame
 * (docs/gl.md, "TAILOR_CONFIG=ir"). Drawn in colour: the comparison takes every image's luma. */
#include <math.h>

#include "gltest.h"

enum { SIZE = 128, TEX = 32, GRID = 10 };

static void sphere(float r, int rings, int segments) {
  for (int i = 0; i < rings; ++i) {
    const float a0 = (float)M_PI * i / rings - (float)M_PI / 2, a1 = (float)M_PI * (i + 1) / rings - (float)M_PI / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= segments; ++j) {
      const float b = 2 * (float)M_PI * j / segments;
      glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
      glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
      glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
      glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
    }
    glEnd();
  }
}

static void box(float s) {
  /* Each face: its normal and its four corners (culling is off: their order is free). */
  static const int faces[6][4] = {{1, 5, 7, 3}, {4, 0, 2, 6}, {2, 3, 7, 6}, {4, 5, 1, 0}, {5, 4, 6, 7}, {0, 1, 3, 2}};
  static const float normals[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3fv(normals[f]);
    for (int k = 0; k < 4; ++k) {
      const int c = faces[f][k]; /* corner c: x from bit 0, y from bit 1, z from bit 2 */
      glVertex3f(c & 1 ? s : -s, c & 2 ? s : -s, c & 4 ? s : -s);
    }
  }
  glEnd();
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(SIZE, SIZE, 16);

  /* Warm and cool patches of ground: a smooth luminance texture, nearest texels. */
  static unsigned char ground[TEX * TEX];
  for (int y = 0; y < TEX; ++y)
    for (int x = 0; x < TEX; ++x)
      ground[y * TEX + x] = (unsigned char)(150 + 60 * sinf(x * 2 * (float)M_PI / TEX) * cosf(y * 2 * (float)M_PI / TEX));
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, TEX, TEX, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, ground);

  glClearColor(0.12f, 0.12f, 0.16f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, -1.6f, -7);
  glRotatef(18, 1, 0, 0);
  glRotatef(25, 0, 1, 0);

  /* The terrain: small tiles, so that the configuration's affine texture stays close. */
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const float extent = 6;
  for (int i = 0; i < GRID; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= GRID; ++j) {
      const float x = -extent + 2 * extent * j / GRID;
      for (int k = 1; k >= 0; --k) {
        const float z = -extent + 2 * extent * (i + k) / GRID;
        const float warm = 0.55f + 0.35f * expf(-(x - 1) * (x - 1) * 0.15f - (z + 1) * (z + 1) * 0.15f);
        glColor3f(warm, warm * 0.9f, warm * 0.8f);
        glTexCoord2f(x * 0.5f, z * 0.5f);
        glVertex3f(x, 0, z);
      }
    }
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);

  /* Lit objects: a directional light, colour material. */
  const GLfloat light[4] = {0.5f, 1.0f, 0.7f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  const float spheres[3][4] = {{-1.8f, 0.8f, -0.5f, 0.8f}, {1.2f, 0.6f, 1.0f, 0.6f}, {0.4f, 1.1f, -2.6f, 1.1f}};
  for (int s = 0; s < 3; ++s) {
    glPushMatrix();
    glTranslatef(spheres[s][0], spheres[s][1], spheres[s][2]);
    glColor3f(0.9f - 0.2f * s, 0.5f + 0.15f * s, 0.4f);
    sphere(spheres[s][3], 8, 14);
    glPopMatrix();
  }
  glPushMatrix();
  glTranslatef(2.6f, 0.5f, -1.8f);
  glRotatef(30, 0, 1, 0);
  glColor3f(0.7f, 0.7f, 0.75f);
  box(0.5f);
  glPopMatrix();
  glDisable(GL_LIGHTING);

  gltest_check("infrared");
  return gltest_close(&t, out);
}
