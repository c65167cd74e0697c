// libFuzzer harness for the two-column CSV tables (contact/src/csv_table.cpp) and the readers built
// on them: pad force curves, measured rail profiles and wheel out-of-roundness. Input: byte 0 picks
// the reader, the rest is the file. The file is an anonymous memory file (memfd), so the readers
// take their normal path through std::ifstream without touching the disk. A table that reads is
// then interpolated at its points, between them and beyond its ends (wheel profiles: over and
// beyond one revolution).
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "trackdyn/contact/force_curve.hpp"
#include "trackdyn/contact/irregularity.hpp"
#include "trackdyn/contact/wheel_defect.hpp"
#include "trackdyn/core/error.hpp"

namespace {

// The path of a memory file holding `data` (reused from one input to the next).
std::string memory_file(const std::uint8_t* data, std::size_t size) {
  static const int fd = memfd_create("fuzz_csv", 0);
  if (fd < 0 || ftruncate(fd, 0) != 0 ||
      (size > 0 && pwrite(fd, data, size, 0) != static_cast<ssize_t>(size))) {
    std::perror("fuzz_csv: memory file");
    std::abort();
  }
  return "/proc/self/fd/" + std::to_string(fd);
}

std::vector<double> probes(const std::vector<double>& x) {
  std::vector<double> p{-1e300, 0.0, 1e300};
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.push_back(x[i]);
    if (i + 1 < x.size()) p.push_back(0.5 * x[i] + 0.5 * x[i + 1]);
  }
  return p;
}

volatile double sink;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string path = memory_file(data + 1, size - 1);
  namespace c = trackdyn::contact;
  try {
    switch (data[0] % 3) {
      case 0: {
        const c::ForceCurve f = c::load_force_curve_csv(path);
        for (double x : probes(f.x())) sink = f.value(x) + f.slope(x);
        break;
      }
      case 1: {
        const c::MeasuredProfile p = c::load_measured_profile_csv(path, data[0] & 0x80 ? -1.0 : 1.0);
        for (double x : probes(p.x())) sink = p.value(x) + p.slope(x);
        break;
      }
      default: {
        const c::WheelProfile w = c::load_wheel_profile_csv(path);
        for (double t : {-1e300, -7.0, -1.0, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 6.3, 7.0, 1e300})
          sink = w.value(t) + w.derivative(t);
        break;
      }
    }
  } catch (const trackdyn::InputError&) {
  }
  return 0;
}
