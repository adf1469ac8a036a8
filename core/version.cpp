#include "core/version.hpp"

namespace gnp {

const char* version_string() noexcept {
  return "0.1.0";
}

}  // namespace gnp
