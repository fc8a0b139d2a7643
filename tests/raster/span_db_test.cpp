// The span database: clipping against nearer spans, splitting what a span hides, depth
// crossings, ties, merging, and the overflow policy.
#include <gtest/gtest.h>

#include "raster/csim.hpp"

namespace {

using C = tailor::raster::ir_config;
using V = hls::value_domain;
using entry = tailor::raster::db_entry<C, V>;

// A span of triangle `tri` over [x0, x1] with depth q(x) = c + m x (raw plane units).
entry span_of(int x0, int x1, int tri, long long c, long long m = 0) {
  entry e;
  e.x0 = hls::uint<C::x_bits>(x0);
  e.x1 = hls::uint<C::x_bits>(x1);
  e.tri = hls::uint<C::triangle_bits>(tri);
  e.depth.c = hls::from_raw<tailor::raster::attribute_value<C>>(hls::sint<tailor::raster::formats<C>::plane>(c));
  e.depth.m = hls::from_raw<tailor::raster::attribute_gradient<C>>(hls::sint<tailor::raster::formats<C>::gradient>(m));
  return e;
}

struct piece {
  int x0, x1, tri;
  bool operator==(const piece&) const = default;
};

std::vector<piece> contents(const tailor::raster::line_db<C>& db) {
  std::vector<piece> out;
  for (int i = 0; i < db.count; ++i) {
    const auto& e = db.entry[static_cast<std::size_t>(i)];
    out.push_back({static_cast<int>(e.x0.to_uint64()), static_cast<int>(e.x1.to_uint64()), static_cast<int>(e.tri.to_uint64())});
  }
  return out;
}

constexpr int bg = static_cast<int>(tailor::raster::background_id<C>);

std::ostream& operator<<(std::ostream& os, const piece& p) { return os << "[" << p.x0 << "," << p.x1 << ":" << p.tri << "]"; }

}  // namespace

TEST(SpanDb, ClearIsOneBackgroundEntry) {
  tailor::raster::line_db<C> db;
  db.clear();
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 127, bg}}));
}

TEST(SpanDb, NearerSpanSplitsWhatItHides) {
  tailor::raster::line_db<C> db;
  db.clear();
  ASSERT_TRUE(db.insert(span_of(10, 100, 1, 1000)));
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 9, bg}, {10, 100, 1}, {101, 127, bg}}));
  ASSERT_TRUE(db.insert(span_of(40, 60, 2, 2000)));  // nearer: splits span 1
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 9, bg}, {10, 39, 1}, {40, 60, 2}, {61, 100, 1}, {101, 127, bg}}));
  ASSERT_TRUE(db.insert(span_of(0, 127, 3, 500)));  // farther than both: only the background goes
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 9, 3}, {10, 39, 1}, {40, 60, 2}, {61, 100, 1}, {101, 127, 3}}));
}

TEST(SpanDb, CrossingDepthsSplitAtTheCrossing) {
  tailor::raster::line_db<C> db;
  db.clear();
  // Span 1: constant depth 1000. Span 2: depth 1000 + 100 (x - 50): in front right of x = 50.
  ASSERT_TRUE(db.insert(span_of(0, 127, 1, 1000)));
  ASSERT_TRUE(db.insert(span_of(20, 90, 2, 1000 - 100 * 50, 100)));
  // At x = 50 the depths are equal: the span already there stays in front.
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 50, 1}, {51, 90, 2}, {91, 127, 1}}));
  // And the other way round: nearer on the left.
  tailor::raster::line_db<C> other;
  other.clear();
  ASSERT_TRUE(other.insert(span_of(0, 127, 1, 1000)));
  ASSERT_TRUE(other.insert(span_of(20, 90, 2, 1000 + 100 * 70, -100)));
  EXPECT_EQ(contents(other), (std::vector<piece>{{0, 19, 1}, {20, 69, 2}, {70, 127, 1}}));
}

TEST(SpanDb, EqualDepthKeepsTheFirstAndNeighboursMerge) {
  tailor::raster::line_db<C> db;
  db.clear();
  ASSERT_TRUE(db.insert(span_of(0, 63, 1, 1000)));
  ASSERT_TRUE(db.insert(span_of(0, 63, 2, 1000)));  // a tie: the first one stays
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 63, 1}, {64, 127, bg}}));
  ASSERT_TRUE(db.insert(span_of(64, 127, 1, 1000)));  // the same triangle continues: one entry
  EXPECT_EQ(contents(db), (std::vector<piece>{{0, 127, 1}}));
}

TEST(SpanDb, FullDatabaseDropsTheSpanAndSaysSo) {
  tailor::raster::line_db<C> db;
  db.clear();
  // One-pixel spans on the background, every other pixel: two entries each.
  int accepted = 0;
  for (int x = 0; x < 128 && db.insert(span_of(x, x, 1 + x, 1000 + x)); x += 2) ++accepted;
  EXPECT_EQ(accepted, C::db_entries / 2);
  EXPECT_EQ(db.count, C::db_entries);
  const auto before = contents(db);
  EXPECT_FALSE(db.insert(span_of(101, 101, 500, 9000)));  // would split an entry: dropped
  EXPECT_EQ(contents(db), before);                         // nothing lost or overwritten
  EXPECT_TRUE(db.insert(span_of(0, 0, 501, 9000)));        // replaces a whole entry: fits
  EXPECT_EQ(db.count, C::db_entries);
  EXPECT_EQ(contents(db).front(), (piece{0, 0, 501}));
}

TEST(SpanDb, OverflowIsCountedByTheRenderer) {
  // A frame of 128 one-pixel-wide vertical slivers: line databases overflow, the dropped
  // spans are counted, and every pixel is still filled exactly once.
  tailor::raster::frame_job<C> job;
  job.constants.sky = hls::uint<14>(100);
  for (int i = 0; i < 128; ++i) {
    tailor::raster::input_triangle<C, V> t;
    const long long x = i * 64 + 16;  // sub-pixels
    t.v0.x = hls::sint<C::coord_bits>(x);
    t.v0.y = hls::sint<C::coord_bits>(0);
    t.v1.x = hls::sint<C::coord_bits>(x + 40);
    t.v1.y = hls::sint<C::coord_bits>(128 * 64);
    t.v2.x = hls::sint<C::coord_bits>(x + 48);
    t.v2.y = hls::sint<C::coord_bits>(0);
    for (auto* v : {&t.v0, &t.v1, &t.v2}) {
      v->a[tailor::raster::attr_q] = hls::sint<26>(1000 + (i % 2) * 500000);
      v->a[tailor::raster::attr_intensity] = hls::sint<26>(8000);
    }
    job.triangles.push_back(t);
  }
  tailor::raster::csim<C> sim;
  std::vector<std::uint16_t> frame;
  const auto n = sim.render(job, frame);
  EXPECT_GT(n.spans_dropped, 0);
  EXPECT_EQ(n.db_peak, C::db_entries);
  EXPECT_EQ(n.pixels, C::width * C::height);
}
