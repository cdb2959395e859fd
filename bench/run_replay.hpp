#pragma once
// The bare physics of a run's own steps: the controls a closed-loop run of a scenario gave
// MuJoCo at each step, and the friction map's writes into the model's geom friction, recorded
// once, then replayed with nothing but mj_step on a copy of the compiled model from the same
// start state (no controller, sensors, estimator, log or files). The replayed trajectory is
// the run's to rounding (checked at every step when recorded), so the solver does the run's
// work; a baseline that only rolls straight under a constant torque does 5% more or less of
// it depending on the window (instruction counts on the paper circle: 0.95x the replay's over
// its first 10 s, 1.05x over 60 s). The 0.5 s rest before t = 0 is replayed as the robot
// standing still at its start pose for as long.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "skidpad/app/run.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"

namespace skidpad::bench {

class RunReplay {
 public:
  // Runs `s` (on the MuJoCo plant) once, recording. Throws std::runtime_error when the
  // replay leaves the run's trajectory.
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
    plant.set_step_observer({});
    check();
  }

  const mjModel* model() const { return m_.get(); }
  long steps() const { return rest_steps_ + run_steps(); }

  // The rest (unless `rest` is false: a plant restored from the rest cache) and the run,
  // stepped in `d` (data of model()).
  void replay(mjData* d, bool rest = true) { step(d, rest, nullptr); }

 private:
  struct FrictionChange {
    long step;                          // applied before this step of the run
    std::vector<mjtNum> geom_friction;  // the model's whole geom_friction then
  };

  long run_steps() const { return static_cast<long>(ctrl_.size()) / m_->nu; }

  void record(MujocoPlant& plant) {
    m_.reset(mj_copyModel(nullptr, plant.model()));
    start_ = make_data(m_.get());
    mj_copyData(start_.get(), m_.get(), plant.data());
    friction0_.assign(m_->geom_friction, m_->geom_friction + 3 * m_->ngeom);
    // Called after each step's mj_step2 and the next one's friction map and mj_step1.
    plant.set_step_observer([this](const mjModel* m, const mjData* d) {
      ctrl_.insert(ctrl_.end(), d->ctrl, d->ctrl + m->nu);
      trajectory_.insert(trajectory_.end(), d->qpos, d->qpos + m->nq);
      const std::vector<mjtNum>& last =
          friction_.empty() ? friction0_ : friction_.back().geom_friction;
      if (!std::equal(last.begin(), last.end(), m->geom_friction))
        friction_.push_back(
            {run_steps(), {m->geom_friction, m->geom_friction + 3 * m->ngeom}});
    });
  }

  void check() {
    rest_ = make_data(m_.get());
    mj_copyData(rest_.get(), m_.get(), start_.get());
    mju_zero(rest_->qvel, m_->nv);
    rest_steps_ = std::lround(0.5 / m_->opt.timestep);
    DataPtr d = make_data(m_.get());
    step(d.get(), false, &trajectory_);
    trajectory_ = {};
  }

  // Steps the rest and the run; with `trajectory`, throws where qpos leaves it.
  void step(mjData* d, bool rest, const std::vector<mjtNum>* trajectory) {
    std::copy(friction0_.begin(), friction0_.end(), m_->geom_friction);
    if (rest) {
      mj_copyData(d, m_.get(), rest_.get());
      for (long k = 0; k < rest_steps_; ++k) mj_step(m_.get(), d);
    }
    mj_copyData(d, m_.get(), start_.get());
    auto change = friction_.begin();
    for (long k = 0; k < run_steps(); ++k) {
      if (change != friction_.end() && change->step == k) {
        std::copy(change->geom_friction.begin(), change->geom_friction.end(), m_->geom_friction);
        ++change;
      }
      std::copy_n(ctrl_.begin() + k * m_->nu, m_->nu, d->ctrl);
      mj_step(m_.get(), d);
      if (!trajectory) continue;
      const mjtNum* q = trajectory->data() + k * m_->nq;  // the run's qpos after this step
      for (int i = 0; i < m_->nq; ++i)
        if (std::abs(d->qpos[i] - q[i]) > 1e-9)
          throw std::runtime_error("run replay: the replay leaves the run at step " +
                                   std::to_string(k));
    }
  }

  ModelPtr m_;  // its geom_friction follows the recorded friction map
  DataPtr start_, rest_;
  std::vector<mjtNum> ctrl_;        // per step, nu controls
  std::vector<mjtNum> friction0_;   // geom_friction at the start
  std::vector<FrictionChange> friction_;
  std::vector<mjtNum> trajectory_;  // per step, qpos (until checked)
  long rest_steps_ = 0;
};

}  // namespace skidpad::bench
