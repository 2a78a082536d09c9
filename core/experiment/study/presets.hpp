#pragma once
// Studies that answer the paper's questions in one click, each with the sentence that says
// what it shows (the app's Study dock and `wmr-nmpc-cli sweep --preset` offer the same).
#include <string>
#include <string_view>
#include <vector>

#include "core/experiment/study/study.hpp"

namespace wmr::study {

struct Preset {
  std::string_view name;      // "stall-map", as --preset spells it
  std::string_view title;     // "Stall map", as the app lists it
  std::string_view sentence;  // what it teaches
  std::string_view metric;    // the metric its map shows first
  StudyConfig config;
};

const std::vector<Preset>& presets();
const Preset* findPreset(std::string_view name);
std::string presetNames();

}  // namespace wmr::study
