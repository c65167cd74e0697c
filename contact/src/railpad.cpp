#include "trackdyn/contact/railpad.hpp"

#include <algorithm>
#include <cmath>

#include "number.hpp"

namespace trackdyn::contact {
using detail::number;

double Railpad::steepest_stiffness() const {
  double k = stiffness > 0 ? stiffness : 0.0;
  if (curve) {
    const std::vector<double>& xs = curve->x();
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) k = std::max(k, curve->slope(xs[i]));
  }
  return k;
}

std::vector<std::string> Railpad::validate() const {
  std::vector<std::string> problems;
  if (curve) {
    if (stiffness != 0.0)
      problems.push_back("pad.stiffness: expected absent with pad.curve, got " + number(stiffness));
  } else if (!(stiffness > 0.0) || !std::isfinite(stiffness)) {
    problems.push_back("pad.stiffness: expected > 0 N/m, got " + number(stiffness));
  }
  if (!(damping >= 0.0) || !std::isfinite(damping))
    problems.push_back("pad.damping: expected >= 0 N s/m, got " + number(damping));
  return problems;
}

}  // namespace trackdyn::contact
