#include "cvode_session.h"

#include <cstdlib>

namespace crashfit::sim {

namespace {

void keep_error(int error_code, const char* /*module*/, const char* function, char* msg, void* eh_data) {
  if (error_code >= 0) return;  // warnings (CV_WARNING) are not failures
  static_cast<CvodeSession*>(eh_data)->error_message = std::string(function ? function : "CVODE") + ": " + (msg ? msg : "");
}

}  // namespace

CvodeSession::~CvodeSession() { release(); }

void CvodeSession::release() {
  if (mem) CVodeFree(&mem);
  if (NLS) SUNNonlinSolFree(NLS);
  if (LS) SUNLinSolFree(LS);
  if (A) SUNMatDestroy(A);
  if (y_out) N_VDestroy(y_out);
  if (y) N_VDestroy(y);
  if (ctx) SUNContext_Free(&ctx);
  mem = nullptr;
  NLS = nullptr;
  LS = nullptr;
  A = nullptr;
  y_out = nullptr;
  y = nullptr;
  ctx = nullptr;
}

int CvodeSession::capture_errors() { return CVodeSetErrHandlerFn(mem, keep_error, this); }

std::string cvode_flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : "";
  std::free(name);  // CVodeGetReturnFlagName returns a malloc'd string
  return out;
}

}  // namespace crashfit::sim
