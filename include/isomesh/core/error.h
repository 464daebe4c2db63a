#pragma once
// Exception types. The command line maps InputError and OutputError to exit
// code 2 (bad input: unknown scene, unreadable file, bad option, unwritable
// output) and anything else, WriteError among them, to exit code 1.
#include <stdexcept>
#include <string>

namespace isomesh {

// The user's input is wrong: a file, a scene, a value. The message is one line
// that names the thing and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
