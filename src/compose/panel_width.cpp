#include "dyncomic/compose/panel_width.h"

#include <algorithm>
#include <cmath>

namespace dyncomic {

double natural_panel_width(double aspect, double panel_height, double max_width) {
  if (!std::isfinite(aspect) || aspect <= 0) aspect = 1;
  const double width = panel_height * std::clamp(aspect, kMinPanelAspect, kMaxPanelAspect);
  return std::min(width, max_width);
}

}  // namespace dyncomic
