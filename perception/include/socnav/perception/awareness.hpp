#pragma once
// Whether each tracked person is aware of the robot, from eye contact (the paper's section
// III-C.5): the time integral of p_gaze, the probability that both eyes rest in the camera's
// centre rectangle, against a threshold epsilon (5 s):
//   G(t) = +1 (aware) once the integral exceeds epsilon, -1 otherwise.
// Two behaviours, as the paper describes both: `latched` keeps G = +1 for the rest of the track
// once reached (the experiment's choice); `decaying` lets the integral fall back while the person
// looks away (at `decay_per_s` times the share of the time not looking), so G returns to -1.
// A person the camera does not see this cycle keeps their integral: out of view is not looking
// away. Keyed by track id; tracks that end are forgotten; fixed capacity.
// Awareness belongs to a person, but is kept by track: where two people pass within
// `identity_doubt_m` of each other their tracks may swap, and an aware person's G would pass to
// one who never looked (paper, seed 138: an unaware walker crossed an aware one 0.3 m off, took
// over their track's G, and the robot drove past them at 0.4 m). There each of the two keeps only
// the awareness both had: the smaller integral, latched only if both were. Two who walk together
// that near are both taken as unaware while they do: the safe side.
#include <cstdint>
#include <limits>
#include <span>

#include "socnav/hal/static_vector.hpp"

namespace socnav::perception {

enum class AwarenessMode : std::uint8_t { kLatched, kDecaying };

struct AwarenessConfig {
  double epsilon_s = 5.0;
  AwarenessMode mode = AwarenessMode::kLatched;
  double decay_per_s = 1.0;
  double identity_doubt_m = 0.6;  // 0: never doubted
};

// One tracked person this cycle: their id, p_gaze when the camera saw them (negative: not
// seen), and where a confirmed track is (NaN: not placed, never doubted; a tentative track is no
// one yet).
struct GazeSample {
  std::uint32_t track_id = 0;
  double p_gaze = -1.0;
  double x_m = std::numeric_limits<double>::quiet_NaN();
  double y_m = std::numeric_limits<double>::quiet_NaN();
};

class AwarenessIntegrator {
 public:
  static constexpr std::size_t kMaxPeople = 48;

  explicit AwarenessIntegrator(const AwarenessConfig& config = {}) : config_(config) {}
  void reset() { people_.clear(); }
  // The tracks that exist now (others are forgotten) and what the camera saw of them over dt_s.
  void update(std::span<const GazeSample> samples, double dt_s);
  // +1 aware, -1 not (and for an unknown id).
  int awareness(std::uint32_t track_id) const;
  double integral_s(std::uint32_t track_id) const;
  const AwarenessConfig& config() const { return config_; }
  std::uint64_t overflows() const { return overflows_; }
  // Pairs of tracks that came within identity_doubt_m and so shared their awareness.
  std::uint64_t doubts() const { return doubts_; }

 private:
  struct Person {
    std::uint32_t track_id = 0;
    double integral_s = 0.0;
    bool latched = false;
  };
  int index_of(std::uint32_t track_id) const;  // -1: not known
  void doubt_close_pairs(std::span<const GazeSample> samples);

  AwarenessConfig config_;
  hal::StaticVector<Person, kMaxPeople> people_;
  std::uint64_t overflows_ = 0;
  std::uint64_t doubts_ = 0;
};

}  // namespace socnav::perception
