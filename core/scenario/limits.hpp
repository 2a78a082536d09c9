#pragma once
// The one table of what a scenario and a run may hold. The scenario file reader, the CLI's
// overrides and the app's fields all check against it, so that what one of them accepts the
// others accept too, and no value makes a run that nobody can mean (docs/scenario-format.md
// lists them).
#include <cmath>
#include <optional>
#include <string>

namespace wmr {
struct Scenario;
}

namespace wmr::limits {

struct Range {
  double lo, hi;
  bool loOpen = false;  // lo itself is excluded (a positive quantity)
  bool contains(double v) const {
    return std::isfinite(v) && v <= hi && (loOpen ? v > lo : v >= lo);
  }
  // "[lo, hi]" or "(lo, hi]", as the messages print it.
  std::string text() const;
};

inline constexpr Range kPosition{-1e4, 1e4};       // m: poses, sinusoid centres and amplitudes
inline constexpr Range kAngle{-100.0, 100.0};      // rad: headings, sinusoid phases
inline constexpr Range kFrequency{-100.0, 100.0};  // rad/s of a sinusoid reference
inline constexpr Range kDuration{0.0, 86400.0, true};  // s
inline constexpr Range kDt{1e-3, 10.0};             // s: the controller's step
inline constexpr Range kN{1, 2000};                 // prediction steps
inline constexpr Range kWeight{0.0, 1e6, true};     // Q and R positive definite (13)
inline constexpr Range kGain{0.0, 1e6};             // alpha, beta of (15)
inline constexpr Range kVMin{-10.0, 0.0}, kVMax{0.0, 10.0, true};            // m/s, (21)
inline constexpr Range kOmegaMin{-20.0, 0.0}, kOmegaMax{0.0, 20.0, true};    // rad/s, (21)
inline constexpr Range kTimeLimit{0.0, 3600.0};     // s per solve; 0: SolverOptions::wallClockLimit
inline constexpr Range kSpeed{1e-3, 1e9};           // pace, times real time (1e9: unpaced)

// How a run is solved (SolverOptions): the Controller panel's fields and a file's "solver".
inline constexpr Range kTolerance{0.0, 1.0, true};  // the solver's convergence tolerance
inline constexpr Range kIterations{1, 100000};      // iterations per solve
inline constexpr Range kModelSubsteps{1, 100};      // RK4 substeps of the NMPC's model per dt

// The embedded simulator's effects (SimulatorOptions): its panel and a file's "simulator".
inline constexpr Range kNoiseSigma{0.0, 1.0};               // m or rad, standard deviation
inline constexpr Range kAcceleration{0.0, 1000.0, true};    // m/s^2 or rad/s^2
inline constexpr Range kSlipFactor{0.0, 2.0};               // fraction of the command achieved
inline constexpr Range kSlipSpread{0.0, 1.0};               // standard deviation of the factors
inline constexpr Range kSeed{0, 4294967295.0};              // 32-bit seed
inline constexpr Range kSimulatorSubsteps{1, 1000};         // integration substeps per dt

// Closed-loop steps of one run, and their product with N (the work of a run grows with
// both): a day at 0.3 s is 288 000 steps; 10^6 steps at N = 30 take about ten minutes here.
inline constexpr double kMaxSteps = 1e6;
inline constexpr double kMaxHorizonSteps = 3e7;

// What is wrong with the size of a run of this scenario (its steps, and N times steps),
// with the limit named; nothing when it is inside both.
std::optional<std::string> runSizeError(const Scenario& s);

}  // namespace wmr::limits
