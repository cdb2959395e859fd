#pragma once
// What a run measured, computed online from its log rows as the run makes them.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/app/run.hpp"
#include "skidpad/app/run_status.hpp"
#include "skidpad/app/scenario.hpp"

namespace skidpad {

struct ErrorStats {
  double rms = 0.0, max = 0.0;                  // over the whole run
  double rms_settled = 0.0, max_settled = 0.0;  // from metrics.settle_time on
};

struct Metrics {
  Verdict verdict;                     // the run's status and why (app/run_status.hpp)
  double duration = 0.0;               // simulated time logged [s]
  std::map<std::string, ErrorStats> errors;  // per error column (x_err_m, ...)
  ErrorStats position;                 // |(x~, y~)|, error of M [m]
  std::optional<double> convergence_time;  // enters and stays in the tolerance ball [s]
  double s1_steady = 0.0, s2_steady = 0.0;   // max |s_i| after settling [m/s]
  double phi1_max = 0.0, phi2_max = 0.0;     // max |phi_i| met, phi = s'' - w~ [m/s^3]
  double phi1_max_settled = 0.0, phi2_max_settled = 0.0;  // the same after settling
  double w1_tv_rate = 0.0, w2_tv_rate = 0.0;  // total variation of w~_i per second [m/s^4]
  double mu_req = 0.0;                 // max |a_ref| / g [-]
  std::optional<double> mu_phys;       // RunResult::mu_phys [-]
  double w1_tv_rate_settled = 0.0, w2_tv_rate_settled = 0.0;  // the same after settling
  // Power of w~ above hf_cutoff (high_frequency_power, both channels summed) [(m/s^3)^2],
  // over the run and after settling; 0 when hf_cutoff is not below the Nyquist frequency.
  double w_hf_power = 0.0, w_hf_power_settled = 0.0;
  // Plant-specific figures from the plant's columns (name -> value, unit in the name):
  // torque_tv_rate_Nmps, the total variation of both wheel torques per second;
  // torque_hf_power_N2m2, their high-frequency power (high_frequency_power at
  // hf_cutoff, summed over the two wheels); torque_tv_rate_settled_Nmps and
  // torque_hf_power_settled_N2m2, the same over the samples after settling; energy_J, the
  // integral of |tau omega| over both wheels; peak slip, ...
  std::map<std::string, double> plant;
  // With an estimator that logs est_err_* (the EKF): RMS position (of M) and heading
  // estimation errors, RMS and peak skid (v_x) estimation errors, the mean NEES of
  // (x, y, theta, v_x, v_y) and its degrees of freedom; each over the run and after settling
  // (name suffix _settled). Empty otherwise.
  std::map<std::string, double> estimation;
};

// Cut-off of the high-frequency power of w~ and of the torques [Hz].
inline constexpr double hf_cutoff = 5.0;

// Mean square of x minus its low-pass: x sampled every te [s], the low-pass a second-order
// Butterworth at `cutoff` [Hz] (bilinear transform, pre-warped), run forward then backward
// so without phase lag, over x extended at each end by its odd reflection. The pair's gain is
// |H|^2 = 1 / (1 + (tan(pi f te) / tan(pi cutoff te))^4): 1/2 at the cut-off, so a sinusoid
// of amplitude A at frequency f has power A^2 / 2 (1 - |H(f)|^2)^2, about A^2 / 2 well above
// the cut-off and about 0 well below it.
// [unit of x]^2; 0 for fewer than 3 samples. Throws std::invalid_argument unless
// 0 < cutoff < 1 / (2 te), the Nyquist frequency (compute_metrics then omits the metric).
double high_frequency_power(const std::vector<double>& x, double te, double cutoff);

// The metrics of a run, row by row: a LogSink that keeps a few numbers per metric and,
// for the one metric that needs the whole run (the high-frequency power of w~ and of the
// wheel torques: its zero-phase filter runs backwards from the end), those four columns
// (w~1, w~2, tau_left, tau_right, 32 bytes a sample) in memory up to `spill_block` samples
// each and beyond in an unlinked temporary file (TMPDIR), written and read back a block at
// a time: at most about 7 blocks of 8 bytes a sample (0.46 MB at the default, 82 s of
// samples at te = 0.01 s) whatever the duration, and the numbers do not depend on the block
// size (tests/metrics_test.cpp).
class MetricsAccumulator final : public LogSink {
 public:
  static constexpr std::size_t default_spill_block = 8192;  // samples
  MetricsAccumulator(const MetricsConfig& config, double te,
                     std::size_t spill_block = default_spill_block);
  ~MetricsAccumulator() override;
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // The metrics of the rows seen, for a run that ended as `run` says.
  Metrics finish(const RunOutcome& run);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The same metrics from a log in memory. Both give the run's verdict too (app/run_status.hpp,
// with the RMS position error after settling).
Metrics compute_metrics(const RunResult& run, const MetricsConfig& config, double te);

// metrics.json's text: the metrics, the scenario's name, controller, status and why.
std::string metrics_json(const Metrics& m, const RunOutcome& run, const Scenario& scenario);

}  // namespace skidpad
