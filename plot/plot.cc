#include "plot/plot.h"
#include "plot/scales.h"

#include <cairo.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

// Under LeakSanitizer: fontconfig (behind cairo's text) keeps its font caches for the life of the
// process by design, and they are reported as leaks at exit. They are not granlab's: suppressed
// here, where every program that draws text links them in.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
#endif

namespace granlab::plot {

using namespace detail;

Rgb palette(int index) {
  // Tableau's first eight: distinct in hue and lightness, legible on white.
  static constexpr Rgb kColors[kPaletteSize] = {
      {0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173}, {0.839, 0.153, 0.157},
      {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}};
  return kColors[((index % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

namespace {

constexpr const char* kFont = "DejaVu Sans";
constexpr double kTickFont = 12, kLabelFont = 14, kTitleFont = 15;
constexpr int kLeft = 82, kRight = 25, kTop = 45, kBottom = 58;

// --- Output -------------------------------------------------------------------------------

struct Canvas {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr;
  Canvas(int w, int h)
      : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, std::max(w, 1), std::max(h, 1)),
                &cairo_surface_destroy),
        cr(cairo_create(surface.get()), &cairo_destroy) {
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_select_font_face(cr.get(), kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
};

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write plot '" + path + "': " + why);
}

// PNG bytes in memory, then a temporary file beside the target, then rename(2), which
// replaces the target atomically: readers see the old file or the whole new one.
void write_png(Canvas& canvas, const std::string& path) {
  cairo_surface_flush(canvas.surface.get());
  if (cairo_status(canvas.cr.get()) != CAIRO_STATUS_SUCCESS)
    fail(path, cairo_status_to_string(cairo_status(canvas.cr.get())));
  std::string bytes;
  const auto append = [](void* out, const unsigned char* data, unsigned int n) {
    static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(data), n);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t st = cairo_surface_write_to_png_stream(canvas.surface.get(), append, &bytes);
  if (st != CAIRO_STATUS_SUCCESS) fail(path, cairo_status_to_string(st));

  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string tmp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(tmp.data());
  if (fd < 0) fail(path, std::strerror(errno));
  const auto abandon = [&](const std::string& why) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, why);
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon(std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) abandon(std::strerror(errno));
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    fail(path, std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, why);
  }
}

// --- Text ---------------------------------------------------------------------------------


double label_width(cairo_t* cr, const Label& l, double size) {
  cairo_text_extents_t e;
  cairo_set_font_size(cr, size);
  cairo_text_extents(cr, l.base.c_str(), &e);
  double w = e.x_advance;
  if (!l.sup.empty()) {
    cairo_set_font_size(cr, 0.72 * size);
    cairo_text_extents(cr, l.sup.c_str(), &e);
    w += e.x_advance + 1;
  }
  return w;
}

// Draws `l` with its anchor at (x, y): ax 0 left, 0.5 centre, 1 right; ay likewise from
// top (0) to baseline (1) using the font's cap height.
void draw_label(cairo_t* cr, const Label& l, double x, double y, double size, double ax, double ay,
                bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  const double w = label_width(cr, l, size);
  const double cap = 0.73 * size;
  const double x0 = x - ax * w, base = y + (1.0 - ay) * cap;
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x0, base);
  cairo_show_text(cr, l.base.c_str());
  if (!l.sup.empty()) {
    double cx, cy;
    cairo_get_current_point(cr, &cx, &cy);
    cairo_set_font_size(cr, 0.72 * size);
    cairo_move_to(cr, cx + 1, base - 0.45 * size);
    cairo_show_text(cr, l.sup.c_str());
  }
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

void draw_text(cairo_t* cr, const std::string& s, double x, double y, double size, double ax, double ay,
               bool bold = false) {
  draw_label(cr, {s, ""}, x, y, size, ax, ay, bold);
}

void draw_vertical_text(cairo_t* cr, const std::string& s, double x, double y, double size) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, s, 0, 0, size, 0.5, 0.5);
  cairo_restore(cr);
}

// --- Drawing ------------------------------------------------------------------------------

void set_color(cairo_t* cr, const Rgb& c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

struct Frame {
  PixelRect area;
  Scale x, y;
};

// Frame, grid-free ticks and tick labels; x labels only when `x_labels`.
void draw_axes(cairo_t* cr, const Frame& f, bool x_labels, double px_per_ytick = 55) {
  const PixelRect& a = f.area;
  const TickSet xt = ticks_for(f.x, a.x1 - a.x0, 95), yt = ticks_for(f.y, a.y1 - a.y0, px_per_ytick);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  for (const Tick& t : xt.ticks) {
    const double px = std::round(f.x(t.value)) + 0.5, len = t.major || !t.label.base.empty() ? 6 : 3.5;
    cairo_move_to(cr, px, a.y1), cairo_line_to(cr, px, a.y1 - len);
    cairo_move_to(cr, px, a.y0), cairo_line_to(cr, px, a.y0 + len);
    if (x_labels && !t.label.base.empty()) draw_label(cr, t.label, px, a.y1 + 7, kTickFont, 0.5, 0);
  }
  for (const Tick& t : yt.ticks) {
    const double py = std::round(f.y(t.value)) + 0.5, len = t.major || !t.label.base.empty() ? 6 : 3.5;
    cairo_move_to(cr, a.x0, py), cairo_line_to(cr, a.x0 + len, py);
    cairo_move_to(cr, a.x1, py), cairo_line_to(cr, a.x1 - len, py);
    if (!t.label.base.empty()) draw_label(cr, t.label, a.x0 - 7, py, kTickFont, 1, 0.5);
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, a.x0 + 0.5, a.y0 + 0.5, a.x1 - a.x0 - 1, a.y1 - a.y0 - 1);
  cairo_stroke(cr);
  if (x_labels && !xt.factor.base.empty()) draw_label(cr, xt.factor, a.x1, a.y1 + 24, kTickFont, 1, 0);
  if (!yt.factor.base.empty()) draw_label(cr, yt.factor, a.x0, a.y0 - 4, kTickFont, 0, 1);
}

void draw_marker(cairo_t* cr, double x, double y) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, 3.5, 0, 2 * M_PI);
}

// Lines break at skipped points; the data are clipped to the frame.
void draw_series(cairo_t* cr, const Frame& f, const Series& s, const Rgb& color) {
  cairo_save(cr);
  cairo_rectangle(cr, f.area.x0, f.area.y0, f.area.x1 - f.area.x0, f.area.y1 - f.area.y0);
  cairo_clip(cr);
  set_color(cr, color);
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const std::size_t n = std::min(s.x.size(), s.y.size());
  const bool line = s.style != Series::Style::Markers;
  const bool markers = s.style == Series::Style::Markers || s.style == Series::Style::LineMarkers;
  if (s.style == Series::Style::Dashed) {
    const double dash[] = {8, 5};
    cairo_set_dash(cr, dash, 2, 0);
  }
  if (line) {
    bool pen_down = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!f.x.drawable(s.x[i]) || !f.y.drawable(s.y[i])) {
        pen_down = false;
        continue;
      }
      (pen_down ? cairo_line_to : cairo_move_to)(cr, f.x(s.x[i]), f.y(s.y[i]));
      pen_down = true;
    }
    cairo_stroke(cr);
  }
  if (markers) {
    for (std::size_t i = 0; i < n; ++i)
      if (f.x.drawable(s.x[i]) && f.y.drawable(s.y[i])) draw_marker(cr, f.x(s.x[i]), f.y(s.y[i]));
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

std::vector<Rgb> series_colors(const std::vector<Series>& series) {
  std::vector<Rgb> out;
  int next = 0;
  for (const Series& s : series) out.push_back(palette(s.color >= 0 ? s.color : next++));
  return out;
}

// How much of the data a box would hide: drawn points and points every ~6 px along lines.
int data_under(const Frame& f, const std::vector<Series>& series, double x0, double y0, double x1, double y1) {
  int hidden = 0;
  const auto inside = [&](double px, double py) { return px >= x0 && px <= x1 && py >= y0 && py <= y1; };
  for (const Series& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    bool prev = false;
    double px0 = 0, py0 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!f.x.drawable(s.x[i]) || !f.y.drawable(s.y[i])) {
        prev = false;
        continue;
      }
      const double px = f.x(s.x[i]), py = f.y(s.y[i]);
      hidden += inside(px, py);
      if (prev && s.style != Series::Style::Markers) {
        const int steps = std::min(200, static_cast<int>(std::hypot(px - px0, py - py0) / 6));
        for (int j = 1; j < steps; ++j)
          hidden += inside(px0 + (px - px0) * j / steps, py0 + (py - py0) * j / steps);
      }
      prev = true, px0 = px, py0 = py;
    }
  }
  return hidden;
}

// The legend goes in the corner of the frame where it hides the least data (top right on
// a tie; never top left when the panel's title sits there).
void draw_legend(cairo_t* cr, const Frame& f, const std::vector<Series>& series, const std::vector<Rgb>& colors,
                 bool title_top_left) {
  const PixelRect& a = f.area;
  std::vector<std::size_t> shown;
  double text_w = 0;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!series[i].label.empty()) {
      shown.push_back(i);
      text_w = std::max(text_w, label_width(cr, {series[i].label, ""}, kTickFont));
    }
  if (shown.empty()) return;
  const double row = 18, sample = 28, pad = 7;
  const double w = pad + sample + 6 + text_w + pad, h = 2 * pad + row * shown.size() - 4;
  double x0 = a.x1 - 10 - w, y0 = a.y0 + 10;
  int best = data_under(f, series, x0, y0, x0 + w, y0 + h);
  const double corners[3][2] = {{a.x0 + 10.0, a.y0 + 10.0}, {a.x1 - 10 - w, a.y1 - 10 - h}, {a.x0 + 10.0, a.y1 - 10 - h}};
  for (int c = title_top_left ? 1 : 0; c < 3 && best > 0; ++c) {
    const int hidden = data_under(f, series, corners[c][0], corners[c][1], corners[c][0] + w, corners[c][1] + h);
    if (hidden < best) best = hidden, x0 = corners[c][0], y0 = corners[c][1];
  }
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  for (std::size_t j = 0; j < shown.size(); ++j) {
    const Series& s = series[shown[j]];
    const double yc = y0 + pad + row * j + 7;
    Frame sample_frame{{static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x0 + w), static_cast<int>(y0 + h)},
                       {0, 1, false, x0 + pad, x0 + pad + sample},
                       {0, 1, false, yc, yc}};
    const Rgb& color = colors[shown[j]];
    if (s.style != Series::Style::Markers)
      draw_series(cr, sample_frame, {{0, 1}, {0, 0}, "", s.style == Series::Style::Dashed ? s.style : Series::Style::Line}, color);
    if (s.style == Series::Style::Markers || s.style == Series::Style::LineMarkers)
      draw_series(cr, sample_frame, {{0.5}, {0}, "", Series::Style::Markers}, color);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, s.label, x0 + pad + sample + 6, yc, kTickFont, 0, 0.5);
  }
}

void draw_no_data(cairo_t* cr, const PixelRect& a) {
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  draw_text(cr, "no data", 0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1), kLabelFont, 0.5, 0.5);
}

bool has_points(const Frame& f, const std::vector<Series>& series) {
  for (const Series& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (f.x.drawable(s.x[i]) && f.y.drawable(s.y[i])) return true;
  return false;
}

void check_size(const std::string& path, int w, int h) {
  if (w < 200 || h < 100 || w > 20000 || h > 20000)
    fail(path, "image size " + std::to_string(w) + "x" + std::to_string(h) + " outside 200..20000 x 100..20000");
}

// One frame with its series, legend and labels (the x label only if x_labels).
void draw_plot(cairo_t* cr, const Frame& f, const Axes& axes, const std::vector<Series>& series, bool x_labels,
               double px_per_ytick, bool title_top_left) {
  const std::vector<Rgb> colors = series_colors(series);
  for (std::size_t i = 0; i < series.size(); ++i) draw_series(cr, f, series[i], colors[i]);
  if (!has_points(f, series)) draw_no_data(cr, f.area);
  draw_axes(cr, f, x_labels, px_per_ytick);
  draw_legend(cr, f, series, colors, title_top_left);
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!axes.ylabel.empty()) draw_vertical_text(cr, axes.ylabel, 16, 0.5 * (f.area.y0 + f.area.y1), kLabelFont);
  if (x_labels && !axes.xlabel.empty())
    draw_text(cr, axes.xlabel, 0.5 * (f.area.x0 + f.area.x1), f.area.y1 + 30, kLabelFont, 0.5, 0);
}

}  // namespace

PixelRect line_plot_area(int width_px, int height_px) {
  return {kLeft, kTop, width_px - kRight, height_px - kBottom};
}

void line_plot(const std::string& png_path, const Axes& axes, const std::vector<Series>& series, int width_px,
               int height_px) {
  check_size(png_path, width_px, height_px);
  Canvas c(width_px, height_px);
  cairo_t* cr = c.cr.get();
  const PixelRect a = line_plot_area(width_px, height_px);
  const DataRanges d = data_ranges(series, axes.logx, axes.logy);
  const Range xr = finish_range(d.x, axes.logx, d.markers ? 0.03 : 0.0, axes.xmin, axes.xmax);
  const Range yr = finish_range(d.y, axes.logy, 0.05, axes.ymin, axes.ymax);
  const Frame f{a, {xr.lo, xr.hi, axes.logx, double(a.x0), double(a.x1)}, {yr.lo, yr.hi, axes.logy, double(a.y1), double(a.y0)}};
  draw_plot(cr, f, axes, series, true, 55, false);
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!axes.title.empty()) draw_text(cr, axes.title, 0.5 * (a.x0 + a.x1), 14, kTitleFont, 0.5, 0, true);
  write_png(c, png_path);
}

int panels_height_px(std::size_t n_panels, int height_px_per_panel) {
  return kTop + static_cast<int>(std::max<std::size_t>(n_panels, 1)) * height_px_per_panel + kBottom;
}

void panels_plot(const std::string& png_path, const std::string& title,
                 const std::vector<std::pair<Axes, std::vector<Series>>>& panels, int width_px,
                 int height_px_per_panel) {
  const int height = panels_height_px(panels.size(), height_px_per_panel);
  check_size(png_path, width_px, height);
  if (height_px_per_panel < 60) fail(png_path, "panels must be at least 60 px tall");
  Canvas c(width_px, height);
  cairo_t* cr = c.cr.get();
  // The shared x range: the union of all panels' data, unless a panel fixes a limit.
  const bool logx = !panels.empty() && panels.front().first.logx;
  Range x_data;
  bool markers = false;
  std::optional<double> xmin, xmax;
  for (const auto& [axes, series] : panels) {
    const DataRanges d = data_ranges(series, logx, axes.logy);
    if (!d.x.empty()) x_data.add(d.x.lo), x_data.add(d.x.hi);
    markers |= d.markers;
    if (!xmin) xmin = axes.xmin;
    if (!xmax) xmax = axes.xmax;
  }
  const Range xr = finish_range(x_data, logx, markers ? 0.03 : 0.0, xmin, xmax);
  constexpr int kGap = 10;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const auto& [axes, series] = panels[i];
    const int top = kTop + static_cast<int>(i) * height_px_per_panel;
    const PixelRect a{kLeft, top + (i == 0 ? 0 : kGap / 2), width_px - kRight,
                      top + height_px_per_panel - (i + 1 == panels.size() ? 0 : kGap / 2)};
    const DataRanges d = data_ranges(series, logx, axes.logy);
    const Range yr = finish_range(d.y, axes.logy, 0.08, axes.ymin, axes.ymax);
    const Frame f{a, {xr.lo, xr.hi, logx, double(a.x0), double(a.x1)}, {yr.lo, yr.hi, axes.logy, double(a.y1), double(a.y0)}};
    const bool bottom = i + 1 == panels.size();
    draw_plot(cr, f, axes, series, bottom, 45, !axes.title.empty());
    if (!axes.title.empty()) {
      cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
      draw_text(cr, axes.title, a.x0 + 8, a.y0 + 7, kTickFont, 0, 0, true);
    }
  }
  if (panels.empty()) draw_no_data(cr, {kLeft, kTop, width_px - kRight, kTop + height_px_per_panel});
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!title.empty()) draw_text(cr, title, 0.5 * (kLeft + width_px - kRight), 14, kTitleFont, 0.5, 0, true);
  write_png(c, png_path);
}

void scene_plot(const std::string& png_path, const std::string& title, const std::vector<Disk>& disks,
                const std::vector<Segment>& segments, const std::vector<Band>& shaded_bands, int width_px) {
  check_size(png_path, width_px, 150);
  // World extent of everything drawable; bands only add height.
  Range wx, wy;
  for (const Disk& d : disks)
    if (std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.r) && d.r >= 0)
      wx.add(d.x - d.r), wx.add(d.x + d.r), wy.add(d.y - d.r), wy.add(d.y + d.r);
  for (const Segment& s : segments)
    if (std::isfinite(s.x0 + s.y0 + s.x1 + s.y1)) wx.add(s.x0), wx.add(s.x1), wy.add(s.y0), wy.add(s.y1);
  const bool any = !wx.empty();
  for (const Band& b : shaded_bands)
    if (std::isfinite(b.y0) && std::isfinite(b.y1)) wy.add(b.y0), wy.add(b.y1);
  if (wx.empty()) wx = {0, 1};
  if (wy.empty()) wy = {0, 1};
  const double span = std::max({wx.hi - wx.lo, wy.hi - wy.lo, 1e-300});
  const double pad = 0.03 * span;
  wx = {wx.lo - pad, wx.hi + pad}, wy = {wy.lo - pad, wy.hi + pad};

  // Equal aspect: one scale for both axes, the height following from the extent.
  double aw = width_px - kLeft - kRight;
  double s = aw / (wx.hi - wx.lo);
  double ah = (wy.hi - wy.lo) * s;
  const double max_ah = 4.0 * width_px - kTop - kBottom;
  if (ah > max_ah) s = max_ah / (wy.hi - wy.lo), ah = max_ah, aw = (wx.hi - wx.lo) * s;
  const int height = std::max(150, static_cast<int>(std::ceil(kTop + ah + kBottom)));
  Canvas c(width_px, height);
  cairo_t* cr = c.cr.get();
  const int x0 = kLeft + static_cast<int>(0.5 * (width_px - kLeft - kRight - aw));
  const int y0 = kTop + static_cast<int>(0.5 * (height - kTop - kBottom - ah));
  const PixelRect a{x0, y0, x0 + static_cast<int>(std::round(aw)), y0 + static_cast<int>(std::round(ah))};
  const Frame f{a, {wx.lo, wx.hi, false, double(a.x0), double(a.x0) + aw}, {wy.lo, wy.hi, false, double(a.y0) + ah, double(a.y0)}};

  cairo_save(cr);
  cairo_rectangle(cr, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0);
  cairo_clip(cr);
  for (const Band& b : shaded_bands) {
    if (!std::isfinite(b.y0) || !std::isfinite(b.y1)) continue;
    set_color(cr, palette(b.color), 0.18);
    cairo_rectangle(cr, a.x0, f.y(std::max(b.y0, b.y1)), a.x1 - a.x0, std::abs(f.y(b.y1) - f.y(b.y0)));
    cairo_fill(cr);
  }
  cairo_set_line_width(cr, 1);
  for (const Disk& d : disks) {
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.r) || d.r < 0) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, f.x(d.x), f.y(d.y), std::max(d.r * s, 0.5), 0, 2 * M_PI);
    if (d.filled) {
      set_color(cr, palette(d.color), 0.55);
      cairo_fill_preserve(cr);
    }
    set_color(cr, palette(d.color));
    cairo_stroke(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const Segment& g : segments) {
    if (!std::isfinite(g.x0 + g.y0 + g.x1 + g.y1)) continue;
    set_color(cr, palette(g.color));
    cairo_set_line_width(cr, std::max(g.width_px, 0.1));
    cairo_move_to(cr, f.x(g.x0), f.y(g.y0));
    cairo_line_to(cr, f.x(g.x1), f.y(g.y1));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  if (!any && shaded_bands.empty()) draw_no_data(cr, a);
  draw_axes(cr, f, true);
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!title.empty()) draw_text(cr, title, 0.5 * (kLeft + width_px - kRight), 14, kTitleFont, 0.5, 0, true);
  write_png(c, png_path);
}

}  // namespace granlab::plot
