#pragma once
// The last resort of every program: an exception nothing else caught (a bug in TrajLab, or memory
// exhausted) still ends in a message and exit status 1, never in std::terminate, and the message
// says what failed without the library's internals.

#include <exception>
#include <functional>
#include <ostream>
#include <string>

namespace trajlab {

// Why `failure` ended a run, for a message: "out of memory", or "an unexpected internal error (a
// bug in TrajLab: please report it with what you did)".
std::string unexpectedFailure(const std::exception_ptr& failure);

// Runs `body` and returns its exit status; an exception it lets through is reported on `err` as
// "PROGRAM: stopped by " + unexpectedFailure(…) and gives 1.
int runWithLastResort(const std::string& program, std::ostream& err,
                      const std::function<int()>& body);

}  // namespace trajlab
