// The NASA Task Load Index (NASA-TLX) a participant gives after a trial: six subscales rated 0..100
// (the paper form's 21 marks are the multiples of 5). tovsim keeps the raw TLX, the unweighted mean
// of the six (Hart, "NASA-Task Load Index (NASA-TLX); 20 years later", HFES 2006), and no pairwise
// weights. The names are those of the records' columns, the window's form and the wire's order.
#pragma once

#include <array>

namespace tov {

inline constexpr int kTlxScales = 6;
inline constexpr const char* kTlxScaleNames[kTlxScales] = {"mental",      "physical", "temporal",
                                                           "performance", "effort",   "frustration"};

/// One trial's ratings, in the order of kTlxScaleNames.
struct Workload {
  std::array<double, kTlxScales> ratings{};
  /// The raw TLX: the mean of the six ratings.
  double raw() const {
    double sum = 0.0;
    for (double r : ratings) sum += r;
    return sum / kTlxScales;
  }
};

}  // namespace tov
