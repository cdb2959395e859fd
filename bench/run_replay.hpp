#pragma once
// The bare physics of a run's own steps: the controls a closed-loop run of a scenario gave
// MuJoCo at each step, recorded once, then replayed with nothing but mj_step on the same
// compiled model from the same start state (no controller, sensors, estimator, log or files).
// The replayed trajectory is the run's to rounding (qpos within about 1e-14), so the solver
// does the run's work; a baseline that only rolls straight under a constant torque does less
// (about 5% less per step on the circles here). The 0.5 s rest before t = 0 is replayed as the
// robot standing still at its start pose for as long.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "skidpad/app/run.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"

namespace skidpad::bench {

class RunReplay {
 public:
  // Runs `s` (on the MuJoCo plant) once, recording. Throws std::runtime_error when the
  // replay does not follow the run.
  explicit RunReplay(const Scenario& s) {
    RunHooks hooks;
    hooks.on_start = [this](Plant& plant, ReferenceStream) {
      record(dynamic_cast<MujocoPlant&>(plant));
    };
    simulate(s, hooks);
    check();
  }

  // Records `plant` from its state now while `run` advances it. Throws as above.
  RunReplay(MujocoPlant& plant, const std::function<void()>& run) {
    record(plant);
    run();
    check();
  }

  const mjModel* model() const { return m_.get(); }
  long steps() const { return rest_steps_ + static_cast<long>(ctrl_.size()) / m_->nu; }

  // The rest (unless `rest` is false: a plant restored from the rest cache) and the run,
  // stepped in `d` (data of model()).
  void replay(mjData* d, bool rest = true) const {
    mj_copyData(d, m_.get(), rest_.get());
    for (long k = 0; rest && k < rest_steps_; ++k) mj_step(m_.get(), d);
    mj_copyData(d, m_.get(), start_.get());
    for (auto u = ctrl_.begin(); u != ctrl_.end(); u += m_->nu) {
      std::copy(u, u + m_->nu, d->ctrl);
      mj_step(m_.get(), d);
    }
  }

 private:
  void record(MujocoPlant& plant) {
    m_.reset(mj_copyModel(nullptr, plant.model()));
    start_ = make_data(m_.get());
    mj_copyData(start_.get(), m_.get(), plant.data());
    plant.set_step_observer([this](const mjModel* m, const mjData* d) {
      ctrl_.insert(ctrl_.end(), d->ctrl, d->ctrl + m->nu);
      end_.assign(d->qpos, d->qpos + m->nq);
    });
  }

  void check() {
    rest_ = make_data(m_.get());
    mj_copyData(rest_.get(), m_.get(), start_.get());
    mju_zero(rest_->qvel, m_->nv);
    rest_steps_ = std::lround(0.5 / m_->opt.timestep);
    DataPtr d = make_data(m_.get());
    replay(d.get());
    for (int i = 0; i < m_->nq; ++i)
      if (std::abs(d->qpos[i] - end_[static_cast<std::size_t>(i)]) > 1e-9)
        throw std::runtime_error("run replay: the replayed trajectory leaves the run's");
  }

  ModelPtr m_;
  DataPtr start_, rest_;
  std::vector<mjtNum> ctrl_;  // per step, nu controls
  std::vector<mjtNum> end_;   // the run's last qpos
  long rest_steps_ = 0;
};

}  // namespace skidpad::bench
