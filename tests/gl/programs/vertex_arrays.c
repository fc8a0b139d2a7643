/* GL test: a height-field mesh and its props through glDrawArrays, glDrawElements (ubyte, ushort,
 * uint), glInterleavedArrays and glArrayElement, with strided arrays. */
#include "gltest.h"
#include <math.h>

typedef struct { float x, y, z; unsigned char rgba[4]; float pad; } vertex; /* stride 20 bytes */

int main(int argc, char **argv) {
  const char *out = gltest_output(argc, argv);
  gltest t = gltest_open(320, 240, 16);
  glViewport(0, 0, t.width, t.height);
  glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 2.0, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, -0.5f, -8.0f);
  glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);

  /* A 17x17 height field: positions and colours interleaved by hand, with a stride. */
  enum { N = 17 };
  static vertex grid[N * N];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      vertex *v = &grid[i * N + j];
      v->x = -4.0f + 0.5f * j, v->z = -4.0f + 0.5f * i;
      v->y = 0.6f * sinf(v->x * 0.9f) * cosf(v->z * 0.7f);
      v->rgba[0] = (unsigned char)(128 + 120 * (v->y / 0.6f));
      v->rgba[1] = (unsigned char)(90 + 10 * j), v->rgba[2] = (unsigned char)(200 - 8 * i), v->rgba[3] = 255;
    }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(vertex), &grid[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(vertex), grid[0].rgba);
  /* Rows 0-7: triangle strips through ushort indices. */
  static unsigned short strip16[2 * N];
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < N; ++j) strip16[2 * j] = (unsigned short)((i + 1) * N + j), strip16[2 * j + 1] = (unsigned short)(i * N + j);
    glDrawElements(GL_TRIANGLE_STRIP, 2 * N, GL_UNSIGNED_SHORT, strip16);
  }
  /* Rows 8-15: separate triangles through uint indices. */
  static unsigned int tris[8 * (N - 1) * 6];
  int n = 0;
  for (int i = 8; i < 16; ++i)
    for (int j = 0; j < N - 1; ++j) {
      unsigned a = i * N + j, b = a + 1, c = a + N, d = c + 1;
      tris[n++] = a, tris[n++] = c, tris[n++] = b, tris[n++] = b, tris[n++] = c, tris[n++] = d;
    }
  glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, tris);

  /* A pyramid on the field through ubyte indices into a small tightly packed array. */
  static const float pyr_v[5][3] = {{-0.5f, 0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}, {0.0f, 1.6f, 0.0f}};
  static const float pyr_c[5][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 1, 1}};
  static const unsigned char pyr_i[12] = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  glVertexPointer(3, GL_FLOAT, 0, pyr_v);
  glColorPointer(3, GL_FLOAT, 0, pyr_c);
  glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, pyr_i);

  /* A fence of quads through glDrawArrays on a strided sub-range. */
  static float fence[2 * 10][3];
  static float fence_c[2 * 10][3];
  for (int k = 0; k < 10; ++k) {
    fence[2 * k][0] = fence[2 * k + 1][0] = -4.0f + 0.8f * k;
    fence[2 * k][1] = 0.2f, fence[2 * k + 1][1] = 1.0f + 0.1f * (k & 1);
    fence[2 * k][2] = fence[2 * k + 1][2] = -4.0f;
    fence_c[2 * k][0] = fence_c[2 * k + 1][0] = 0.6f;
    fence_c[2 * k][1] = 0.4f, fence_c[2 * k + 1][1] = 0.7f;
    fence_c[2 * k][2] = 0.2f, fence_c[2 * k + 1][2] = 0.1f * k;
  }
  glVertexPointer(3, GL_FLOAT, 0, fence);
  glColorPointer(3, GL_FLOAT, 0, fence_c);
  glDrawArrays(GL_QUAD_STRIP, 2, 16);
  glDisableClientState(GL_COLOR_ARRAY);

  /* A banner through glInterleavedArrays GL_C3F_V3F and glDrawArrays GL_TRIANGLE_FAN. */
  static const float banner[6 * 6] = {
      1.0f, 0.8f, 0.2f, 2.0f, 1.2f, 0.0f, 0.9f, 0.2f, 0.1f, 1.0f, 0.8f, 0.0f, 0.9f, 0.2f, 0.1f, 1.0f, 1.6f, 0.0f,
      0.2f, 0.2f, 0.9f, 3.0f, 1.8f, 0.0f, 0.2f, 0.9f, 0.2f, 3.0f, 0.6f, 0.0f, 0.9f, 0.2f, 0.1f, 1.0f, 0.8f, 0.0f};
  glInterleavedArrays(GL_C3F_V3F, 0, banner);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 6);

  /* A marker post through glArrayElement inside glBegin/glEnd (C4UB_V3F interleaved). */
  static struct { unsigned char c[4]; float v[3]; } post[4] = {
      {{255, 255, 255, 255}, {-2.6f, 0.0f, 1.0f}}, {{200, 200, 255, 255}, {-2.3f, 0.0f, 1.0f}},
      {{40, 40, 200, 255}, {-2.3f, 1.8f, 1.0f}},   {{40, 40, 120, 255}, {-2.6f, 1.8f, 1.0f}}};
  glInterleavedArrays(GL_C4UB_V3F, sizeof(post[0]), post);
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) glArrayElement(k);
  glEnd();
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  gltest_check("vertex_arrays");
  return gltest_close(&t, out);
}
