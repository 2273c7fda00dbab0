#pragma once
/// @file
/// Conversions between ViSP's matrix types and Eigen (docs/design.md §4: ViSP
/// types at the API boundary, Eigen in the numerics). Every conversion copies the
/// coefficients exactly; none re-orthonormalizes a rotation. Where ViSP has the
/// conversion (`vp::visp2eigen`, `vp::eigen2visp` of `visp3/core/vpEigenConversion.h`)
/// it is the one used.

#include <Eigen/Core>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

class vpHomography;

namespace vmnav {

/// The 4x4 matrix of the pose `aMb`.
Eigen::Matrix4d toEigen(const vpHomogeneousMatrix& aMb);

/// The rotation `aRb` of the pose `aMb`.
Eigen::Matrix3d rotationOf(const vpHomogeneousMatrix& aMb);

/// The translation `atb` of the pose `aMb` (the unit of the pose, m in vmnav).
Eigen::Vector3d translationOf(const vpHomogeneousMatrix& aMb);

/// The 3x3 matrix of the rotation `aRb`.
Eigen::Matrix3d toEigen(const vpRotationMatrix& aRb);

/// The 3-vector of the translation `atb`.
Eigen::Vector3d toEigen(const vpTranslationVector& atb);

/// The 3-vector held by a ViSP column vector of size 3 (throws std::invalid_argument
/// on another size).
Eigen::Vector3d toEigen3(const vpColVector& v);

/// The 3x3 matrix of the homography `aHb`.
Eigen::Matrix3d toEigen(const vpHomography& aHb);

/// The pose `aMb` with rotation `aRb` and translation `atb`, copied as they are.
vpHomogeneousMatrix toVisp(const Eigen::Matrix3d& aRb, const Eigen::Vector3d& atb);

/// The homography `aHb` of a 3x3 matrix, copied as it is.
vpHomography toVispHomography(const Eigen::Matrix3d& aHb);

}  // namespace vmnav
