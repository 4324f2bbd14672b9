// A progress bar on stderr ("[=====     ] 3/9 text"), redrawn in place only on a terminal:
// when stderr is a file or a pipe (logs, CI), draw() writes nothing and line() writes plain
// lines, so that logs hold no carriage returns or escape codes.
#pragma once

#include <cstddef>
#include <string>

namespace hzdhlip {

class ProgressBar {
 public:
  explicit ProgressBar(int width = 30);
  bool onTerminal() const { return terminal_; }
  // Redraws the bar in place (terminal only).
  void draw(std::size_t done, std::size_t total, const std::string& text = "") const;
  // A permanent line: the bar and text on a terminal (replacing the bar being drawn), else
  // "done/total text".
  void line(std::size_t done, std::size_t total, const std::string& text = "") const;

 private:
  int width_;
  bool terminal_;
};

}  // namespace hzdhlip
