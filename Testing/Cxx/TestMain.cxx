// The main of every C++ test: like gtest_main, but with DISPLAY unset, so that rendering
// tests prove that offscreen rendering needs no X display.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv)
{
  ::unsetenv("DISPLAY");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
