// External tools that viz/ drives (gnuplot, ffmpeg, ffprobe): finding them, running them
// as child processes, and the temporary files around them.
//
// Outputs made by an external tool follow the rule of util/files.hpp: the tool writes a
// temporary file beside the destination (AtomicOutput), which is renamed onto the
// destination only when the tool succeeded; on any failure an existing file is left as it
// was and the temporary one is removed.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hzdhlip::viz {

// The program to run for `tool` ("gnuplot", "ffmpeg", "ffprobe"): the environment variable
// HZDHLIP_<TOOL> (HZDHLIP_GNUPLOT, ...) if set, else `tool` looked up on PATH. Throws
// InputError "<tool> not found on PATH (install <package>, or set HZDHLIP_<TOOL>)" when
// there is no such executable; `package` names the Debian package in that message.
std::string findTool(const std::string& tool, const std::string& package);

// How a child process ended: its exit code (128 + signal if killed) and what it printed on
// stdout and stderr (each truncated to its last 64 KiB).
struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs argv (argv[0] an executable path or a name looked up on PATH) with stdin from
// /dev/null and waits for it. Throws InputError when the program cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv);

// A child process whose stdin is a pipe fed by write() (raw video frames into ffmpeg).
// stdout and stderr are captured. The destructor kills a child that was not finished.
class PipeProcess {
 public:
  explicit PipeProcess(const std::vector<std::string>& argv);  // throws InputError
  ~PipeProcess();
  PipeProcess(const PipeProcess&) = delete;
  PipeProcess& operator=(const PipeProcess&) = delete;

  // Writes all n bytes; false when the child has stopped reading (it exited). Never raises
  // SIGPIPE.
  bool write(const void* data, std::size_t n);
  // Closes the pipe, waits for the child and returns how it ended.
  ProcessResult finish();
  // Kills the child (SIGKILL) and waits for it; no-op once finished.
  void kill();

 private:
  int pid_ = -1;
  int stdin_fd_ = -1;
  std::filesystem::path out_file_, err_file_;
};

// A fresh private directory under the system's temporary directory, removed with
// everything in it by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "hzdhlip-viz");
  // The same inside `parent` (same filesystem, so its files can be renamed into `parent`).
  TempDir(const std::filesystem::path& parent, const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The temporary name an external tool writes instead of `file`: ".<name>.tmp<random>"
// beside it. commit() renames it onto `file`; the destructor removes it if not committed.
// Throws InputError naming `file` when its directory does not exist.
class AtomicOutput {
 public:
  explicit AtomicOutput(const std::filesystem::path& file);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& tempPath() const { return tmp_; }
  const std::filesystem::path& path() const { return file_; }
  // Renames the temporary file onto the destination. Throws InputError when the tool left
  // no file (or an empty one) or the rename fails.
  void commit();

 private:
  std::filesystem::path file_, tmp_;
  bool committed_ = false;
};

// The last lines of a tool's output, for an error message: at most `max_lines` lines,
// trimmed, joined with "; ".
std::string tailLines(const std::string& text, int max_lines = 3);

}  // namespace hzdhlip::viz
