#pragma once
// Exception types. The command line maps InputError and OutputError to exit
// code 2 (bad input: unknown scene, unreadable file, bad option, unwritable
// output) and anything else, WriteError among them, to exit code 1.
#include <stdexcept>
#include <string>
#include <utility>

namespace isomesh {

// The user's input is wrong: a file, a scene, a value. The message is one line
// that names the thing and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A library parameter has a value it cannot take. The message names the
// parameter as the library calls it ("transfer", "step"); a front end that
// spells it otherwise (the command line's --transfer) rebuilds the message
// from the three parts.
class ParameterError : public InputError {
 public:
  ParameterError(std::string parameter, std::string value, std::string problem)
      : InputError(parameter + (value.empty() ? "" : " " + value) + ": " + problem),
        parameter_(std::move(parameter)), value_(std::move(value)), problem_(std::move(problem)) {}
  const std::string& parameter() const { return parameter_; }
  const std::string& value() const { return value_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string parameter_, value_, problem_;
};

// An output cannot be made as asked (its folder is missing or not writable,
// it names an input): a user's error, exit code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writing an output failed part-way (no space left, file too large, I/O
// error): exit code 1. The message names the output and the system's reason.
class WriteError : public OutputError {
 public:
  using OutputError::OutputError;
};

}  // namespace isomesh
