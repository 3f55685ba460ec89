#include "common/last_resort.h"

#include <new>

namespace trajlab {

std::string unexpectedFailure(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (...) {
    return "an unexpected internal error (a bug in TrajLab: please report it with what you did)";
  }
}

int runWithLastResort(const std::string& program, std::ostream& err,
                      const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    err << program << ": stopped by " << unexpectedFailure(std::current_exception()) << "\n";
    return 1;
  }
}

}  // namespace trajlab
