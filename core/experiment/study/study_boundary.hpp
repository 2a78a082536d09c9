#pragma once
// The boundary of the region where (17a) and (17b) hold, drawn over a study's map. Only the
// weights (13) and the gains (15) enter (17); a study that sweeps one of them has a
// boundary, any other study is admissible everywhere or nowhere.
#include <vector>

#include "core/experiment/study/study.hpp"

namespace wmr::study {

struct Segment {
  double x0, y0, x1, y1;  // in cell units of the map (StudyAxis::indexOf)
};

struct Admissibility {
  enum class Kind { Everywhere, Nowhere, Partly } kind = Kind::Everywhere;
  // Where (17a) or (17b) stops holding while the other holds, over the map's extent
  // [-0.5, columns - 0.5] x [-0.5, rows - 0.5], sampled `resolution` times per cell.
  std::vector<Segment> boundary;
};

Admissibility admissibility(const StudyConfig& c, int resolution = 8);

struct Point {
  double x, y;
};
// The segments joined end to end into polylines (a closed one ends where it starts), for
// drawing the boundary as lines rather than thousands of pieces.
std::vector<std::vector<Point>> polylines(const std::vector<Segment>& segments);

// Whether (17) holds at the map point (x, y) in cell units (between cells too).
bool admissibleAt(const StudyConfig& c, double x, double y);

}  // namespace wmr::study
