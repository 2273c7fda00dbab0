#pragma once
/// @file
/// The unified central camera model (Geyer–Daniilidis / Barreto / Mei), docs/design.md §2.2.

#include <Eigen/Core>
#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

namespace vmnav {

/// Radial-tangential distortion applied on the normalized plane, after the
/// projection on the unit sphere and before K (the convention of `cv::omnidir`):
/// `md = m (1 + k1 r^2 + k2 r^4) + [2 p1 x y + p2 (r^2 + 2 x^2), p1 (r^2 + 2 y^2) + 2 p2 x y]`.
/// All coefficients are dimensionless.
struct Distortion {
  double k1 = 0.0;  ///< radial, r^2 term
  double k2 = 0.0;  ///< radial, r^4 term
  double p1 = 0.0;  ///< tangential
  double p2 = 0.0;  ///< tangential
  /// True when all coefficients are zero (no distortion).
  bool isZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0; }
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const Distortion& a, const Distortion& b);
/// Negation of operator==.
inline bool operator!=(const Distortion& a, const Distortion& b) { return !(a == b); }

/// Parameters of a CentralCamera. Angles in radians, lengths in pixels.
struct CentralCameraParameters {
  int width = 0;       ///< image width (px)
  int height = 0;      ///< image height (px)
  double xi = 0.0;     ///< mirror parameter: 0 perspective, 1 parabolic (dimensionless, >= 0)
  double gx = 0.0;     ///< generalized focal along u (px), > 0
  double gy = 0.0;     ///< generalized focal along v (px), > 0
  double s = 0.0;      ///< skew (px), usually 0
  double u0 = 0.0;     ///< principal point u (px), inside the image
  double v0 = 0.0;     ///< principal point v (px), inside the image
  Distortion distortion;  ///< optional distortion on the normalized plane
  /// Field-of-view limits of a catadioptric sensor, as elevations of the ray
  /// above the plane orthogonal to the camera axis, counted positive *against* the
  /// axis: `elevation = atan2(-Z, sqrt(X^2 + Y^2))`. With the axis pointing down at
  /// the floor (the usual mounting of a mirror above the camera), this is the
  /// elevation above the horizon; the image centre (ray along +Z) is -pi/2.
  /// Rays below `min_elevation` (the robot and the camera itself: the dark centre)
  /// or above `max_elevation` (beyond the mirror's rim) are not seen.
  bool has_elevation_limits = false;
  double min_elevation = -1.5707963267948966;  ///< (rad)
  double max_elevation = 1.5707963267948966;   ///< (rad)

  /// Throws InputError naming every bad field and value (`source` names the file
  /// they came from, may be empty): non-positive or non-finite focal, `xi < 0` or
  /// NaN, principal point outside the image, missing size, bad elevation limits.
  void validate(const std::string& source = "") const;
};

/// True when every field of `a` and `b` is equal (exactly, for numbers).
bool operator==(const CentralCameraParameters& a, const CentralCameraParameters& b);
/// Negation of operator==.
inline bool operator!=(const CentralCameraParameters& a, const CentralCameraParameters& b) { return !(a == b); }

/// A central camera in the unified model: project a 3D point of the camera frame
/// onto the unit sphere, then perspectively from a centre at distance `xi` on the
/// axis, then apply distortion and the generalized intrinsics K.
/// `xi = 0` is the ordinary pinhole camera.
///
/// Pixel convention: pixel (u, v) = (0, 0) is the *centre* of the top-left pixel
/// (ViSP and OpenCV convention).
class CentralCamera {
 public:
  /// An invalid, empty camera (width = height = 0). Use the other constructor.
  CentralCamera() = default;
  /// Validates `p` (throws InputError on bad values).
  explicit CentralCamera(const CentralCameraParameters& p, const std::string& source = "");

  /// A distortion-free pinhole camera with focal `f` (px) and the principal point
  /// at the image centre ((w-1)/2, (h-1)/2).
  static CentralCamera pinhole(int width, int height, double f);

  /// The parameters.
  const CentralCameraParameters& parameters() const { return p_; }
  /// Image width (px).
  int width() const { return p_.width; }
  /// Image height (px).
  int height() const { return p_.height; }
  /// Mirror parameter xi.
  double xi() const { return p_.xi; }
  /// True for a pinhole camera (`xi == 0`).
  bool isPerspective() const { return p_.xi == 0.0; }
  /// Generalized intrinsic matrix K = [gx s u0; 0 gy v0; 0 0 1].
  Eigen::Matrix3d K() const;

  /// Projects a point of the camera frame (m) to a pixel. Returns nullopt when the
  /// point is at the centre, when the projection is not defined
  /// (`Xs_z + xi <= 0`), or when the pixel is outside the image or the
  /// field-of-view mask.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& cX) const;
  /// Projects without the image-bounds and mask checks (still nullopt when the
  /// projection is undefined). Useful for points near the border.
  std::optional<Eigen::Vector2d> projectUnbounded(const Eigen::Vector3d& cX) const;

  /// Lifts a pixel to the unit ray of the camera frame (the inverse of project).
  /// Returns nullopt when the pixel is not the image of any ray (outside the
  /// lifting domain for xi > 1, or distortion that cannot be inverted).
  /// Does not apply the mask; see isVisible().
  std::optional<Eigen::Vector3d> lift(const Eigen::Vector2d& px) const;

  /// Pixel to undistorted normalized coordinates m (K^-1 then undistortion).
  Eigen::Vector2d normalize(const Eigen::Vector2d& px) const;
  /// Undistorted normalized coordinates m to pixel (distortion then K).
  Eigen::Vector2d denormalize(const Eigen::Vector2d& m) const;

  /// Lifts normalized coordinates m (undistorted) to a unit ray.
  std::optional<Eigen::Vector3d> liftNormalized(const Eigen::Vector2d& m) const;
  /// Projects a unit ray to undistorted normalized coordinates, nullopt when undefined.
  std::optional<Eigen::Vector2d> projectToNormalized(const Eigen::Vector3d& cX) const;

  /// True when a ray (any norm) lies inside the sensor's elevation limits
  /// (always true without limits). Does not check image bounds.
  bool rayInFieldOfView(const Eigen::Vector3d& cX) const;
  /// True when the pixel is inside the image and its ray inside the elevation limits.
  bool isVisible(const Eigen::Vector2d& px) const;
  /// 8-bit mask of the image: 255 where pixels see the scene, 0 elsewhere.
  cv::Mat fieldOfViewMask() const;

  /// This camera with K scaled by `focal_scale`, principal point shifted by
  /// (du, dv) px and xi scaled by `xi_scale`: used to model calibration errors.
  CentralCamera perturbed(double focal_scale_x, double focal_scale_y, double du, double dv,
                          double xi_scale) const;

  /// Conversion to ViSP's camera (only for xi = 0). ViSP's single radial
  /// coefficient `kud` is our `k1`; `kdu` is set to the best first-order inverse.
  vpCameraParameters toVisp() const;
  /// Builds a pinhole camera from ViSP's parameters and an image size. With a
  /// distortion model, `kud` becomes `k1`.
  static CentralCamera fromVisp(const vpCameraParameters& cam, int width, int height,
                                const std::string& source = "");

 private:
  Eigen::Vector2d distort(const Eigen::Vector2d& m) const;
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& md) const;

  CentralCameraParameters p_;
};

/// True when the two cameras have equal parameters (every field, exactly). The
/// render cache keys on it (docs/design.md §7).
bool operator==(const CentralCamera& a, const CentralCamera& b);
/// Negation of operator==.
inline bool operator!=(const CentralCamera& a, const CentralCamera& b) { return !(a == b); }

}  // namespace vmnav
