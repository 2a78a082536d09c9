#include "core/experiment/study/study_param.hpp"

#include <sstream>
#include <stdexcept>

namespace wmr::study {

std::string number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

Param param(std::string_view name) {
  if (const settings::Parameter* p = settings::findParameter(name)) return p;
  throw std::invalid_argument("no parameter named " + std::string(name) + " (" + paramNames() + ")");
}

std::optional<Param> findParam(std::string_view name) {
  if (const settings::Parameter* p = settings::findParameter(name)) return p;
  return std::nullopt;
}

}  // namespace wmr::study
