// File helpers: output files are written whole or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace hzdhlip {

// Writes a file atomically: `write` fills a temporary file beside `path`, which
// replaces `path` only when `write` returns normally and the stream is good.
// On any failure the temporary file is removed, an existing `path` is left as
// it was, and the error propagates (InputError for I/O failures).
void writeFileAtomic(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& write);

// Reads a whole text file; throws InputError naming the file when it cannot.
std::string readTextFile(const std::filesystem::path& path);

// The directory of bundled data (models, gaits, scenarios): $HZDHLIP_DATA if set, else
// share/hzdhlip of the prefix the library was loaded from (lib/ and share/ side by side, as
// installed and in the build tree). InputError when neither exists.
std::filesystem::path dataDir();

}  // namespace hzdhlip
