#include "adaptive_locomanip/qp/QpSolver.h"

namespace adaptive_locomanip {

const char* qpStatusName(QpStatus s) {
  switch (s) {
    case QpStatus::Success:
      return "Success";
    case QpStatus::MaxIterations:
      return "MaxIterations";
    case QpStatus::Infeasible:
      return "Infeasible";
    case QpStatus::NumericalError:
      return "NumericalError";
    case QpStatus::InvalidInput:
      return "InvalidInput";
  }
  return "Unknown";
}

}  // namespace adaptive_locomanip
