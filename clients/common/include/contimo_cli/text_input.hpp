#pragma once
// An input file named on the command line, where "-" means standard input (a spec or a job list piped in:
//   generate-jobs | contimo-pick-and-place --jobs -
// ). Shared by contimo (plan --spec) and contimo-pick-and-place (--jobs).
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace contimo::cli {

//! The whole text of PATH, or of standard input when PATH is "-"; throws std::runtime_error naming the input.
inline std::string read_text_input(const std::string& path) {
  std::stringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
    if (std::cin.bad()) throw std::runtime_error("standard input: cannot be read");
    return text.str();
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  text << in.rdbuf();
  return text.str();
}

//! How PATH is named in messages: "standard input" for "-".
inline std::string input_name(const std::string& path) { return path == "-" ? "standard input" : path; }

}  // namespace contimo::cli
