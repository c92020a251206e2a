/* ----------------------------------------------------------------------
   liggghts-flexnet: check_vars' pure parts (see check_vars_kernel.h).
------------------------------------------------------------------------- */

#include "check_vars_kernel.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace flexnet {

namespace {

// The text before a '#' that is not inside quotes.
std::string strip_comment(const std::string &line)
{
  char quote = 0;
  for (size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, k);
    }
  }
  return line;
}

std::vector<std::string> words(const std::string &command)
{
  std::istringstream in(command);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

// The second word of every command whose first word is `keyword`.
std::vector<std::string> second_words(const std::vector<std::string> &commands, const std::string &keyword)
{
  std::vector<std::string> out;
  for (const std::string &command : commands) {
    const std::vector<std::string> w = words(command);
    if (w.size() >= 2 && w[0] == keyword) out.push_back(w[1]);
  }
  return out;
}

}  // namespace

std::vector<std::string> deck_commands(const std::string &text)
{
  std::vector<std::string> commands;
  std::istringstream in(text);
  std::string line, pending;
  while (std::getline(in, line)) {
    std::string body = line;
    // LIGGGHTS joins a line ending in '&' (before any comment is taken off) with the next
    size_t end = body.find_last_not_of(" \t\r");
    const bool continued = end != std::string::npos && body[end] == '&';
    if (continued) body = body.substr(0, end);
    pending += strip_comment(body) + " ";
    if (!continued) {
      commands.push_back(pending);
      pending.clear();
    }
  }
  if (!pending.empty()) commands.push_back(pending);
  return commands;
}

std::vector<std::string> declared_names(const std::vector<std::string> &commands)
{
  return second_words(commands, "variable");
}

std::vector<std::string> included_paths(const std::vector<std::string> &commands)
{
  return second_words(commands, "include");
}

bool substitute_vars(std::string &text, const std::function<bool(const std::string &, std::string &)> &lookup)
{
  std::string out;
  for (size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '$' || k + 1 >= text.size()) {
      out += text[k];
      continue;
    }
    std::string name;
    if (text[k + 1] == '{') {
      const size_t close = text.find('}', k + 2);
      if (close == std::string::npos) return false;
      name = text.substr(k + 2, close - k - 2);
      k = close;
    } else {
      name = text.substr(k + 1, 1);
      ++k;
    }
    std::string value;
    if (!lookup(name, value)) return false;
    out += value;
  }
  text = out;
  return true;
}

std::vector<std::string> command_line_names(const std::string &settings)
{
  std::vector<std::string> names;
  if (settings == "none") return names;
  for (const std::string &w : words(settings)) {
    const size_t eq = w.find('=');
    // a word with '=' starts a setting; the words after it without one continue its value
    if (eq != std::string::npos && eq > 0) names.push_back(w.substr(0, eq));
  }
  return names;
}

int edit_distance(const std::string &a, const std::string &b)
{
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min(std::min(row[j] + 1, row[j - 1] + 1), diagonal + (a[i - 1] == b[j - 1] ? 0 : 1));
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string &name, const std::vector<std::string> &candidates)
{
  // a name that starts with a declared one, or that one with it (mesh_size, mesh), is most
  // likely that one with a word added or cut: the longest such
  std::string prefix;
  for (const std::string &c : candidates)
    if (!c.empty() && (name.compare(0, c.size(), c) == 0 || c.compare(0, name.size(), name) == 0) &&
        c.size() > prefix.size())
      prefix = c;
  if (!prefix.empty()) return prefix;
  std::string best;
  int best_distance = 0;
  for (const std::string &c : candidates) {
    const int d = edit_distance(name, c);
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace flexnet
