// Clusters Fitness Function (eq. 2) and Distance Fitness Function.
#include "fitness.hpp"

#include <cmath>
#include <cstdlib>

namespace glassbot::detector::internal {

double ClusterFitness(double c_ind, double md, double sigma_c, double sigma_d) {
  return std::exp(-(c_ind * c_ind / (2.0 * sigma_c * sigma_c) + md * md / (2.0 * sigma_d * sigma_d)));
}

double DistanceFitness(double distance, double sigma) {
  return std::exp(-distance * distance / (2.0 * sigma * sigma));
}

std::vector<double> ClusterFitnessTable(const Clusters& clusters, const Options& options) {
  const int n = clusters.count();
  std::vector<double> table(static_cast<size_t>(n) * n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double c_ind = std::abs(clusters.rank[a] - clusters.rank[b]);
      const double md = std::hypot(clusters.centres[a].x - clusters.centres[b].x,
                                   clusters.centres[a].y - clusters.centres[b].y);
      table[a * n + b] = ClusterFitness(c_ind, md, options.sigma_c, options.sigma_d);
    }
  }
  return table;
}

}  // namespace glassbot::detector::internal
