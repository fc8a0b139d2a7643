/* Experiment: which pixels whose centre lies exactly on a triangle's edge does the renderer draw?
 * Draws random triangles with vertices on a half-pixel grid (so that edges pass through centres),
 * both windings, and tallies the on-edge centres drawn by the edge's direction (GL window, y up). */
#include "../programs/gltest.h"

enum { W = 64, H = 64 };

/* Edge categories, named for the side of the triangle the edge is on. */
enum { LEFT, RIGHT, BOTTOM, TOP, CATEGORIES };
static const char *category_name[CATEGORIES] = {"left (interior to its right, not horizontal)",
                                                "right (interior to its left, not horizontal)",
                                                "bottom (horizontal, interior above)", "top (horizontal, interior below)"};
static long drawn[CATEGORIES], total[CATEGORIES];
static long inside_missed, outside_drawn, two_edges_drawn, two_edges_total;
static long vertex_drawn[CATEGORIES][CATEGORIES], vertex_total[CATEGORIES][CATEGORIES]; /* by its edges */
static const char *short_name[CATEGORIES] = {"left", "right", "bottom", "top"};

static unsigned rng = 12345u;
static int rnd(int n) { rng = rng * 1103515245u + 12345u; return (int)((rng >> 16) % (unsigned)n); }

/* Twice the signed area of (a, b, p): > 0 when p is left of a->b. Exact for half-integer inputs. */
static double edge(const double *a, const double *b, double px, double py) {
  return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

static void one_triangle(double v[3][2]) {
  double area = edge(v[0], v[1], v[2][0], v[2][1]);
  if (area == 0.0) return;
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) glVertex2d(v[i][0], v[i][1]);
  glEnd();
  glFinish();
}

static unsigned char *pixels;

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
  for (int n = 0; n < 3000; ++n) {
    double v[3][2];
    for (int i = 0; i < 3; ++i) v[i][0] = 4 + 0.5 * rnd(2 * (W - 8)), v[i][1] = 4 + 0.5 * rnd(2 * (H - 8));
    if (n % 4 == 0) v[1][1] = v[0][1]; /* often a horizontal edge */
    if (n % 4 == 1) v[2][0] = v[1][0]; /* often a vertical edge */
    double area = edge(v[0], v[1], v[2][0], v[2][1]);
    if (area == 0.0) continue;
    one_triangle(v);
    /* Orient the edges counter-clockwise for the classification (the drawing kept the winding). */
    int order[3] = {0, 1, 2};
    if (area < 0) order[1] = 2, order[2] = 1;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        double px = x + 0.5, py = y + 0.5;
        int on = 0, out = 0, cats[3], ncat = 0;
        for (int k = 0; k < 3; ++k) {
          const double *a = v[order[k]], *b = v[order[(k + 1) % 3]];
          double e = edge(a, b, px, py);
          if (e < 0) out = 1;
          else if (e == 0) {
            ++on;
            double dx = b[0] - a[0], dy = b[1] - a[1];
            cats[ncat++] = dy == 0 ? (dx > 0 ? BOTTOM : TOP) : (dy < 0 ? LEFT : RIGHT);
          }
        }
        int is_drawn = pixels[(y * W + x) * 4] != 0;
        if (out) { outside_drawn += is_drawn; continue; }
        if (on == 0) { inside_missed += !is_drawn; continue; }
        if (on == 2) { /* both edges through the centre: at their shared vertex when it is the centre */
          int at_vertex = 0;
          for (int k = 0; k < 3; ++k) at_vertex |= v[k][0] == px && v[k][1] == py;
          if (at_vertex) {
            int a = cats[0] < cats[1] ? cats[0] : cats[1], b = cats[0] < cats[1] ? cats[1] : cats[0];
            ++vertex_total[a][b], vertex_drawn[a][b] += is_drawn;
            continue;
          }
        }
        if (on >= 2) { ++two_edges_total, two_edges_drawn += is_drawn; continue; }
        ++total[cats[0]], drawn[cats[0]] += is_drawn;
      }
  }
  printf("centres strictly inside but not drawn: %ld; strictly outside but drawn: %ld\n", inside_missed, outside_drawn);
  for (int c = 0; c < CATEGORIES; ++c)
    printf("centre exactly on a %-46s edge: drawn %ld of %ld\n", category_name[c], drawn[c], total[c]);
  for (int a = 0; a < CATEGORIES; ++a)
    for (int b = a; b < CATEGORIES; ++b)
      if (vertex_total[a][b])
        printf("centre exactly on a vertex between a %s and a %s edge: drawn %ld of %ld\n", short_name[a], short_name[b],
               vertex_drawn[a][b], vertex_total[a][b]);
  printf("centre on two edges (not a vertex): drawn %ld of %ld\n", two_edges_drawn, two_edges_total);
  /* Sub-pixel precision: a left edge at x = 10.5 + d (a tall thin rectangle from x = 10.5 + d to
   * 20.25); the centre at x = 10.5 is drawn only while the edge is snapped onto it or left of it. */
  printf("left edge at x = 10.5 + d, is pixel 10 (centre 10.5) drawn?\n");
  static const double d[] = {-1.0 / 256, -1.0 / 1024, 1.0 / 4096, 1.0 / 1024, 1.0 / 600, 1.0 / 512, 1.0 / 400, 1.0 / 256, 1.0 / 200};
  for (unsigned i = 0; i < sizeof d / sizeof d[0]; ++i) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex2d(10.5 + d[i], 8.25), glVertex2d(20.25, 8.25), glVertex2d(20.25, 30.25), glVertex2d(10.5 + d[i], 30.25);
    glEnd();
    glFinish();
    printf("  d = %+.6f (%+8.3f/256 pixel): %s\n", d[i], d[i] * 256, pixels[(16 * W + 10) * 4] ? "drawn" : "not drawn");
  }
  return gltest_close(&t, "/dev/null");
}
