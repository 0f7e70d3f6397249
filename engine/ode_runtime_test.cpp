// ODE's error and assertion handlers (engine/ode_runtime.cpp): a failure inside ODE ends the
// process with one line and status 2, never with abort()'s SIGABRT.
#include "engine/ode_runtime.h"

#include <gtest/gtest.h>

#include <ode/ode.h>

namespace fg {
namespace {

// A zero quaternion cannot be normalised: ODE's dNormalize4 assertion fires.
void set_a_zero_quaternion() {
  ensure_ode_initialized();
  ensure_ode_thread_data();
  dWorldID world = dWorldCreate();
  dBodyID body = dBodyCreate(world);
  const dQuaternion zero = {0, 0, 0, 0};
  dBodySetQuaternion(body, zero);
}

void report_an_error() {
  ensure_ode_initialized();
  dError(7, "forced error %d", 42);
}

TEST(OdeRuntimeDeathTest, AFailedInternalAssertionExitsWithStatusTwo) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(set_a_zero_quaternion(), ::testing::ExitedWithCode(2),
              "fingergait: error: ODE internal error 1: .*Normalize4");
}

TEST(OdeRuntimeDeathTest, AnErrorReportExitsWithStatusTwo) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(report_an_error(), ::testing::ExitedWithCode(2),
              "fingergait: error: ODE error 7: forced error 42");
}

TEST(OdeRuntime, MessagesAreCountedNotFatal) {
  ensure_ode_initialized();
  const int before = ode_messages_on_this_thread();
  dMessage(3, "a solver message");
  EXPECT_EQ(ode_messages_on_this_thread(), before + 1);
}

}  // namespace
}  // namespace fg
