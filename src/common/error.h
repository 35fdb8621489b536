// Errors that the library reports to its callers.
//
// Every stage reports bad external input (a motion file, a layout, a template,
// a command-line value) by throwing `InputError`, which carries where the
// problem is (file, line, column) and what is wrong. Only `cli/` prints it
// and turns it into an exit code. Internal invariants use `assert`.
#pragma once

#include <stdexcept>
#include <string>

namespace dyncomic {

// A place in an input file. Lines and columns are 1-based; 0 means unknown
// (a message about the whole file leaves both 0).
struct SourceLocation {
  std::string file;  // as the user named it; "-" for standard input
  int line = 0;
  int column = 0;

  // "file", "file:line" or "file:line:column".
  std::string to_string() const;
};

// Bad external input. what() is the full one-line message
// "file:line:column: message"; message() is the part after the location.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string message);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace dyncomic
