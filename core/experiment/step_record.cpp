#include "core/experiment/step_record.hpp"

namespace wmr {

const char* toString(RunEnd e) {
  switch (e) {
    case RunEnd::Completed: return "completed";
    case RunEnd::Stopped: return "stopped";
    case RunEnd::Faulted: return "faulted";
    case RunEnd::Interrupted: return "interrupted";
  }
  return "unknown";
}

}  // namespace wmr
