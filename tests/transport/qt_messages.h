#pragma once
// Every message Qt prints (warnings such as "QSocketNotifier: Can only be used with threads
// started with QThread") recorded instead of printed, so that tests can check there was none.

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace trajlab {

// Installs the recorder (once per program, before the tests run).
void recordQtMessages();

// The messages recorded since the last call, in order.
std::vector<std::string> takeQtMessages();

// A test after which Qt must have said nothing.
class QtQuietTest : public ::testing::Test {
 protected:
  void SetUp() override { takeQtMessages(); }
  void TearDown() override { EXPECT_EQ(takeQtMessages(), std::vector<std::string>{}); }
};

}  // namespace trajlab
