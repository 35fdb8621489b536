#include "dyncomic/snapshot/scene2d.h"

#include <algorithm>

namespace dyncomic {

double Scene2D::aspect() const {
  if (size.y() <= 0) return 1.0;
  return std::max(size.x(), 0.0) / size.y();
}

}  // namespace dyncomic
