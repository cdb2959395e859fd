#include "skidpad/study/sweep_grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

// The whole of `s` as a number, or nullopt.
std::optional<double> whole_number(const std::string& s) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = s.find(sep, start)) != std::string::npos; start = at + 1)
    parts.push_back(s.substr(start, at - start));
  parts.push_back(s.substr(start));
  return parts;
}

// The items of a comma list, each a TOML value: commas inside [], {} or quotes do not split.
std::vector<std::string> split_items(const std::string& s, const std::string& bad) {
  std::vector<std::string> items(1);
  int depth = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      items.emplace_back();
      continue;
    }
    items.back() += c;
  }
  if (quote || depth != 0) throw InputError(bad + "unbalanced quotes or brackets");
  return items;
}

std::vector<std::string> parse_range(const std::vector<std::string>& parts,
                                     const std::string& bad) {
  const std::optional<double> start = whole_number(parts[0]), stop = whole_number(parts[1]);
  if (!start || !stop || !std::isfinite(*start) || !std::isfinite(*stop))
    throw InputError(bad + "start and stop must be numbers");
  std::size_t count = 0;
  const auto [end, ec] = std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), count);
  if (parts[2].empty() || parts[2][0] == '-' || ec != std::errc() ||
      end != parts[2].data() + parts[2].size())
    throw InputError(bad + "count must be a whole number of points");
  if (count < 2)
    throw InputError(bad + "count must be >= 2 (" + parts[2] + "); give a single value as a list");
  if (count > max_list_values)
    throw InputError(bad + "count must be <= " + std::to_string(max_list_values) + " (" +
                     parts[2] + ")");
  if (!(*start < *stop))
    throw InputError(bad + "start must be below stop (" + parts[0] + " >= " + parts[1] + ")");
  std::vector<std::string> values;
  const double within = 1e-12 * std::max(std::abs(*start), std::abs(*stop));
  values.push_back(number_text(*start));  // the ends as written
  for (std::size_t i = 1; i + 1 < count; ++i)
    values.push_back(decimal_text(
        *start + static_cast<double>(i) * (*stop - *start) / static_cast<double>(count - 1),
        within));
  values.push_back(number_text(*stop));
  return values;
}

}  // namespace

std::vector<std::string> parse_value_list(const std::string& spec, const std::string& what) {
  const std::string bad = what + " " + spec + ": ";
  if (spec.empty()) throw InputError(what + ": no values");
  if (spec.find_first_of(",[{\"'") == std::string::npos && spec.find(':') != std::string::npos) {
    const std::vector<std::string> colon = split(spec, ':');
    if (colon.size() != 3) throw InputError(bad + "expected start:stop:count or a comma list");
    return parse_range(colon, bad);
  }
  // Numbers are written in shortest form, so equal values are equal text.
  std::vector<std::string> values = split_items(spec, bad);
  if (values.size() > max_list_values)
    throw InputError(bad + "more than " + std::to_string(max_list_values) + " values");
  std::set<std::string> seen;
  for (std::string& v : values) {
    if (v.empty()) throw InputError(bad + "empty item in the list");
    if (const std::optional<double> x = whole_number(v)) v = number_text(*x);
    if (!seen.insert(v).second) throw InputError(bad + "'" + v + "' is listed twice");
  }
  return values;
}

std::vector<double> parse_friction_list(const std::string& spec) {
  std::vector<double> mu;
  std::set<double> seen;
  for (const std::string& v : parse_value_list(spec, "--mu")) {
    const std::optional<double> x = whole_number(v);
    if (!x || !std::isfinite(*x))
      throw InputError("--mu " + spec + ": '" + v + "' is not a number");
    if (*x < 0.0) throw InputError("--mu " + spec + ": friction must be >= 0 (" + v + ")");
    if (!seen.insert(*x).second) throw InputError("--mu " + spec + ": " + v + " is listed twice");
    mu.push_back(*x);
  }
  return mu;
}

SweepAxis parse_vary(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--vary " + item + ": expected section.key=LIST");
  SweepAxis axis{item.substr(0, eq), {}};
  static const std::vector<std::string> keys = scenario_keys();
  if (!std::binary_search(keys.begin(), keys.end(), axis.key)) {
    const std::string near = closest_key(axis.key);
    throw InputError("--vary " + axis.key + ": unknown key" +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  if (axis.key == "mujoco.mu") throw InputError("--vary mujoco.mu: give the frictions with --mu");
  if (axis.key == "controller.type")
    throw InputError("--vary controller.type: give the controllers with --controller");
  if (axis.key == "simulation.plant")
    throw InputError("--vary simulation.plant: give the plant with --plant");
  if (axis.key == "metrics.tol_lost")
    throw InputError("--vary metrics.tol_lost: give the tolerance with --tol");
  axis.values = parse_value_list(item.substr(eq + 1), "--vary " + axis.key);
  return axis;
}

Shard parse_shard(const std::string& spec) {
  const std::vector<std::string> parts = split(spec, '/');
  Shard s;
  auto whole = [](const std::string& p, int& out) {
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), out);
    return !p.empty() && ec == std::errc() && end == p.data() + p.size();
  };
  if (parts.size() != 2 || !whole(parts[0], s.k) || !whole(parts[1], s.n))
    throw InputError("--shard " + spec + ": expected K/N, e.g. 2/8");
  if (s.n < 1 || s.k < 1 || s.k > s.n)
    throw InputError("--shard " + spec + ": need 1 <= K <= N (K counts from 1)");
  return s;
}

std::optional<Shard> shard_from_slurm(const char* id, const char* min, const char* count) {
  if (!id || !count) return std::nullopt;
  auto whole = [](const char* name, const char* p) {
    const std::string s = p;
    long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      throw InputError(std::string(name) + "=" + s + ": expected a whole number");
    return v;
  };
  const long k =
      whole("SLURM_ARRAY_TASK_ID", id) - (min ? whole("SLURM_ARRAY_TASK_MIN", min) : 1) + 1;
  const long n = whole("SLURM_ARRAY_TASK_COUNT", count);
  if (n < 1 || k < 1 || k > n)
    throw InputError("Slurm array task " + std::string(id) + " of " + count +
                     ": not a shard 1 <= K <= N (K = ID - MIN + 1 = " + std::to_string(k) + ")");
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

SweepGrid::SweepGrid(std::vector<double> mu, std::vector<SweepAxis> axes)
    : mu_(std::move(mu)), axes_(std::move(axes)) {
  for (const SweepAxis& a : axes_) {
    groups_ *= a.values.size();
    if (static_cast<double>(groups_) * static_cast<double>(mu_.size()) > max_grid_points)
      throw InputError("sweep: the grid has more than " + number_text(max_grid_points) +
                       " points (--mu, --controller and --vary multiply)");
  }
}

std::vector<std::size_t> SweepGrid::indices(std::size_t group) const {
  std::vector<std::size_t> i;
  for (const SweepAxis& a : axes_) {
    i.push_back(group % a.values.size());
    group /= a.values.size();
  }
  return i;
}

std::vector<std::string> SweepGrid::values(std::size_t group) const {
  const std::vector<std::size_t> i = indices(group);
  std::vector<std::string> v;
  for (std::size_t a = 0; a < axes_.size(); ++a) v.push_back(axes_[a].values[i[a]]);
  return v;
}

std::vector<std::size_t> SweepGrid::points(const Shard& shard) const {
  std::vector<std::size_t> p;
  for (std::size_t i = static_cast<std::size_t>(shard.k - 1); i < size();
       i += static_cast<std::size_t>(shard.n))
    p.push_back(i);
  return p;
}

}  // namespace skidpad
