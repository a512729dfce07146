#pragma once
// The error hierarchy shared by every layer. Messages are written for a user:
// they name the element, parameter, file or line that is wrong.
#include <stdexcept>
#include <string>

namespace topmod {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A core operator was called where its precondition does not hold
// (delete_vertex on a vertex that still has edges, a dead handle, ...).
struct PreconditionError : Error {
  using Error::Error;
};

// An operator above the core refused its input (wrong element kind,
// parameter out of range, a face the tool cannot apply to).
struct InvalidInput : Error {
  using Error::Error;
};

// A file could not be read or written. The message names the file and line.
struct IoError : Error {
  using Error::Error;
};

// A long operation was cancelled by the user through its progress callback.
struct Cancelled : Error {
  Cancelled() : Error("operation cancelled") {}
};

}  // namespace topmod
