// A teach process killed (SIGKILL) while it saves a memory over an existing one
// leaves the previous memory intact and loadable (docs/design.md §5: atomic saving).
// Runs save_child as a real child process.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "vmnav/memory/memory_storage.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "save_interrupt_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

/// A running save_child; its stdout is readable line by line.
struct Child {
  pid_t pid = -1;
  FILE* out = nullptr;

  explicit Child(const std::vector<std::string>& args) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      std::vector<char*> argv;
      static const std::string exe = VMNAV_SAVE_CHILD;
      argv.push_back(const_cast<char*>(exe.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      _exit(127);
    }
    close(fds[1]);
    out = fdopen(fds[0], "r");
  }
  std::string readLine() {
    char buf[512];
    if (!fgets(buf, sizeof buf, out)) return "";
    std::string s(buf);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  }
  /// SIGKILLs the child and returns its wait status.
  int kill() {
    ::kill(pid, SIGKILL);
    return wait();
  }
  int wait() {
    int status = 0;
    waitpid(pid, &status, 0);
    fclose(out);
    pid = -1;
    return status;
  }
  ~Child() {
    if (pid > 0) kill();
  }
};

/// Saves the memory of `seed` over `dir` in a child process and returns it loaded.
VisualMemory saveInChild(const fs::path& dir, unsigned seed) {
  Child c({dir.string(), std::to_string(seed), "once"});
  const int status = c.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  return loadMemory(dir.string());
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

/// True when every key image of `m` equals the one of `ref` (same ids).
bool sameKeys(const VisualMemory& m, const VisualMemory& ref) {
  if (m.size() != ref.size()) return false;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!sameImage(m.keyImages()[i].image, ref.keyImages()[i].image)) return false;
  return true;
}

/// Nothing but the memory (and possibly a stale temporary directory) is left.
void expectNoStrayFiles(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name == dir.filename().string()) continue;
    const std::string stem = "." + dir.filename().string();
    EXPECT_TRUE(name.rfind(stem + ".tmp-", 0) == 0 || name.rfind(stem + ".old-", 0) == 0) << "unexpected " << name;
  }
}

TEST(SaveInterrupt, KilledAtEachStageOfTheSaveKeepsThePreviousMemory) {
  const fs::path dir = scratch("paused") / "memory";
  fs::create_directories(dir.parent_path());
  const VisualMemory previous = saveInChild(dir, 1);
  const VisualMemory other = [&] {
    const fs::path tmp = dir.parent_path() / "other";
    return saveInChild(tmp, 2);
  }();
  fs::remove_all(dir.parent_path() / "other");
  ASSERT_FALSE(sameKeys(previous, other));
  // Files written by one save: memory.yaml, camera.yaml, one PNG and one feature
  // file per key image (7 key images); pause after the first, a middle and the last.
  for (int n : {1, 5, 10, 15, 16}) {
    SCOPED_TRACE("killed after file " + std::to_string(n));
    Child c({dir.string(), "2", "pause", std::to_string(n)});
    const std::string line = c.readLine();
    ASSERT_EQ(line.rfind("paused ", 0), 0u) << "child said '" << line << "'";
    const int status = c.kill();
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    VisualMemory loaded;
    ASSERT_NO_THROW(loaded = loadMemory(dir.string()));
    EXPECT_TRUE(sameKeys(loaded, previous));
    expectNoStrayFiles(dir);
  }
}

TEST(SaveInterrupt, KilledAtRandomTimesLeavesOneCompleteMemory) {
  const fs::path dir = scratch("random") / "memory";
  fs::create_directories(dir.parent_path());
  const VisualMemory first = saveInChild(dir, 1);
  const VisualMemory second = saveInChild(dir.parent_path() / "second", 2);
  fs::remove_all(dir.parent_path() / "second");
  saveInChild(dir, 1);
  for (int i = 0; i < 8; ++i) {
    SCOPED_TRACE("trial " + std::to_string(i));
    // Alternate the saved content so a kill can land between two complete saves.
    Child c({dir.string(), i % 2 ? "1" : "2", "loop"});
    ASSERT_EQ(c.readLine(), "saving");
    std::this_thread::sleep_for(std::chrono::milliseconds(40 + 37 * i));
    c.kill();
    VisualMemory loaded;
    ASSERT_NO_THROW(loaded = loadMemory(dir.string()));
    EXPECT_TRUE(sameKeys(loaded, first) || sameKeys(loaded, second));
    expectNoStrayFiles(dir);
  }
}

}  // namespace
}  // namespace vmnav
