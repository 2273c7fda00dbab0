#pragma once
// Helpers shared by vmnav's apps: error handling around main, parsing of option
// values, progress on stderr. Header-only, private to apps/.

#include <execinfo.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vmnav/core/error.h"

namespace vmnav::app {

namespace detail {

inline char crash_name[64] = "vmnav";

/// On a fatal signal: one line naming the app and the signal, the call stack
/// (function names where exported, else library+offset), then the default
/// action, so the exit status still tells the signal.
inline void onFatalSignal(int sig) {
  char line[160];
  const int n = std::snprintf(line, sizeof line, "%s: fatal signal %d (%s); call stack:\n", crash_name, sig,
                              strsignal(sig));
  if (n > 0) (void)!write(STDERR_FILENO, line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1)));
  void* frames[64];
  backtrace_symbols_fd(frames, backtrace(frames, 64), STDERR_FILENO);
  signal(sig, SIG_DFL);
  raise(sig);
}

/// Installs onFatalSignal for SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT. The
/// main thread gets an alternate signal stack, so that its stack overflow is
/// reported too; other threads run the handler on their own stack.
inline void installCrashReport(const char* name) {
  std::snprintf(crash_name, sizeof crash_name, "%s", name);
  void* warm[1];
  (void)backtrace(warm, 1);  // loads the unwinder now, not inside the handler
  static std::vector<char> alt_stack(1 << 16);
  stack_t ss{};
  ss.ss_sp = alt_stack.data();
  ss.ss_size = alt_stack.size();
  sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = onFatalSignal;
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
}

}  // namespace detail

/// Runs `body` and maps failures to exit codes: InputError and option errors → 2
/// with one line on stderr; other exceptions → 1 (an internal error, reported).
/// A fatal signal prints the call stack on stderr and keeps its exit status.
inline int guardedMain(const char* name, const std::function<int()>& body) {
  detail::installCrashReport(name);
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << name << ": error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

/// Parses CLI11 options; returns -1 to continue, else the exit code (0 for --help, 2 on errors).
inline int parseOptions(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }
  return -1;
}

/// Splits "a,b,c" into finite numbers; throws InputError naming the option.
inline std::vector<double> parseNumbers(const std::string& text, const std::string& option, std::size_t n) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw InputError(option, "", "expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
    }
  }
  if (out.size() != n)
    throw InputError(option, "", "expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return out;
}

/// True when stderr is a terminal (progress is shown only then).
inline bool stderrIsTerminal() { return isatty(fileno(stderr)) != 0; }

/// A one-line progress display on stderr (only on a terminal).
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled) {}
  void show(const std::string& line) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%-110s", line.substr(0, 110).c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void done() {
    if (enabled_ && shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }
  ~Progress() { done(); }

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace vmnav::app
