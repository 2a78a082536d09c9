#pragma once
// Studies of more than two parameters: a seeded Latin hypercube over the axes' ranges (fewer
// points than the full grid, every axis's range still covered evenly), and the two-parameter
// slices of a full grid that a map can draw.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/experiment/study/study.hpp"

namespace wmr::study {

// `count` points, one value per axis each: every axis's range (in log for a log axis; a list
// axis's list) cut into `count` strata, one point per stratum, the strata of the axes paired
// by seeded permutations and each point uniform within its stratum. Whole-valued parameters
// (N, delay) are rounded. The same seed gives the same points on every machine.
std::vector<std::vector<double>> latinHypercube(const std::vector<StudyAxis>& axes, int count,
                                                std::uint64_t seed);

// A slice of a full grid: axes a (x) and b (y), the others at `at` (one value per axis; the
// entries of a and b are not read).
struct Slice {
  int a = 0, b = 1;
  std::vector<double> at;
};

// The grid value nearest `value` on axis `axis` (nearest in log on a log axis).
double nearestOnAxis(const StudyAxis& axis, double value);
// The slice's two-axis study (the others' values set into its base) and its cells, indexed
// as that study's.
StudyConfig sliceConfig(const StudyConfig& c, const Slice& s);
std::vector<CellResult> sliceCells(const StudyConfig& c, const std::vector<CellResult>& cells, const Slice& s);

// The pair of axes whose values explain most of `metric`'s variance for the design in lane
// `lane` (the share of the variance between the means over that pair's values), the others
// at the grid values nearest the base study's. Throws StudyError for fewer than two axes.
Slice defaultSlice(const StudyConfig& c, const std::vector<CellResult>& cells, const MetricInfo& metric, int lane);

}  // namespace wmr::study
