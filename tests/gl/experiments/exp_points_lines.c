/* Experiment: the pixels that points (glPointSize) and lines (glLineWidth) cover, printed as maps
 * in GL window coordinates (y up, the top row printed first). */
#include "../programs/gltest.h"

enum { W = 24, H = 16 };
static unsigned char *pixels;

static void show(const char *what) {
  glFinish();
  printf("%s\n", what);
  for (int y = H - 1; y >= 0; --y) {
    printf("  y=%2d ", y);
    for (int x = 0; x < W; ++x) putchar(pixels[(y * W + x) * 4] ? '#' : '.');
    putchar('\n');
  }
  printf("       x=0 at the left\n");
}

static void point(double size, double x, double y) {
  char what[96];
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize((float)size);
  glBegin(GL_POINTS);
  glVertex2d(x, y);
  glEnd();
  snprintf(what, sizeof what, "point size %g at (%g, %g)", size, x, y);
  show(what);
}

static void line(double width, double x0, double y0, double x1, double y1) {
  char what[96];
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth((float)width);
  glBegin(GL_LINES);
  glVertex2d(x0, y0), glVertex2d(x1, y1);
  glEnd();
  snprintf(what, sizeof what, "line width %g from (%g, %g) to (%g, %g)", width, x0, y0, x1, y1);
  show(what);
}

int main(void) {
  gltest t = gltest_open(W, H, 0);
  pixels = t.pixels;
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glColor3f(1, 1, 1);
  point(1, 5.5, 5.5), point(1, 5.0, 5.0), point(1, 5.9, 5.2);
  point(2, 5.5, 5.5), point(2, 5.0, 5.0), point(2, 5.3, 5.7);
  point(3, 5.5, 5.5), point(3, 5.0, 5.0);
  point(4, 5.0, 5.0), point(4, 5.5, 5.5), point(5, 10.5, 7.5), point(6, 10.2, 7.7);
  /* Width 1: x-major, y-major and diagonal, and the end points (half-open?). */
  line(1, 2.5, 3.5, 12.5, 3.5), line(1, 2.0, 3.0, 12.0, 3.0), line(1, 3.5, 1.5, 3.5, 12.5);
  line(1, 2.5, 2.5, 12.5, 12.5), line(1, 2.2, 2.7, 20.6, 9.1), line(1, 20.6, 9.1, 2.2, 2.7);
  /* Wide lines. */
  line(2, 2.5, 5.5, 18.5, 5.5), line(3, 2.5, 5.5, 18.5, 5.5), line(3, 2.0, 5.0, 18.0, 5.0);
  line(3, 5.5, 2.5, 5.5, 13.5), line(3, 2.5, 2.5, 14.5, 10.5), line(4, 2.5, 2.5, 14.5, 10.5);
  return gltest_close(&t, "/dev/null");
}
