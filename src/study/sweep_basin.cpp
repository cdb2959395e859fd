#include "skidpad/study/sweep_basin.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace skidpad {
namespace {

using nlohmann::ordered_json;

// Starts and converging starts of each controller over all its panels, in column order.
std::vector<std::pair<std::size_t, std::size_t>> totals(const Basin& b) {
  std::vector<std::pair<std::size_t, std::size_t>> t(b.columns);
  for (std::size_t i = 0; i < b.panels.size(); ++i) {
    t[i % b.columns].first += b.panels[i].cells.size();
    t[i % b.columns].second += b.panels[i].converging();
  }
  return t;
}

ordered_json share_json(std::size_t starts, std::size_t converging) {
  return {
      {"starts", starts},
      {"converging", converging},
      {"share", starts ? ordered_json(static_cast<double>(converging) / static_cast<double>(starts))
                       : ordered_json(nullptr)}};
}

}  // namespace

std::size_t BasinPanel::converging() const {
  return static_cast<std::size_t>(std::count_if(
      cells.begin(), cells.end(), [](const BasinCell& c) { return c.status == Status::ok; }));
}

std::string BasinPanel::title() const {
  std::string t = controller;
  if (mu) t += ", mu=" + number_text(*mu);
  for (const std::string& o : others) t += ", " + o;
  return t + ": " + std::to_string(converging()) + "/" + std::to_string(cells.size()) + " converge";
}

bool has_basin(const SweepGrid& grid) { return grid.axes().size() >= 3; }

Basin make_basin(const SweepGrid& grid, const std::vector<SweepRow>& rows) {
  const std::vector<SweepAxis>& axes = grid.axes();
  Basin b;
  b.x = axes[1];
  b.y = axes[2];
  b.columns = axes[0].values.size();
  const std::size_t per_group = grid.size() / grid.groups();  // frictions, or 1
  // Panels: controller fastest, then friction, then the further keys (first fastest).
  std::size_t panels = b.columns * per_group;
  for (std::size_t a = 3; a < axes.size(); ++a) panels *= axes[a].values.size();
  b.panels.resize(panels);
  for (std::size_t i = 0; i < panels; ++i) {
    BasinPanel& panel = b.panels[i];
    std::size_t rest = i;
    panel.controller = axes[0].values[rest % b.columns];
    rest /= b.columns;
    if (!grid.mu().empty()) panel.mu = grid.mu()[rest % per_group];
    rest /= per_group;
    for (std::size_t a = 3; a < axes.size(); ++a) {
      panel.others.push_back(axes[a].key + "=" + axes[a].values[rest % axes[a].values.size()]);
      rest /= axes[a].values.size();
    }
  }
  for (const SweepRow& r : rows) {
    if (r.refine) continue;
    const std::vector<std::size_t> at = grid.indices(r.group);
    std::size_t panel = 0;
    for (std::size_t a = axes.size(); a-- > 3;) panel = panel * axes[a].values.size() + at[a];
    panel = (panel * per_group + r.point % per_group) * b.columns + at[0];
    b.panels[panel].cells.push_back({at[1], at[2], r.status, r.convergence_time});
  }
  return b;
}

ordered_json basin_json(const Basin& b) {
  ordered_json j;
  j["x"] = b.x.key;
  j["y"] = b.y.key;
  const auto t = totals(b);
  j["controllers"] = ordered_json::array();
  for (std::size_t c = 0; c < b.columns; ++c) {
    ordered_json e = {{"controller", b.panels[c].controller}};
    e.update(share_json(t[c].first, t[c].second));
    j["controllers"].push_back(e);
  }
  j["panels"] = ordered_json::array();
  for (const BasinPanel& p : b.panels) {
    ordered_json e = {{"controller", p.controller}};
    if (p.mu) e["mu"] = *p.mu;
    for (const std::string& o : p.others) {
      const auto eq = o.find('=');
      e[o.substr(0, eq)] = o.substr(eq + 1);
    }
    e.update(share_json(p.cells.size(), p.converging()));
    j["panels"].push_back(e);
  }
  return j;
}

std::string basin_summary(const Basin& b) {
  std::ostringstream out;
  out << "converging starts (status ok) over " << b.x.key << " x " << b.y.key << ":\n";
  const auto t = totals(b);
  for (std::size_t c = 0; c < b.columns; ++c) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %5zu / %-5zu (%.0f%%)\n",
                  b.panels[c].controller.c_str(), t[c].second, t[c].first,
                  t[c].first
                      ? 100.0 * static_cast<double>(t[c].second) / static_cast<double>(t[c].first)
                      : 0.0);
    out << line;
  }
  return out.str();
}

}  // namespace skidpad
