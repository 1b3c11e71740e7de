// Shared by the gate file tests: a gate holding one default pair, and the check that a pair is
// refused naming the file, the JSON pointer and the problem.
#pragma once

#include "shadeproof/harness/gate.hpp"
#include "shadeproof/model/errors.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shadeproof::harness::testing {

inline std::string gate_with_pair(const std::string& pair) {
  return R"({"version": 1, "why": "w", "default": {"why": "d", "pairs": [)" + pair + "]}}";
}

// A pair the gate must refuse, at `pointer`, with `problem` in its message.
struct GateRefusal {
  const char* name;
  const char* pair;
  const char* pointer;
  const char* problem;
};

inline void expect_gate_refused(const GateRefusal& bad) {
  try {
    parse_gate(gate_with_pair(bad.pair), "suite/gate.json", {});
    ADD_FAILURE() << "accepted: " << bad.pair;
  } catch (const model::InputError& e) {
    EXPECT_EQ(e.file(), "suite/gate.json");
    EXPECT_EQ(e.where(), bad.pointer);
    EXPECT_NE(e.problem().find(bad.problem), std::string::npos) << e.what();
  }
}

inline std::string refusal_name(const ::testing::TestParamInfo<GateRefusal>& info) {
  return info.param.name;
}

}  // namespace shadeproof::harness::testing
