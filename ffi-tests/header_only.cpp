// graspspan.hpp (and through it graspspan.h) must compile first in a
// translation unit, as C++17.
#include <graspspan.hpp>

[[nodiscard]] bool header_only_cpp(const graspspan::Grasp& g) {
  return graspspan::filter(g).value_or(false);
}
