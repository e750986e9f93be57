// Small PNG plots on cairo for the paper's figures: line plots (velocity histories, log-log
// strength against crack length, Pareto fronts), vertically stacked panels sharing a time
// axis, and DEM scenes (disks, bonds as segments, shaded regions) at equal aspect.
//
// Every writer renders in memory, writes a temporary file in the target's directory and
// renames it over the target, so a failure leaves no partial PNG; failures throw
// std::runtime_error naming the path. Non-finite points, and non-positive ones on a log
// axis, are skipped (a line breaks there); a plot with nothing to draw says "no data".
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace granlab::plot {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
};
inline constexpr int kPaletteSize = 8;
// Eight distinct colours (blue, orange, green, red, purple, brown, pink, grey); any int
// is taken modulo kPaletteSize.
Rgb palette(int index);

struct Series {
  enum class Style { Line, Dashed, Markers, LineMarkers };
  std::vector<double> x{}, y{};
  std::string label{};  // empty: not in the legend
  Style style = Style::Line;
  int color = -1;  // palette index; -1: the next unused one in the plot
};

struct Axes {
  std::string title{}, xlabel{}, ylabel{};
  bool logx = false, logy = false;
  std::optional<double> xmin{}, xmax{}, ymin{}, ymax{};  // unset: from the data
};

// One plot. Ticks at 1-2-5 steps on linear axes (with a common "x10^n" factor when the
// numbers are very large or small); on log axes at decades with minor ticks at 2..9, the
// labels plain numbers within 10^-2..10^3 and 10^k otherwise, 2 and 5 labelled too on
// short axes. Labelled series get a legend in the corner where it hides the least data.
void line_plot(const std::string& png_path, const Axes& axes, const std::vector<Series>& series,
               int width_px = 900, int height_px = 600);

// Panels stacked top to bottom sharing one x range (the union of the panels' data, or the
// first explicit xmin/xmax found); x tick labels and the x label (the last panel's) at the
// bottom only; each panel's Axes::title is written inside its top-left corner. The image is
// width_px by panels_height_px(panels.size(), height_px_per_panel).
void panels_plot(const std::string& png_path, const std::string& title,
                 const std::vector<std::pair<Axes, std::vector<Series>>>& panels, int width_px = 900,
                 int height_px_per_panel = 180);
int panels_height_px(std::size_t n_panels, int height_px_per_panel);

struct Disk {
  double x, y, r;
  int color = 0;
  bool filled = false;
};
struct Segment {
  double x0, y0, x1, y1;
  int color = 0;
  double width_px = 1;
};
struct Band {  // a horizontal strip y0 <= y <= y1 across the scene, drawn translucent
  double y0, y1;
  int color;
};

// A scene in world coordinates at equal aspect (the height follows from the scene's
// extent; between 150 and 4 * width_px pixels); bands first, then disks, then segments on
// top (so bonds between centres stay visible over filled disks).
void scene_plot(const std::string& png_path, const std::string& title, const std::vector<Disk>& disks,
                const std::vector<Segment>& segments, const std::vector<Band>& shaded_bands = {},
                int width_px = 900);

// Where line_plot draws its data rectangle, in pixels [x0, x1) x [y0, y1) from the top
// left, for annotations and tests.
struct PixelRect {
  int x0, y0, x1, y1;
};
PixelRect line_plot_area(int width_px, int height_px);

}  // namespace granlab::plot
