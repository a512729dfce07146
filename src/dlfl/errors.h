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
//
// A refusal of one parameter carries it as data besides the text: the operator, the
// parameter's key, the value given (as text) and the problem, so that each front end can
// word it (the CLI as `faces=`, a panel with the parameter's label).
struct InvalidInput : Error {
  using Error::Error;
  enum class Problem {
    None,     // not about one parameter: the text says it all
    Value,    // the value given is wrong (`problem` says why)
    Missing,  // a required parameter was not given (`problem` says what it is)
    Unknown,  // the key is not a parameter of the operator (`problem` lists them)
    Both,     // a parameter was given under two of its keys
  };
  InvalidInput(Problem kind, std::string op_name, std::string param_key, std::string value_text,
               std::string problem_text);

  Problem kind = Problem::None;
  std::string op, param, value, problem;
};

inline std::string invalid_input_text(InvalidInput::Problem kind, const std::string& op, const std::string& param,
                                      const std::string& value, const std::string& problem) {
  switch (kind) {
    case InvalidInput::Problem::Value:
      return op + ": " + param + "=" + value + " is invalid: " + problem;
    case InvalidInput::Problem::Missing:
      return op + ": needs " + param + "= (" + problem + ")";
    case InvalidInput::Problem::Unknown:
      return op + ": unknown parameter '" + param + "'" + (problem.empty() ? "" : " (" + problem + ")");
    case InvalidInput::Problem::Both:
      return op + ": " + problem;
    case InvalidInput::Problem::None:
      break;
  }
  return op + ": " + problem;
}

inline InvalidInput::InvalidInput(Problem k, std::string op_name, std::string param_key, std::string value_text,
                                  std::string problem_text)
    : Error(invalid_input_text(k, op_name, param_key, value_text, problem_text)),
      kind(k),
      op(std::move(op_name)),
      param(std::move(param_key)),
      value(std::move(value_text)),
      problem(std::move(problem_text)) {}

// A file could not be read or written. The message names the file and line.
struct IoError : Error {
  using Error::Error;
};

// A long operation was cancelled by the user through its progress callback.
struct Cancelled : Error {
  Cancelled() : Error("operation cancelled") {}
};

}  // namespace topmod
