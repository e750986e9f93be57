#include "lab/table1_scan.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "core/errors.h"
#include "core/output.h"
#include "core/toml_input.h"
#include "lab/table1.h"
#include "plot/plot.h"

namespace granlab::lab {

namespace {

constexpr double kPaperRatio = 830.0 / 1480.0, kPaperGapGain = 1430.0 / 1050.0, kPaperCrack = 1160.0 / 1430.0;
constexpr double kPaperBonds1 = 397, kPaperBonds3 = 480;

// The override "key=value" of a grid value, and its short form "last_key=value" for the
// recipe's name.
std::pair<std::string, std::string> grid_set(const std::string& path, const std::string& key, const toml::node& v) {
  const std::string last = key.substr(key.rfind('.') + 1);
  if (auto s = v.as_string()) return {key + "=" + s->get(), last + "=" + s->get()};
  if (auto d = v.value<double>()) {
    char full[64], brief[64];
    std::snprintf(full, sizeof full, "%.17g", *d);
    std::snprintf(brief, sizeof brief, "%.4g", *d);
    return {key + "=" + full, last + "=" + brief};
  }
  throw InputError(path + ": key 'grid." + key + "': " + input::TableReader::describe(v) +
                   "; allowed: numbers or strings");
}

// Every combination of the [grid] table's value lists, the first key varying slowest.
std::vector<ScanRecipe> grid_recipes(const std::string& path, const toml::table& grid) {
  std::vector<ScanRecipe> out = {{"", {}}};
  for (const auto& [key, node] : grid) {
    const toml::array* values = node.as_array();
    if (!values || values->empty())
      throw InputError(path + ": key 'grid." + std::string(key.str()) + "': " + input::TableReader::describe(node) +
                       "; allowed: a non-empty array of values");
    std::vector<ScanRecipe> next;
    for (const auto& r : out)
      for (const auto& v : *values) {
        ScanRecipe n = r;
        const auto [set, brief] = grid_set(path, std::string(key.str()), v);
        n.sets.push_back(set);
        n.name += (n.name.empty() ? "" : " ") + brief;
        next.push_back(n);
      }
    out = next;
  }
  return out;
}

}  // namespace

Table1Scan load_table1_scan(const std::string& path) {
  const toml::table root = input::read_toml_file(path, "Table 1 scan");
  input::TableReader r(path, &root, "");
  Table1Scan s;
  s.path = path;
  s.title = r.string("title", "");
  s.scene = r.string("scene", "");
  if (s.scene.empty()) r.fail("scene", "missing (the baseline scene every recipe overrides)");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!std::filesystem::path(s.scene).is_absolute()) s.scene = (dir / s.scene).lexically_normal().string();
  s.packings = int(r.integer("packings", 20, 1, 10000));
  s.fixed = r.strings("fixed");
  if (const toml::table* g = r.table("grid")) s.recipes = grid_recipes(path, *g);
  if (const toml::array* list = r.array_of_tables("recipe"))
    for (std::size_t i = 0; i < list->size(); ++i) {
      input::TableReader rr(path, list->get(i)->as_table(), "recipe[" + std::to_string(i) + "]");
      s.recipes.push_back({rr.string("name", "recipe" + std::to_string(i)), rr.strings("set")});
      rr.finish();
    }
  r.finish();
  if (s.recipes.empty()) r.fail("recipe", "missing (a [grid] table or at least one [[recipe]] is required)");
  for (const auto& rec : s.recipes) {
    Table1Recipe t{s.scene, s.fixed, s.packings, 1};
    t.sets.insert(t.sets.end(), rec.sets.begin(), rec.sets.end());
    try {
      check_table1_recipe(t);
    } catch (const InputError& e) {
      throw InputError(path + ": recipe '" + rec.name + "': " + e.what());
    }
  }
  return s;
}

void mark_pareto(std::vector<RecipeReading>& r) {
  auto misses = [](const RecipeReading& x) {
    return std::array<double, 3>{std::fabs(x.miss_ratio), std::fabs(x.miss_gap), x.miss_bonds};
  };
  for (auto& a : r) {
    a.pareto = true;
    const auto ma = misses(a);
    for (const auto& b : r) {
      const auto mb = misses(b);
      bool no_worse = true, better = false;
      for (int k = 0; k < 3; ++k) no_worse = no_worse && mb[k] <= ma[k], better = better || mb[k] < ma[k];
      if (no_worse && better) a.pareto = false;
    }
  }
}

namespace {

// Per packing: a / b of two tests' readings on the same seed.
std::vector<double> paired(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out;
  for (std::size_t k = 0; k < a.size(); ++k) out.push_back(a[k] / b[k]);
  return out;
}

RecipeReading read_recipe(const std::vector<Table1Case>& c) {
  // c holds tests 1, 2, 3, 4 in that order.
  RecipeReading r;
  r.ratio = mean_se(paired(c[0].c_s_m_s, c[0].c_l_m_s));
  r.gap_gain = mean_se(paired(c[2].c_l_m_s, c[1].c_l_m_s));
  r.crack_effect = mean_se(paired(c[3].c_l_m_s, c[2].c_l_m_s));
  r.ratio_arrival = mean_se(c[0].ratio_arrival);
  r.ratio_spectrum = mean_se(c[0].ratio_spectrum);
  r.bonds_1 = mean_se(c[0].n_bonds);
  r.bonds_3 = mean_se(c[2].n_bonds);
  r.miss_ratio = r.ratio.mean / kPaperRatio - 1;
  r.miss_gap = r.gap_gain.mean / kPaperGapGain - 1;
  r.miss_bonds = std::max(std::fabs(r.bonds_1.mean / kPaperBonds1 - 1), std::fabs(r.bonds_3.mean / kPaperBonds3 - 1));
  return r;
}

nlohmann::json ms(const MeanSe& m) { return {{"mean", m.mean}, {"se", m.se}, {"packings_read", m.n}}; }

std::string scan_csv(const Table1Scan& s, const std::vector<RecipeReading>& r) {
  std::ostringstream o;
  o << "recipe,sets,ratio,ratio_se,gap_gain,gap_gain_se,crack_effect,crack_effect_se,bonds_1,bonds_1_se,bonds_3,"
       "bonds_3_se,ratio_arrival,ratio_arrival_se,ratio_spectrum,ratio_spectrum_se,miss_ratio,miss_gap,miss_bonds,"
       "pareto\n";
  o.precision(6);
  for (std::size_t i = 0; i < r.size(); ++i) {
    std::string sets;
    for (const auto& x : s.recipes[i].sets) sets += (sets.empty() ? "" : " ") + x;
    const RecipeReading& x = r[i];
    o << '"' << s.recipes[i].name << "\",\"" << sets << "\"," << x.ratio.mean << ',' << x.ratio.se << ','
      << x.gap_gain.mean << ',' << x.gap_gain.se << ',' << x.crack_effect.mean << ',' << x.crack_effect.se << ','
      << x.bonds_1.mean << ',' << x.bonds_1.se << ',' << x.bonds_3.mean << ',' << x.bonds_3.se << ',' << x.ratio_arrival.mean << ','
      << x.ratio_arrival.se << ',' << x.ratio_spectrum.mean << ',' << x.ratio_spectrum.se << ',' << x.miss_ratio
      << ',' << x.miss_gap << ',' << x.miss_bonds << ',' << (x.pareto ? 1 : 0) << '\n';
  }
  return o.str();
}

// Two panels against the bond count of test 1: c_s / c_l, and the gap gain; the Pareto
// recipes apart from the others, the paper's point on each.
void pareto_png(const std::string& path, const std::vector<RecipeReading>& r) {
  using plot::Series;
  std::vector<std::pair<plot::Axes, std::vector<Series>>> panels;
  for (int panel = 0; panel < 2; ++panel) {
    Series all{{}, {}, "recipes", Series::Style::Markers, 0}, front{{}, {}, "Pareto front", Series::Style::Markers, 3};
    for (const auto& x : r) {
      Series& s = x.pareto ? front : all;
      s.x.push_back(x.bonds_1.mean);
      s.y.push_back(panel == 0 ? x.ratio.mean : x.gap_gain.mean);
    }
    Series paper{{kPaperBonds1}, {panel == 0 ? kPaperRatio : kPaperGapGain}, "paper", Series::Style::Markers, 2};
    plot::Axes ax;
    ax.title = panel == 0 ? "c_s / c_l of test 1" : "gap gain c_l(test 3) / c_l(test 2)";
    ax.xlabel = "bonds of test 1 (mean over the packings)";
    panels.push_back({ax, {all, front, paper}});
  }
  plot::panels_plot(path, "Table 1 recipes against the paper", panels, 900, 300);
}

// The trade-off itself: c_s / c_l against the gap gain, the paper's point in its corner.
void tradeoff_png(const std::string& path, const std::vector<RecipeReading>& r) {
  using plot::Series;
  Series all{{}, {}, "recipes", Series::Style::Markers, 0}, front{{}, {}, "Pareto front", Series::Style::Markers, 3};
  for (const auto& x : r) {
    Series& s = x.pareto ? front : all;
    s.x.push_back(x.gap_gain.mean);
    s.y.push_back(x.ratio.mean);
  }
  Series paper{{kPaperGapGain}, {kPaperRatio}, "paper", Series::Style::Markers, 2};
  plot::Axes ax;
  ax.title = "c_s / c_l of test 1 against the gap gain (means over the packings)";
  ax.xlabel = "gap gain c_l(test 3) / c_l(test 2)";
  ax.ylabel = "c_s / c_l";
  plot::line_plot(path, ax, {all, front, paper});
}

}  // namespace

nlohmann::json run_table1_scan(const Table1Scan& s, const std::string& out_dir, bool progress) {
  std::vector<RecipeReading> readings;
  for (std::size_t i = 0; i < s.recipes.size(); ++i) {
    Table1Recipe t{s.scene, s.fixed, s.packings, 1};
    t.sets.insert(t.sets.end(), s.recipes[i].sets.begin(), s.recipes[i].sets.end());
    readings.push_back(read_recipe(run_table1_cases(t, {1, 2, 3, 4}, false)));
    if (progress)
      std::fprintf(stderr, "table1 scan: %zu of %zu: %-40s ratio %.3f (arrival %.3f), gap gain %.3f, bonds %.0f / %.0f\n", i + 1,
                   s.recipes.size(), s.recipes[i].name.c_str(), readings.back().ratio.mean,
                   readings.back().ratio_arrival.mean, readings.back().gap_gain.mean, readings.back().bonds_1.mean, readings.back().bonds_3.mean);
  }
  mark_pareto(readings);
  nlohmann::json recipes = nlohmann::json::array();
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const RecipeReading& x = readings[i];
    recipes.push_back({{"name", s.recipes[i].name}, {"set", s.recipes[i].sets}, {"ratio", ms(x.ratio)},
                       {"gap_gain", ms(x.gap_gain)}, {"crack_effect", ms(x.crack_effect)},
                       {"bonds_test1", ms(x.bonds_1)}, {"bonds_test3", ms(x.bonds_3)},
                       {"ratio_arrival", ms(x.ratio_arrival)}, {"ratio_spectrum", ms(x.ratio_spectrum)},
                       {"miss", {{"ratio", x.miss_ratio}, {"gap_gain", x.miss_gap}, {"bonds", x.miss_bonds}}},
                       {"pareto", x.pareto}});
  }
  nlohmann::json out = {
      {"scan", s.path}, {"title", s.title}, {"packings", s.packings}, {"fixed", s.fixed},
      {"paper", {{"ratio", kPaperRatio}, {"gap_gain", kPaperGapGain}, {"crack_effect", kPaperCrack},
                 {"bonds_test1", kPaperBonds1}, {"bonds_test3", kPaperBonds3}}},
      {"recipes", recipes}};
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);  // --out may name a folder still to be made (core/output.h)
    output::write_text(out_dir + "/table1_scan.csv", scan_csv(s, readings));
    output::write_text(out_dir + "/table1_scan.json", out.dump(2) + "\n");
    pareto_png(out_dir + "/table1_pareto.png", readings);
    tradeoff_png(out_dir + "/table1_tradeoff.png", readings);
  }
  return out;
}

}  // namespace granlab::lab
