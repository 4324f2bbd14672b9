// The stderr progress bar, redrawn in place on a terminal only (progress.hpp).
#include "hzdhlip/util/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace hzdhlip {
namespace {
std::string bar(int width, std::size_t done, std::size_t total) {
  const int filled = total ? static_cast<int>(static_cast<std::size_t>(width) * std::min(done, total) / total) : width;
  return "[" + std::string(static_cast<std::size_t>(filled), '=') +
         std::string(static_cast<std::size_t>(width - filled), ' ') + "]";
}
}  // namespace

ProgressBar::ProgressBar(int width) : width_(width), terminal_(isatty(fileno(stderr)) == 1) {}

void ProgressBar::draw(std::size_t done, std::size_t total, const std::string& text) const {
  if (!terminal_) return;
  std::fprintf(stderr, "\r%s %zu/%zu %s\033[K", bar(width_, done, total).c_str(), done, total, text.c_str());
  std::fflush(stderr);
}

void ProgressBar::line(std::size_t done, std::size_t total, const std::string& text) const {
  if (terminal_) {
    std::fprintf(stderr, "\r%s %zu/%zu %s\033[K\n", bar(width_, done, total).c_str(), done, total, text.c_str());
  } else {
    std::fprintf(stderr, "%zu/%zu %s\n", done, total, text.c_str());
  }
  std::fflush(stderr);
}

}  // namespace hzdhlip
