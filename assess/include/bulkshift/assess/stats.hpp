#pragma once
/// \file stats.hpp
/// Statistics over repeats: the tilting test's seeds (tilt.hpp, AngleStats) and a sweep's
/// fills (roll.hpp, SweepRequest::fills). Sample standard deviation (n - 1) and the two-sided
/// 95 % interval of the mean from Student's t.
#include <optional>
#include <vector>

namespace bulkshift::assess {

/// Two-sided Student-t quantile t_{1-alpha/2, dof}, e.g. studentT(0.95, 2) = 4.303; NaN for
/// dof < 1 or a confidence outside (0, 1).
double studentT(double confidence, int dof);

/// Mean, sample standard deviation and 95 % half-width over the values present (a missing
/// value, std::nullopt, is left out; so is a NaN). NaN where it is undefined: the mean of none,
/// the standard deviation and half-width of fewer than two.
struct SampleStats {
  int count = 0;            ///< values present
  double mean = 0.0;
  double stdev = 0.0;       ///< sample standard deviation (n - 1)
  double ci95Half = 0.0;    ///< t_{0.975, n-1} stdev / sqrt(n)
  double min = 0.0, max = 0.0;
};
SampleStats sampleStats(const std::vector<std::optional<double>>& values);

}  // namespace bulkshift::assess
