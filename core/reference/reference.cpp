#include "core/reference/reference.hpp"

#include <sstream>

namespace wmr {

std::string ParkingReference::describe() const {
  std::ostringstream os;
  os << "parking pose (" << goal_.x << " m, " << goal_.y << " m, " << goal_.theta << " rad)";
  return os.str();
}

}  // namespace wmr
