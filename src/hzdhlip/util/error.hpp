// Errors raised at the library's boundary.
//
// Every error names what was expected and what was found, and the file, key or
// value it concerns ("gait.yaml: key 'period': expected a positive number, got -1").
// The command-line tool prints the message on one line and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hzdhlip {

// Bad input: a malformed or missing file, an unknown key, a value out of range.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A computation that could not produce a result (a solver that did not converge).
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hzdhlip
