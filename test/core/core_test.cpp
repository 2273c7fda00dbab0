// Errors, data directory, atomic output directories, recorded image sequences.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "vmnav/core/data_dir.h"
#include "vmnav/core/error.h"
#include "vmnav/core/image_sequence.h"
#include "vmnav/core/output_dir.h"

namespace fs = std::filesystem;
using namespace vmnav;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "core_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(InputError, NamesFileFieldAndValue) {
  InputError e("cam.yaml:3", "gx", "must be positive, got " + formatValue(std::nan("")));
  EXPECT_EQ(std::string(e.what()), "cam.yaml:3: field 'gx': must be positive, got nan");
  EXPECT_EQ(e.file(), "cam.yaml:3");
  EXPECT_EQ(e.field(), "gx");
  EXPECT_EQ(formatValue(INFINITY), "inf");
  EXPECT_EQ(formatValue(-INFINITY), "-inf");
}

TEST(DataDir, ResolvesPresetsAndRejectsMissing) {
  EXPECT_TRUE(fs::is_directory(dataDir()));
  const std::string cam = resolveDataFile("perspective", "cameras", ".yaml");
  EXPECT_TRUE(fs::is_regular_file(cam));
  EXPECT_THROW(resolveDataFile("no_such_camera", "cameras", ".yaml"), InputError);
  EXPECT_THROW(resolveDataFile("/no/such/dir/file.yaml", "cameras"), InputError);
}

TEST(OutputDir, ReplacesOnlyOnCommit) {
  const fs::path base = scratch("outdir");
  const std::string dir = (base / "run").string();
  fs::create_directories(dir);
  std::ofstream(dir + "/old.txt") << "previous";
  {
    OutputDir out(dir);
    std::ofstream(out.file("new.txt")) << "new";
    // Not committed: the previous content stays, the partial one goes away.
  }
  EXPECT_TRUE(fs::exists(dir + "/old.txt"));
  EXPECT_FALSE(fs::exists(dir + "/new.txt"));
  EXPECT_FALSE(fs::exists(dir + ".partial"));
  {
    OutputDir out(dir);
    std::ofstream(out.file("new.txt")) << "new";
    EXPECT_TRUE(fs::exists(dir + "/old.txt"));  // still intact while writing
    out.commit();
  }
  EXPECT_FALSE(fs::exists(dir + "/old.txt"));
  EXPECT_TRUE(fs::exists(dir + "/new.txt"));
  EXPECT_FALSE(fs::exists(dir + ".old"));
  std::ofstream(base / "afile") << "x";
  EXPECT_THROW(OutputDir((base / "afile").string()), InputError);
}

TEST(ImageSequence, ReadsInOrderWithTimes) {
  const fs::path dir = scratch("seq");
  for (int i = 0; i < 3; ++i) {
    cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10 * i, 20 * i, 30 * i));
    cv::imwrite((dir / ("frame_" + std::to_string(i) + ".png")).string(), img);
  }
  std::ofstream(dir / "times.txt") << "0.0\n0.5\n1.25\n";
  ImageSequenceOptions o;
  o.expected_width = 64;
  o.expected_height = 48;
  ImageSequenceSource src(dir.string(), o);
  ASSERT_EQ(src.files().size(), 3u);
  double times[3] = {0.0, 0.5, 1.25};
  for (int i = 0; i < 3; ++i) {
    auto f = src.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->timestamp, times[i]);
    EXPECT_EQ(f->image.type(), CV_8UC1);
  }
  EXPECT_FALSE(src.next());
}

TEST(ImageSequence, BadInputsNameTheFile) {
  const fs::path dir = scratch("badseq");
  EXPECT_THROW(ImageSequenceSource((dir / "missing").string()), InputError);
  EXPECT_THROW(ImageSequenceSource(dir.string()), InputError);  // empty
  cv::imwrite((dir / "a.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(1)));
  std::ofstream(dir / "b.png") << "not a png";
  ImageSequenceOptions o;
  o.expected_width = 10;
  o.expected_height = 10;
  ImageSequenceSource src(dir.string(), o);
  EXPECT_TRUE(src.next());
  try {
    src.next();
    FAIL() << "corrupt image accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.png"), std::string::npos) << e.what();
  }
  o.expected_width = 20;
  ImageSequenceSource wrong(dir.string(), o);
  EXPECT_THROW(wrong.next(), InputError);
  std::ofstream(dir / "times.txt") << "0\n";
  EXPECT_THROW(ImageSequenceSource(dir.string(), o), InputError);  // 1 time for 2 images
}
