// A test library for external objects (tests/e2e/ExternalCounter.mo): the constructor writes
// "constructed" to a log file and the destructor appends "destructed", so run_e2e.py can check
// that each runs exactly once, whether the run completes, fails an assert or fails in an external
// function (vmt_external_error at the requested time).
#include <cstdio>
#include <string>

#include "solver/ExternalError.h"

namespace {

struct Counter {
  std::string log;
  double rate;
  double failAt;  // vmt_external_error from this time on; 0: never
};

void append(const std::string& path, const char* mode, const char* line) {
  if (std::FILE* f = std::fopen(path.c_str(), mode)) {
    std::fputs(line, f);
    std::fclose(f);
  }
}

}  // namespace

extern "C" void* vmt_test_counter_open(const char* log, double rate, double failAt) {
  append(log, "w", "constructed\n");
  return new Counter{log, rate, failAt};
}

extern "C" void vmt_test_counter_close(void* handle) {
  auto* counter = static_cast<Counter*>(handle);
  append(counter->log, "a", "destructed\n");
  delete counter;
}

// rate * x, or an error from failAt on.
extern "C" double vmt_test_counter_rate(void* handle, double t, double x) {
  const auto* counter = static_cast<const Counter*>(handle);
  if (counter->failAt > 0 && t >= counter->failAt) vmt_external_error("vmt_test_counter_rate: failure requested");
  return counter->rate * x;
}
