#pragma once
// The SUNDIALS objects of a CVODE run, owned together and freed in reverse order of creation, with
// CVODE's own error message kept for the caller's status. The trajectory to rest keeps one per
// thread from run to run (re-initialised with CVodeReInit); the finite-duration impact makes one
// per run. Shared by the trajectory to rest
// (sim/src/trajectory.cpp) and the finite-duration impact (sim/src/finite_impact.cpp); internal to sim/.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <string>

namespace crashfit::sim {

struct CvodeSession {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  N_Vector y_out = nullptr;  // output samples, when the run keeps them apart from y
  void* mem = nullptr;
  // CVODE's last error ("CVode: At t = 0, too much accuracy requested."), not its warnings;
  // filled once capture_errors() has installed the handler.
  std::string error_message;

  CvodeSession() = default;
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;
  ~CvodeSession();

  // Frees every object (in reverse order of creation) and leaves the session empty, as made.
  void release();

  // Routes CVODE's error messages into error_message instead of stderr. Needs mem; returns
  // CVodeSetErrHandlerFn's flag.
  int capture_errors();
};

// CVODE's name of a return flag ("CV_TOO_MUCH_WORK"); CVodeGetReturnFlagName's string is freed.
std::string cvode_flag_name(int flag);

}  // namespace crashfit::sim
