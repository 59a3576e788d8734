// Joint velocities and accelerations estimated from a log of positions, for logs that hold what
// a robot records (encoders and motor currents: t, q and tau), as identification's rates
// (the practice of Swevers et al. 1997 and 2007, docs/references.md):
//   1. the samples on a uniform grid of the median step (linear interpolation of q and tau,
//      where the time column shows jitter; a grid of the samples themselves otherwise);
//   2. q and tau low-passed by the same zero-phase filter: a 4th-order Butterworth run forwards
//      and backwards (its gain squared: -6 dB at the cutoff, no phase lag), the ends padded by
//      odd reflection and started at rest on their first value;
//   3. qd and qdd of the filtered q by central differences;
//   4. the filter's transient dropped at both ends, 3 fs / fc samples each (the padding twice that).
// tau filtered alike keeps the fit's two sides in phase: what the filter takes off q's noise it
// also takes off tau's, and the trajectory's own band (well below the cutoff) passes both.
#pragma once

#include <optional>
#include <string>

#include "identify/log.hpp"

namespace eomgen::identify {

/// The default cutoff: a tenth of the sampling rate, at most 20 Hz (an excitation trajectory's
/// harmonics lie below a few hertz; a motor's current noise well above).
double default_cutoff(double sampling_rate);

/// A log's rates as estimated, and how.
struct EstimatedRates {
  Log log;                  // t, q, qd, qdd and tau on the grid, the transient dropped
  double sampling_rate = 0;  // of the grid (Hz)
  double cutoff = 0;         // of the filter (Hz)
  bool resampled = false;    // the log's steps were uneven: q and tau interpolated onto the grid
  int dropped = 0;           // samples dropped at each end
  bool qd_estimated = false;  // qd from q; otherwise qdd alone, from the given qd
  /// One line for people: what was estimated, and how.
  std::string summary() const;
};

/// The rates `log` lacks (qd and qdd, or qdd alone: from the given qd, filtered the same way)
/// estimated from its t column. Throws a DescriptionError, at the line and column of the sample,
/// where t does not increase, where a step is more than 3 times the median (a gap), or where too
/// few samples remain after the transient; and where the cutoff is not below half the sampling
/// rate (Nyquist).
EstimatedRates estimate_rates(const Log& log, std::optional<double> cutoff = std::nullopt);

}  // namespace eomgen::identify
