// Errors that the library reports to its callers.
//
// Two kinds, and only these two leave the library:
// - `InputError`: bad external input (a motion file, a layout, a template),
//   carrying where the problem is (file, line, column) and what is wrong;
// - `RequestError`: a parameter of a call that cannot be honoured, naming
//   the parameter.
// Only `cli/` prints them and turns them into exit codes. Internal
// invariants use `assert`.
#pragma once

#include <cstdint>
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
//
// remedy_field() names the request parameter that would let the input be
// read anyway, in the library's terms ("fps": a frame rate given in place of
// a file's unusable one), or is empty; the message says what to give, and
// the command line adds the option that gives it.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string message, std::string remedy_field = {});

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::string& remedy_field() const { return remedy_field_; }

 private:
  SourceLocation where_;
  std::string message_;
  std::string remedy_field_;
};

// A request the library cannot carry out as asked: a parameter out of its
// range, or parameters that contradict each other or the data ("panels: 12
// asked for, the tree has 7 leaves"). field() names the parameter in the
// library's own terms ("panels", "frames", "timebar_width"); message() says
// what is wrong and what would be right. The command line maps the field to
// its option and reports it as bad usage.
// value() is the offending value as text where one helps ("9:3"), else "";
// what() is "field value: message".
class RequestError : public std::runtime_error {
 public:
  RequestError(std::string field, std::string message);
  RequestError(std::string field, std::string value, std::string message);

  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string value_;
  std::string message_;
};

// Where a piece of text came from, so that an error about it (a character
// no installed font can draw) is of the right kind: text read from a file
// is bad input (InputError at that file), text given as a parameter is a
// bad request (RequestError naming the field, such as "title").
struct TextOrigin {
  enum class Kind : std::uint8_t { kFile, kField };
  Kind kind = Kind::kFile;
  std::string name;  // the file as the user named it, or the field

  static TextOrigin file(std::string name) { return {Kind::kFile, std::move(name)}; }
  static TextOrigin field(std::string name) { return {Kind::kField, std::move(name)}; }

  // Throws the error of this origin's kind: InputError at the file, or
  // RequestError naming the field.
  [[noreturn]] void fail(const std::string& message) const;
};

}  // namespace dyncomic
