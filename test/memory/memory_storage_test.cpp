// Saving and loading visual memories: lossless round trip, a clear InputError for
// every corruption (never a crash), atomic replacement.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "memory_fixtures.h"
#include "support/text_files.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/memory_storage.h"

namespace fs = std::filesystem;

namespace vmnav {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(VMNAV_TEST_BINARY_DIR) / "memory_storage_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

using test::readText;
using test::writeText;

bool sameDouble(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void expectSameMemory(const VisualMemory& a, const VisualMemory& b) {
  // Camera.
  const auto& pa = a.rig.camera.parameters();
  const auto& pb = b.rig.camera.parameters();
  EXPECT_EQ(pa.width, pb.width);
  EXPECT_EQ(pa.height, pb.height);
  EXPECT_DOUBLE_EQ(pa.gx, pb.gx);
  EXPECT_DOUBLE_EQ(pa.u0, pb.u0);
  EXPECT_DOUBLE_EQ(pa.xi, pb.xi);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a.rig.rMc[i][j], b.rig.rMc[i][j], 1e-12);
  EXPECT_EQ(a.descriptor_options.image_width, b.descriptor_options.image_width);
  EXPECT_EQ(a.descriptor_options.panorama_cols, b.descriptor_options.panorama_cols);
  EXPECT_DOUBLE_EQ(a.descriptor_options.blur_sigma, b.descriptor_options.blur_sigma);
  // Paths.
  ASSERT_EQ(a.paths().size(), b.paths().size());
  for (std::size_t i = 0; i < a.paths().size(); ++i) {
    EXPECT_EQ(a.paths()[i].id, b.paths()[i].id);
    EXPECT_EQ(a.paths()[i].name, b.paths()[i].name);
    EXPECT_EQ(a.paths()[i].key_ids, b.paths()[i].key_ids);
  }
  // Key images.
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const KeyImage& x = a.keyImages()[i];
    const KeyImage& y = b.keyImages()[i];
    SCOPED_TRACE("key image " + std::to_string(x.id));
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.path_id, y.path_id);
    EXPECT_EQ(x.index, y.index);
    ASSERT_EQ(x.image.size(), y.image.size());
    EXPECT_EQ(y.image.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(x.image, y.image, cv::NORM_INF), 0.0);
    ASSERT_EQ(x.features.keypoints.size(), y.features.keypoints.size());
    for (std::size_t k = 0; k < x.features.keypoints.size(); ++k) {
      const auto &u = x.features.keypoints[k], &v = y.features.keypoints[k];
      EXPECT_EQ(u.pt, v.pt);
      EXPECT_EQ(u.size, v.size);
      EXPECT_EQ(u.angle, v.angle);
      EXPECT_EQ(u.response, v.response);
      EXPECT_EQ(u.octave, v.octave);
      EXPECT_EQ(u.class_id, v.class_id);
    }
    ASSERT_EQ(x.features.descriptors.size(), y.features.descriptors.size());
    if (!x.features.descriptors.empty()) {
      EXPECT_EQ(cv::norm(x.features.descriptors, y.features.descriptors, cv::NORM_HAMMING), 0.0);
    }
    ASSERT_EQ(x.global_descriptor.total(), y.global_descriptor.total());
    EXPECT_EQ(std::memcmp(x.global_descriptor.data, y.global_descriptor.data, x.global_descriptor.total() * 4), 0);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(x.odo_from_previous[j], y.odo_from_previous[j]);
    EXPECT_EQ(x.dk, y.dk);
    EXPECT_EQ(x.dk_estimated, y.dk_estimated);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(x.nk[j], y.nk[j], 1e-15);
  }
  // Junctions.
  ASSERT_EQ(a.junctions().size(), b.junctions().size());
  for (std::size_t i = 0; i < a.junctions().size(); ++i) {
    const Junction& x = a.junctions()[i];
    const Junction& y = b.junctions()[i];
    EXPECT_EQ(x.from, y.from);
    EXPECT_EQ(x.to, y.to);
    EXPECT_EQ(x.weight, y.weight);
    EXPECT_EQ(x.automatic, y.automatic);
    EXPECT_EQ(x.matches, y.matches);
    EXPECT_EQ(x.inliers, y.inliers);
    EXPECT_TRUE(sameDouble(x.s, y.s));
    EXPECT_TRUE(sameDouble(x.y, y.y));
    EXPECT_TRUE(sameDouble(x.theta, y.theta));
  }
  // Same graph.
  for (const auto& k : a.keyImages()) EXPECT_EQ(a.successors(k.id), b.successors(k.id));
}

class MemoryStorage : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_ = test::smallPinholeRig();
    memory_ = test::texturedMemory(rig_, {3, 4, 2});
    root_ = scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
    saved_ = root_ / "memory";
    saveMemory(memory_, saved_.string());
  }

  // Copies the saved memory, lets `corrupt` damage it, and expects loadMemory to
  // throw an InputError whose message contains every string of `needles`.
  void expectCorruption(const std::string& name, const std::function<void(const fs::path&)>& corrupt,
                        const std::vector<std::string>& needles) {
    SCOPED_TRACE(name);
    const fs::path dir = root_ / name;
    fs::remove_all(dir);
    fs::copy(saved_, dir, fs::copy_options::recursive);
    corrupt(dir);
    try {
      loadMemory(dir.string());
      ADD_FAILURE() << "loading a memory with " << name << " did not throw";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      if (std::getenv("VMNAV_TEST_VERBOSE")) std::cout << name << ": " << msg << "\n";
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "message not on one line: " << msg;
      for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
    }
  }

  // Edits memory.yaml through yaml-cpp.
  static void editIndex(const fs::path& dir, const std::function<void(YAML::Node&)>& edit) {
    YAML::Node doc = YAML::LoadFile((dir / "memory.yaml").string());
    YAML::Node root = doc["vmnav_memory"];
    edit(root);
    YAML::Emitter e;
    e << doc;
    writeText(dir / "memory.yaml", e.c_str());
  }

  CameraRig rig_;
  VisualMemory memory_;
  fs::path root_, saved_;
};

TEST_F(MemoryStorage, RoundTripIsLossless) {
  const VisualMemory loaded = loadMemory(saved_.string());
  expectSameMemory(memory_, loaded);
  // Saving what was loaded gives the same files again.
  const fs::path again = root_ / "again";
  saveMemory(loaded, again.string());
  EXPECT_EQ(readText(saved_ / "memory.yaml"), readText(again / "memory.yaml"));
  for (const auto& k : memory_.keyImages()) {
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06d", k.id);
    EXPECT_EQ(readText(saved_ / "features" / (std::string(stem) + ".bin")),
              readText(again / "features" / (std::string(stem) + ".bin")));
  }
  // Routes are the same.
  const Route a = memory_.planRoute(1, 8), b = loaded.planRoute(1, 8);
  ASSERT_TRUE(a.found);
  ASSERT_EQ(a.steps.size(), b.steps.size());
}

TEST_F(MemoryStorage, IndexHasNoAbsolutePose) {
  const std::string yaml = readText(saved_ / "memory.yaml");
  EXPECT_NE(yaml.find("schema_version: 1"), std::string::npos);
  EXPECT_NE(yaml.find("odo_from_previous"), std::string::npos);
  for (const char* forbidden : {"pose", "wMr", "wMc", "world", "position"})
    EXPECT_EQ(yaml.find(forbidden), std::string::npos) << forbidden;
}

TEST_F(MemoryStorage, EachCorruptionGivesAClearError) {
  const std::string png1 = "keys/000001.png", feat2 = "features/000002.bin";
  expectCorruption("truncated_yaml", [](const fs::path& d) {
    const std::string s = readText(d / "memory.yaml");
    writeText(d / "memory.yaml", s.substr(0, s.size() / 2));
  }, {"memory.yaml"});
  expectCorruption("invalid_yaml", [](const fs::path& d) {
    writeText(d / "memory.yaml", "vmnav_memory: {schema_version: 1, paths: [\n  - {id: 0,, }}]]\n");
  }, {"memory.yaml", "invalid YAML", "line"});
  expectCorruption("empty_yaml", [](const fs::path& d) { writeText(d / "memory.yaml", ""); },
                   {"memory.yaml", "vmnav_memory"});
  expectCorruption("wrong_version", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["schema_version"] = 7; });
  }, {"memory.yaml", "schema_version", "7"});
  expectCorruption("missing_png", [&](const fs::path& d) { fs::remove(d / png1); }, {"000001.png", "missing"});
  expectCorruption("png_wrong_size", [&](const fs::path& d) {
    cv::imwrite((d / png1).string(), cv::Mat(50, 70, CV_8UC1, cv::Scalar(3)));
  }, {"000001.png", "70x50", "160x120"});
  expectCorruption("png_colour", [&](const fs::path& d) {
    cv::imwrite((d / png1).string(), cv::Mat(120, 160, CV_8UC3, cv::Scalar(3, 4, 5)));
  }, {"000001.png", "8-bit gray"});
  expectCorruption("png_garbage", [&](const fs::path& d) { writeText(d / png1, "not a png at all"); },
                   {"000001.png", "unreadable"});
  expectCorruption("truncated_features", [&](const fs::path& d) {
    const std::string s = readText(d / feat2);
    writeText(d / feat2, s.substr(0, s.size() - 100));
  }, {"000002.bin", "truncated"});
  expectCorruption("tiny_features", [&](const fs::path& d) { writeText(d / feat2, "VMNV"); },
                   {"000002.bin", "header"});
  expectCorruption("flipped_feature_byte", [&](const fs::path& d) {
    std::string s = readText(d / feat2);
    s[s.size() / 2] = static_cast<char>(s[s.size() / 2] ^ 0x5a);
    writeText(d / feat2, s);
  }, {"000002.bin", "checksum"});
  expectCorruption("missing_features", [&](const fs::path& d) { fs::remove(d / feat2); }, {"000002.bin", "missing"});
}

TEST_F(MemoryStorage, EachBadIndexValueGivesAClearError) {
  expectCorruption("duplicate_id", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][2]["id"] = 1; });
  }, {"memory.yaml", "key_images[2].id", "duplicate", "1"});
  expectCorruption("edge_to_missing_key", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["junctions"][0]["to"] = 999; });
  }, {"memory.yaml", "junctions[0].to", "999"});
  expectCorruption("path_to_missing_key", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["paths"][1]["key_ids"][0] = 555; });
  }, {"memory.yaml", "paths[1].key_ids[0]", "555"});
  expectCorruption("nan_distance", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][3]["dk"] = ".nan"; });
  }, {"memory.yaml", "key_images[3].dk", "nan"});
  expectCorruption("plane_normal_nan", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["plane_normal"] = std::vector<std::string>{"0", ".nan", "1"}; });
  }, {"memory.yaml", "plane_normal"});
  expectCorruption("plane_normal_not_unit", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["plane_normal"] = std::vector<double>{0.0, 0.0, 2.0}; });
  }, {"memory.yaml", "plane_normal", "unit"});
  expectCorruption("plane_normal_short", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["plane_normal"] = std::vector<double>{0.0, 1.0}; });
  }, {"memory.yaml", "key_images[0].plane_normal"});
  expectCorruption("negative_distance", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["dk"] = -2.0; });
  }, {"memory.yaml", "key_images[0].dk", "-2"});
  expectCorruption("inf_odometry", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][1]["odo_from_previous"][2] = ".inf"; });
  }, {"memory.yaml", "key_images[1].odo_from_previous", "inf"});
  expectCorruption("key_in_no_path", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) {
      YAML::Node ids = r["paths"][2]["key_ids"];
      YAML::Node shorter(YAML::NodeType::Sequence);
      shorter.push_back(ids[0]);
      r["paths"][2]["key_ids"] = shorter;
    });
  }, {"memory.yaml", "in no path"});
  expectCorruption("index_mismatch", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][1]["index"] = 5; });
  }, {"memory.yaml", "key_images[1]", "index"});
  expectCorruption("absolute_image_path", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["image"] = "/etc/passwd"; });
  }, {"memory.yaml", "key_images[0].image", "relative"});
  expectCorruption("escaping_image_path", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["image"] = "../x.png"; });
  }, {"memory.yaml", "key_images[0].image", "inside"});
  expectCorruption("missing_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0].remove("features"); });
  }, {"memory.yaml", "key_images[0].features", "missing"});
  expectCorruption("wrong_type", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][0]["id"] = "seven"; });
  }, {"memory.yaml", "key_images[0].id", "seven"});
  expectCorruption("missing_camera", [](const fs::path& d) { fs::remove(d / "camera.yaml"); }, {"camera.yaml"});
  expectCorruption("descriptor_shape", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["global_descriptor"]["image_width"] = 16; });
  }, {"000000.bin", "global_descriptor", "768", "384"});
  expectCorruption("bad_descriptor_option", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["global_descriptor"]["blur_sigma"] = -1; });
  }, {"memory.yaml", "blur_sigma"});
  EXPECT_THROW(loadMemory((root_ / "does_not_exist").string()), InputError);
}

TEST_F(MemoryStorage, UnknownIndexFieldsAreErrors) {
  expectCorruption("unknown_top_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["schema"] = 1; });
  }, {"memory.yaml", "schema", "unknown field"});
  expectCorruption("unknown_key_image_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["key_images"][1]["dk_estimate"] = true; });
  }, {"memory.yaml", "key_images[1].dk_estimate", "unknown field"});
  expectCorruption("unknown_descriptor_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["global_descriptor"]["blur"] = 1.0; });
  }, {"memory.yaml", "global_descriptor.blur", "unknown field"});
  expectCorruption("unknown_junction_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["junctions"][0]["cost"] = 1; });
  }, {"memory.yaml", "junctions[0].cost", "unknown field"});
  expectCorruption("unknown_path_field", [](const fs::path& d) {
    editIndex(d, [](YAML::Node& r) { r["paths"][0]["keys"] = 1; });
  }, {"memory.yaml", "paths[0].keys", "unknown field"});
  expectCorruption("unknown_document_field", [](const fs::path& d) {
    writeText(d / "memory.yaml", readText(d / "memory.yaml") + "vmnav_extra: 1\n");
  }, {"memory.yaml", "vmnav_extra", "unknown field"});
}

// Random byte damage of the index and of feature files: a clear error or a
// valid memory, never a crash or another exception type.
TEST_F(MemoryStorage, FuzzedFilesNeverCrash) {
  std::mt19937 rng(5);
  const fs::path dir = root_ / "fuzz";
  int errors = 0;
  for (int it = 0; it < 150; ++it) {
    fs::remove_all(dir);
    fs::copy(saved_, dir, fs::copy_options::recursive);
    const fs::path victim = (it % 2 == 0) ? dir / "memory.yaml" : dir / "features" / "000004.bin";
    std::string s = readText(victim);
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[at] = static_cast<char>(rng()); break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        default: s.insert(at, 1, "{}[]:-,#\"'\n0"[rng() % 12]); break;
      }
      if (s.empty()) s = "x";
    }
    writeText(victim, s);
    try {
      const VisualMemory m = loadMemory(dir.string());
      EXPECT_EQ(m.size(), memory_.size());
    } catch (const InputError&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "iteration " << it << ": unexpected exception type: " << e.what();
    }
  }
  EXPECT_GT(errors, 100);
}

TEST_F(MemoryStorage, InterruptedSaveKeepsThePreviousMemory) {
  const VisualMemory other = test::texturedMemory(rig_, {2, 2}, 9);
  for (int stop_after : {1, 5, 8}) {
    SCOPED_TRACE("interrupted after file " + std::to_string(stop_after));
    SaveMemoryOptions o;
    int written = 0;
    o.after_file_written = [&](const std::string& rel) {
      EXPECT_FALSE(rel.empty());
      if (++written == stop_after) throw std::runtime_error("simulated crash after " + rel);
    };
    EXPECT_THROW(saveMemory(other, saved_.string(), o), std::runtime_error);
    EXPECT_EQ(written, stop_after);
    expectSameMemory(memory_, loadMemory(saved_.string()));
    // Nothing left beside it.
    for (const auto& e : fs::directory_iterator(root_)) EXPECT_EQ(e.path().filename(), "memory") << e.path();
  }
  // A stale temporary directory from a crash does not disturb anything.
  fs::create_directories(root_ / ".memory.tmp-1-1" / "keys");
  saveMemory(other, saved_.string());
  expectSameMemory(other, loadMemory(saved_.string()));
  // A save into a new directory with an interruption leaves nothing behind.
  SaveMemoryOptions fail_last;
  fail_last.after_file_written = [](const std::string& rel) {
    if (rel == "memory.yaml") throw std::runtime_error("crash before rename");
  };
  EXPECT_THROW(saveMemory(other, (root_ / "fresh").string(), fail_last), std::runtime_error);
  EXPECT_FALSE(fs::exists(root_ / "fresh"));
}

TEST_F(MemoryStorage, RefusesToReplaceSomethingElse) {
  const fs::path not_memory = root_ / "photos";
  fs::create_directories(not_memory);
  writeText(not_memory / "holiday.jpg", "precious");
  EXPECT_THROW(saveMemory(memory_, not_memory.string()), InputError);
  EXPECT_EQ(readText(not_memory / "holiday.jpg"), "precious");
  writeText(root_ / "file", "x");
  EXPECT_THROW(saveMemory(memory_, (root_ / "file").string()), InputError);
  SaveMemoryOptions no_overwrite;
  no_overwrite.overwrite = false;
  EXPECT_THROW(saveMemory(memory_, saved_.string(), no_overwrite), InputError);
  // An empty directory is fine, and a trailing slash too.
  fs::create_directories(root_ / "empty");
  saveMemory(memory_, (root_ / "empty").string() + "/");
  EXPECT_EQ(loadMemory((root_ / "empty").string()).size(), memory_.size());
  // A key image without image cannot be saved.
  VisualMemory graph_only(rig_);
  graph_only.addPath("x", std::vector<KeyImage>(2));
  EXPECT_THROW(saveMemory(graph_only, (root_ / "graph_only").string()), InputError);
}

}  // namespace
}  // namespace vmnav
