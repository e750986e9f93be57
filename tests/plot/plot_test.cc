// The plots are checked by reading the PNGs back with cairo and looking at pixels: data
// must land where the axes say, in the colour the palette says.
#include "plot/plot.h"

#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace granlab::plot {
namespace {

namespace fs = std::filesystem;

// cairo keeps font faces (fontconfig patterns) cached for the process; release them at the
// end so a sanitizer build's leak check sees only leaks of our own.
class CairoCaches : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    FcFini();
  }
};
const auto* const kCairoCaches = ::testing::AddGlobalTestEnvironment(new CairoCaches);

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "granlab_plot_test.XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {  // GRANLAB_KEEP_PLOTS=1 keeps the PNGs to look at
    if (!getenv("GRANLAB_KEEP_PLOTS")) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

struct Image {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s{nullptr, &cairo_surface_destroy};
  int w = 0, h = 0;
  // 0..255 per channel.
  void rgb(int x, int y, int& r, int& g, int& b) const {
    const auto* row = cairo_image_surface_get_data(s.get()) + y * cairo_image_surface_get_stride(s.get());
    const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(row)[x];
    r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
  }
  // Within `tol` per channel of `c` blended over white with opacity `alpha`.
  bool is(int x, int y, const Rgb& c, double alpha = 1.0, int tol = 25) const {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    int r, g, b;
    rgb(x, y, r, g, b);
    auto near = [&](int v, double want) { return std::abs(v - 255.0 * (alpha * want + 1.0 - alpha)) <= tol; };
    return near(r, c.r) && near(g, c.g) && near(b, c.b);
  }
  bool white(int x, int y) const {
    int r, g, b;
    rgb(x, y, r, g, b);
    return r == 255 && g == 255 && b == 255;
  }
};

// Reads a PNG back; fails the test unless it has the PNG signature and decodes.
Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  Image img;
  img.s.reset(cairo_image_surface_create_from_png(path.c_str()));
  EXPECT_EQ(cairo_surface_status(img.s.get()), CAIRO_STATUS_SUCCESS) << path;
  cairo_surface_flush(img.s.get());
  img.w = cairo_image_surface_get_width(img.s.get());
  img.h = cairo_image_surface_get_height(img.s.get());
  return img;
}

TEST_F(PlotTest, LinePlotIsAValidPngOfTheStatedSize) {
  const Series s{{0, 1, 2}, {0, 1, 4}, "y = x^2"};
  line_plot(path("a.png"), {"title", "x", "y"}, {s});
  line_plot(path("b.png"), {"title", "x", "y"}, {s}, 640, 400);
  const Image a = read_png(path("a.png")), b = read_png(path("b.png"));
  EXPECT_EQ(a.w, 900);
  EXPECT_EQ(a.h, 600);
  EXPECT_EQ(b.w, 640);
  EXPECT_EQ(b.h, 400);
}

TEST_F(PlotTest, HorizontalLineLandsInItsRowAcrossThePlotArea) {
  Axes axes;
  axes.xmin = 0, axes.xmax = 1, axes.ymin = 0, axes.ymax = 1;
  line_plot(path("h.png"), axes, {Series{{0, 1}, {0.5, 0.5}}});
  const Image img = read_png(path("h.png"));
  const PixelRect a = line_plot_area(900, 600);
  const int row = static_cast<int>(std::floor(a.y1 + 0.5 * (a.y0 - a.y1)));  // y = 0.5
  // A 2 px line centred on that pixel edge covers rows row-1 and row.
  for (int x = a.x0 + 2; x < a.x1 - 2; ++x) {
    EXPECT_TRUE(img.is(x, row, palette(0)) || img.is(x, row - 1, palette(0))) << "x " << x;
    EXPECT_TRUE(img.white(x, row - 40) && img.white(x, row + 40)) << "x " << x;  // nothing else drawn
  }
}

TEST_F(PlotTest, PaletteIsAssignedInOrderAndExplicitColoursAreKept) {
  Axes axes;
  axes.xmin = 0, axes.xmax = 1, axes.ymin = 0, axes.ymax = 1;
  std::vector<Series> s = {{{0, 1}, {0.2, 0.2}}, {{0, 1}, {0.5, 0.5}, "", Series::Style::Line, 3},
                           {{0, 1}, {0.8, 0.8}}};
  line_plot(path("c.png"), axes, s);
  const Image img = read_png(path("c.png"));
  const PixelRect a = line_plot_area(900, 600);
  const int xc = (a.x0 + a.x1) / 2;
  auto row = [&](double y) { return static_cast<int>(std::floor(a.y1 + y * (a.y0 - a.y1))); };
  auto hit = [&](double y, int colour) { return img.is(xc, row(y), palette(colour)) || img.is(xc, row(y) - 1, palette(colour)); };
  EXPECT_TRUE(hit(0.2, 0));  // first automatic colour
  EXPECT_TRUE(hit(0.5, 3));  // explicit
  EXPECT_TRUE(hit(0.8, 1));  // explicit colours do not use up the automatic sequence
}

TEST_F(PlotTest, LogAxesSkipNonPositivePointsAndRangeFromTheRest) {
  // (1,1)-(10,10)-(100,100) on log-log is one straight diagonal; the points at x = -1 and
  // x = 0 must neither be drawn nor widen the automatic range.
  Axes axes;
  axes.logx = axes.logy = true;
  line_plot(path("log.png"), axes, {Series{{-1, 1, 10, 100, 0}, {3, 1, 10, 100, 7}}});
  const Image img = read_png(path("log.png"));
  const PixelRect a = line_plot_area(900, 600);
  // x: no padding for lines, [1, 100]; y: 5 % of the 2-decade span each side.
  auto px = [&](double x) { return a.x0 + std::log10(x) / 2.0 * (a.x1 - a.x0); };
  auto py = [&](double y) { return a.y1 - (std::log10(y) + 0.1) / 2.2 * (a.y1 - a.y0); };
  const double x0 = px(1), y0 = py(1), x1 = px(100), y1 = py(100);
  const double len = std::hypot(x1 - x0, y1 - y0);
  int on_line = 0, left_end = 0, right_end = 0;
  for (int y = a.y0 + 1; y < a.y1 - 1; ++y)
    for (int x = a.x0 + 1; x < a.x1 - 1; ++x) {
      if (!img.is(x, y, palette(0), 1.0, 90)) continue;  // anti-aliased edges included
      const double dist = std::abs((x1 - x0) * (y0 - (y + 0.5)) - (x0 - (x + 0.5)) * (y1 - y0)) / len;
      EXPECT_LT(dist, 2.5) << "stray pixel at " << x << "," << y;
      ++on_line;
      left_end += x < a.x0 + 6;
      right_end += x > a.x1 - 7;
    }
  EXPECT_GT(on_line, 700);  // the diagonal is ~860 px long
  EXPECT_GT(left_end, 0);
  EXPECT_GT(right_end, 0);
}

TEST_F(PlotTest, NonFiniteAndEmptyDataDoNotCrash) {
  const double nan = std::nan(""), inf = INFINITY;
  line_plot(path("nan.png"), {}, {Series{{0, nan, 2, 3, inf}, {1, 2, nan, 3, 4}, "x", Series::Style::LineMarkers}});
  read_png(path("nan.png"));
  line_plot(path("empty.png"), {"empty"}, {});
  line_plot(path("empty_series.png"), {"", "", "", true, true}, {Series{{0, -1}, {-2, 0}, "none"}});
  for (const char* name : {"empty.png", "empty_series.png"}) {
    const Image img = read_png(path(name));
    // The "no data" note sits at the centre of the plot area.
    const PixelRect a = line_plot_area(900, 600);
    int dark = 0;
    for (int y = (a.y0 + a.y1) / 2 - 10; y < (a.y0 + a.y1) / 2 + 10; ++y)
      for (int x = (a.x0 + a.x1) / 2 - 40; x < (a.x0 + a.x1) / 2 + 40; ++x) dark += !img.white(x, y);
    EXPECT_GT(dark, 50) << name;
  }
  panels_plot(path("no_panels.png"), "none", {});
  EXPECT_EQ(read_png(path("no_panels.png")).h, panels_height_px(0, 180));
  scene_plot(path("no_scene.png"), "none", {}, {});
  read_png(path("no_scene.png"));
}

TEST_F(PlotTest, LegendShowsLabelledSeries) {
  Axes axes;
  axes.xmin = 0, axes.xmax = 1, axes.ymin = 0, axes.ymax = 1;
  line_plot(path("legend.png"), axes, {Series{{0, 1}, {0.1, 0.1}, "dem", Series::Style::Line, 5}});
  const Image img = read_png(path("legend.png"));
  const PixelRect a = line_plot_area(900, 600);
  int in_legend = 0;
  for (int y = a.y0; y < a.y0 + 60; ++y)
    for (int x = (a.x0 + a.x1) / 2; x < a.x1; ++x) in_legend += img.is(x, y, palette(5));
  EXPECT_GT(in_legend, 20);  // the legend's sample line, far from the data at y = 0.1
}

TEST_F(PlotTest, PanelsStackTopToBottomAndShareTheXRange) {
  std::vector<std::pair<Axes, std::vector<Series>>> panels;
  for (int i = 0; i < 3; ++i) {
    Axes axes{"region " + std::to_string(i + 1), "t", "v"};
    axes.ymin = 0, axes.ymax = 2;
    // The middle panel's data cover only half the shared x range.
    panels.push_back({axes, {Series{{0, i == 1 ? 0.5 : 1.0}, {1, 1}, "", Series::Style::Line, i}}});
  }
  panels_plot(path("panels.png"), "three", panels, 900, 180);
  const Image img = read_png(path("panels.png"));
  ASSERT_EQ(img.w, 900);
  ASSERT_EQ(img.h, panels_height_px(3, 180));
  double row[3] = {0, 0, 0};
  int x_max[3] = {0, 0, 0}, count[3] = {0, 0, 0};
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      for (int i = 0; i < 3; ++i)
        if (img.is(x, y, palette(i), 1.0, 10)) row[i] += y, ++count[i], x_max[i] = std::max(x_max[i], x);
  for (int i = 0; i < 3; ++i) ASSERT_GT(count[i], 100) << "panel " << i;
  for (int i = 0; i < 3; ++i) row[i] /= count[i];
  // Panels are one panel height apart (the outer panels lack a half gap: 5 px slack).
  EXPECT_NEAR(row[1] - row[0], 180, 5);
  EXPECT_NEAR(row[2] - row[1], 180, 5);
  // x = 1 ends at the same pixel in panels 1 and 3; x = 0.5 halfway along in panel 2.
  EXPECT_NEAR(x_max[0], x_max[2], 1);
  const PixelRect a = line_plot_area(900, 600);  // same left and right margins
  EXPECT_NEAR(x_max[1], 0.5 * (a.x0 + x_max[0]), 2);
}

TEST_F(PlotTest, SceneHasEqualAspectDisksBondsAndBands) {
  // Two filled disks ten radii apart, a bond between them, a band through their centres.
  const std::vector<Disk> disks = {{0, 0, 1, 1, true}, {10, 0, 1, 3, true}};
  const std::vector<Segment> bonds = {{1, 0, 9, 0, 7, 3}};
  const std::vector<Band> bands = {{-0.5, 0.5, 2}};
  scene_plot(path("scene.png"), "scene", disks, bonds, bands);
  const Image img = read_png(path("scene.png"));
  ASSERT_EQ(img.w, 900);
  // Filled disks: the palette colour at 55 % over white, the band's tint included.
  struct Blob {
    double sx = 0, sy = 0;
    int n = 0, x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  } blob[2];
  const int colour[2] = {1, 3};
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      for (int i = 0; i < 2; ++i)
        if (img.is(x, y, palette(colour[i]), 0.6, 30)) {
          Blob& b = blob[i];
          b.sx += x, b.sy += y, ++b.n;
          b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
        }
  ASSERT_GT(blob[0].n, 100);
  ASSERT_GT(blob[1].n, 100);
  const double diameter = blob[0].x1 - blob[0].x0 + 1;
  EXPECT_NEAR(blob[0].y1 - blob[0].y0 + 1, diameter, 2.0);  // equal aspect: round disks
  const double cx0 = blob[0].sx / blob[0].n, cx1 = blob[1].sx / blob[1].n;
  const double cy0 = blob[0].sy / blob[0].n, cy1 = blob[1].sy / blob[1].n;
  EXPECT_NEAR(cy0, cy1, 1.0);
  EXPECT_NEAR((cx1 - cx0) / diameter, 5.0, 0.1);  // centres 10 apart, diameter 2
  // The bond runs between the disks at their centres' height; the band tints above it.
  const int xm = static_cast<int>((cx0 + cx1) / 2), ym = static_cast<int>(cy0);
  EXPECT_TRUE(img.is(xm, ym, palette(7), 1.0, 30));
  EXPECT_TRUE(img.is(xm, ym - static_cast<int>(0.15 * diameter), palette(2), 0.18, 8));  // y = 0.3
  EXPECT_TRUE(img.white(xm, ym - static_cast<int>(0.4 * diameter)));  // y = 0.8, outside the band
}

TEST_F(PlotTest, FailureNamesThePathAndLeavesNoPartialFile) {
  const std::string bad = path("missing_dir/x.png");
  try {
    line_plot(bad, {}, {});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(scene_plot(bad, "", {}, {}), std::runtime_error);
  EXPECT_THROW(panels_plot(bad, "", {}), std::runtime_error);
  // A successful write, twice over the same target, leaves just the target behind.
  line_plot(path("ok.png"), {}, {Series{{0, 1}, {0, 1}}});
  line_plot(path("ok.png"), {}, {Series{{0, 1}, {1, 0}}});
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  read_png(path("ok.png"));
}

}  // namespace
}  // namespace granlab::plot
