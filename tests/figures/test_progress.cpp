// The progress bar of long sweeps (issue 9, item 3): its text, its throttled drawing into a
// given stream, and its silence when stderr is not a terminal. The terminal case needs a
// pseudo-terminal and skips where none can be opened (tests/figures/no_pty_test.sh checks that).
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "Progress.hpp"

using whirl::app::Progress;

namespace {

long count(const std::string& s, char c) { return long(std::count(s.begin(), s.end(), c)); }

/// Points fd 2 and std::cerr somewhere else for the lifetime of the object.
class StderrRedirect {
 public:
  StderrRedirect(int fd, std::ostream& sink) : saved_fd_(dup(STDERR_FILENO)), saved_buf_(std::cerr.rdbuf(sink.rdbuf())) {
    dup2(fd, STDERR_FILENO);
  }
  ~StderrRedirect() {
    std::cerr.rdbuf(saved_buf_);
    dup2(saved_fd_, STDERR_FILENO);
    close(saved_fd_);
  }

 private:
  int saved_fd_;
  std::streambuf* saved_buf_;
};

/// A pseudo-terminal pair; `slave` is a file descriptor for which isatty() is true, or -1 with
/// `error` saying why when none can be opened (a container or chroot without /dev/pts).
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0) {
      error_ = std::string("posix_openpt: ") + std::strerror(errno);
      return;
    }
    char name[128];
    if (grantpt(master_) != 0 || unlockpt(master_) != 0 || ptsname_r(master_, name, sizeof name) != 0) {
      error_ = std::string("grantpt/unlockpt/ptsname: ") + std::strerror(errno);
      return;
    }
    slave_ = open(name, O_RDWR | O_NOCTTY);
    if (slave_ < 0) error_ = std::string("open ") + name + ": " + std::strerror(errno);
  }
  ~PseudoTerminal() {
    if (slave_ >= 0) close(slave_);
    if (master_ >= 0) close(master_);
  }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  int slave() const { return slave_; }
  const std::string& error() const { return error_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string error_;
};

}  // namespace

TEST(Progress, RendersLabelBarPercentCountAndTime) {
  EXPECT_EQ(Progress::render("Campbell", 10, 20, 1.25), "Campbell [############............]  50% (10/20) 1.2 s");
  EXPECT_EQ(Progress::render("x", 0, 7, 0.0), "x [........................]   0% (0/7) 0.0 s");
  EXPECT_EQ(Progress::render("x", 7, 7, 3.0), "x [########################] 100% (7/7) 3.0 s");
  EXPECT_EQ(Progress::render("x", 9, 7, 3.0), "x [########################] 100% (9/7) 3.0 s");  // never overfull
  EXPECT_EQ(Progress::render("x", 0, 0, 0.0), "x [........................]   0% (0/0) 0.0 s");
}

TEST(Progress, DrawsIntoAGivenStreamThrottledAndErasesItsLine) {
  std::ostringstream out;
  {
    Progress bar("sweep", 1000, &out, 0.0);
    for (int i = 0; i < 1000; ++i) bar.step();  // far quicker than one redraw interval (0.1 s)
    const std::string drawn = out.str();
    EXPECT_EQ(drawn.rfind('\r'), 0u) << "one carriage return per drawing; the first step draws, the rest are throttled";
    EXPECT_NE(drawn.find("sweep [........................]   0% (1/1000)"), std::string::npos) << drawn;
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    bar.step();
    EXPECT_NE(out.str().find("100% (1001/1000)"), std::string::npos) << out.str();
    EXPECT_EQ(count(out.str(), '\r'), 2);
  }
  const std::string all = out.str();
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all.back(), '\r') << "the destructor erases the line and returns the cursor";
  const std::size_t last_text = all.rfind('\r', all.size() - 2);
  EXPECT_EQ(all.substr(last_text + 1, all.size() - last_text - 2).find_first_not_of(' '), std::string::npos);
}

TEST(Progress, WaitsForTheDelayBeforeDrawing) {
  std::ostringstream out;
  Progress bar("slow", 3, &out, 0.2);
  bar.step();
  EXPECT_TRUE(out.str().empty()) << "nothing before the delay";
  std::this_thread::sleep_for(std::chrono::milliseconds(220));
  bar.update(2, 3);
  EXPECT_NE(out.str().find("slow [################........]  66% (2/3)"), std::string::npos) << out.str();
}

TEST(Progress, KernelCallbackForwardsToTheBar) {
  std::ostringstream out;
  Progress bar("cb", 4, &out, 0.0);
  const whirl::ProgressCallback cb = bar.callback();
  cb(3, 6);
  EXPECT_NE(out.str().find("cb [############............]  50% (3/6)"), std::string::npos) << out.str();
}

TEST(Progress, SilentWhenStderrIsNotATerminal) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  EXPECT_EQ(Progress::terminalOrNull(fds[0], std::cerr), nullptr);
  std::ostringstream sink;
  {
    StderrRedirect redirect(fds[1], sink);
    Progress bar("quiet", 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(450));  // past the terminal delay
    bar.step();
    bar.step();
  }
  EXPECT_TRUE(sink.str().empty()) << "drew into a pipe: " << sink.str();
  close(fds[0]);
  close(fds[1]);
}

TEST(Progress, DrawsOnStderrWhenItIsATerminal) {
  const PseudoTerminal terminal;
  const int tty = terminal.slave();
  // A machine without pseudo-terminals (no /dev/pts in a container or chroot) cannot stand
  // one in for the terminal: the behaviour is untestable there, not broken.
  if (tty < 0) GTEST_SKIP() << "no pseudo-terminal can be opened here (" << terminal.error() << ")";
  EXPECT_EQ(Progress::terminalOrNull(tty, std::cerr), &std::cerr);
  std::ostringstream sink;
  {
    StderrRedirect redirect(tty, sink);
    Progress bar("loud", 2);
    bar.step();
    EXPECT_TRUE(sink.str().empty()) << "quick sweeps do not flash a bar";
    std::this_thread::sleep_for(std::chrono::milliseconds(450));
    bar.step();
    EXPECT_NE(sink.str().find("loud [########################] 100% (2/2)"), std::string::npos) << sink.str();
  }
}
