#include "vmnav/memory/localizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/option_errors_internal.h"
#include "verification_internal.h"
#include "vmnav/core/parallel_for.h"
#include "vmnav/core/error.h"

namespace vmnav {

namespace {

using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Radius (in undirected graph edges) of the neighbourhood that does not count as a rival.
constexpr int kNeighbourhood = 2;

// Azimuthal harmonics kept in the fast stage for panoramas (DC included): the low
// frequencies carry the place, the high ones mostly aliasing and noise.
constexpr int kPanoramaBins = 17;

int panoramaBins(cv::Size grid) { return std::min(grid.width / 2 + 1, kPanoramaBins); }
cv::Size coarseGrid(cv::Size grid) { return cv::Size(std::max(2, grid.width / 2), std::max(2, grid.height / 2)); }

// The fast-stage descriptor of a full descriptor (unit norm row):
// panoramas: per-row azimuthal DFT magnitudes (invariant to circular shift);
// perspective: the grid blurred along x (tolerant to small horizontal shifts) at half resolution.
void coarseDescriptor(const cv::Mat& full, cv::Size grid, bool panoramic, double x_sigma, float* out) {
  const int H = grid.height;
  const cv::Mat g = full.reshape(1, H);
  if (panoramic) {
    cv::Mat spec;
    cv::dft(g, spec, cv::DFT_ROWS | cv::DFT_COMPLEX_OUTPUT);
    const int bins = panoramaBins(grid);
    double n2 = 0.0;
    for (int r = 0; r < H; ++r) {
      const cv::Vec2f* s = spec.ptr<cv::Vec2f>(r);
      for (int b = 0; b < bins; ++b) {
        const float m = std::hypot(s[b][0], s[b][1]);
        out[r * bins + b] = m;
        n2 += static_cast<double>(m) * m;
      }
    }
    const float inv = n2 > 1e-18 ? static_cast<float>(1.0 / std::sqrt(n2)) : 0.0f;
    for (int i = 0; i < H * bins; ++i) out[i] *= inv;
    return;
  }
  cv::Mat b;
  if (x_sigma > 0.3) {
    cv::GaussianBlur(g, b, cv::Size(0, 0), x_sigma, 1e-3, cv::BORDER_REFLECT);
  } else {
    b = g.clone();
  }
  cv::Mat small;
  cv::resize(b, small, coarseGrid(grid), 0, 0, cv::INTER_AREA);
  small -= cv::mean(small)[0];
  const double n = cv::norm(small);
  if (n > 1e-9) small /= n;
  std::copy(small.ptr<float>(), small.ptr<float>() + small.total(), out);
}

int coarseLength(cv::Size grid, bool panoramic) {
  return panoramic ? grid.height * panoramaBins(grid) : coarseGrid(grid).area();
}

}  // namespace

void LocalizerOptions::validate() const {
  internal::OptionErrors e("LocalizerOptions");
  e.require(shortlist >= 1, "shortlist", shortlist, ">= 1");
  e.require(rerank >= 1 && rerank <= std::max(1, shortlist), "rerank", rerank, "in [1, shortlist]");
  e.require(max_shift_fraction >= 0.0 && max_shift_fraction <= 0.5, "max_shift_fraction", max_shift_fraction,
            "in [0, 0.5]");
  e.require(min_inliers >= 4, "min_inliers", min_inliers, ">= 4");
  e.require(threads >= 1, "threads", threads, ">= 1");
  e.require(confident_inliers >= min_inliers, "confident_inliers", confident_inliers, ">= min_inliers");
  e.require(eligible_inlier_fraction >= 0.0 && eligible_inlier_fraction <= 1.0, "eligible_inlier_fraction",
            eligible_inlier_fraction, "in [0, 1]");
  e.require(ambiguity_score_margin >= 0.0 && ambiguity_score_margin <= 2.0, "ambiguity_score_margin",
            ambiguity_score_margin, "in [0, 2]");
  e.require(ambiguity_ratio > 0.0 && ambiguity_ratio <= 1.0, "ambiguity_ratio", ambiguity_ratio, "in (0, 1]");
  // The nested options are checked too, so that every bad field is named at once.
  e.nested("orb", orb);
  e.nested("matching", matching);
  e.nested("homography", homography);
  e.throwIfAny();
}

struct Localizer::Index {
  cv::Size grid;
  bool panoramic = false;
  int full_len = 0;
  int coarse_len = 0;
  int max_shift_cells = 0;
  double x_sigma = 0.0;
  double heading_sign = 0.0;  // robot yaw per unit of panorama shift
  std::vector<int> slots;     // index row -> position in memory.keyImages()
  cv::Mat full;               // N x full_len CV_32F, one descriptor per row
  RowMatrixXf coarse;         // N x coarse_len
  cv::Mat fov_mask;           // ORB detection mask: the field of view, eroded
};

Localizer::Localizer(const VisualMemory& memory, LocalizerOptions options)
    : memory_(memory), options_(std::move(options)), index_(std::make_unique<Index>()) {
  options_.validate();
  memory_.descriptor_options.validate();
  const CentralCamera& cam = memory_.rig.camera;
  if (cam.width() <= 0 || cam.height() <= 0)
    throw InputError("", "camera", "the memory has no valid camera: cannot localize");
  Index& ix = *index_;
  ix.grid = globalDescriptorGrid(cam, memory_.descriptor_options);
  ix.panoramic = globalDescriptorIsPanoramic(cam);
  ix.full_len = ix.grid.area();
  ix.coarse_len = coarseLength(ix.grid, ix.panoramic);
  ix.max_shift_cells = static_cast<int>(std::round(options_.max_shift_fraction * ix.grid.width));
  ix.x_sigma = 0.5 * ix.max_shift_cells;
  {
    // Robot z axis in the camera frame: yaw about z_r vs rotation about z_c.
    const vpHomogeneousMatrix& rMc = memory_.rig.rMc;
    const double zc_in_r_z = rMc[2][2];  // z component of the camera axis in the robot frame
    ix.heading_sign = std::abs(zc_in_r_z) > 0.5 ? (zc_in_r_z > 0 ? 1.0 : -1.0) : 0.0;
  }
  const auto& keys = memory_.keyImages();
  ix.slots.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) ix.slots.push_back(static_cast<int>(i));
  ix.full = cv::Mat(static_cast<int>(keys.size()), ix.full_len, CV_32F);
  ix.coarse.resize(static_cast<Eigen::Index>(keys.size()), ix.coarse_len);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const KeyImage& k = keys[i];
    cv::Mat d = k.global_descriptor;
    if (d.empty() || static_cast<int>(d.total()) != ix.full_len || d.type() != CV_32FC1) {
      if (k.image.empty())
        throw InputError("", "key_images[id=" + std::to_string(k.id) + "].global_descriptor",
                         "has " + std::to_string(d.total()) + " values, expected " + std::to_string(ix.full_len) +
                             ", and there is no image to recompute it from");
      d = computeGlobalDescriptor(k.image, cam, memory_.descriptor_options);
    }
    d.reshape(1, 1).copyTo(ix.full.row(static_cast<int>(i)));
    coarseDescriptor(ix.full.row(static_cast<int>(i)), ix.grid, ix.panoramic, ix.x_sigma,
                     ix.coarse.row(static_cast<Eigen::Index>(i)).data());
  }
  ix.fov_mask = featureDetectionMask(cam.fieldOfViewMask(), options_.orb);
}

Localizer::~Localizer() = default;

std::vector<LocalizationCandidate> Localizer::rank(const cv::Mat& qd) const {
  const Index& ix = *index_;
  const auto& keys = memory_.keyImages();
  const Eigen::Index n = ix.coarse.rows();
  std::vector<LocalizationCandidate> out;
  if (n == 0) return out;
  std::vector<float> qc(ix.coarse_len);
  coarseDescriptor(qd, ix.grid, ix.panoramic, ix.x_sigma, qc.data());
  const Eigen::Map<const Eigen::VectorXf> q(qc.data(), ix.coarse_len);
  const Eigen::VectorXf scores = ix.coarse * q;
  const int m = static_cast<int>(std::min<Eigen::Index>(options_.shortlist, n));
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + m, order.end(),
                    [&](int a, int b) { return scores[a] > scores[b] || (scores[a] == scores[b] && a < b); });
  out.reserve(m);
  for (int i = 0; i < m; ++i) {
    const int row = order[i];
    const DescriptorSimilarity sim =
        compareGlobalDescriptors(qd, ix.full.row(row), ix.grid, ix.panoramic, ix.max_shift_cells);
    LocalizationCandidate c;
    c.key_id = keys[ix.slots[row]].id;
    c.global_score = sim.score;
    c.heading = ix.panoramic ? ix.heading_sign * sim.shift : 0.0;
    c.heading_measured = ix.panoramic && ix.heading_sign != 0.0;
    if (c.heading > M_PI) c.heading -= 2 * M_PI;
    if (c.heading <= -M_PI) c.heading += 2 * M_PI;
    out.push_back(c);
  }
  std::stable_sort(out.begin(), out.end(), [](const LocalizationCandidate& a, const LocalizationCandidate& b) {
    return a.global_score > b.global_score;
  });
  return out;
}

std::vector<LocalizationCandidate> Localizer::rankByDescriptor(const cv::Mat& image) const {
  return rank(computeGlobalDescriptor(image, memory_.rig.camera, memory_.descriptor_options));
}

LocalizationResult Localizer::localize(const cv::Mat& image) const {
  const CentralCamera& cam = memory_.rig.camera;
  const cv::Mat qd = computeGlobalDescriptor(image, cam, memory_.descriptor_options);  // validates the image
  LocalizationResult res;
  // The ranking by the global descriptor and the query's features are
  // independent: computed side by side.
  std::vector<LocalizationCandidate> cands;
  KeyFeatures qf;
  FeatureDetectorOptions detection = options_.orb;
  detection.erode_mask = false;  // index_->fov_mask is eroded already
  const unsigned threads = static_cast<unsigned>(options_.threads);
  parallelFor(2, threads, [&](std::size_t task) {
    if (task == 0)
      cands = rank(qd);
    else
      qf = detectFeatures(image, index_->fov_mask, detection);
  });
  if (cands.empty()) {
    res.reason = "the memory has no key image";
    return res;
  }
  res.query_features = static_cast<int>(qf.keypoints.size());
  const internal::LiftedFeatures ql = internal::liftFeatures(qf, cam);
  const int k = std::min<int>(options_.rerank, static_cast<int>(cands.size()));
  parallelFor(static_cast<std::size_t>(k), threads, [&](std::size_t i) {
    LocalizationCandidate& c = cands[i];
    const KeyImage& key = memory_.keyImage(c.key_id);
    c.verified = true;
    if (key.features.keypoints.empty() || qf.keypoints.empty()) return;
    const internal::LiftedFeatures kl = internal::liftFeatures(key.features, cam);
    const internal::PairEvidence ev =
        internal::verifyPair(ql, kl, options_.matching, options_.homography, options_.min_inliers);
    c.matches = ev.matches;
    c.inliers = ev.inliers;
  });
  // Geometry gates, appearance ranks: among the candidates with enough inliers
  // (at least min_inliers and eligible_inlier_fraction of the most), the best
  // global score wins. A homography alone can be fooled by a repeated texture
  // (floor tiles a period away give many inliers); the whole image much less so.
  int most = 0;
  for (int i = 0; i < k; ++i) most = std::max(most, cands[i].inliers);
  const double gate = std::max<double>(options_.min_inliers, options_.eligible_inlier_fraction * most);
  auto eligible = [&](const LocalizationCandidate& c) { return c.verified && c.inliers >= gate; };
  std::stable_sort(cands.begin(), cands.begin() + k, [&](const LocalizationCandidate& a, const LocalizationCandidate& b) {
    const bool ea = eligible(a), eb = eligible(b);
    if (ea != eb) return ea;
    if (ea) return a.global_score > b.global_score;
    return a.inliers > b.inliers;
  });
  res.candidates = cands;
  const LocalizationCandidate& best = cands.front();
  if (most < options_.min_inliers) {
    res.score = cands.front().global_score;
    std::ostringstream os;
    os << "no key image verified: best candidate " << best.key_id << " has " << best.inliers
       << " homography inliers (" << best.matches << " matches, " << res.query_features
       << " query features), need " << options_.min_inliers;
    res.reason = os.str();
    return res;
  }
  res.found = true;
  res.key_id = best.key_id;
  res.score = best.inliers;
  // Rivals: verified candidates outside the best's graph neighbourhood.
  std::set<int> near{best.key_id};
  std::vector<int> frontier{best.key_id};
  for (int r = 0; r < kNeighbourhood; ++r) {
    std::vector<int> next;
    for (int id : frontier) {
      for (int s : memory_.successors(id))
        if (near.insert(s).second) next.push_back(s);
      for (int p : memory_.predecessors(id))
        if (near.insert(p).second) next.push_back(p);
    }
    frontier.swap(next);
  }
  // A rival explains the query about as well: eligible, nearly the same global
  // score and a comparable number of inliers.
  int rival = -1, rival_inliers = 0;
  for (int i = 1; i < k; ++i) {
    const LocalizationCandidate& c = cands[i];
    if (near.count(c.key_id) || !eligible(c)) continue;
    if (c.global_score >= best.global_score - options_.ambiguity_score_margin &&
        c.inliers >= options_.ambiguity_ratio * best.inliers && c.inliers > rival_inliers) {
      rival = c.key_id;
      rival_inliers = c.inliers;
    }
  }
  const bool enough = best.inliers >= options_.confident_inliers;
  const bool unrivalled = rival < 0;
  res.confident = enough && unrivalled;
  if (!enough) {
    res.reason = "only " + std::to_string(best.inliers) + " inliers (confident needs " +
                 std::to_string(options_.confident_inliers) + ")";
  } else if (!unrivalled) {
    res.reason = "ambiguous: key image " + std::to_string(rival) + " elsewhere in the memory looks as close (" +
                 std::to_string(rival_inliers) + " inliers against " + std::to_string(best.inliers) + ")";
  }
  return res;
}

}  // namespace vmnav
