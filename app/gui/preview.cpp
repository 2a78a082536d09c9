#include "app/gui/preview.hpp"

#include <algorithm>

namespace wmr::gui {

ScenarioPreview previewOf(const Scenario& s) {
  ScenarioPreview p;
  if (s.reference.kind == ReferenceKind::Parking) {
    p.goal = s.reference.goal;
    return p;
  }
  const auto ref = s.reference.make();
  // A periodic path is drawn once, however long the run: the map redraws it every frame.
  const double period = s.reference.sinusoid.period();
  const double span = period > 0.0 ? std::min(s.duration, period) : s.duration;
  // 0.05 s is smooth at the paper's speeds (0.5 m/s: 2.5 cm between samples); the cap keeps
  // a long typed-in duration cheap.
  const int n = std::clamp(int(span / 0.05), 2, 4000);
  for (int k = 0; k <= n; ++k) {
    const ReferenceSample r = ref->at(span * k / n);
    p.pathX.push_back(r.x);
    p.pathY.push_back(r.y);
  }
  return p;
}

}  // namespace wmr::gui
