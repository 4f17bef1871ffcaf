#pragma once
/// \file integer_successors.hpp
/// The integer fast path of the successor generator: the same proposals and
/// outcomes as SuccessorGenerator::actions(), computed on a configuration of
/// Gaussian integers, each successor given as a patch of its parent (one
/// robot's new l and d) instead of a configuration of GMP rationals.  It
/// allocates nothing per successor once its buffers have grown.

#include "algorithms/algorithm.hpp"
#include "geometry/integer_configuration.hpp"
#include "schedulers/proposal_kinds.hpp"
#include "schedulers/proposals.hpp"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace ascat {

/// A successor: the parent with every point scaled by `mult` over the
/// denominator den * mult, except the acting robot, whose l and d are these.
struct IntegerOutcome {
  std::uint32_t probability = 0;  ///< id: IntegerSuccessors::probability(id)
  std::int64_t mult = 1;
  GaussianInteger l, d;
};

struct IntegerAction {
  int robot = 0;
  bool compute = false;
  std::uint32_t residual = 0;  ///< probability id of the mass cut off by Expansion::max_outcomes
  std::uint32_t coins = 0;     ///< value id (IntegerSuccessors::probability) of the expected coins
  std::uint32_t begin = 0, end = 0;  ///< outcomes [begin, end) of IntegerActions::outcomes
};

struct IntegerActions {
  std::vector<IntegerAction> actions;
  std::vector<IntegerOutcome> outcomes;
  void clear() {
    actions.clear();
    outcomes.clear();
  }
};

class IntegerSuccessors {
public:
  /// Whether the integer path covers this setting: min-move, scales and
  /// fractions that fit in 61 bits, and, with extended proposals, an
  /// algorithm without scheduler suggestions or whose suggestions follow a
  /// rule this class reproduces (Algorithm::suggestion_rule()).  Blind
  /// models and models with vision alike.
  static bool covers(const Model& m, const Algorithm& a, const ProposalOptions& o);

  /// Precondition: covers(m, a, o).  `a` must outlive this object.
  IntegerSuccessors(const Model& m, const Algorithm& a, ProposalOptions o, Expansion e);

  /// The actions of SuccessorGenerator::actions(to_configuration(c)), in the
  /// same order, with the same outcomes in the same order.  One difference:
  /// SuccessorGenerator removes frames proposed twice, this does not, so an
  /// action may be followed later by a copy of itself (same robot, same
  /// outcomes); a search that keeps the first of equal actions lists the
  /// same actions either way.  Returns false, with `out` unspecified, when
  /// an exact value does not fit in 64/128 bits: use the exact path then.
  /// Cost: O(robots x frames x outcomes) integer operations; the algorithm
  /// is asked once per distinct view (with vision: per distinct local view,
  /// up to scale where Algorithm::scales_with_view() allows, among the
  /// views of the last states met) over the object's lifetime.
  bool actions(const IntegerConfiguration& c, IntegerActions& out);

  /// The probability (or expected coins) with id `id`; equal ids <=> equal
  /// values.  Probabilities and coins share the one table of exact values.
  const Rational& probability(std::uint32_t id) const { return probabilities_[id]; }
  bool positive(std::uint32_t id) const { return sgn(probabilities_[id]) > 0; }

private:
  /// (a + b i) / c with c > 0, every part below kIntegerLimit.
  struct GaussianRational {
    std::int64_t a = 0, b = 0, c = 1;
  };
  /// A point of interest or a stop: n / (den * e), e > 0.
  struct ScaledPoint {
    GaussianInteger n;
    std::int64_t e = 1;
  };
  /// What depends on a robot's view only (cached: algorithms are oblivious).
  struct ViewData {
    bool ready = false;
    bool fits = true;         ///< every rho below fits; otherwise the exact path
    bool invariant = false;   ///< Algorithm::frame_invariant()
    FrameLayout layout;       ///< the frame kinds of this view's robot (schedulers/proposal_kinds.hpp)
    std::vector<std::uint32_t> alt_begin;  ///< outcome offsets of each alternative, and the total
    std::vector<std::uint32_t> outcome_probability;
    std::vector<std::uint32_t> residual;
    std::vector<std::uint32_t> coins;  ///< per alternative: the expected coins (sum of probability x coins)
    /// rho[kind * total + offset]: the global displacement factor of an
    /// outcome under a frame of that kind (see the .cpp).
    std::vector<GaussianRational> rho;
  };

  /// With vision: what the algorithm answers for one local view, cached
  /// by the view's integer form (see the .cpp).
  struct VisionView {
    bool fits = true;        ///< every destination below fits; otherwise the exact path
    bool invariant = false;  ///< Algorithm::frame_invariant()
    bool scales = false;     ///< Algorithm::scales_with_view(): the key is the view's shape
    std::vector<std::uint32_t> alt_begin;  ///< outcome offsets of each alternative, and the total
    std::vector<GaussianRational> destination;  ///< local, of the keyed view
    std::vector<std::uint32_t> outcome_probability, residual, coins;
    /// The frames of a robot whose identity view this is and that is not
    /// frame-invariant: per kind, the factor of frame_factor() for the keyed
    /// view (divide coincidence factors by the view's scale) and whether it
    /// mirrors.  Built on first use.
    bool frames_ready = false;
    FrameLayout layout;
    std::vector<GaussianRational> factor;
    std::vector<std::uint8_t> mirrored;
  };
  struct KeyHash {
    std::size_t operator()(const std::vector<std::int64_t>& k) const;
  };
  /// A view met: its entry and the scale s = num / den of the met view
  /// over the keyed one (1 for an exact key).
  struct ScaledView {
    VisionView* view = nullptr;
    i128 num = 1, den = 1;
  };
  /// The cache's bounds: views, and destinations plus frame factors held.
  static constexpr std::size_t kMaxVisionViews = std::size_t{1} << 16;
  static constexpr std::size_t kMaxVisionValues = std::size_t{1} << 20;

  std::uint32_t intern(const Rational& p);
  ScaledView vision_view(bool sees_only_itself, i128 qa, i128 qb, i128 r, bool mirror);
  VisionView& build_vision_view(std::size_t count, std::int64_t den, bool scaled);
  void vision_frames(VisionView& v);
  void vision_compute_actions(const IntegerConfiguration& c, int k, IntegerActions& out);
  void emit_vision(const IntegerConfiguration& c, int k, const ScaledView& sv, i128 zna, i128 znb, i128 zm,
                   bool mirror, IntegerActions& out);
  void emit_suggestions(const IntegerConfiguration& c, int k, IntegerActions& out);
  ViewData& view_data(int key);
  void compute_actions(const IntegerConfiguration& c, int k, IntegerActions& out);
  void move_actions(const IntegerConfiguration& c, int k, IntegerActions& out);
  void emit_compute(const IntegerConfiguration& c, int k, const ViewData& v, std::size_t kind,
                    const ScaledPoint* target, IntegerActions& out);
  void points_of_interest(const IntegerConfiguration& c);

  Model model_;
  const Algorithm& algorithm_;
  ProposalOptions proposals_;
  Expansion expansion_;
  std::vector<Rational> probabilities_;
  std::uint32_t one_ = 0, zero_ = 0;
  std::array<ViewData, 3> views_;  ///< keyed by the weak local bit: absent, false, true
  std::vector<std::pair<std::int64_t, std::int64_t>> fractions_;  ///< extended: 0 < num/den < 1
  std::int64_t min_num_ = 0, min_den_ = 1;
  std::vector<ScaledPoint> poi_;     ///< of the current configuration
  std::vector<ScaledPoint> stops_;   ///< of the current moving robot
  // With vision.
  bool voronoi_suggestions_ = false;  ///< extended proposals and SuggestionRule::voronoi_coin
  std::int8_t bit_ = -1;              ///< the acting robot's weak bit: -1 absent, 0, 1
  std::uint32_t half_ = 0;            ///< probability id of 1/2
  std::size_t vision_values_ = 0;     ///< destinations and factors the cache holds
  std::unordered_map<std::vector<std::int64_t>, VisionView, KeyHash> vision_;
  std::vector<std::int64_t> key_;
  std::vector<GaussianInteger> relative_;          ///< distinct l_i - p of the acting robot, over den
  std::vector<std::pair<i128, i128>> local_;       ///< its view in the frame at hand, over r
};

}  // namespace ascat
