#pragma once
// The belief as a set of weighted particles in fixed storage, updated by sequential importance
// resampling: each particle is moved by the model with a fresh random number, weighted by the
// observation's probability, and the set is resampled (systematic resampling) when its effective
// size falls below half. When every particle is ruled out (particle depletion) the set is drawn
// anew from the model's initial belief and the event is counted: the caller reports it as health.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>

#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/systematic_resampling.hpp"

namespace socnav::planner::despot {

template <Model M>
class ParticleBelief {
 public:
  using State = typename M::State;
  using P = Particle<State>;

  hal::Status init(const M& model, std::uint32_t capacity) {
    if (capacity == 0) {
      return hal::Error::make(hal::ErrorCode::kInvalidArgument, "belief: no particles");
    }
    model_ = &model;
    capacity_ = capacity;
    particles_ = std::make_unique<P[]>(capacity);
    resampled_ = std::make_unique<P[]>(capacity);
    return hal::Status::success();
  }

  // Draws the whole set from the model's initial belief.
  void reset(hal::Random& rng) {
    for (std::uint32_t i = 0; i < capacity_; ++i) {
      StepRandom step_rng(rng.next_u64());
      particles_[i] = P{model_->sample_initial(step_rng), 1.0 / capacity_, i};
    }
    size_ = capacity_;
  }

  // Sets the particles directly (a known start, or a belief built elsewhere); equal weights.
  void assign(std::span<const State> states) {
    size_ = static_cast<std::uint32_t>(std::min<std::size_t>(states.size(), capacity_));
    for (std::uint32_t i = 0; i < size_; ++i) particles_[i] = P{states[i], 1.0 / size_, i};
  }

  // Bayes' update for `action` and the observation `obs`. Returns false when the set was
  // depleted and drawn anew.
  bool update(int action, Observation obs, hal::Random& rng) {
    double total = 0.0;
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < size_; ++i) {
      P p = particles_[i];
      StepRandom step_rng(rng.next_u64());
      double reward = 0.0;
      Observation simulated = 0;
      if (model_->step(p.state, step_rng, action, reward, simulated)) continue;  // ended
      p.weight *= model_->observation_probability(p.state, action, obs);
      if (p.weight <= 0.0) continue;
      total += p.weight;
      particles_[kept++] = p;
    }
    size_ = kept;
    if (kept == 0 || !(total > 0.0)) {
      ++depletions_;
      reset(rng);
      return false;
    }
    double sum_sq = 0.0;
    for (std::uint32_t i = 0; i < size_; ++i) {
      particles_[i].weight /= total;
      sum_sq += particles_[i].weight * particles_[i].weight;
    }
    if (1.0 / sum_sq < 0.5 * capacity_) resample(capacity_, rng);
    return true;
  }

  // K draws for the solver's scenarios (systematic: low variance, deterministic for the rng).
  void sample(std::span<State> out, hal::Random& rng) const {
    if (size_ == 0) return;
    systematic(out.size(), rng, [&](std::size_t n, const P& p) { out[n] = p.state; });
  }

  std::span<const P> particles() const { return {particles_.get(), size_}; }
  std::uint32_t size() const { return size_; }
  std::uint32_t capacity() const { return capacity_; }
  std::uint64_t depletions() const { return depletions_; }
  std::size_t pool_bytes() const { return 2 * sizeof(P) * capacity_; }

 private:
  // Systematic resampling: `count` evenly spaced draws along the cumulative weights.
  template <typename Emit>
  void systematic(std::size_t count, hal::Random& rng, Emit&& emit) const {
    systematic_resample(
        size_, count, rng, [&](std::size_t i) { return particles_[i].weight; },
        [&](std::size_t n, std::size_t i) { emit(n, particles_[i]); });
  }

  void resample(std::uint32_t count, hal::Random& rng) {
    const double weight = 1.0 / count;
    systematic(count, rng, [&](std::size_t n, const P& p) {
      resampled_[n] = P{p.state, weight, static_cast<std::uint32_t>(n)};
    });
    std::swap(particles_, resampled_);
    size_ = count;
  }

  const M* model_ = nullptr;
  std::uint32_t capacity_ = 0;
  std::uint32_t size_ = 0;
  std::uint64_t depletions_ = 0;
  std::unique_ptr<P[]> particles_;
  std::unique_ptr<P[]> resampled_;
};

}  // namespace socnav::planner::despot
