#pragma once
// Every validation test runs on each backend through one parameterised test: instantiate with
// POROSPH_ALL_BACKENDS; a backend that cannot run here (no GPU) is skipped, not failed. "cpufloat" is
// the CPU backend with the GPU's storage and precision (device "cpu-float"), so CI covers that code path.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace porosph::test {

class OnBackend : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!device_usable(device())) GTEST_SKIP() << GetParam() << " backend not usable here";
  }
  std::string device() const { return GetParam() == "cpufloat" ? "cpu-float" : GetParam(); }
};

}  // namespace porosph::test

#define POROSPH_ALL_BACKENDS(Suite)                                                                             \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite,                                                                     \
                           ::testing::Values(std::string("cpu"), std::string("cpufloat"), std::string("cuda")), \
                           [](const ::testing::TestParamInfo<std::string>& i) { return i.param; })
