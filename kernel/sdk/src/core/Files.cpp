#include "whirl/core/Files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "whirl/core/Error.hpp"

namespace whirl {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int code) { return std::error_code(code, std::generic_category()).message(); }

/// What a file that is not a regular file is, for messages.
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISCHR(mode)) return "it is a character device";
  if (S_ISBLK(mode)) return "it is a block device";
  if (S_ISFIFO(mode)) return "it is a FIFO";
  if (S_ISSOCK(mode)) return "it is a socket";
  return "it is a special file";
}

/// Closes a descriptor on every path out of a scope unless released.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  /// close(2) once, reporting its error (0 or errno).
  int close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

/// Writes all of `text` to `fd`; 0 or the errno of the failing write.
int writeAll(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    p += n;
    left -= std::size_t(n);
  }
  return 0;
}

/// The file a path names after following symbolic links in its last component (a link to a
/// link, ...), also when the last link dangles (the file it names is then created).
fs::path followLinks(const fs::path& path) {
  fs::path p = path;
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p;
}

/// The destination as messages name it: the path, and the file a link leads to.
std::string shown(const std::string& path) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
  return path + " (-> " + followLinks(path).string() + ")";
}

[[noreturn]] void cannotWrite(const std::string& path, const std::string& reason) {
  throw Error(shown(path) + ": cannot write: " + reason);
}

std::atomic<unsigned> temporaries{0};

}  // namespace

std::string readInputFile(const std::string& path, const std::string& what) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below)
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) throw InputError(path + ": cannot open " + what + ": " + errnoText(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(path + ": cannot read " + what + ": " + errnoText(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": cannot read " + what + ": " + kindOf(st.st_mode) + ", not a regular file");
  const auto tooLarge = [&](const std::string& size) {
    return InputError(path + ": cannot read " + what + ": it is " + size + " bytes; the limit is " +
                      std::to_string(kMaxInputFileBytes) + " bytes (64 MiB)");
  };
  if (std::uintmax_t(st.st_size) > kMaxInputFileBytes) throw tooLarge(std::to_string(st.st_size));
  std::string text(std::size_t(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {  // the file may grow or shrink while it is read: read until its end, up to the limit
    if (got == text.size()) {
      if (text.size() > kMaxInputFileBytes) throw tooLarge("more than " + std::to_string(kMaxInputFileBytes));
      text.resize(std::max<std::size_t>(text.size() * 2, 4096));
    }
    const ssize_t n = ::read(fd.get(), &text[got], text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": cannot read " + what + ": " + errnoText(errno));
    }
    if (n == 0) break;
    got += std::size_t(n);
  }
  if (got > kMaxInputFileBytes) throw tooLarge("more than " + std::to_string(kMaxInputFileBytes));
  text.resize(got);
  return text;
}

bool isRegularFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;  // through every link
  if (exists && S_ISDIR(st.st_mode)) cannotWrite(path, "it is a directory");
  if (exists && !S_ISREG(st.st_mode)) {
    // a device or FIFO (/dev/null, /dev/full, /dev/stdout on a pipe) cannot be replaced by a
    // rename: write into it, checked the same way
    Descriptor fd(::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) cannotWrite(path, errnoText(errno));
    ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
    if (const int e = writeAll(fd.get(), text)) cannotWrite(path, errnoText(e));
    if (const int e = fd.close()) cannotWrite(path, errnoText(e));
    return;
  }
  // the file to replace: an existing one by its real path (through links, also /proc's), a
  // new one where a dangling link points, else the path itself
  std::error_code ec;
  fs::path target = exists ? fs::canonical(path, ec) : followLinks(path);
  if (ec) target = followLinks(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::path temporary;
  int raw = -1;
  for (int attempt = 0; attempt < 100 && raw < 0; ++attempt) {
    temporary = dir / ("." + target.filename().string() + ".whirl-" + std::to_string(::getpid()) + "-" +
                       std::to_string(temporaries++));
    raw = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (raw < 0 && errno != EEXIST) break;
  }
  if (raw < 0) cannotWrite(path, "cannot create a temporary file in " + dir.string() + ": " + errnoText(errno));
  Descriptor fd(raw);
  const auto fail = [&](int e) {
    ::unlink(temporary.c_str());
    cannotWrite(path, errnoText(e));
  };
  if (exists && ::fchmod(fd.get(), st.st_mode & 07777) != 0) fail(errno);  // a replaced file keeps its mode
  if (const int e = writeAll(fd.get(), text)) fail(e);
  if (const int e = fd.close()) fail(e);
  if (::rename(temporary.c_str(), target.c_str()) != 0) fail(errno);
}

void createFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": cannot create the folder: it exists and is not a folder");
}

}  // namespace whirl
