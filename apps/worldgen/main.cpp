// vmnav-worldgen: generates a realistic world and its taught paths from a seed
// (share/worlds/README.md, "Generated worlds").
//   vmnav-worldgen --seed N --style office|corridor|lab|flat --out DIR
// writes DIR/world.yaml and DIR/paths.yaml (DIR replaced atomically) and prints
// a short report.

#include <fstream>
#include <cstdint>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/app_util.h"
#include "vmnav/core/error.h"
#include "vmnav/core/output_dir.h"
#include "vmnav/sim/world_generator.h"

namespace {

void writeText(const std::string& file, const std::string& text) {
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw vmnav::InputError(file, "", "cannot write");
}

int run(int argc, char** argv) {
  CLI::App cli{"vmnav-worldgen: generate a realistic world (scene and chained taught paths) from a seed.",
               "vmnav-worldgen"};
  std::string style = "office", out = "out/world";
  std::string seed = "1";
  cli.add_option("--seed", seed,
                 "seed, 0 to 2^64-1 (the world column of vmnav-trials --worlds names its trials' seeds): the same "
                 "seed gives the same files")
      ->capture_default_str();
  cli.add_option("--style", style, "office, corridor, lab or flat")->capture_default_str();
  cli.add_option("--out", out, "directory to write world.yaml and paths.yaml into (replaced atomically)")
      ->capture_default_str();
  if (int rc = vmnav::app::parseOptions(cli, argc, argv); rc >= 0) return rc;
  vmnav::WorldGeneratorOptions o;
  o.style = vmnav::parseWorldStyle(style, "--style");
  // Digits only: a negative number would wrap round to a large seed.
  if (seed.empty() || seed.size() > 20 || seed.find_first_not_of("0123456789") != std::string::npos ||
      (seed.size() == 20 && seed > "18446744073709551615"))
    throw vmnav::InputError("--seed", "", "expected an integer from 0 to 18446744073709551615, got '" + seed + "'");
  o.seed = std::stoull(seed);
  const vmnav::GeneratedWorld g = vmnav::generateWorld(o);
  vmnav::OutputDir dir(out);
  writeText(dir.file("world.yaml"), g.world_yaml);
  writeText(dir.file("paths.yaml"), g.paths_yaml);
  dir.commit();
  std::cout << g.report() << "wrote " << out << "/world.yaml and " << out << "/paths.yaml\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return vmnav::app::guardedMain("vmnav-worldgen", [&] { return run(argc, argv); }); }
