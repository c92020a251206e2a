// What the unit tests of the argument parsers share: a style's arguments from one string, split
// at white space as LIGGGHTS splits a command.
#ifndef FLEXNET_TEST_SPLIT_WORDS_H
#define FLEXNET_TEST_SPLIT_WORDS_H

#include <sstream>
#include <string>
#include <vector>

inline std::vector<std::string> split_words(const std::string &text)
{
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

#endif
