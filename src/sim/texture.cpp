#include "vmnav/sim/texture.h"

#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vmnav/core/error.h"

namespace vmnav {
namespace {

/// A tileable value-noise octave in [0, 1] with cells of about `cell` px.
cv::Mat noiseOctave(cv::RNG& rng, int w, int h, double cell) {
  const int cw = std::max(1, static_cast<int>(std::lround(w / cell)));
  const int ch = std::max(1, static_cast<int>(std::lround(h / cell)));
  cv::Mat small(ch, cw, CV_32F);
  rng.fill(small, cv::RNG::UNIFORM, 0.0f, 1.0f);
  const int pad = 2;
  cv::Mat padded;
  cv::copyMakeBorder(small, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  const double sx = static_cast<double>(w) / cw, sy = static_cast<double>(h) / ch;
  cv::Mat big;
  cv::resize(padded, big, cv::Size(static_cast<int>(std::lround((cw + 2 * pad) * sx)),
                                   static_cast<int>(std::lround((ch + 2 * pad) * sy))),
             0, 0, cv::INTER_CUBIC);
  const int ox = static_cast<int>(std::lround(pad * sx)), oy = static_cast<int>(std::lround(pad * sy));
  return big(cv::Rect(ox, oy, w, h)).clone();
}

/// Fractal noise in [0, 1]: octaves from `coarse` px cells down to `fine` px cells.
cv::Mat fractalNoise(cv::RNG& rng, int w, int h, double coarse, double fine, double persistence = 0.55) {
  cv::Mat acc = cv::Mat::zeros(h, w, CV_32F);
  double amp = 1.0, total = 0.0;
  for (double cell = coarse; cell >= fine; cell /= 2.0) {
    acc += amp * noiseOctave(rng, w, h, cell);
    total += amp;
    amp *= persistence;
  }
  acc /= total;
  // Stretch to use the full range.
  double mn, mx;
  cv::minMaxLoc(acc, &mn, &mx);
  if (mx > mn) acc = (acc - mn) / (mx - mn);
  return acc;
}

/// Blends two RGB colours with weight t in [0, 1] (t = 1: colour a). Returns BGR.
cv::Mat blend(const cv::Mat& t, const std::array<double, 3>& a, const std::array<double, 3>& b) {
  std::vector<cv::Mat> ch(3);
  for (int c = 0; c < 3; ++c) {
    const double ca = a[2 - c], cb = b[2 - c];  // RGB -> BGR
    cv::Mat v = t * (ca - cb) + cb;
    v.convertTo(ch[c], CV_8U);
  }
  cv::Mat out;
  cv::merge(ch, out);
  return out;
}

/// Multiplies an 8-bit BGR image by a per-pixel factor.
void modulate(cv::Mat& bgr, const cv::Mat& factor) {
  cv::Mat f3;
  cv::Mat fs[] = {factor, factor, factor};
  cv::merge(fs, 3, f3);
  cv::Mat tmp;
  bgr.convertTo(tmp, CV_32FC3);
  tmp = tmp.mul(f3);
  tmp.convertTo(bgr, CV_8UC3);
}

cv::Scalar toBgr(const std::array<double, 3>& rgb, double k = 1.0) {
  return cv::Scalar(std::min(255.0, rgb[2] * k), std::min(255.0, rgb[1] * k), std::min(255.0, rgb[0] * k));
}

/// Draws a shape at the 9 wrapped positions so that the texture tiles seamlessly.
template <class F>
void drawWrapped(int w, int h, F draw) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) draw(cv::Point(dx * w, dy * h));
}

cv::Mat genNoise(const TextureSpec& s, cv::RNG& rng) {
  const double k = s.feature_scale;
  cv::Mat n = fractalNoise(rng, s.width, s.height, 128 * k, 2);
  // Sharpen the contrast a little (blobs with edges are better features).
  cv::Mat t;
  cv::pow(n, 1.3, t);
  return blend(t, s.color_a, s.color_b);
}

cv::Mat genBrick(const TextureSpec& s, cv::RNG& rng) {
  const int w = s.width, h = s.height;
  // Bricks of about 256 x 85 px at scale 1, a whole number per row (tileable).
  const int cols = std::max(1, static_cast<int>(std::lround(w / (256.0 * s.feature_scale))));
  const int rows = std::max(2, static_cast<int>(std::lround(h / (85.0 * s.feature_scale))) / 2 * 2);
  const double bw = static_cast<double>(w) / cols, bh = static_cast<double>(h) / rows;
  const double mortar = std::max(2.0, bh * 0.12);
  cv::Mat out(h, w, CV_8UC3, toBgr(s.color_b));
  cv::Mat grain = fractalNoise(rng, w, h, 32, 2);
  for (int r = 0; r < rows; ++r) {
    const double off = (r % 2) * bw / 2;
    for (int c = -1; c <= cols; ++c) {
      const double shade = rng.uniform(0.65, 1.25);
      const cv::Scalar col = toBgr(s.color_a, shade);
      const int x0 = static_cast<int>(std::lround(c * bw + off + mortar / 2));
      const int x1 = static_cast<int>(std::lround((c + 1) * bw + off - mortar / 2));
      const int y0 = static_cast<int>(std::lround(r * bh + mortar / 2));
      const int y1 = static_cast<int>(std::lround((r + 1) * bh - mortar / 2));
      drawWrapped(w, h, [&](cv::Point o) {
        cv::rectangle(out, cv::Point(x0, y0) + o, cv::Point(x1 - 1, y1 - 1) + o, col, cv::FILLED);
      });
      // Chips and stains make each brick distinct.
      const int marks = rng.uniform(0, 4);
      for (int m = 0; m < marks; ++m) {
        const cv::Point p(rng.uniform(x0, std::max(x0 + 1, x1)), rng.uniform(y0, std::max(y0 + 1, y1)));
        const int rad = rng.uniform(2, std::max(3, static_cast<int>(bh / 4)));
        const cv::Scalar mc = toBgr(s.color_a, rng.uniform(0.4, 1.4));
        drawWrapped(w, h, [&](cv::Point o) { cv::circle(out, p + o, rad, mc, cv::FILLED, cv::LINE_AA); });
      }
    }
  }
  cv::Mat f = 0.75 + 0.5 * grain;
  modulate(out, f);
  return out;
}

cv::Mat genWood(const TextureSpec& s, cv::RNG& rng) {
  const int w = s.width, h = s.height;
  const int planks = std::max(1, static_cast<int>(std::lround(w / (170.0 * s.feature_scale))));
  cv::Mat warp = fractalNoise(rng, w, h, 64, 4);
  cv::Mat t(h, w, CV_32F);
  std::vector<double> shade(planks), freq(planks), phase(planks);
  for (int p = 0; p < planks; ++p) {
    shade[p] = rng.uniform(0.7, 1.15);
    freq[p] = rng.uniform(0.15, 0.35);
    phase[p] = rng.uniform(0.0, 6.28);
  }
  const double pw = static_cast<double>(w) / planks;
  for (int y = 0; y < h; ++y) {
    const float* wp = warp.ptr<float>(y);
    float* tp = t.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const int p = std::min(planks - 1, static_cast<int>(x / pw));
      const double xl = x - p * pw;
      const double g = 0.5 + 0.5 * std::sin(xl * freq[p] + 9.0 * wp[x] + phase[p]);
      double v = shade[p] * (0.55 + 0.45 * g);
      if (xl < 2.0 || xl > pw - 2.0) v *= 0.35;  // gaps between planks
      tp[x] = static_cast<float>(std::min(1.0, v));
    }
  }
  // Plank ends at random heights.
  for (int p = 0; p < planks; ++p) {
    const int y = rng.uniform(0, h);
    const int x0 = static_cast<int>(p * pw), x1 = static_cast<int>((p + 1) * pw);
    cv::line(t, cv::Point(x0, y), cv::Point(x1, y), cv::Scalar(0.3), 2);
  }
  return blend(t, s.color_a, s.color_b);
}

cv::Mat genShapes(const TextureSpec& s, cv::RNG& rng) {
  const int w = s.width, h = s.height;
  cv::Mat base = fractalNoise(rng, w, h, 96 * s.feature_scale, 4);
  cv::Mat out = blend(base * 0.5 + 0.25, s.color_a, s.color_b);
  const double area = static_cast<double>(w) * h;
  const double size0 = 61.0 * s.feature_scale;  // typical shape size (px)
  const int count = static_cast<int>(area / (size0 * size0) * 1.2);
  for (int i = 0; i < count; ++i) {
    const cv::Point c(rng.uniform(0, w), rng.uniform(0, h));
    const double sz = size0 * std::exp(rng.uniform(-1.2, 0.6));
    const double t = rng.uniform(0.0, 1.0);
    // Mostly shades between the two colours, sometimes a saturated accent.
    cv::Scalar col;
    if (rng.uniform(0.0, 1.0) < 0.2) {
      col = cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
    } else {
      std::array<double, 3> mix;
      for (int k = 0; k < 3; ++k) mix[k] = s.color_a[k] * t + s.color_b[k] * (1 - t);
      col = toBgr(mix, rng.uniform(0.6, 1.3));
    }
    const int kind = rng.uniform(0, 5);
    const double ang = rng.uniform(0.0, 180.0);
    drawWrapped(w, h, [&](cv::Point o) {
      const cv::Point p = c + o;
      switch (kind) {
        case 0: {
          cv::RotatedRect rr(p, cv::Size2f(static_cast<float>(sz), static_cast<float>(sz * 0.6)),
                             static_cast<float>(ang));
          cv::Point2f v[4];
          rr.points(v);
          std::vector<cv::Point> poly(v, v + 4);
          cv::fillConvexPoly(out, poly, col, cv::LINE_AA);
          break;
        }
        case 1:
          cv::circle(out, p, std::max(2, static_cast<int>(sz / 2)), col, cv::FILLED, cv::LINE_AA);
          break;
        case 2: {
          std::vector<cv::Point> tri;
          for (int k = 0; k < 3; ++k) {
            const double a = (ang + 120.0 * k + 20.0 * k * k) * M_PI / 180.0;
            tri.emplace_back(p + cv::Point(static_cast<int>(sz * 0.6 * std::cos(a)),
                                           static_cast<int>(sz * 0.6 * std::sin(a))));
          }
          cv::fillConvexPoly(out, tri, col, cv::LINE_AA);
          break;
        }
        case 3:
          cv::rectangle(out, p, p + cv::Point(static_cast<int>(sz), static_cast<int>(sz * 0.4)), col,
                        cv::FILLED, cv::LINE_AA);
          break;
        default: {
          const cv::Point d(static_cast<int>(sz * std::cos(ang)), static_cast<int>(sz * std::sin(ang)));
          cv::line(out, p - d, p + d, col, std::max(1, static_cast<int>(sz / 10)), cv::LINE_AA);
          break;
        }
      }
    });
  }
  return out;
}

cv::Mat genTiles(const TextureSpec& s, cv::RNG& rng) {
  // Terrazzo-like tiles: each tile has its own shade and cloudiness, sprinkled
  // with stone chips of many sizes and shades, between dark grout lines.
  const int w = s.width, h = s.height;
  const int n = std::max(1, static_cast<int>(std::lround(w / (256.0 * s.feature_scale))));
  const int m_rows = std::max(1, static_cast<int>(std::lround(h / (256.0 * s.feature_scale))));
  const double tw = static_cast<double>(w) / n, th = static_cast<double>(h) / m_rows;
  const double grout = std::max(2.0, tw * 0.03);
  cv::Mat cloud = fractalNoise(rng, w, h, 64, 4);
  cv::Mat t(h, w, CV_32F);
  std::vector<double> shade(n * m_rows);
  for (auto& v : shade) v = rng.uniform(0.5, 0.95);
  for (int y = 0; y < h; ++y) {
    float* tp = t.ptr<float>(y);
    const float* cp = cloud.ptr<float>(y);
    const int ty = std::min(m_rows - 1, static_cast<int>(y / th));
    for (int x = 0; x < w; ++x) {
      const int tx = std::min(n - 1, static_cast<int>(x / tw));
      tp[x] = static_cast<float>(shade[ty * n + tx] * (0.65 + 0.35 * cp[x]));
    }
  }
  cv::Mat out = blend(t, s.color_a, s.color_b);
  const int chips = static_cast<int>(static_cast<double>(w) * h / 90.0);
  for (int i = 0; i < chips; ++i) {
    const cv::Point c(rng.uniform(0, w), rng.uniform(0, h));
    const int r = std::max(1, static_cast<int>(std::exp(rng.uniform(0.0, 1.0) * rng.uniform(0.0, 2.2))));
    const double k = rng.uniform(0.0, 1.0) < 0.5 ? rng.uniform(0.1, 0.45) : rng.uniform(1.15, 1.6);
    std::array<double, 3> mix;
    const double m = rng.uniform(0.0, 1.0);
    for (int q = 0; q < 3; ++q) mix[q] = s.color_a[q] * m + s.color_b[q] * (1 - m);
    const cv::Scalar col = toBgr(mix, k);
    drawWrapped(w, h, [&](cv::Point o) { cv::circle(out, c + o, r, col, cv::FILLED, cv::LINE_AA); });
  }
  // Grout lines on top.
  const cv::Scalar g = toBgr(s.color_b, 0.8);
  const int half = static_cast<int>(grout / 2);
  for (int k = 0; k <= n; ++k) {
    const int x = static_cast<int>(std::lround(k * tw));
    cv::rectangle(out, cv::Point(x - half, 0), cv::Point(x + half, h - 1), g, cv::FILLED);
  }
  for (int k = 0; k <= m_rows; ++k) {
    const int y = static_cast<int>(std::lround(k * th));
    cv::rectangle(out, cv::Point(0, y - half), cv::Point(w - 1, y + half), g, cv::FILLED);
  }
  return out;
}

cv::Mat genChecker(const TextureSpec& s, cv::RNG&) {
  cv::Mat out(s.height, s.width, CV_8UC3);
  const int n = s.cells;
  for (int y = 0; y < s.height; ++y) {
    const int cy = y * n / s.height;
    for (int x = 0; x < s.width; ++x) {
      const int cx = x * n / s.width;
      const auto& c = ((cx + cy) % 2 == 0) ? s.color_a : s.color_b;
      out.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(c[2]), static_cast<uchar>(c[1]),
                                          static_cast<uchar>(c[0]));
    }
  }
  return out;
}

cv::Mat genSolid(const TextureSpec& s, cv::RNG&) {
  return cv::Mat(s.height, s.width, CV_8UC3, toBgr(s.color_a));
}

std::string key(const TextureSpec& s) {
  std::ostringstream os;
  os.precision(17);
  os << s.file << '|' << s.generator << '|' << s.width << 'x' << s.height << '|' << s.seed << '|'
     << s.color_a[0] << ',' << s.color_a[1] << ',' << s.color_a[2] << '|' << s.color_b[0] << ','
     << s.color_b[1] << ',' << s.color_b[2] << '|' << s.feature_scale << '|' << s.cells;
  return os.str();
}

cv::Mat generate(const TextureSpec& s) {
  if (!s.file.empty()) {
    cv::Mat img = cv::imread(s.file, cv::IMREAD_COLOR);
    if (img.empty()) throw InputError(s.file, "textures." + s.name, "cannot read image file");
    return img;
  }
  if (s.width < 8 || s.height < 8 || s.width > 4096 || s.height > 4096)
    throw InputError("", "textures." + s.name + ".size", "must be in [8, 4096] px");
  cv::RNG rng(s.seed * 0x9E3779B97F4A7C15ULL + 12345);
  if (s.generator == "noise") return genNoise(s, rng);
  if (s.generator == "brick") return genBrick(s, rng);
  if (s.generator == "wood") return genWood(s, rng);
  if (s.generator == "shapes") return genShapes(s, rng);
  if (s.generator == "tiles") return genTiles(s, rng);
  if (s.generator == "checker") return genChecker(s, rng);
  if (s.generator == "solid") return genSolid(s, rng);
  throw InputError("", "textures." + s.name + ".generator", "unknown generator '" + s.generator + "'");
}

}  // namespace

const std::vector<std::string>& textureGenerators() {
  static const std::vector<std::string> names = {"noise", "brick", "wood", "shapes",
                                                 "tiles", "checker", "solid"};
  return names;
}

cv::Mat textureImage(const TextureSpec& spec) {
  static std::mutex mutex;
  static std::map<std::string, cv::Mat> cache;
  const std::string k = key(spec);
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(k);
    if (it != cache.end()) return it->second;
  }
  cv::Mat img = generate(spec);
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace(k, img);
  return img;
}

}  // namespace vmnav
