// Finding and running gnuplot, ffmpeg and ffprobe as child processes (tools.hpp).
#include "hzdhlip/viz/tools.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>

#include "hzdhlip/util/error.hpp"

extern char** environ;

namespace hzdhlip::viz {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxCapture = 64 * 1024;

bool isExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// Reads a captured output file, keeping its last kMaxCapture bytes.
std::string readCapture(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > kMaxCapture) s = s.substr(s.size() - kMaxCapture);
  return s;
}

int decodeStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int waitChild(int pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return decodeStatus(status);
}

std::string randomSuffix() {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  std::ostringstream ss;
  ss << std::hex << rng();
  return ss.str();
}

// Spawns argv with stdin from `stdin_fd` (or /dev/null when -1) and stdout/stderr into
// the given files. Returns the pid; throws InputError when the program cannot start.
int spawn(const std::vector<std::string>& argv, int stdin_fd, const fs::path& out_file,
          const fs::path& err_file) {
  if (argv.empty()) throw InputError("runProcess: empty command");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (stdin_fd >= 0) {
    posix_spawn_file_actions_adddup2(&fa, stdin_fd, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    throw InputError("cannot run '" + argv[0] + "': " + std::strerror(rc));
  }
  return pid;
}

// Temporary capture files for one child: private names in the temporary directory.
std::pair<fs::path, fs::path> captureFiles() {
  const fs::path base = fs::temp_directory_path() / ("hzdhlip-proc-" + randomSuffix());
  return {base.string() + ".out", base.string() + ".err"};
}

void removeQuietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

}  // namespace

std::string findTool(const std::string& tool, const std::string& package) {
  std::string var = "HZDHLIP_";
  for (char c : tool) var += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const char* env = std::getenv(var.c_str());
  const std::string name = env && *env ? env : tool;
  const std::string how = "(install " + package + ", or set " + var + ")";
  if (name.find('/') != std::string::npos) {
    if (!isExecutable(name)) {
      throw InputError(tool + ": '" + name + "' (from " + var + ") is not an executable " + how);
    }
    return name;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (isExecutable(candidate)) return candidate.string();
  }
  throw InputError(tool + ": '" + name + "' not found on PATH " + how);
}

ProcessResult runProcess(const std::vector<std::string>& argv) {
  const auto [out_file, err_file] = captureFiles();
  ProcessResult r;
  try {
    const int pid = spawn(argv, -1, out_file, err_file);
    r.exit_code = waitChild(pid);
  } catch (...) {
    removeQuietly(out_file);
    removeQuietly(err_file);
    throw;
  }
  r.out = readCapture(out_file);
  r.err = readCapture(err_file);
  removeQuietly(out_file);
  removeQuietly(err_file);
  return r;
}

PipeProcess::PipeProcess(const std::vector<std::string>& argv) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw InputError("cannot create a pipe for '" + argv.at(0) + "': " + std::strerror(errno));
  }
  std::tie(out_file_, err_file_) = captureFiles();
  try {
    pid_ = spawn(argv, fds[0], out_file_, err_file_);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    removeQuietly(out_file_);
    removeQuietly(err_file_);
    throw;
  }
  ::close(fds[0]);
  stdin_fd_ = fds[1];
}

PipeProcess::~PipeProcess() {
  kill();
  removeQuietly(out_file_);
  removeQuietly(err_file_);
}

bool PipeProcess::write(const void* data, std::size_t n) {
  if (stdin_fd_ < 0) return false;
  // Block SIGPIPE in this thread while writing; a write to a closed pipe then fails with
  // EPIPE, and the pending signal is consumed before the mask is restored.
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const char* p = static_cast<const char*>(data);
  bool ok = true;
  while (n > 0) {
    const ssize_t w = ::write(stdin_fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

ProcessResult PipeProcess::finish() {
  ProcessResult r;
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (pid_ > 0) {
    r.exit_code = waitChild(pid_);
    pid_ = -1;
  }
  r.out = readCapture(out_file_);
  r.err = readCapture(err_file_);
  return r;
}

void PipeProcess::kill() {
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitChild(pid_);
    pid_ = -1;
  }
}

TempDir::TempDir(const std::string& prefix) {
  std::string tmpl = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) {
    throw InputError("cannot create a temporary directory '" + tmpl + "': " + std::strerror(errno));
  }
  path_ = tmpl;
}

TempDir::TempDir(const fs::path& parent, const std::string& prefix) {
  std::string tmpl = (parent / (prefix + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) {
    throw InputError("cannot create a temporary directory '" + tmpl + "': " + std::strerror(errno));
  }
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

AtomicOutput::AtomicOutput(const fs::path& file) : file_(file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) {
    throw InputError(file.string() + ": directory '" + dir.string() + "' does not exist");
  }
  tmp_ = dir / ("." + file.filename().string() + ".tmp" + randomSuffix());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) removeQuietly(tmp_);
}

void AtomicOutput::commit() {
  std::error_code ec;
  const auto size = fs::file_size(tmp_, ec);
  if (ec || size == 0) {
    throw InputError(file_.string() + ": the tool wrote no output");
  }
  fs::rename(tmp_, file_, ec);
  if (ec) throw InputError(file_.string() + ": cannot rename the output into place: " + ec.message());
  committed_ = true;
}

std::string tailLines(const std::string& text, int max_lines) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const auto e = line.find_last_not_of(" \t\r");
    lines.push_back(line.substr(b, e - b + 1));
  }
  std::string out;
  const int n = static_cast<int>(lines.size());
  for (int i = std::max(0, n - max_lines); i < n; ++i) {
    if (!out.empty()) out += "; ";
    out += lines[static_cast<std::size_t>(i)];
  }
  return out.empty() ? "(no output)" : out;
}

}  // namespace hzdhlip::viz
