/* GL test: the ir configuration's documented limits, met on purpose in one frame (docs/gl.md,
 * "TAILOR_CONFIG=ir"): 21 textured quads whose textures exceed the texture region (16 of
 * 256x256 fit) or its largest side (one of 512x512), then a grid of 1,200 triangles, more than
 * the 1,023 triangle ids. The test reads the counts from TAILOR_STATS. */
#include <string.h>

#include "gltest.h"

enum { SIZE = 128, TEXTURES = 20, SIDE = 256, COLUMNS = 40, ROWS = 15 };

static void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0), glVertex2f(x0, y0);
  glTexCoord2f(1, 0), glVertex2f(x1, y0);
  glTexCoord2f(1, 1), glVertex2f(x1, y1);
  glTexCoord2f(0, 1), glVertex2f(x0, y1);
  glEnd();
}

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(SIZE, SIZE, 16);
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  printf("GL_MAX_VIEWPORT_DIMS %d %d\n", dims[0], dims[1]);

  static unsigned char texels[512 * 512];
  GLuint names[TEXTURES + 1];
  glGenTextures(TEXTURES + 1, names);
  for (int i = 0; i <= TEXTURES; ++i) {
    const int side = i < TEXTURES ? SIDE : 512;
    memset(texels, 40 + 10 * i, (size_t)side * side);
    glBindTexture(GL_TEXTURE_2D, names[i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, side, side, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels);
  }

  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, SIZE, 0, SIZE, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  for (int i = 0; i <= TEXTURES; ++i) {
    glBindTexture(GL_TEXTURE_2D, names[i]);
    quad(6.0f * i, 120, 6.0f * i + 5, 127);
  }
  glDisable(GL_TEXTURE_2D);
  /* Cells of 3 x 8 pixels on whole pixels: every triangle holds pixel centres. */
  for (int r = 0; r < ROWS; ++r)
    for (int c = 0; c < COLUMNS; ++c) {
      glColor3f((c % 5) / 5.0f, (r % 3) / 3.0f, 0.5f);
      quad(3.0f * c, 8.0f * r, 3.0f * c + 3, 8.0f * r + 8);
    }
  gltest_check("ir_limits");
  return gltest_close(&t, out);
}
