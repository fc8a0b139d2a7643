/* Experiment: how the renderer splits GL_QUADS, GL_QUAD_STRIP and GL_POLYGON into triangles (smooth
 * colours read back against each candidate split), and which vertex's colour flat shading uses. */
#include "../programs/gltest.h"
#include <math.h>

enum { W = 128, H = 128 };
static unsigned char *pixels;

static void setup(void) {
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
}

static double cross(const double *a, const double *b, double px, double py) {
  return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

/* The red channel that triangle (a, b, c) with red values (ra, rb, rc) gives at (px, py), or -1 outside. */
static double interpolate(const double *a, const double *b, const double *c, double ra, double rb, double rc, double px,
                          double py) {
  double area = cross(a, b, c[0], c[1]);
  double wa = cross(b, c, px, py) / area, wb = cross(c, a, px, py) / area, wc = cross(a, b, px, py) / area;
  if (wa < 0 || wb < 0 || wc < 0) return -1;
  return 255.0 * (wa * ra + wb * rb + wc * rc);
}

/* Smooth red values on a convex polygon v[0..n-1] drawn as `mode` with the vertices in `order`;
 * prints the mean error of "fan from vertex k" for every k, over the pixel centres inside. */
static void split(const char *what, GLenum mode, double v[][2], const double *red, int n, const int *order) {
  glShadeModel(GL_SMOOTH);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(mode);
  for (int i = 0; i < n; ++i) glColor3f((float)red[order[i]], 0, 0), glVertex2d(v[order[i]][0], v[order[i]][1]);
  glEnd();
  glFinish();
  printf("%s: mean |error| of each split, fan from polygon vertex k (vertices counter-clockwise):\n", what);
  for (int k = 0; k < n; ++k) {
    double sum = 0;
    long count = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int i = 1; i + 1 < n; ++i) {
          int a = k, b = (k + i) % n, c = (k + i + 1) % n;
          double p = interpolate(v[a], v[b], v[c], red[a], red[b], red[c], x + 0.5, y + 0.5);
          if (p < 0) continue;
          sum += fabs(p - pixels[(y * W + x) * 4]), ++count;
          break;
        }
    printf("  fan from v%d (diagonals from v%d): %.2f over %ld pixels\n", k, k, count ? sum / count : -1.0, count);
  }
}

/* Flat shading: vertex i has red 20 * (i + 1); prints the vertex whose colour each probe point has. */
static void provoking(const char *what, GLenum mode, const double (*v)[2], int n, const double (*probe)[2], int probes) {
  glShadeModel(GL_FLAT);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(mode);
  for (int i = 0; i < n; ++i) glColor3ub((GLubyte)(20 * (i + 1)), 0, 0), glVertex2d(v[i][0], v[i][1]);
  glEnd();
  glFinish();
  printf("%-16s flat colour at each probe is vertex:", what);
  for (int p = 0; p < probes; ++p) {
    int r = pixels[((int)probe[p][1] * W + (int)probe[p][0]) * 4];
    printf(" %d", r % 20 == 0 && r ? r / 20 - 1 : -1);
  }
  printf("\n");
}

int main(void) {
  gltest t = gltest_open(W, H, 0);
  pixels = t.pixels;
  setup();
  /* A quad: bright v0, dark others. */
  double quad[4][2] = {{10, 12}, {110, 8}, {118, 115}, {6, 100}};
  const double quad_red[4] = {1.0, 0.0, 0.3, 0.0};
  const int identity[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  split("GL_QUADS v0 v1 v2 v3", GL_QUADS, quad, quad_red, 4, identity);
  /* The same quad as a quad strip: strip order v0 v1 v3 v2 is the polygon v0 v1 v2 v3. */
  const int strip_order[4] = {0, 1, 3, 2};
  split("GL_QUAD_STRIP s0 s1 s2 s3 = polygon v0 v1 v3 v2 (s2 = v3, s3 = v2)", GL_QUAD_STRIP, quad, quad_red, 4, strip_order);
  /* A convex hexagon. */
  double hex[6][2];
  double hex_red[6] = {1.0, 0.0, 0.5, 0.0, 0.8, 0.1};
  for (int i = 0; i < 6; ++i) hex[i][0] = 64 + 55 * cos(0.3 + i * 1.0471976), hex[i][1] = 64 + 50 * sin(0.3 + i * 1.0471976);
  split("GL_POLYGON of six", GL_POLYGON, hex, hex_red, 6, identity);

  /* Provoking vertices. */
  static const double tris[6][2] = {{10, 10}, {60, 10}, {30, 60}, {70, 20}, {120, 20}, {90, 80}};
  static const double tris_probe[2][2] = {{33, 27}, {93, 40}};
  provoking("GL_TRIANGLES", GL_TRIANGLES, tris, 6, tris_probe, 2);
  static const double strip[5][2] = {{10, 10}, {30, 80}, {50, 10}, {70, 80}, {90, 10}};
  static const double strip_probe[3][2] = {{30, 33}, {50, 57}, {70, 33}};
  provoking("GL_TRIANGLE_STRIP", GL_TRIANGLE_STRIP, strip, 5, strip_probe, 3);
  static const double fan[5][2] = {{64, 10}, {120, 60}, {90, 110}, {40, 110}, {8, 60}};
  static const double fan_probe[3][2] = {{91, 60}, {65, 77}, {37, 60}};
  provoking("GL_TRIANGLE_FAN", GL_TRIANGLE_FAN, fan, 5, fan_probe, 3);
  static const double quads[8][2] = {{10, 10}, {60, 10}, {60, 60}, {10, 60}, {70, 70}, {120, 70}, {120, 120}, {70, 120}};
  static const double quads_probe[4][2] = {{45, 20}, {20, 45}, {105, 80}, {80, 105}};
  provoking("GL_QUADS", GL_QUADS, quads, 8, quads_probe, 4);
  static const double qstrip[6][2] = {{10, 10}, {10, 60}, {60, 10}, {60, 60}, {110, 10}, {110, 60}};
  static const double qstrip_probe[4][2] = {{22, 40}, {45, 20}, {72, 40}, {95, 20}};
  provoking("GL_QUAD_STRIP", GL_QUAD_STRIP, qstrip, 6, qstrip_probe, 4);
  static const double poly[5][2] = {{64, 10}, {120, 60}, {90, 110}, {40, 110}, {8, 60}};
  provoking("GL_POLYGON", GL_POLYGON, poly, 5, fan_probe, 3);
  static const double lines[4][2] = {{10, 20.5}, {100, 20.5}, {10, 40.5}, {100, 40.5}};
  static const double lines_probe[2][2] = {{50, 20}, {50, 40}};
  provoking("GL_LINES", GL_LINES, lines, 4, lines_probe, 2);
  static const double lstrip[3][2] = {{10, 20.5}, {60, 20.5}, {110, 20.5}};
  static const double lstrip_probe[2][2] = {{30, 20}, {90, 20}};
  provoking("GL_LINE_STRIP", GL_LINE_STRIP, lstrip, 3, lstrip_probe, 2);
  static const double lloop[3][2] = {{10, 20.5}, {110, 20.5}, {110, 90.5}};
  static const double lloop_probe[3][2] = {{60, 20}, {110, 50}, {60, 55}};
  provoking("GL_LINE_LOOP", GL_LINE_LOOP, lloop, 3, lloop_probe, 3);
  return gltest_close(&t, "/dev/null");
}
