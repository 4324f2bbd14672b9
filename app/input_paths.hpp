// Checks of the paths given on the command line, made before any work starts:
//
//   requireInputFile("--config", o.config);   // exists and is a regular file
//   requireOutputFile("--out", o.out);         // not a directory; its directory exists and is writable
//
// Both do nothing for an empty path (an option not given) and throw InputError naming the
// option and the path ("--out /tmp: is a directory, expected a file").
#pragma once

#include <string>

namespace hzdhlip::app {

void requireInputFile(const std::string& option, const std::string& path);
void requireOutputFile(const std::string& option, const std::string& path);

// An output directory (plot --out, sim --plots): not an existing non-directory, and the
// directory it is in, or would be created in, is writable.
void requireOutputDir(const std::string& option, const std::string& path);

}  // namespace hzdhlip::app
