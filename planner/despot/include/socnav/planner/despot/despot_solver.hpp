#pragma once
// DESPOT, the online POMDP planner of Somani, Ye, Hsu & Lee (NIPS 2013) in its anytime,
// regularised form (AR-DESPOT, Ye et al., JAIR 2017), built for a fixed-deadline loop:
//  - K scenarios, each a start state drawn from the belief and a stream of random numbers that
//    the model's deterministic step consumes, one entry per depth;
//  - the sparse belief tree of VNodes (belief nodes: the scenarios that reach them) and QNodes
//    (actions) in pools sized at init; when a pool would overflow, the search stops and says so;
//    a node's particles go into the pool when it is expanded;
//  - trials that descend by the action with the highest upper bound and the observation branch
//    with the largest weighted excess uncertainty WEU(b) = gap(b) - xi * |Phi_b|/K * gap(root),
//    then back up lower, upper and regularised upper bounds along the trial's path;
//  - blockers: where the regularised utility of a subtree cannot beat its default policy by more
//    than lambda per node, the subtree is pruned to the default policy;
//  - anytime: stops at a wall-clock deadline (a trial is not started when the longest trial so
//    far would not fit), after a number of trials, or when the root's gap closes.
// Node values are stored weighted by |Phi_b|/K and discounted to the root, as the papers define
// the regularised weighted discounted utility, so backups are sums.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include "socnav/hal/clock.hpp"
#include "socnav/hal/random.hpp"
#include "socnav/hal/result.hpp"
#include "socnav/planner/despot/despot_model.hpp"
#include "socnav/planner/despot/search_cut.hpp"

namespace socnav::planner::despot {

struct SolverConfig {
  std::uint32_t scenarios = 500;    // K
  std::uint32_t search_depth = 90;  // D
  double xi = 0.95;                 // target gap, as a share of the root's gap
  double lambda = 0.0;              // regularisation: the cost of one policy node
  std::uint32_t max_vnodes = 200'000;
  std::uint32_t max_qnodes = 200'000;
  std::uint32_t max_tree_particles = 2'000'000;
  // Default-policy rollouts split by observation, as the papers' history-based policy (true), or
  // one action for the node's whole set (false: the policy's own reading of the set decides).
  bool split_rollouts = true;
  // A node's split rollout already played out, group by group, what the children of its first
  // action would roll out: their lower bounds are taken from it rather than rolled out again
  // (the same values, summed in another order). Costs a double per tree particle.
  bool reuse_rollouts = true;
  // A child's particles are written to the pool only when the child is expanded (its parent's
  // particles stepped again by the same random numbers give them back), not when it is made:
  // most children are never expanded, and a model of many actions (RS(15,15): 20, each child a
  // copy of the set or half of it) fills the pool with them. Bounds and tree are the same. The
  // reused rollouts keep a value per tree particle, so with them the children are written at
  // once.
  bool lazy_particles = true;
};

struct SearchLimits {
  const hal::Clock* clock = nullptr;  // required with a deadline
  hal::TimeNs deadline_ns = std::numeric_limits<hal::TimeNs>::max();
  std::uint32_t max_trials = std::numeric_limits<std::uint32_t>::max();
  // In place of the clock and deadline: the deadline's cut of a recorded search.
  const SearchCut* cut = nullptr;
};

struct SearchStats {
  std::uint32_t trials = 0;
  std::uint32_t vnodes = 0;
  std::uint32_t qnodes = 0;
  std::uint32_t tree_particles = 0;
  std::uint32_t max_depth = 0;
  std::uint32_t reused_rollouts = 0;  // nodes whose default policy's value came from the parent's
  double root_lower = 0.0;            // bounds on the value of the root belief
  double root_upper = 0.0;
  bool pool_exhausted = false;
  bool deadline_reached = false;
  bool gap_closed = false;
  // A trial expanded nothing and moved neither root bound: every node on the way has a weighted
  // excess uncertainty of zero or less for this target gap, so each further trial would be the
  // same one. The search ends there rather than at the deadline (its answer is the same).
  bool converged = false;
  hal::TimeNs longest_trial_ns = 0;
  std::uint32_t expansions = 0;    // nodes expanded
  bool expansion_refused = false;  // the deadline came at an expansion (else before a trial)

  // Where the deadline cut this search (nowhere, when it did not).
  SearchCut cut() const {
    SearchCut c;
    if (!deadline_reached) return c;
    if (expansion_refused) {
      c.expansions = expansions;
    } else {
      c.trials = trials;
    }
    return c;
  }
};

template <Model M>
class Solver {
 public:
  using State = typename M::State;
  using P = Particle<State>;

  // Sizes every pool once. Initialisation only: this is where the memory comes from.
  hal::Status init(const M& model, const SolverConfig& config) {
    if (config.scenarios == 0 || config.search_depth == 0 || config.max_vnodes < 2 ||
        config.max_qnodes < static_cast<std::uint32_t>(model.num_actions()) ||
        config.max_tree_particles < config.scenarios) {
      return hal::Error::make(hal::ErrorCode::kInvalidArgument,
                              "DESPOT: K %u, depth %u, pools %u / %u / %u too small",
                              config.scenarios, config.search_depth, config.max_vnodes,
                              config.max_qnodes, config.max_tree_particles);
    }
    model_ = &model;
    config_ = config;
    actions_ = model.num_actions();
    vnodes_ = std::make_unique<VNode[]>(config.max_vnodes);
    qnodes_ = std::make_unique<QNode[]>(config.max_qnodes);
    particles_ = std::make_unique<P[]>(config.max_tree_particles);
    scratch_ = std::make_unique<Outcome[]>(config.scenarios);
    child_ = std::make_unique<P[]>(config.scenarios);
    rollout_ = std::make_unique<P[]>(config.scenarios);
    rollout_split_ = std::make_unique<Outcome[]>(config.scenarios);
    spare_ = std::make_unique<Outcome[]>(config.scenarios);
    group_begin_ = std::make_unique<std::uint32_t[]>(2 * (std::size_t{config.scenarios} + 1));
    if (reuses_rollouts()) {
      continuation_ = std::make_unique<double[]>(config.max_tree_particles);
      rollout_return_ = std::make_unique<double[]>(config.scenarios);
      reused_return_ = std::make_unique<double[]>(config.scenarios);
    }
    streams_ =
        std::make_unique<std::uint64_t[]>(std::size_t{config.scenarios} * config.search_depth);
    discount_pow_ = std::make_unique<double[]>(config.search_depth + 1);
    discount_pow_[0] = 1.0;
    for (std::uint32_t d = 1; d <= config.search_depth; ++d) {
      discount_pow_[d] = discount_pow_[d - 1] * model.discount();
    }
    return hal::Status::success();
  }

  // Plans from a belief given as K start states (one per scenario). `stream_seed` draws the
  // scenarios' random numbers. Returns the best action and its lower-bound value.
  ValuedAction search(std::span<const State> starts, std::uint64_t stream_seed,
                      const SearchLimits& limits, SearchStats& stats) {
    stats = SearchStats{};
    stats_ = &stats;
    vnode_count_ = qnode_count_ = particle_count_ = 0;
    const std::uint32_t k =
        std::min<std::uint32_t>(config_.scenarios, static_cast<std::uint32_t>(starts.size()));
    hal::Random streams(stream_seed);
    // Drawn scenario by scenario, stored depth by depth: a rollout steps every particle of a node
    // (in scenario order) at one depth, and reads them one after the other.
    for (std::uint32_t scenario = 0; scenario < k; ++scenario) {
      for (std::uint32_t depth = 0; depth < config_.search_depth; ++depth) {
        streams_[std::size_t{depth} * config_.scenarios + scenario] = streams.next_u64();
      }
    }
    const double weight = 1.0 / k;
    for (std::uint32_t i = 0; i < k; ++i) particles_[i] = P{starts[i], weight, i};
    particle_count_ = k;
    root_ = new_vnode();
    VNode& root = vnodes_[root_];
    root.first_particle = 0;
    root.particle_count = k;
    root.weight = 1.0;
    init_bounds(root, std::span<const P>(particles_.get(), k));

    const hal::Clock* clock = limits.clock;
    limits_ = &limits;
    // The expansion cost estimate forgets a little each search: a preempted expansion must not
    // make every later search refuse to expand (with no expansion there is nothing to measure).
    ns_per_work_ *= 0.8;
    while (stats.trials < limits.max_trials) {
      if (gap(vnodes_[root_]) <= 1e-6) {
        stats.gap_closed = true;
        break;
      }
      hal::TimeNs start_ns = 0;
      if (limits.cut != nullptr && stats.trials >= limits.cut->trials) {
        stats.deadline_reached = true;
        break;
      }
      if (clock != nullptr) {
        start_ns = clock->now_ns();
        if (start_ns + stats.longest_trial_ns >= limits.deadline_ns) {
          stats.deadline_reached = true;
          break;
        }
      }
      const std::uint32_t nodes_before = vnode_count_;
      const double lower_before = vnodes_[root_].lower, upper_before = vnodes_[root_].upper;
      const std::uint32_t leaf = trial();
      backup(leaf);
      ++stats.trials;
      if (vnode_count_ == nodes_before && vnodes_[root_].lower == lower_before &&
          vnodes_[root_].upper == upper_before) {
        stats.converged = true;
        break;
      }
      if (clock != nullptr) {
        stats.longest_trial_ns = std::max(stats.longest_trial_ns, clock->now_ns() - start_ns);
      }
      if (stats.pool_exhausted || stats.deadline_reached) break;
    }
    stats.vnodes = vnode_count_;
    stats.qnodes = qnode_count_;
    stats.tree_particles = particle_count_;
    stats.root_lower = vnodes_[root_].lower;
    stats.root_upper = vnodes_[root_].upper;
    return best_action();
  }

  // Bounds of the root and of its actions after a search, for tests.
  double root_lower() const { return vnodes_[root_].lower; }
  double root_upper() const { return vnodes_[root_].upper; }
  // Checks lower <= upper at every node of the current tree.
  bool bounds_consistent(double tolerance = 1e-9) const {
    for (std::uint32_t v = 0; v < vnode_count_; ++v) {
      if (vnodes_[v].lower > vnodes_[v].upper + tolerance) return false;
    }
    for (std::uint32_t q = 0; q < qnode_count_; ++q) {
      if (qnodes_[q].lower > qnodes_[q].upper + tolerance) return false;
    }
    return true;
  }
  // Nodes of the regularised policy at the root: the tree the lower bound's actions span.
  std::uint32_t policy_size() const { return policy_size_from(root_); }

  std::size_t pool_bytes() const {
    return sizeof(VNode) * config_.max_vnodes + sizeof(QNode) * config_.max_qnodes +
           sizeof(P) *
               (std::size_t{config_.max_tree_particles} + 2 * std::size_t{config_.scenarios}) +
           3 * sizeof(Outcome) * config_.scenarios +
           2 * sizeof(std::uint32_t) * (std::size_t{config_.scenarios} + 1) +
           sizeof(std::uint64_t) * config_.scenarios * config_.search_depth +
           (reuses_rollouts()
                ? sizeof(double) * (std::size_t{config_.max_tree_particles} + 2 * config_.scenarios)
                : 0);
  }
  const SolverConfig& config() const { return config_; }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  struct VNode {
    std::uint32_t first_particle = kNone;  // kNone: not in the pool yet (lazy_particles)
    std::uint32_t particle_count = 0;
    std::uint32_t parent_q = kNone;
    std::uint32_t first_q = kNone;  // its actions' QNodes, contiguous, once expanded
    std::uint32_t depth = 0;
    Observation obs = 0;
    double weight = 0.0;  // |Phi_b| / K
    double lower = 0.0;
    double upper = 0.0;
    double utility_upper = 0.0;
    ValuedAction default_move;
    bool has_continuation = false;  // continuation_ holds its rollout past the first step
  };
  struct QNode {
    std::uint32_t parent_v = 0;
    std::uint32_t first_child = 0;
    std::uint32_t child_count = 0;
    double step_reward = 0.0;  // discounted, weighted, minus lambda
    double lower = 0.0;
    double upper = 0.0;
    double utility_upper = 0.0;
  };
  struct Outcome {
    Observation obs;
    P particle;
  };

  double gap(const VNode& v) const { return v.upper - v.lower; }
  double weu(const VNode& v) const { return gap(v) - config_.xi * v.weight * gap(vnodes_[root_]); }

  std::uint32_t new_vnode() {
    vnodes_[vnode_count_] = VNode{};
    return vnode_count_++;
  }

  bool reuses_rollouts() const {
    return !HasAnalyticDefault<M> && config_.split_rollouts && config_.reuse_rollouts;
  }
  bool lazy_particles() const { return config_.lazy_particles && !reuses_rollouts(); }

  std::uint64_t stream(std::uint32_t scenario, std::uint32_t depth) const {
    return streams_[std::size_t{depth} * config_.scenarios + scenario];
  }

  // The default policy from the node's particles: its first action and its weighted value,
  // undiscounted from the node's depth.
  ValuedAction default_policy(VNode& v, std::span<const P> particles) {
    if constexpr (HasAnalyticDefault<M>) {
      return model_->analytic_default(particles);
    } else if (config_.split_rollouts) {
      return split_rollout(v, particles);
    } else {
      return blind_rollout(v, particles);
    }
  }

  // Every particle follows the action the policy picks for the whole set, whatever it observes.
  ValuedAction blind_rollout(const VNode& v, std::span<const P> particles) {
    std::uint32_t n = v.particle_count;
    std::copy_n(particles.begin(), n, rollout_.get());
    ValuedAction result{model_->default_action(particles), 0.0};
    double discount = 1.0;
    for (std::uint32_t depth = v.depth; depth < config_.search_depth && n > 0; ++depth) {
      const int action = depth == v.depth
                             ? result.action
                             : model_->default_action(std::span<const P>(rollout_.get(), n));
      for (std::uint32_t i = 0; i < n;) {
        P& p = rollout_[i];
        StepRandom rng(stream(p.scenario, depth));
        double reward = 0.0;
        Observation obs = 0;
        const bool terminal = model_->step(p.state, rng, action, reward, obs);
        result.value += p.weight * discount * reward;
        if (terminal) {
          p = rollout_[--n];  // order changes; the default policy must not depend on it
        } else {
          ++i;
        }
      }
      discount *= model_->discount();
    }
    return result;
  }

  // The papers' default policy is a policy on histories: after each step the particles are
  // grouped by what they observed, and each group follows the action the policy picks for it (a
  // robot that saw the opponent is not in its cell does not tag there). Depth by depth over
  // contiguous groups, so the work is the blind rollout's plus the grouping, and no recursion.
  // With reuse_rollouts, each scenario's return past the first step is kept too (continuation_,
  // by the node's particles), for the children of the node's first action.
  ValuedAction split_rollout(VNode& v, std::span<const P> particles) {
    std::uint32_t n = v.particle_count;
    const bool keep = reuses_rollouts();
    for (std::uint32_t i = 0; i < n; ++i) {
      rollout_split_[i] = Outcome{0, particles[i]};
      if (keep) rollout_return_[particles[i].scenario] = 0.0;
    }
    std::uint32_t* groups = group_begin_.get();
    std::uint32_t* next_groups = group_begin_.get() + config_.scenarios + 1;
    std::uint32_t group_count = 1;
    groups[0] = 0;
    groups[1] = n;
    ValuedAction result{model_->default_action(particles), 0.0};
    double discount = 1.0;
    double later_discount = 1.0;  // from the second step on
    for (std::uint32_t depth = v.depth; depth < config_.search_depth && n > 0; ++depth) {
      std::uint32_t kept = 0, next_count = 0;
      for (std::uint32_t g = 0; g < group_count; ++g) {
        const std::uint32_t begin = groups[g], end = groups[g + 1];
        int action = result.action;
        if (depth != v.depth) {
          for (std::uint32_t i = begin; i < end; ++i)
            rollout_[i - begin] = rollout_split_[i].particle;
          action = model_->default_action(std::span<const P>(rollout_.get(), end - begin));
        }
        const std::uint32_t first_kept = kept;
        for (std::uint32_t i = begin; i < end; ++i) {
          Outcome o = rollout_split_[i];
          StepRandom rng(stream(o.particle.scenario, depth));
          double reward = 0.0;
          const bool terminal = model_->step(o.particle.state, rng, action, reward, o.obs);
          result.value += o.particle.weight * discount * reward;
          if (keep && depth != v.depth)
            rollout_return_[o.particle.scenario] += later_discount * reward;
          if (!terminal) rollout_split_[kept++] = o;  // kept <= i: compaction in place
        }
        group_by_observation(first_kept, kept, next_groups, next_count);
      }
      next_groups[next_count] = kept;
      std::swap(groups, next_groups);
      group_count = next_count;
      n = kept;
      if (depth != v.depth) later_discount *= model_->discount();
      discount *= model_->discount();
    }
    if (keep) {
      for (std::uint32_t i = 0; i < v.particle_count; ++i) {
        continuation_[v.first_particle + i] = rollout_return_[particles[i].scenario];
      }
      v.has_continuation = true;
    }
    return result;
  }

  // Appends the starts of the runs of one observation in [begin, end) of the rollout, grouped.
  void group_by_observation(std::uint32_t begin, std::uint32_t end, std::uint32_t* starts,
                            std::uint32_t& count) {
    Outcome* const first = rollout_split_.get() + begin;
    group_by_observation(first, rollout_split_.get() + end);
    for (std::uint32_t i = begin; i < end; ++i) {
      if (i == begin || rollout_split_[i].obs != rollout_split_[i - 1].obs) starts[count++] = i;
    }
  }

  // Groups [first, last) by observation into contiguous runs, each keeping the order it had (in
  // a node, the scenarios'), in the order of their first appearance. Mostly one or two
  // observations: a pass each, through the spare buffer; past four, the rest is sorted
  // (observation, then scenario: a total, deterministic order).
  void group_by_observation(Outcome* first, Outcome* const last) {
    constexpr int kStablePasses = 4;
    for (int pass = 0; first != last; ++pass) {
      if (pass == kStablePasses) {
        std::sort(first, last, [](const Outcome& x, const Outcome& y) {
          return x.obs != y.obs ? x.obs < y.obs : x.particle.scenario < y.particle.scenario;
        });
        return;
      }
      const Observation pivot = first->obs;
      // The run already in place: often all of it (a move observes nothing new).
      Outcome* kept =
          std::find_if(first, last, [pivot](const Outcome& o) { return o.obs != pivot; });
      if (kept == last) return;
      Outcome* other = spare_.get();
      for (Outcome* o = kept; o != last; ++o) {
        if (o->obs == pivot) {
          *kept++ = *o;  // kept <= o
        } else {
          *other++ = *o;
        }
      }
      std::copy(spare_.get(), other, kept);
      first = kept;
    }
  }

  // `known`: the default policy's move and value when they are already known (a reused rollout).
  // `particles`: the node's, in the pool or not yet.
  void init_bounds(VNode& v, std::span<const P> particles, const ValuedAction* known = nullptr) {
    const double discount = discount_pow_[std::min(v.depth, config_.search_depth)];
    ValuedAction move = known != nullptr                 ? *known
                        : v.depth < config_.search_depth ? default_policy(v, particles)
                                                         : ValuedAction{};
    move.value *= discount;
    v.default_move = move;
    v.lower = move.value;
    double upper = 0.0;
    if (v.depth < config_.search_depth) {
      for (const P& p : particles) upper += p.weight * model_->upper_bound(p.state);
    }
    v.utility_upper = discount * upper;
    v.upper = discount * upper - config_.lambda;
    if (v.upper < v.lower || v.upper - v.lower < 1e-5) v.upper = v.lower;  // rounding
  }

  // Expands v by every action; false (and nothing changed) when a pool would overflow or the
  // expansion is predicted not to finish before the deadline. The prediction: the work (particle
  // steps of the children's rollouts) times the slowest rate measured recently.
  bool expand(std::uint32_t vi) {
    const std::uint32_t n = vnodes_[vi].particle_count;
    const auto a = static_cast<std::uint32_t>(actions_);
    const bool in_pool = vnodes_[vi].first_particle != kNone;
    const std::uint32_t new_particles = lazy_particles() ? (in_pool ? 0 : n) : a * n;
    if (qnode_count_ + a > config_.max_qnodes || vnode_count_ + a * n > config_.max_vnodes ||
        particle_count_ + new_particles > config_.max_tree_particles) {
      stats_->pool_exhausted = true;
      return false;
    }
    const hal::Clock* clock = limits_->clock;
    const double work =
        static_cast<double>(a) * n *
        (config_.search_depth - std::min(vnodes_[vi].depth, config_.search_depth) + 1);
    hal::TimeNs start_ns = 0;
    const SearchCut* cut = limits_->cut;
    if (cut != nullptr && stats_->expansions >= cut->expansions) {
      stats_->deadline_reached = stats_->expansion_refused = true;
      return false;
    }
    if (clock != nullptr) {
      start_ns = clock->now_ns();
      if (start_ns + static_cast<hal::TimeNs>(ns_per_work_ * work) >= limits_->deadline_ns) {
        stats_->deadline_reached = stats_->expansion_refused = true;
        return false;
      }
    }
    ++stats_->expansions;
    if (!in_pool) write_particles(vi);
    vnodes_[vi].first_q = qnode_count_;
    qnode_count_ += a;
    if (vnodes_[vi].has_continuation) {
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t p = vnodes_[vi].first_particle + i;
        reused_return_[particles_[p].scenario] = continuation_[p];
      }
    }
    for (std::uint32_t action = 0; action < a; ++action) {
      const std::uint32_t qi = vnodes_[vi].first_q + action;
      expand_action(vi, qi, static_cast<int>(action));
    }
    if (clock != nullptr) {
      const double rate = static_cast<double>(clock->now_ns() - start_ns) / work;
      ns_per_work_ = std::max(0.99 * ns_per_work_, rate);
    }
    return true;
  }

  // Puts a child's particles into the pool: its parent's (in the pool, since the parent was
  // expanded) stepped by the child's action with the same random numbers, those that saw the
  // child's observation, in the parent's order, as the expansion grouped them.
  void write_particles(std::uint32_t vi) {
    VNode& v = vnodes_[vi];
    const QNode& q = qnodes_[v.parent_q];
    const VNode& parent = vnodes_[q.parent_v];
    const int action = static_cast<int>(v.parent_q - parent.first_q);
    v.first_particle = particle_count_;
    for (std::uint32_t i = 0; i < parent.particle_count; ++i) {
      P p = particles_[parent.first_particle + i];
      StepRandom rng(stream(p.scenario, parent.depth));
      double reward = 0.0;
      Observation obs = 0;
      if (!model_->step(p.state, rng, action, reward, obs) && obs == v.obs) {
        particles_[particle_count_++] = p;
      }
    }
  }

  void expand_action(std::uint32_t vi, std::uint32_t qi, int action) {
    const VNode parent = vnodes_[vi];  // a copy: new_vnode() may not move the pool, but be clear
    // The children of the action the parent's rollout began with: that rollout went on from
    // each of them, split as their own rollouts would be.
    const bool reuse = parent.has_continuation && action == parent.default_move.action;
    double reward_sum = 0.0;
    std::uint32_t outcomes = 0;
    for (std::uint32_t i = 0; i < parent.particle_count; ++i) {
      P p = particles_[parent.first_particle + i];
      StepRandom rng(stream(p.scenario, parent.depth));
      double reward = 0.0;
      Observation obs = 0;
      const bool terminal = model_->step(p.state, rng, action, reward, obs);
      reward_sum += p.weight * reward;
      if (!terminal) scratch_[outcomes++] = Outcome{obs, p};
    }
    group_by_observation(scratch_.get(), scratch_.get() + outcomes);
    QNode q;
    q.parent_v = vi;
    q.first_child = vnode_count_;
    q.step_reward = discount_pow_[parent.depth] * reward_sum - config_.lambda;
    q.lower = q.upper = q.step_reward;
    q.utility_upper = q.step_reward + config_.lambda;
    for (std::uint32_t begin = 0; begin < outcomes;) {
      std::uint32_t end = begin + 1;
      while (end < outcomes && scratch_[end].obs == scratch_[begin].obs) ++end;
      const std::uint32_t ci = new_vnode();
      VNode& child = vnodes_[ci];
      child.parent_q = qi;
      child.depth = parent.depth + 1;
      child.obs = scratch_[begin].obs;
      child.particle_count = end - begin;
      P* const placed = lazy_particles() ? child_.get() : &particles_[particle_count_];
      if (!lazy_particles()) {
        child.first_particle = particle_count_;
        particle_count_ += child.particle_count;
      }
      double reused = 0.0;
      for (std::uint32_t k = begin; k < end; ++k) {
        placed[k - begin] = scratch_[k].particle;
        child.weight += scratch_[k].particle.weight;
        if (reuse)
          reused += scratch_[k].particle.weight * reused_return_[scratch_[k].particle.scenario];
      }
      const std::span<const P> particles(placed, child.particle_count);
      if (reuse && child.depth < config_.search_depth) {
        const ValuedAction known{model_->default_action(particles), reused};
        init_bounds(child, particles, &known);
        ++stats_->reused_rollouts;
      } else {
        init_bounds(child, particles);
      }
      q.lower += child.lower;
      q.upper += child.upper;
      q.utility_upper += child.utility_upper;
      ++q.child_count;
      stats_->max_depth = std::max(stats_->max_depth, child.depth);
      begin = end;
    }
    qnodes_[qi] = q;
  }

  std::uint32_t best_upper_action(const VNode& v) const {
    std::uint32_t best = v.first_q;
    for (std::uint32_t a = 1; a < static_cast<std::uint32_t>(actions_); ++a) {
      if (qnodes_[v.first_q + a].upper > qnodes_[best].upper) best = v.first_q + a;
    }
    return best;
  }

  std::uint32_t best_weu_child(const QNode& q) const {
    std::uint32_t best = kNone;
    double best_weu = -std::numeric_limits<double>::infinity();
    for (std::uint32_t c = q.first_child; c < q.first_child + q.child_count; ++c) {
      const double w = weu(vnodes_[c]);
      if (w > best_weu) {
        best_weu = w;
        best = c;
      }
    }
    return best;
  }

  std::uint32_t trial() {
    std::uint32_t cur = root_;
    for (;;) {
      if (config_.lambda > 0.0) exploit_blockers(cur);
      if (gap(vnodes_[cur]) <= 0.0) break;
      if (vnodes_[cur].first_q == kNone && !expand(cur)) break;
      const std::uint32_t next = best_weu_child(qnodes_[best_upper_action(vnodes_[cur])]);
      if (next == kNone) break;
      cur = next;
      if (vnodes_[cur].depth >= config_.search_depth || weu(vnodes_[cur]) <= 0.0) break;
    }
    return cur;
  }

  void update(VNode& v) {
    if (v.first_q == kNone) return;
    double lower = v.default_move.value;
    double upper = v.default_move.value;
    double utility = -std::numeric_limits<double>::infinity();
    for (std::uint32_t a = 0; a < static_cast<std::uint32_t>(actions_); ++a) {
      const QNode& q = qnodes_[v.first_q + a];
      lower = std::max(lower, q.lower);
      upper = std::max(upper, q.upper);
      utility = std::max(utility, q.utility_upper);
    }
    v.lower = std::max(v.lower, lower);
    v.upper = std::min(v.upper, upper);
    v.utility_upper = std::min(v.utility_upper, utility);
  }

  void update(QNode& q) {
    double lower = q.step_reward;
    double upper = q.step_reward;
    double utility = q.step_reward + config_.lambda;
    for (std::uint32_t c = q.first_child; c < q.first_child + q.child_count; ++c) {
      lower += vnodes_[c].lower;
      upper += vnodes_[c].upper;
      utility += vnodes_[c].utility_upper;
    }
    q.lower = std::max(q.lower, lower);
    q.upper = std::min(q.upper, upper);
    q.utility_upper = std::min(q.utility_upper, utility);
  }

  // From a node up to the root; the depth bounds the loop.
  void backup(std::uint32_t vi) {
    while (vnodes_[vi].parent_q != kNone) {
      QNode& q = qnodes_[vnodes_[vi].parent_q];
      update(q);
      vi = q.parent_v;
      update(vnodes_[vi]);
    }
  }

  // The nearest ancestor (or the node itself) whose regularised utility cannot exceed its
  // default policy's value by the cost of the nodes on the way: the papers' blocker.
  std::uint32_t find_blocker(std::uint32_t vi) const {
    std::uint32_t count = 1;
    for (std::uint32_t cur = vi;;) {
      const VNode& v = vnodes_[cur];
      if (v.utility_upper - count * config_.lambda <= v.default_move.value) return cur;
      ++count;
      if (v.parent_q == kNone) return kNone;
      cur = qnodes_[v.parent_q].parent_v;
    }
  }

  void collapse_to_default(VNode& v) { v.lower = v.upper = v.utility_upper = v.default_move.value; }

  void exploit_blockers(std::uint32_t vi) {
    for (std::uint32_t cur = vi; cur != kNone;) {
      const std::uint32_t blocker = find_blocker(cur);
      if (blocker == kNone) return;
      const VNode& v = vnodes_[cur];
      if (v.parent_q == kNone || blocker == cur) {
        collapse_to_default(vnodes_[cur]);
      } else {
        const QNode& q = qnodes_[v.parent_q];
        for (std::uint32_t c = q.first_child; c < q.first_child + q.child_count; ++c) {
          if (c != cur) collapse_to_default(vnodes_[c]);
        }
      }
      backup(cur);
      cur = v.parent_q == kNone ? kNone : qnodes_[v.parent_q].parent_v;
    }
  }

  ValuedAction best_action() const {
    const VNode& root = vnodes_[root_];
    ValuedAction best = root.default_move;
    if (root.first_q == kNone) return best;
    for (std::uint32_t a = 0; a < static_cast<std::uint32_t>(actions_); ++a) {
      const double value = qnodes_[root.first_q + a].lower;
      if (value > best.value) best = ValuedAction{static_cast<int>(a), value};
    }
    return best;
  }

  // Size of the policy the lower bound stands for: a node is a leaf when its default policy is
  // at least as good as its best action's lower bound. Bounded by the tree's depth.
  std::uint32_t policy_size_from(std::uint32_t vi) const {
    const VNode& v = vnodes_[vi];
    if (v.first_q == kNone) return 1;
    std::uint32_t best = v.first_q;
    for (std::uint32_t a = 1; a < static_cast<std::uint32_t>(actions_); ++a) {
      if (qnodes_[v.first_q + a].lower > qnodes_[best].lower) best = v.first_q + a;
    }
    if (qnodes_[best].lower <= v.default_move.value) return 1;
    std::uint32_t size = 1;
    const QNode& q = qnodes_[best];
    for (std::uint32_t c = q.first_child; c < q.first_child + q.child_count; ++c) {
      size += policy_size_from(c);
    }
    return size;
  }

  const M* model_ = nullptr;
  SolverConfig config_;
  int actions_ = 0;
  std::unique_ptr<VNode[]> vnodes_;
  std::unique_ptr<QNode[]> qnodes_;
  std::unique_ptr<P[]> particles_;
  std::unique_ptr<Outcome[]> scratch_;
  std::unique_ptr<P[]> child_;  // a new child's particles while its bounds are computed (lazy)
  std::unique_ptr<P[]> rollout_;
  std::unique_ptr<Outcome[]> rollout_split_;
  std::unique_ptr<Outcome[]> spare_;              // the grouping's second half
  std::unique_ptr<std::uint32_t[]> group_begin_;  // two rows of K + 1: this depth's, the next's
  std::unique_ptr<double[]> continuation_;    // per tree particle: its node's rollout past step one
  std::unique_ptr<double[]> rollout_return_;  // per scenario, while a rollout runs
  std::unique_ptr<double[]> reused_return_;   // per scenario, while a node is expanded
  std::unique_ptr<std::uint64_t[]> streams_;
  std::unique_ptr<double[]> discount_pow_;
  std::uint32_t vnode_count_ = 0;
  std::uint32_t qnode_count_ = 0;
  std::uint32_t particle_count_ = 0;
  std::uint32_t root_ = 0;
  SearchStats* stats_ = nullptr;
  const SearchLimits* limits_ = nullptr;
  double ns_per_work_ = 0.0;  // measured cost of one particle step of an expansion
};

}  // namespace socnav::planner::despot
