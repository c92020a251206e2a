/* ----------------------------------------------------------------------
   liggghts-flexnet: reading a style's arguments, as pure functions with no
   LIGGGHTS dependency, so that a style's whole parser can be unit tested.
   A bad argument throws ArgError with the message the user sees (it names
   the style, the keyword and the value); style_io.h turns it into a
   LIGGGHTS error.
------------------------------------------------------------------------- */

#ifndef FLEXNET_STYLE_ARGS_H
#define FLEXNET_STYLE_ARGS_H

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexnet {

/* printf's formatting into a string of any length: the one way the package's messages are
   built (values as %g, IDs as %d). */
inline std::string format(const char *pattern, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char *pattern, ...)
{
  va_list args;
  va_start(args, pattern);
  va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(NULL, 0, pattern, args);
  va_end(args);
  std::string text(length > 0 ? length : 0, '\0');
  if (length > 0) std::vsnprintf(&text[0], length + 1, pattern, again);
  va_end(again);
  return text;
}

// A number as %g prints it: how the package's messages show values.
inline std::string fmt(double value)
{
  return format("%g", value);
}

struct ArgError : std::runtime_error {
  explicit ArgError(const std::string &message) : std::runtime_error(message) {}
};

enum NumberBound { ANY_NUMBER, POSITIVE, NON_NEGATIVE };

/* A style's arguments after its ID, group and name, read in order: each read names the style
   (`fix <style>: ...`) and the keyword in what it throws. */
class ArgReader {
public:
  ArgReader(const std::string &style, const std::vector<std::string> &args) : style_(style), args_(args), next_(0) {}
  bool done() const { return next_ >= args_.size(); }
  // the next word, or "" past the end
  std::string word() { return done() ? std::string() : args_[next_++]; }
  const std::string *peek() const { return done() ? NULL : &args_[next_]; }
  // throws "fix <style>: <message>"
  [[noreturn]] void fail(const std::string &message) const { throw ArgError(prefix() + message); }

  // the next number, or ArgError: missing, not a number, or outside bound
  double number(const std::string &what, NumberBound bound = ANY_NUMBER)
  {
    if (done()) fail("missing value for '" + what + "'");
    const std::string &text = args_[next_];
    char *end = NULL;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') fail("'" + what + "' expects a number, got '" + text + "'");
    if ((bound == POSITIVE && !(value > 0.0)) || (bound == NON_NEGATIVE && !(value >= 0.0)))
      fail("'" + what + "' must be " + (bound == POSITIVE ? "> 0" : ">= 0") + ", got " + text);
    ++next_;
    return value;
  }

  // the next whole number, at least lowest (a fraction, a word, too small or beyond an int: ArgError)
  int integer(const std::string &what, int lowest)
  {
    if (done()) fail("missing value for '" + what + "'");
    const std::string &text = args_[next_];
    char *end = NULL;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(value >= lowest && value <= 2147483647.0) ||
        value != std::floor(value))
      fail("'" + what + "' expects a whole number >= " + std::to_string(lowest) + ", got '" + text + "'");
    ++next_;
    return static_cast<int>(value);
  }

private:
  std::string prefix() const { return "fix " + style_ + ": "; }
  std::string style_;
  std::vector<std::string> args_;
  size_t next_;
};

}  // namespace flexnet

#endif
