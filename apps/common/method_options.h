#pragma once
// The navigation method on the command line, shared by vmnav-navigate and
// vmnav-trials: --method paper|vmnav, --with and --without additions.
// Header-only, private to apps/.

#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "vmnav/navigate/navigator_options.h"

namespace vmnav::app {

/// The additions' names, comma-separated (for --help).
inline std::string additionNames() {
  std::string names;
  for (Addition a : allAdditions()) names += (names.empty() ? "" : ", ") + toString(a);
  return names;
}

/// Switches the comma-separated additions of `list` on or off (InputError naming `option`).
inline void applyAdditions(NavigatorOptions& options, const std::string& list, const std::string& option, bool on) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) setAddition(options, parseAddition(item, option), on);
}

/// The method options of one app.
struct MethodArgs {
  std::string method = "vmnav";
  std::string with;
  std::string without;
  /// Adds --method, --with and --without to `cli`.
  void add(CLI::App& cli) {
    cli.add_option("--method", method,
                   "navigation method: vmnav (the paper's law and geometry with every addition) or paper (the "
                   "paper's method as written: straight lines, switching on a small state, a rough stop)")
        ->capture_default_str();
    cli.add_option("--with", with,
                   "switch these additions on, comma-separated (docs/design.md §2.10): " + additionNames());
    cli.add_option("--without", without, "switch these additions off, comma-separated");
  }
  /// The preset with the additions applied (InputError on a bad name).
  NavigatorOptions options() const {
    NavigatorOptions o = NavigatorOptions::preset(parseNavigationMethod(method));
    applyAdditions(o, with, "--with", true);
    applyAdditions(o, without, "--without", false);
    return o;
  }
};

}  // namespace vmnav::app
