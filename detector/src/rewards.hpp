// Feature-reward functions (paper III-A): the feature distortion of a connection (p_i, p_e)
// and the reward each of the six feature cues gives it, eq. (3).
#pragma once

#include <array>
#include <vector>

#include "glassbot/detector/reward_model.hpp"
#include "nodes.hpp"

namespace glassbot::detector::internal {

// Seen through glass, a colour is blended with the light the surface reflects and scatters, so
// its saturation is scaled down by a share that depends on the glass, not on how vivid the
// colour was: the saturation distortion is that share. Below this exterior saturation (8-bit
// HSV) the share is taken of this value instead, so that near-grey pairs do not divide noise
// (32 beat 16 and 64 on validation renders).
constexpr float kSaturationFloor = 32.0f;

// What differs between an interior point and its exterior counterpart.
struct Distortion {
  double cr = 0, cb = 0;          // |Cr_i - Cr_e|, |Cb_i - Cb_e|
  double saturation = 0;          // (S_e - S_i) / max(S_e, kSaturationFloor): the share of the
                                  // exterior's saturation the interior lost (> 0: less vivid)
  double highlight_distance = 0;  // distance of p_i to the nearest highlight, reference px
  double michelson_interior = 0, michelson_exterior = 0;
  double ncc = 0;                 // NCC of the two patches
  bool ncc_valid = false;         // both patches textured
};

Distortion ComputeDistortion(const NodeSet& nodes, int interior, int exterior);

// Hand-set models: Gaussian of the distance to the closest highlight point ...
double HighlightReward(double distance_px, double sigma_px);
// ... a threshold on the lowering of Michelson contrast inside relative to outside ...
double IntensityReward(double michelson_interior, double michelson_exterior,
                       const HandSetParameters& parameters);
// ... and a band on the normalized cross-correlation.
double CrossCorrelationReward(double ncc, bool valid, const HandSetParameters& parameters);

// I_{i,j}^f = Rw(d) for every feature f, in Feature order.
std::array<double, kFeatureCount> FeatureRewards(const Distortion& d, const RewardModel& model);
// The same with the highlight reward given: it depends on p_i alone (its distance to the
// nearest highlight), so a caller scoring k connections of one point computes it once.
std::array<double, kFeatureCount> FeatureRewards(const Distortion& d, const RewardModel& model,
                                                 double highlight_reward);

// n_d^tr and n_d^bg of eq. (1), over equal bins of [lo, hi) (d outside goes to the end bins).
class RewardHistogram {
 public:
  RewardHistogram(double lo, double hi, int bins);
  // Counts d once, or `weight` times (a connection's fitness W, so that the table describes the
  // connections as eq. (4) weighs them: mostly those to a similar background).
  void Add(double d, bool transparent, double weight = 1.0);
  double TransparentTotal() const;
  // Rw(d) = n_tr / (n_tr + n_bg), eq. (1), with each class reweighted to half of the sample set
  // (so the table does not learn how rare glass is), both histograms smoothed by a Gaussian of
  // smoothing_bins (a density estimate, not raw counts: sparse bins far out do not spike), and
  // prior_strength * (mean bin count) added to every bin of both classes, which pulls bins with
  // little evidence towards 0.5 ("no evidence").
  RewardTable Table(double prior_strength, double smoothing_bins) const;

 private:
  double lo_, hi_;
  std::vector<double> transparent_, background_;
};

}  // namespace glassbot::detector::internal
