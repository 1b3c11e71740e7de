// Running independent tasks on a TBB arena of a chosen size, reporting progress from the
// calling thread.
#pragma once

#include "shadeproof/formulas/scalar.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <type_traits>

namespace shadeproof::reference {

// Runs task(i) for i in [0, count) on `threads` threads (0: all). With a progress callback
// the work runs on a helper thread while the calling thread reports the fraction done
// (mapped to [from, to]) every tenth of a second. Tasks must not throw.
void run_parallel(std::size_t count, int threads, const std::function<void(double)>& progress,
                  double from, double to, const std::function<void(std::size_t)>& task);

// Every task working in S constructs one before creating any scalar: for MPFR it sets the
// thread's default precision (formulas::MpfrPrecision); for the other types it does nothing.
template <class S>
class TaskPrecision {
 public:
  explicit TaskPrecision(int bits) {
    if constexpr (std::is_same_v<S, formulas::mpfr_float>) guard_.emplace(bits);
  }

 private:
  std::optional<formulas::MpfrPrecision> guard_;
};

}  // namespace shadeproof::reference
