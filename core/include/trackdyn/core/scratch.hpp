#pragma once
// The value every state, workspace and scratch buffer starts with. A checking build (cmake -DTRACKDYN_NAN_INIT=ON)
// starts them as quiet NaN, as EIGEN_INITIALIZE_MATRICES_BY_NAN does for Eigen's uninitialised constructors, so a
// read of an entry nothing has written turns the results non-finite instead of silently reading 0.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

namespace trackdyn {

#ifdef TRACKDYN_NAN_INIT
inline constexpr double kScratchInit = std::numeric_limits<double>::quiet_NaN();
#else
inline constexpr double kScratchInit = 0.0;
#endif

/// Sizes an Eigen vector or matrix (size or rows, cols) and fills it with kScratchInit.
template <typename Derived, typename... Size>
void scratch_fill(Eigen::PlainObjectBase<Derived>& buffer, Size... size) {
  buffer.setConstant(size..., kScratchInit);
}

/// Sizes a std::vector<double> to n and fills it with kScratchInit.
inline void scratch_fill(std::vector<double>& buffer, std::size_t n) { buffer.assign(n, kScratchInit); }

}  // namespace trackdyn
