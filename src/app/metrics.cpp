#include "skidpad/app/metrics.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <span>
#include <stdexcept>
#include <utility>

namespace skidpad {
namespace {

// RMS and max of |x| over the run and over the samples from `settle` on, accumulated.
struct StatsSum {
  ErrorStats s;
  double sum = 0.0, sum_settled = 0.0;
  std::size_t n = 0, n_settled = 0;

  void add(double x, bool settled) {
    const double a = std::abs(x);
    sum += a * a;
    s.max = std::max(s.max, a);
    ++n;
    if (settled) {
      sum_settled += a * a;
      s.max_settled = std::max(s.max_settled, a);
      ++n_settled;
    }
  }
  ErrorStats result() const {
    ErrorStats r = s;
    if (n) r.rms = std::sqrt(sum / static_cast<double>(n));
    if (n_settled) r.rms_settled = std::sqrt(sum_settled / static_cast<double>(n_settled));
    return r;
  }
};

// Total variation of x per second of t, over the run and from the first settled sample on;
// 0 over fewer than two samples.
struct TvSum {
  double tv = 0.0, tv_settled = 0.0, prev = 0.0;
  bool any = false;

  void add(double x, bool after_settled_start) {
    if (any) {
      tv += std::abs(x - prev);
      if (after_settled_start) tv_settled += std::abs(x - prev);
    }
    prev = x;
    any = true;
  }
};

bool below_nyquist(double cutoff, double te) { return cutoff > 0.0 && cutoff * 2.0 * te < 1.0; }

// A column of doubles held in memory up to `block` values and beyond that in an unlinked
// temporary file, written and read a block at a time: its memory is bounded whatever its
// length.
class Column {
 public:
  explicit Column(std::size_t block) : block_(block) {}
  // All in memory.
  explicit Column(std::vector<double> values)
      : block_(std::numeric_limits<std::size_t>::max()),
        buffer_(std::move(values)),
        size_(buffer_.size()) {}

  Column(Column&& other) noexcept { *this = std::move(other); }
  Column& operator=(Column&& other) noexcept {
    if (fd_ >= 0) ::close(fd_);
    block_ = other.block_, buffer_ = std::move(other.buffer_), size_ = other.size_;
    fd_ = std::exchange(other.fd_, -1);
    return *this;
  }
  ~Column() {
    if (fd_ >= 0) ::close(fd_);
  }

  std::size_t size() const { return size_; }
  std::size_t block() const { return block_; }
  void push_back(double x) {
    buffer_.push_back(x);
    ++size_;
    if (buffer_.size() >= block_) spill();
  }
  // Values [first, first + out.size()).
  void read(std::size_t first, std::span<double> out) {
    if (fd_ < 0) return void(std::copy_n(buffer_.begin() + offset(first), out.size(), out.begin()));
    spill();
    transfer(first, out.data(), out.size_bytes(), false);
  }
  // Overwrites values [first, first + in.size()).
  void write(std::size_t first, std::span<const double> in) {
    if (fd_ < 0) return void(std::copy(in.begin(), in.end(), buffer_.begin() + offset(first)));
    spill();
    transfer(first, const_cast<double*>(in.data()), in.size_bytes(), true);
  }

 private:
  static std::ptrdiff_t offset(std::size_t k) { return static_cast<std::ptrdiff_t>(k); }

  // The values in memory to the end of the file, made in TMPDIR (else /tmp) and unlinked.
  void spill() {
    if (buffer_.empty()) return;
    if (fd_ < 0) {
      const char* dir = std::getenv("TMPDIR");
      std::string name = std::string(dir && *dir ? dir : "/tmp") + "/skidpad-metrics-XXXXXX";
      fd_ = ::mkstemp(name.data());
      if (fd_ < 0) fail("create", name);
      ::unlink(name.c_str());
    }
    transfer(size_ - buffer_.size(), buffer_.data(), buffer_.size() * sizeof(double), true);
    buffer_.clear();
  }
  void transfer(std::size_t first, double* data, std::size_t bytes, bool writing) {
    auto* p = reinterpret_cast<char*>(data);
    for (off_t at = static_cast<off_t>(first * sizeof(double)); bytes > 0;) {
      const ssize_t done = writing ? ::pwrite(fd_, p, bytes, at) : ::pread(fd_, p, bytes, at);
      if (done < 0 && errno == EINTR) continue;
      if (done <= 0) fail(writing ? "write" : "read", "its temporary file");
      p += done, at += done, bytes -= static_cast<std::size_t>(done);
    }
  }
  [[noreturn]] static void fail(const char* what, const std::string& file) {
    throw std::runtime_error(std::string("metrics: high-frequency power: cannot ") + what + " " +
                             file + ": " + std::strerror(errno));
  }

  std::size_t block_;
  std::vector<double> buffer_;  // the values after those in the file
  std::size_t size_ = 0;
  int fd_ = -1;                 // the file, once spilled
};

// Calls f(first, values) over y's blocks in order, backwards if `backward`, and writes the
// block back if f returns true.
template <class F>
void for_blocks(Column& y, bool backward, F f) {
  const std::size_t n = y.size(), b = y.block();
  std::vector<double> buf;
  for (std::size_t i = 0; i < n; i += b) {
    const std::size_t count = std::min(b, n - i), first = backward ? n - i - count : i;
    buf.resize(count);
    y.read(first, buf);
    if (f(first, std::span<double>(buf))) y.write(first, buf);
  }
}

// The mean squares of x minus its zero-phase low-pass (high_frequency_power's filter), over
// all of x and over x from k0 on (0 when k0 is past the end); x not empty, cutoff below
// Nyquist. The same numbers whatever x's block size: each value goes through the same
// operations in the same order.
std::pair<double, double> high_pass_mean_squares(Column& x, double te, double cutoff,
                                                 std::size_t k0) {
  // Bilinear transform of the analogue Butterworth, pre-warped to put -3 dB at the cut-off.
  const double K = std::tan(std::numbers::pi * cutoff * te), K2 = K * K;
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * K + K2);
  const double b0 = K2 * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (K2 - 1.0) * norm, a2 = (1.0 - std::numbers::sqrt2 * K + K2) * norm;
  // One pass over y in place, from the steady state of its first value met.
  auto pass = [&](Column& y, bool backward) {
    bool started = false;
    double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
    for_blocks(y, backward, [&](std::size_t, std::span<double> values) {
      auto step = [&](double& v) {
        if (!started) x1 = x2 = y1 = y2 = v, started = true;
        const double out = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1, x1 = v, y2 = y1, y1 = out;
        v = out;
      };
      if (backward)
        std::for_each(values.rbegin(), values.rend(), step);
      else
        std::for_each(values.begin(), values.end(), step);
      return true;
    });
  };
  // Odd extension at both ends (2 x_0 - x_k) over four decay times sqrt(2) / (2 pi cutoff)
  // of the filter: value and slope continue, and the start-up transients stay outside x.
  const std::size_t n = x.size();
  const std::size_t pad = std::min<std::size_t>(
      n - 1, static_cast<std::size_t>(
                 std::ceil(4.0 * std::numbers::sqrt2 / (2.0 * std::numbers::pi * cutoff * te))));
  double front = 0.0, back = 0.0;
  x.read(0, std::span(&front, 1));
  x.read(n - 1, std::span(&back, 1));
  Column y(x.block());
  std::vector<double> buf;
  // Appends 2 c - x[k] for k from `last` down to `last - count + 1`.
  auto reflect = [&](double c, std::size_t last, std::size_t count) {
    for (std::size_t done = 0; done < count;) {
      const std::size_t m = std::min(x.block(), count - done);
      buf.resize(m);
      x.read(last + 1 - done - m, buf);
      for (auto v = buf.rbegin(); v != buf.rend(); ++v) y.push_back(2.0 * c - *v);
      done += m;
    }
  };
  reflect(front, pad, pad);
  for_blocks(x, false, [&](std::size_t, std::span<double> values) {
    for (double v : values) y.push_back(v);
    return false;
  });
  reflect(back, n - 2, pad);
  pass(y, false);
  pass(y, true);
  double sum = 0.0, sum_from = 0.0;
  std::vector<double> low;
  for_blocks(x, false, [&](std::size_t first, std::span<double> values) {
    low.resize(values.size());
    y.read(pad + first, low);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double h = values[i] - low[i];
      sum += h * h;
      if (first + i >= k0) sum_from += h * h;
    }
    return false;
  });
  return {sum / static_cast<double>(n), k0 < n ? sum_from / static_cast<double>(n - k0) : 0.0};
}

const char* const error_columns[] = {"x_err_m",    "y_err_m",    "theta_err_rad",
                                     "vx_err_mps", "vy_err_mps", "vtheta_err_mps"};
const char* const peak_columns[] = {"slip_lat_mps", "slip_ratio_left", "slip_ratio_right",
                                    "mu_used_left", "mu_used_right"};

}  // namespace

double high_frequency_power(const std::vector<double>& x, double te, double cutoff) {
  if (!below_nyquist(cutoff, te))
    throw std::invalid_argument("high_frequency_power: cut-off must lie in (0, 1 / (2 te)) (" +
                                std::to_string(cutoff) + " Hz at te = " + std::to_string(te) +
                                " s)");
  if (x.size() < 3) return 0.0;
  Column column(x);
  return high_pass_mean_squares(column, te, cutoff, 0).first;
}

struct MetricsAccumulator::State {
  MetricsConfig config;
  double te;
  // Column indices (-1: absent).
  int t = -1, ex = -1, ey = -1, eth = -1, s1 = -1, s2 = -1, ds1 = -1, ds2 = -1, w1 = -1,
      w2 = -1, tl = -1, tr = -1, wl = -1, wr = -1, tilt = -1;
  int errors[6] = {};
  std::vector<std::pair<std::string, int>> peaks;  // present peak columns

  std::size_t n = 0;
  double t_first = 0.0, t_last = 0.0;
  std::optional<std::size_t> k_settled;  // the first sample at or after settle_time
  double t_settled = 0.0;
  StatsSum error_stats[6], position;
  bool last_out = false, any_out = false;  // outside the tolerance ball: the last sample, any
  double t_after_out = 0.0;               // time of the sample after the latest one outside
  double s1_steady = 0.0, s2_steady = 0.0;
  double phi1 = 0.0, phi2 = 0.0, phi1_settled = 0.0, phi2_settled = 0.0;
  std::vector<double> prev;  // the previous row
  TvSum w1_tv, w2_tv, tl_tv, tr_tv;
  std::size_t spill_block = 0;
  // For the high-frequency power: w~1, w~2, tau_left, tau_right.
  Column w1_all{1}, w2_all{1}, tl_all{1}, tr_all{1};
  double energy = 0.0;
  std::vector<double> peak;
  // The estimator's columns (est_err_pos_m, est_err_theta_rad, est_err_vx_mps, nees), if any.
  int est_pos = -1, est_theta = -1, est_vx = -1, nees = -1;
  StatsSum est_pos_stats, est_theta_stats, est_vx_stats;
  double nees_sum = 0.0, nees_sum_settled = 0.0;
  std::size_t nees_n = 0, nees_n_settled = 0, nees_undefined = 0;  // NaN: P not definite
  StatusTracker status{config};

  double tv_rate(double tv, double t0, std::size_t k0) const {
    return k0 + 1 >= n ? 0.0 : tv / (t_last - t0);
  }
};

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& config, double te,
                                       std::size_t spill_block)
    : state_(std::make_unique<State>()) {
  if (spill_block < 1) throw std::invalid_argument("MetricsAccumulator: spill_block must be >= 1");
  state_->config = config;
  state_->te = te;
  state_->spill_block = spill_block;
  state_->status = StatusTracker(config);
}

MetricsAccumulator::~MetricsAccumulator() = default;

void MetricsAccumulator::begin(const std::vector<std::string>& columns, std::size_t) {
  const MetricsConfig config = state_->config;
  const double te = state_->te;
  const std::size_t spill_block = state_->spill_block;
  state_ = std::make_unique<State>();
  State& S = *state_;
  S.config = config;
  S.te = te;
  S.spill_block = spill_block;
  auto find = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  };
  S.t = find("t_s"), S.ex = find("x_err_m"), S.ey = find("y_err_m"), S.eth = find("theta_err_rad");
  S.s1 = find("s1_mps"), S.s2 = find("s2_mps"), S.ds1 = find("ds1_mps2"), S.ds2 = find("ds2_mps2");
  S.w1 = find("w1_tilde_mps3"), S.w2 = find("w2_tilde_mps3");
  S.tl = find("tau_left_Nm"), S.tr = find("tau_right_Nm");
  S.wl = find("omega_left_radps"), S.wr = find("omega_right_radps");
  S.tilt = find("tilt_rad");
  S.status = StatusTracker(config);
  for (int i = 0; i < 6; ++i) S.errors[i] = find(error_columns[i]);
  for (const char* c : peak_columns)
    if (find(c) >= 0) S.peaks.emplace_back(c, find(c));
  S.peak.assign(S.peaks.size(), 0.0);
  S.est_pos = find("est_err_pos_m"), S.est_theta = find("est_err_theta_rad");
  S.est_vx = find("est_err_vx_mps"), S.nees = find("nees");
  if (S.est_pos < 0 || S.est_theta < 0 || S.est_vx < 0 || S.nees < 0) S.est_pos = -1;
  if (S.t < 0 || S.ex < 0 || S.ey < 0 || S.eth < 0 || S.s1 < 0 || S.s2 < 0 || S.ds1 < 0 ||
      S.ds2 < 0 || S.w1 < 0 || S.w2 < 0 || std::find(S.errors, S.errors + 6, -1) != S.errors + 6)
    throw std::invalid_argument("metrics: the log lacks a column of the run's base set");
  if (S.tl < 0 || S.tr < 0) S.tl = S.tr = -1;
  if (S.tl < 0 || S.wl < 0 || S.wr < 0) S.wl = S.wr = -1;
  for (Column* c : {&S.w1_all, &S.w2_all, &S.tl_all, &S.tr_all}) *c = Column(S.spill_block);
}

void MetricsAccumulator::append(std::span<const double> row) {
  State& S = *state_;
  const auto at = [&row](int c) { return row[static_cast<std::size_t>(c)]; };
  const double t = at(S.t);
  const bool settled = t >= S.config.settle_time;
  if (S.n == 0) S.t_first = t;
  if (settled && !S.k_settled) S.k_settled = S.n, S.t_settled = t;
  const bool after_settled_start = S.k_settled && S.n > *S.k_settled;
  for (int i = 0; i < 6; ++i) S.error_stats[i].add(at(S.errors[i]), settled);
  const double pos = std::hypot(at(S.ex), at(S.ey));
  S.position.add(pos, settled);
  if (S.last_out) S.t_after_out = t;
  S.last_out = pos > S.config.tol_pos || std::abs(at(S.eth)) > S.config.tol_theta;
  S.any_out = S.any_out || S.last_out;
  S.status.add(t, pos, at(S.eth), S.tilt >= 0 ? std::optional(at(S.tilt)) : std::nullopt);
  if (settled) {
    S.s1_steady = std::max(S.s1_steady, std::abs(at(S.s1)));
    S.s2_steady = std::max(S.s2_steady, std::abs(at(S.s2)));
  }
  if (S.n > 0) {
    // phi(k) = (ds(k+1) - ds(k)) / te - w~(k): under zero-order hold s'' = phi + w~
    // (section III); the previous row is sample k.
    const auto was = [&S](int c) { return S.prev[static_cast<std::size_t>(c)]; };
    const double p1 = std::abs((at(S.ds1) - was(S.ds1)) / S.te - was(S.w1));
    const double p2 = std::abs((at(S.ds2) - was(S.ds2)) / S.te - was(S.w2));
    if (was(S.t) >= 0.0) S.phi1 = std::max(S.phi1, p1), S.phi2 = std::max(S.phi2, p2);
    if (was(S.t) >= S.config.settle_time)
      S.phi1_settled = std::max(S.phi1_settled, p1), S.phi2_settled = std::max(S.phi2_settled, p2);
    if (S.wl >= 0)
      S.energy += (std::abs(was(S.tl) * was(S.wl)) + std::abs(was(S.tr) * was(S.wr))) *
                  (t - was(S.t));
  }
  S.w1_tv.add(at(S.w1), after_settled_start);
  S.w2_tv.add(at(S.w2), after_settled_start);
  S.w1_all.push_back(at(S.w1));
  S.w2_all.push_back(at(S.w2));
  if (S.tl >= 0) {
    S.tl_tv.add(at(S.tl), after_settled_start);
    S.tr_tv.add(at(S.tr), after_settled_start);
    S.tl_all.push_back(at(S.tl));
    S.tr_all.push_back(at(S.tr));
  }
  if (t >= 0.0)
    for (std::size_t i = 0; i < S.peaks.size(); ++i)
      S.peak[i] = std::max(S.peak[i], std::abs(at(S.peaks[i].second)));
  if (S.est_pos >= 0) {
    S.est_pos_stats.add(at(S.est_pos), settled);
    S.est_theta_stats.add(at(S.est_theta), settled);
    S.est_vx_stats.add(at(S.est_vx), settled);
    if (const double nees = at(S.nees); std::isnan(nees)) {
      ++S.nees_undefined;
    } else {
      S.nees_sum += nees, ++S.nees_n;
      if (settled) S.nees_sum_settled += nees, ++S.nees_n_settled;
    }
  }
  S.prev.assign(row.begin(), row.end());
  S.t_last = t;
  ++S.n;
}

Metrics MetricsAccumulator::finish(const RunOutcome& run) {
  State& S = *state_;
  Metrics m;
  m.mu_req = run.mu_req;
  m.mu_phys = run.mu_phys;
  if (S.n == 0) {
    m.verdict = S.status.verdict(run, 0.0);
    return m;
  }
  m.duration = S.t_last;
  for (int i = 0; i < 6; ++i) m.errors[error_columns[i]] = S.error_stats[i].result();
  m.position = S.position.result();
  m.verdict = S.status.verdict(run, m.position.rms_settled);
  // The ball is entered for good after the last sample outside it.
  if (run.status == RunStatus::ok && !S.last_out)
    m.convergence_time = S.any_out ? S.t_after_out : S.t_first;
  m.s1_steady = S.s1_steady, m.s2_steady = S.s2_steady;
  m.phi1_max = S.phi1, m.phi2_max = S.phi2;
  m.phi1_max_settled = S.phi1_settled, m.phi2_max_settled = S.phi2_settled;
  const std::size_t k_settled = S.k_settled.value_or(S.n);
  m.w1_tv_rate = S.tv_rate(S.w1_tv.tv, S.t_first, 0);
  m.w2_tv_rate = S.tv_rate(S.w2_tv.tv, S.t_first, 0);
  m.w1_tv_rate_settled = S.tv_rate(S.w1_tv.tv_settled, S.t_settled, k_settled);
  m.w2_tv_rate_settled = S.tv_rate(S.w2_tv.tv_settled, S.t_settled, k_settled);
  // One column at a time, each released once used: the memory peak is one column's copy.
  const auto hf = [&](Column& x) {
    const auto p = high_pass_mean_squares(x, S.te, hf_cutoff, k_settled);
    x = Column(1);
    return p;
  };
  const bool hf_defined = below_nyquist(hf_cutoff, S.te);
  if (S.n >= 3 && hf_defined) {
    const auto p1 = hf(S.w1_all), p2 = hf(S.w2_all);
    m.w_hf_power = p1.first + p2.first;
    m.w_hf_power_settled = p1.second + p2.second;
  }

  // Plant columns, where the plant logs them.
  if (S.tl >= 0) {
    m.plant["torque_tv_rate_Nmps"] =
        S.tv_rate(S.tl_tv.tv, S.t_first, 0) + S.tv_rate(S.tr_tv.tv, S.t_first, 0);
    m.plant["torque_tv_rate_settled_Nmps"] = S.tv_rate(S.tl_tv.tv_settled, S.t_settled, k_settled) +
                                             S.tv_rate(S.tr_tv.tv_settled, S.t_settled, k_settled);
    if (S.n >= 3 && hf_defined) {
      const auto pl = hf(S.tl_all), pr = hf(S.tr_all);
      m.plant["torque_hf_power_N2m2"] = pl.first + pr.first;
      if (k_settled < S.n) m.plant["torque_hf_power_settled_N2m2"] = pl.second + pr.second;
    }
    if (S.wl >= 0) m.plant["energy_J"] = S.energy;
  }
  for (std::size_t i = 0; i < S.peaks.size(); ++i)
    m.plant[std::string("peak_") + S.peaks[i].first] = S.peak[i];
  if (S.est_pos >= 0) {
    const ErrorStats p = S.est_pos_stats.result(), th = S.est_theta_stats.result(),
                     vx = S.est_vx_stats.result();
    m.estimation["rms_position_m"] = p.rms;
    m.estimation["rms_position_settled_m"] = p.rms_settled;
    m.estimation["rms_heading_rad"] = th.rms;
    m.estimation["rms_heading_settled_rad"] = th.rms_settled;
    m.estimation["rms_skid_mps"] = vx.rms;
    m.estimation["rms_skid_settled_mps"] = vx.rms_settled;
    m.estimation["peak_skid_err_mps"] = vx.max;
    m.estimation["peak_skid_err_settled_mps"] = vx.max_settled;
    // Means over the samples where the NEES is defined; the others are counted, if any.
    if (S.nees_n) m.estimation["nees_mean"] = S.nees_sum / static_cast<double>(S.nees_n);
    if (S.nees_n_settled)
      m.estimation["nees_mean_settled"] =
          S.nees_sum_settled / static_cast<double>(S.nees_n_settled);
    if (S.nees_undefined) m.estimation["nees_undefined_samples"] = S.nees_undefined;
    m.estimation["nees_dof"] = 5;
  }
  return m;
}

Metrics compute_metrics(const RunResult& run, const MetricsConfig& config, double te) {
  MetricsAccumulator acc(config, te);
  if (run.log.columns().empty()) return acc.finish(run);
  run.log.replay(acc);
  return acc.finish(run);
}

std::string metrics_json(const Metrics& m, const RunOutcome& run, const Scenario& scenario) {
  using nlohmann::ordered_json;
  auto stats_json = [](const ErrorStats& s) {
    return ordered_json{{"rms", s.rms},
                        {"max", s.max},
                        {"rms_settled", s.rms_settled},
                        {"max_settled", s.max_settled}};
  };
  ordered_json j;
  j["scenario"] = scenario.name;
  j["controller"] = run.controller;
  j["plant"] = scenario.simulation.plant == PlantKind::paper ? "paper" : "mujoco";
  j["status"] = status_name(m.verdict.status);
  if (!m.verdict.reason.empty()) j["failure"] = m.verdict.reason;
  j["duration_s"] = m.duration;
  j["settle_time_s"] = scenario.metrics.settle_time;
  j["position_error_m"] = stats_json(m.position);
  for (const auto& [name, s] : m.errors) j["errors"][name] = stats_json(s);
  j["tolerance"] = {{"pos_m", scenario.metrics.tol_pos},
                    {"theta_rad", scenario.metrics.tol_theta},
                    {"lost_m", scenario.metrics.tol_lost}};
  j["convergence_time_s"] = m.convergence_time ? ordered_json(*m.convergence_time) : nullptr;
  j["s_steady_mps"] = {m.s1_steady, m.s2_steady};
  j["phi_max_mps3"] = {m.phi1_max, m.phi2_max};
  j["phi_max_settled_mps3"] = {m.phi1_max_settled, m.phi2_max_settled};
  if (scenario.controller.K1 || scenario.controller.K2)
    j["K_stated_mps3"] = {scenario.controller.K1 ? ordered_json(*scenario.controller.K1) : nullptr,
                          scenario.controller.K2 ? ordered_json(*scenario.controller.K2) : nullptr};
  j["w_tilde_tv_rate_mps4"] = {m.w1_tv_rate, m.w2_tv_rate};
  j["w_tilde_tv_rate_settled_mps4"] = {m.w1_tv_rate_settled, m.w2_tv_rate_settled};
  j["hf_cutoff_Hz"] = hf_cutoff;
  j["w_tilde_hf_power_m2ps6"] = m.w_hf_power;
  j["w_tilde_hf_power_settled_m2ps6"] = m.w_hf_power_settled;
  j["mu_req"] = m.mu_req;
  if (m.mu_phys) j["mu_phys"] = *m.mu_phys;
  for (const auto& [name, v] : m.plant) j["plant_metrics"][name] = v;
  for (const auto& [name, v] : m.estimation) j["estimation"][name] = v;
  return j.dump(2) + "\n";
}

}  // namespace skidpad
