#include "collbing/render/frames.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace collbing::render {

std::string frameFileName(base::Turn turn) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frame_%06lld.png", static_cast<long long>(turn));
  return buf;
}

namespace {

namespace fs = std::filesystem;

bool isExecutable(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

/// `name` if it contains a slash, else its first match on PATH; empty when not found.
std::string findExecutable(const std::string& name) {
  if (name.empty()) {
    return {};
  }
  if (name.find('/') != std::string::npos) {
    return isExecutable(name) ? name : std::string();
  }
  const char* path = std::getenv("PATH");
  if (path == nullptr) {
    return {};
  }
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) {
      end = dirs.size();
    }
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (!dir.empty() && isExecutable(candidate)) {
      return candidate;
    }
    start = end + 1;
  }
  return {};
}

/// Escapes glob(3) metacharacters so `dir` is matched literally.
std::string globEscape(const std::string& dir) {
  std::string out;
  for (char c : dir) {
    if (c == '*' || c == '?' || c == '[' || c == ']' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) {
    return false;
  }
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char a = s[s.size() - suffix.size() + i];
    if (std::tolower(static_cast<unsigned char>(a)) != suffix[i]) {
      return false;
    }
  }
  return true;
}

/// Runs `argv` and collects what it writes to stdout and stderr. Returns the exit status, or
/// -1 if it could not be started.
int run(const std::vector<std::string>& argv, std::string* output) {
  int fds[2];
  if (::pipe(fds) != 0) {
    *output = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    *output = std::string("fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) {
      ::dup2(devnull, STDIN_FILENO);
    }
    ::execv(args[0], args.data());
    _exit(127);
  }
  ::close(fds[1]);
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) {
      output->append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

VideoResult assembleVideo(const std::string& dir, const std::string& out_file, int fps,
                          const std::string& ffmpeg) {
  VideoResult result;
  const bool mp4 = endsWith(out_file, ".mp4");
  const bool gif = endsWith(out_file, ".gif");
  if (!mp4 && !gif) {
    result.status = VideoResult::Status::UnsupportedFormat;
    result.message = "cannot make a video named " + out_file + ": use a .mp4 or .gif name";
    return result;
  }
  std::size_t frames = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("frame_", 0) == 0 && endsWith(name, ".png")) {
      ++frames;
    }
  }
  if (frames == 0) {
    result.status = VideoResult::Status::NoFrames;
    result.message = "no frame_*.png files in " + dir + ": no video made";
    return result;
  }
  const std::string exe = findExecutable(ffmpeg);
  if (exe.empty()) {
    result.status = VideoResult::Status::FfmpegMissing;
    result.message = "ffmpeg is not installed; frames are in " + dir;
    return result;
  }
  if (fps <= 0) {
    fps = 10;
  }
  std::vector<std::string> argv = {exe,
                                   "-y",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-framerate",
                                   std::to_string(fps),
                                   "-pattern_type",
                                   "glob",
                                   "-i",
                                   globEscape(dir) + "/frame_*.png"};
  if (mp4) {
    // yuv420p needs even sides.
    argv.insert(argv.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                             "yuv420p", "-movflags", "+faststart"});
  } else {
    argv.insert(argv.end(), {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse",
                             "-loop", "0"});
  }
  argv.push_back(out_file);
  std::string output;
  const int status = run(argv, &output);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) {
    output.pop_back();
  }
  if (status != 0) {
    result.status = VideoResult::Status::Failed;
    result.message = "ffmpeg failed (exit " + std::to_string(status) + ") making " + out_file +
                     " from " + std::to_string(frames) + " frames in " + dir +
                     (output.empty() ? std::string() : ": " + output);
    return result;
  }
  result.status = VideoResult::Status::Written;
  result.message = "wrote " + out_file + " from " + std::to_string(frames) + " frames";
  return result;
}

}  // namespace collbing::render
