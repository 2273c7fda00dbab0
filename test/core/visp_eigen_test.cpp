// ViSP <-> Eigen conversions: seeded random matrices go through and back, and
// every coefficient comes out bit for bit (signed zeros, NaN, huge and tiny
// values included); nothing is re-orthonormalized.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

#include <visp3/vision/vpHomography.h>

#include "vmnav/core/visp_eigen.h"

using namespace vmnav;

namespace {

/// Random coefficients, with now and then a value that a careless copy (through
/// float, an orthonormalization, a sum) would change.
class Coefficients {
 public:
  explicit Coefficients(unsigned seed) : rng_(seed) {}
  double next() {
    static const double special[] = {-0.0, 0.0, 1e300, -1e-300, std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::quiet_NaN(), 1.0 + 1e-16, M_PI};
    std::uniform_int_distribution<int> pick(0, 9);
    const int k = pick(rng_);
    if (k < 8 && pick(rng_) == 0) return special[k];
    return std::uniform_real_distribution<double>(-10.0, 10.0)(rng_);
  }

 private:
  std::mt19937_64 rng_;
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(VispEigen, HomogeneousMatrixRoundTripsBitForBit) {
  Coefficients c(1);
  for (int trial = 0; trial < 500; ++trial) {
    vpHomogeneousMatrix aMb;  // a 3x4 top of random numbers: not a rotation
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 4; ++j) aMb[i][j] = c.next();
    const Eigen::Matrix4d m = toEigen(aMb);
    const Eigen::Matrix3d aRb = rotationOf(aMb);
    const Eigen::Vector3d atb = translationOf(aMb);
    const vpHomogeneousMatrix back = toVisp(aRb, atb);
    for (unsigned i = 0; i < 4; ++i) {
      for (unsigned j = 0; j < 4; ++j) {
        ASSERT_TRUE(sameBits(m(i, j), aMb[i][j])) << i << "," << j;
        ASSERT_TRUE(sameBits(back[i][j], aMb[i][j])) << i << "," << j;
        if (i < 3 && j < 3) {
          ASSERT_TRUE(sameBits(aRb(i, j), aMb[i][j]));
        }
      }
      if (i < 3) {
        ASSERT_TRUE(sameBits(atb(i), aMb[i][3]));
      }
    }
  }
}

TEST(VispEigen, EigenPoseRoundTripsBitForBit) {
  Coefficients c(2);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Matrix3d aRb;
    Eigen::Vector3d atb;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) aRb(i, j) = c.next();
      atb(i) = c.next();
    }
    const vpHomogeneousMatrix aMb = toVisp(aRb, atb);
    EXPECT_EQ(aMb[3][0], 0.0);
    EXPECT_EQ(aMb[3][3], 1.0);
    const Eigen::Matrix3d r = rotationOf(aMb);
    const Eigen::Vector3d t = translationOf(aMb);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) ASSERT_TRUE(sameBits(r(i, j), aRb(i, j)));
      ASSERT_TRUE(sameBits(t(i), atb(i)));
    }
  }
}

TEST(VispEigen, RotationTranslationAndColumnVectorCopyTheirCoefficients) {
  Coefficients c(3);
  for (int trial = 0; trial < 500; ++trial) {
    vpRotationMatrix aRb;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) aRb[i][j] = c.next();
    vpTranslationVector atb(c.next(), c.next(), c.next());
    vpColVector v(3);
    for (unsigned i = 0; i < 3; ++i) v[i] = c.next();
    const Eigen::Matrix3d r = toEigen(aRb);
    const Eigen::Vector3d t = toEigen(atb), x = toEigen3(v);
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned j = 0; j < 3; ++j) ASSERT_TRUE(sameBits(r(i, j), aRb[i][j]));
      ASSERT_TRUE(sameBits(t(i), atb[i]));
      ASSERT_TRUE(sameBits(x(i), v[i]));
    }
  }
  EXPECT_THROW(toEigen3(vpColVector(4)), std::invalid_argument);
  EXPECT_THROW(toEigen3(vpColVector()), std::invalid_argument);
}

TEST(VispEigen, HomographyRoundTripsBitForBit) {
  Coefficients c(4);
  for (int trial = 0; trial < 500; ++trial) {
    vpHomography aHb;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) aHb[i][j] = c.next();
    const Eigen::Matrix3d h = toEigen(aHb);
    const vpHomography back = toVispHomography(h);
    for (unsigned i = 0; i < 3; ++i) {
      for (unsigned j = 0; j < 3; ++j) {
        ASSERT_TRUE(sameBits(h(i, j), aHb[i][j]));
        ASSERT_TRUE(sameBits(back[i][j], aHb[i][j]));
      }
    }
  }
}

TEST(VispEigen, RowsAndColumnsAreNotSwapped) {
  vpHomogeneousMatrix aMb;
  aMb[0][1] = 2.0;
  aMb[1][0] = -3.0;
  aMb[0][3] = 5.0;
  EXPECT_EQ(toEigen(aMb)(0, 1), 2.0);
  EXPECT_EQ(rotationOf(aMb)(1, 0), -3.0);
  EXPECT_EQ(translationOf(aMb).x(), 5.0);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h(0, 2) = 7.0;
  EXPECT_EQ(toVispHomography(h)[0][2], 7.0);
  EXPECT_EQ(toVispHomography(h)[2][0], 0.0);
}
