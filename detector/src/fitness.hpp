// Support fitness functions (paper III-B): the Clusters Fitness Function of eq. (2) and the
// Distance Fitness Function; a connection (p_i, p_e) weighs W = W_C * W_D.
#pragma once

#include <vector>

#include "clustering.hpp"
#include "glassbot/detector/options.hpp"

namespace glassbot::detector::internal {

// eq. (2): W_C = exp(-(c_ind^2 / (2 sigma_c^2) + md^2 / (2 sigma_d^2))).
double ClusterFitness(double c_ind, double md, double sigma_c, double sigma_d);

// Gaussian of the image distance between p_i and p_e (reference px): exp(-d^2 / (2 sigma^2)).
double DistanceFitness(double distance, double sigma);

// W_C between every pair of clusters, row-major count x count: c_ind = rank difference,
// md = distance of the centres.
std::vector<double> ClusterFitnessTable(const Clusters& clusters, const Options& options);

}  // namespace glassbot::detector::internal
