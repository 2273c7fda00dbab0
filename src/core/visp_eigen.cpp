#include "vmnav/core/visp_eigen.h"

#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <visp3/core/vpEigenConversion.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/vision/vpHomography.h>

namespace vmnav {

Eigen::Matrix4d toEigen(const vpHomogeneousMatrix& aMb) {
  Eigen::Matrix4d m;
  vp::visp2eigen(aMb, m);
  return m;
}

Eigen::Matrix3d rotationOf(const vpHomogeneousMatrix& aMb) { return toEigen(aMb).topLeftCorner<3, 3>(); }

Eigen::Vector3d translationOf(const vpHomogeneousMatrix& aMb) { return toEigen(aMb).topRightCorner<3, 1>(); }

Eigen::Matrix3d toEigen(const vpRotationMatrix& aRb) {
  Eigen::Matrix3d m;
  vp::visp2eigen(vpMatrix(aRb), m);
  return m;
}

Eigen::Vector3d toEigen(const vpTranslationVector& atb) { return toEigen3(vpColVector(atb)); }

Eigen::Vector3d toEigen3(const vpColVector& v) {
  if (v.size() != 3) throw std::invalid_argument("toEigen3: a vector of size " + std::to_string(v.size()) + ", not 3");
  Eigen::VectorXd x;
  vp::visp2eigen(v, x);
  return x;
}

Eigen::Matrix3d toEigen(const vpHomography& aHb) {
  Eigen::Matrix3d m;
  vp::visp2eigen(aHb.convert(), m);
  return m;
}

vpHomogeneousMatrix toVisp(const Eigen::Matrix3d& aRb, const Eigen::Vector3d& atb) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = aRb;
  m.topRightCorner<3, 1>() = atb;
  vpHomogeneousMatrix aMb;
  vp::eigen2visp(m, aMb);
  return aMb;
}

vpHomography toVispHomography(const Eigen::Matrix3d& aHb) {
  vpMatrix m;
  vp::eigen2visp(aHb, m);
  vpHomography h;
  h = m;
  return h;
}

}  // namespace vmnav
