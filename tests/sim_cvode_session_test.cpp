// The CVODE session (sim/src/cvode_session.h, internal to sim/): the names of CVODE's return flags,
// and CVODE's error messages kept for the caller's status instead of printed.
#include "cvode_session.h"

#include <gtest/gtest.h>

#include <string>

namespace crashfit::sim {
namespace sim_cvode_session_test {

int zero_rhs(sunrealtype, N_Vector, N_Vector ydot, void*) {
  N_VConst(0.0, ydot);
  return 0;
}

TEST(CvodeSession, FlagNames) {
  EXPECT_EQ(cvode_flag_name(CV_TOO_MUCH_WORK), "CV_TOO_MUCH_WORK");
  EXPECT_EQ(cvode_flag_name(CV_SUCCESS), "CV_SUCCESS");
  EXPECT_EQ(cvode_flag_name(CV_RHSFUNC_FAIL), "CV_RHSFUNC_FAIL");
}

// A negative tolerance is refused by CVODE with CV_ILL_INPUT; its message lands in error_message.
TEST(CvodeSession, ErrorsAreCapturedNotPrinted) {
  CvodeSession cv;
  ASSERT_EQ(SUNContext_Create(nullptr, &cv.ctx), 0);
  cv.y = N_VNew_Serial(3, cv.ctx);
  ASSERT_NE(cv.y, nullptr);
  N_VConst(1.0, cv.y);
  cv.mem = CVodeCreate(CV_ADAMS, cv.ctx);
  ASSERT_NE(cv.mem, nullptr);
  ASSERT_EQ(cv.capture_errors(), CV_SUCCESS);
  ASSERT_EQ(CVodeInit(cv.mem, zero_rhs, 0.0, cv.y), CV_SUCCESS);
  EXPECT_TRUE(cv.error_message.empty());
  EXPECT_EQ(CVodeSStolerances(cv.mem, -1.0, 1e-8), CV_ILL_INPUT);
  EXPECT_NE(cv.error_message.find("CVodeSStolerances"), std::string::npos) << cv.error_message;
  EXPECT_NE(cv.error_message.find("reltol"), std::string::npos) << cv.error_message;
  // The session frees everything it holds (ASan checks the leaks).
}

}  // namespace sim_cvode_session_test
}  // namespace crashfit::sim
