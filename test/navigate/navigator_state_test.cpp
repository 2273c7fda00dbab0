// The Navigator's state machine phase by phase, without the simulator: a
// synthetic memory of one straight path, a synthetic correspondence source that
// projects a scene of wall and floor points from the true key and robot poses,
// and a perfect unicycle. Localizing -> following -> aligning -> goal reached,
// retreating, relocalizing, blocked, not localized, the paper's method; lost on
// the goal: regaining a view, and the relocalization limit deferring to the
// last estimate or deciding.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/control/unicycle.h"
#include "vmnav/core/error.h"
#include "vmnav/memory/localizer.h"
#include "vmnav/navigate/navigator.h"
#include "vmnav/tracking/feature_detector.h"
#include "synthetic_path.h"

using namespace vmnav;

namespace {

constexpr int kKeys = 5;           // key images 0.6 m apart along x, heading 0
constexpr double kSpacing = 0.6;   // (m)
constexpr double kDt = 1.0 / 30;   // (s)

/// A mission: the memory, the navigator, the robot, and what happened.
struct Mission {
  CameraRig rig;
  test::Scene scene;
  VisualMemory memory;
  std::map<int, cv::Mat> images;  // key images by id
  PlanarPose robot;
  test::SourceFaults faults;  // blind, blind_at: the source sees nothing (from these poses)
  /// The image of a robot pose (null: the nearest key image, see step()).
  std::function<cv::Mat(const PlanarPose&)> view;
  bool wheels = true;    // the robot moves when commanded
  cv::Mat noise;         // an image that matches no key image
  std::unique_ptr<Navigator> nav;
  std::vector<NavigationStepReport> log;
  double t = 0.0;

  explicit Mission(const NavigatorOptions& options, const std::string& camera = "perspective")
      : rig(loadCameraRig(camera)) {
    test::addStraightPath(rig, kKeys, kSpacing, 100, memory, scene, images);
    noise = cv::Mat(rig.camera.height(), rig.camera.width(), CV_8UC1, cv::Scalar(128));
    nav = std::make_unique<Navigator>(memory, rig, options,
                                      std::make_unique<test::SyntheticSource>(scene, rig, robot, faults));
  }
  int key(int index) const { return memory.path(0).key_ids[index]; }
  /// One frame. Its image is what the localizer and the goal's floor check see:
  /// the key image nearest to the robot, or `noise` (blind, or asked for).
  const NavigationStepReport& step(bool noisy = false) {
    const int nearest = std::clamp(static_cast<int>(std::lround(robot.x / kSpacing)), 0, kKeys - 1);
    const cv::Mat seen = view ? view(robot) : images.at(key(nearest));
    Frame f{static_cast<int>(log.size()), t, noisy || faults.blind ? noise : seen};
    NavigationStepReport r = nav->step(f, Odometry{t, robot});
    if (wheels) robot = integrateUnicycle(robot, r.command, kDt);
    t += kDt;
    log.push_back(r);
    return log.back();
  }
  /// Steps until finished or `seconds` pass.
  void run(double seconds) {
    for (int i = 0; i < seconds / kDt && !nav->finished(); ++i) step();
  }
  std::vector<NavigationPhase> phases() const {
    std::vector<NavigationPhase> p;
    for (const auto& r : log)
      if (p.empty() || p.back() != r.phase) p.push_back(r.phase);
    return p;
  }
  bool sawPhase(NavigationPhase phase) const {
    for (const auto& r : log)
      if (r.phase == phase) return true;
    return false;
  }
  double errorTo(int index) const { return std::hypot(robot.x - kSpacing * index, robot.y); }
};

}  // namespace

TEST(NavigatorStates, StepBeforeSetGoalIsAPreconditionFailure) {
  Mission m(NavigatorOptions{});
  EXPECT_THROW(m.step(), std::logic_error);
  EXPECT_THROW(m.nav->setGoal(12345), InputError);
}

TEST(NavigatorStates, LocalizesFollowsAlignsAndReachesTheGoal) {
  Mission m(NavigatorOptions{});
  m.robot = {-0.1, 0.08, 0.15};  // behind key 0, to its left, turned
  m.nav->setGoal(m.key(4));
  const NavigationStepReport& first = m.step();
  EXPECT_EQ(first.phase, NavigationPhase::kFollowing);  // localized and planned in the first frame
  EXPECT_TRUE(first.route_planned);
  EXPECT_NE(first.event.find("localized at key image"), std::string::npos) << first.event;
  EXPECT_EQ(m.nav->route().size(), kKeys);
  m.run(40.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  int switches = 0;
  for (const auto& r : m.log) switches += r.switched;
  EXPECT_EQ(switches, kKeys - 1);
  EXPECT_LT(m.errorTo(4), 0.02);
  EXPECT_LT(std::abs(m.robot.yaw), 0.01);
  EXPECT_EQ(m.log.back().command.v, 0.0);
  EXPECT_EQ(m.log.back().command.omega, 0.0);
  const auto phases = m.phases();
  EXPECT_EQ(phases.front(), NavigationPhase::kFollowing);
  EXPECT_EQ(phases.back(), NavigationPhase::kGoalReached);
  // A finished navigator keeps commanding a stop.
  EXPECT_EQ(m.step().command.v, 0.0);
}

TEST(NavigatorStates, AlignsInPlaceOnTheGoalHeading) {
  Mission m(NavigatorOptions{});
  m.robot = {kSpacing * 4 - 0.05, 0.0, 0.06};  // just before the goal, turned by 3.4 deg
  m.nav->setGoal(m.key(4));
  m.run(30.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kAligning));
  for (const auto& r : m.log)
    if (r.phase == NavigationPhase::kAligning) EXPECT_EQ(r.command.v, 0.0);
  EXPECT_LT(std::abs(m.robot.yaw), 0.01);
}

TEST(NavigatorStates, RetreatsAndApproachesAgainWhenOutsideTheTolerances) {
  Mission m(NavigatorOptions{});
  m.robot = {kSpacing * 4 - 0.3, 0.12, 0.0};  // 0.3 m before the goal, 12 cm aside
  m.nav->setGoal(m.key(4));
  m.run(60.0);
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kRetreating));
  bool backed = false;
  for (const auto& r : m.log) backed |= r.phase == NavigationPhase::kRetreating && r.command.v < 0;
  EXPECT_TRUE(backed);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  EXPECT_LT(m.errorTo(4), 0.02);
}

TEST(NavigatorStates, WithoutRetriesAMissIsAMiss) {
  NavigatorOptions o;
  o.goal.retries = 0;
  Mission m(o);
  m.robot = {kSpacing * 4 - 0.3, 0.12, 0.0};
  m.nav->setGoal(m.key(4));
  m.run(60.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalMissed);
  EXPECT_FALSE(m.sawPhase(NavigationPhase::kRetreating));
  EXPECT_NE(m.log.back().event.find("outside the goal tolerances"), std::string::npos) << m.log.back().event;
}

TEST(NavigatorStates, DeadReckonsThenRelocalizesAfterALongLoss) {
  Mission m(NavigatorOptions{});
  m.robot = {-0.1, 0.0, 0.0};
  m.nav->setGoal(m.key(4));
  m.run(2.0);
  m.faults.blind = true;
  for (int i = 0; i < 90; ++i) m.step();  // 3 s without any correspondence
  m.faults.blind = false;
  m.run(60.0);
  bool dead_reckoning = false;
  for (const auto& r : m.log) dead_reckoning |= r.event.rfind("dead reckoning", 0) == 0;
  EXPECT_TRUE(dead_reckoning);
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kRelocalizing));
  for (const auto& r : m.log)
    if (r.phase == NavigationPhase::kRelocalizing) EXPECT_EQ(r.command.v, 0.0);
  EXPECT_EQ(m.nav->relocalizations(), 1);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  // The robot stood still while it relocalized: the prediction it had is
  // carried into the answered key image's frame (docs/design.md §2.10.4).
  int carried = 0;
  for (const auto& r : m.log) carried += r.event.find("prediction carried through the relocalization") != std::string::npos;
  EXPECT_EQ(carried, 1);
}

// Without the carry the relocalized robot starts from no prediction (another
// path and the distance bound: carried_prediction_test, carryPrediction()).
// Either way this robot, blind 3 s on a textured path, reaches its goal.
TEST(NavigatorStates, ThePredictionIsCarriedOnlyWhenAsked) {
  for (const bool through : {true, false}) {
    NavigatorOptions o;
    o.dead_reckoning.through_relocalization = through;
    Mission m(o);
    m.robot = {-0.1, 0.0, 0.0};
    m.nav->setGoal(m.key(4));
    m.run(2.0);
    m.faults.blind = true;
    for (int i = 0; i < 90; ++i) m.step();
    m.faults.blind = false;
    m.run(60.0);
    int carried = 0;
    for (const auto& r : m.log)
      carried += r.event.find("prediction carried through the relocalization") != std::string::npos;
    EXPECT_EQ(carried, through ? 1 : 0);
    EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  }
  // The paper's method has no dead reckoning: nothing to carry.
  EXPECT_FALSE(NavigatorOptions::paper().dead_reckoning.through_relocalization);
}

namespace {

bool isFinalPhase(NavigationPhase p) { return p == NavigationPhase::kGoalReached || p == NavigationPhase::kFailed; }

/// Every decided_by of the mission, "; "-separated.
std::string decisions(const Mission& m) {
  std::string all;
  for (const auto& r : m.log)
    if (!r.decided_by.empty()) all += r.decided_by + "; ";
  return all;
}

}  // namespace

TEST(NavigatorStates, LostOnTheGoalItMovesToRegainAViewAndReachesTheGoal) {
  Mission m(NavigatorOptions{});
  const double goal_x = kSpacing * 4;
  // The estimates vanish within 5 cm of the goal pose, until the robot has left
  // that zone once after losing them.
  bool lost_once = false, left = false;
  m.faults.blind_at = [&](const PlanarPose& p) {
    const bool near = std::hypot(p.x - goal_x, p.y) < 0.05;
    if (lost_once && !near) left = true;
    return near && !left;
  };
  m.robot = {goal_x - 0.5, 0.02, 0.0};
  m.nav->setGoal(m.key(4));
  double farthest_back = 0.0;
  for (int i = 0; i < 60 / kDt && !m.nav->finished(); ++i) {
    const NavigationStepReport& r = m.step();
    if (r.phase == NavigationPhase::kRegaining) {
      lost_once = true;
      EXPECT_LE(std::abs(r.command.v), NavigatorOptions{}.regain.speed + 1e-12);
      EXPECT_LE(std::abs(r.command.omega), NavigatorOptions{}.regain.scan_rate + 1e-12);
      farthest_back = std::max(farthest_back, goal_x - m.robot.x);
    }
  }
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kRegaining));
  bool backed = false;
  for (const auto& r : m.log) backed |= r.phase == NavigationPhase::kRegaining && r.command.v < 0;
  EXPECT_TRUE(backed);
  EXPECT_GT(farthest_back, 0.05);  // it left the blind zone
  EXPECT_LT(farthest_back, NavigatorOptions{}.regain.back_off_distance + 0.02);
  // The first loss relocalizes (a fresh start); the localizer finds the goal
  // key image, the estimates are still lost: then the robot moves.
  EXPECT_EQ(m.nav->relocalizations(), 1);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  EXPECT_LT(m.errorTo(4), 0.02);
  bool regained = false;
  for (const auto& r : m.log) regained |= r.event.find("view of the goal regained") != std::string::npos;
  EXPECT_TRUE(regained);
  EXPECT_NE(m.log.back().decided_by.find("floor_check"), std::string::npos) << m.log.back().decided_by;
}

TEST(NavigatorStates, ARegainThatFailsIsBoundedAndTheLimitDefersToTheLastEstimate) {
  Mission m(NavigatorOptions{});
  const double goal_x = kSpacing * 4;
  m.robot = {goal_x - 0.4, 0.0, 0.0};
  m.nav->setGoal(m.key(4));
  // Estimates vanish for good within 2 cm of the goal: the robot stops there on
  // dead reckoning, with the last estimate on the goal.
  m.faults.blind_at = [&](const PlanarPose& p) { return std::hypot(p.x - goal_x, p.y) < 0.02 || m.faults.blind; };
  PlanarPose stop;
  bool stopped = false;
  double farthest = 0.0;
  for (int i = 0; i < 400 / kDt && !m.nav->finished(); ++i) {
    const NavigationStepReport& r = m.step();
    if (!stopped && r.phase == NavigationPhase::kRegaining) {
      stopped = true;
      stop = m.robot;
      m.faults.blind = true;  // and nothing is recognized any more: the camera sees noise
    }
    if (stopped) farthest = std::max(farthest, std::hypot(m.robot.x - stop.x, m.robot.y - stop.y));
    EXPECT_TRUE(std::isfinite(r.command.v) && std::isfinite(r.command.omega));
  }
  ASSERT_TRUE(stopped);
  ASSERT_TRUE(m.nav->finished());
  EXPECT_LE(farthest, NavigatorOptions{}.regain.back_off_distance + 0.01);  // bounded
  EXPECT_LT(std::hypot(m.robot.x - stop.x, m.robot.y - stop.y), 0.01);     // back where it started
  EXPECT_TRUE(isFinalPhase(m.log.back().phase));
  EXPECT_EQ(m.log.back().command.v, 0.0);
  const std::string all = decisions(m);
  EXPECT_NE(all.find("regain_view"), std::string::npos) << all;
  // On the goal by its last estimate: the relocalization limit defers to it, the
  // floor check cannot measure on a view of noise, the estimates of measured
  // range taken before the estimates vanished, carried by odometry, decide.
  EXPECT_NE(all.find("relocalization_limit_deferred"), std::string::npos) << all;
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  EXPECT_NE(m.log.back().decided_by.find("repeat_check"), std::string::npos) << m.log.back().decided_by;
  EXPECT_NE(m.log.back().event.find("estimates of measured range"), std::string::npos) << m.log.back().event;
  EXPECT_LT(m.errorTo(4), 0.02);
}

namespace {

/// A mission to the goal from 0.4 m before it, whose view near the goal is one
/// the floor check cannot measure on (noise) and whose estimates there scatter
/// by up to `scatter` m from frame to frame.
void scatteredGoal(Mission& m, double scatter) {
  const double goal_x = kSpacing * 4;
  m.robot = {goal_x - 0.4, 0.0, 0.0};
  m.nav->setGoal(m.key(4));
  auto near = [goal_x](const PlanarPose& p) { return std::hypot(p.x - goal_x, p.y) < 0.2; };
  m.view = [&m, near](const PlanarPose& p) {
    const int nearest = std::clamp(static_cast<int>(std::lround(p.x / kSpacing)), 0, kKeys - 1);
    return near(p) ? m.noise : m.images.at(m.key(nearest));
  };
  m.faults.scatter_at = near;
  m.faults.scatter = scatter;
  m.run(200.0);
}

}  // namespace

TEST(NavigatorStates, EstimatesThatScatterOnTheGoalDeclareNoGoal) {
  // docs/design.md §2.10.18: the floor check cannot measure, the estimates on
  // the goal scatter by up to 3 cm: one of them within the 2 cm tolerances
  // proves nothing, the goal pose is not measured, no goal is declared.
  Mission m(NavigatorOptions{});
  scatteredGoal(m, 0.03);
  ASSERT_TRUE(m.nav->finished());
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalMissed) << m.log.back().event;
  EXPECT_NE(m.log.back().event.find("without measuring the goal pose"), std::string::npos) << m.log.back().event;
  EXPECT_NE(decisions(m).find("unmeasured"), std::string::npos) << decisions(m);
  EXPECT_TRUE(m.sawPhase(NavigationPhase::kRetreating));  // it approached again first
  // Scattered by 2 mm, the same estimates measure the goal pose: their median decides.
  Mission steady(NavigatorOptions{});
  scatteredGoal(steady, 0.002);
  EXPECT_EQ(steady.nav->stopReason(), StopReason::kGoalReached) << steady.log.back().event;
  EXPECT_NE(steady.log.back().decided_by.find("repeat_check"), std::string::npos) << steady.log.back().decided_by;
  EXPECT_LT(steady.errorTo(4), 0.02);
  // Without the repeat check, one of the scattered estimates declares the goal.
  NavigatorOptions single;
  single.goal.repeated.count = 0;
  Mission once(single);
  scatteredGoal(once, 0.03);
  EXPECT_EQ(once.nav->stopReason(), StopReason::kGoalReached) << once.log.back().event;
  std::printf("[figures] scattered by 3 cm, the single estimate decides: %.2f cm from the goal\n",
              100 * once.errorTo(4));
}

TEST(NavigatorStates, TheRelocalizationLimitDecidesWhenTheLastEstimateIsOffTheGoal) {
  NavigatorOptions o;
  o.dead_reckoning.max_distance = 0.05;  // stops short on the prediction
  Mission m(o);
  const double goal_x = kSpacing * 4;
  m.robot = {goal_x - 0.45, 0.0, 0.0};
  m.nav->setGoal(m.key(4));
  m.run(1.0);
  m.faults.blind = true;
  m.run(400.0);
  ASSERT_TRUE(m.nav->finished());
  // Nothing recognized: the localizer never put the robot on the goal, so it
  // does not move on its last estimate alone.
  EXPECT_FALSE(m.sawPhase(NavigationPhase::kRegaining));
  EXPECT_EQ(m.nav->stopReason(), StopReason::kLost) << m.log.back().event;
  EXPECT_NE(m.log.back().decided_by.find("relocalization_limit"), std::string::npos) << m.log.back().decided_by;
  EXPECT_EQ(m.log.back().decided_by.find("deferred"), std::string::npos) << m.log.back().decided_by;
}

TEST(NavigatorStates, WithoutRegainingTheRobotHoldsStillAndRelocalizes) {
  NavigatorOptions o;
  setAddition(o, Addition::kRegainView, false);
  Mission m(o);
  const double goal_x = kSpacing * 4;
  m.faults.blind_at = [&](const PlanarPose& p) { return std::hypot(p.x - goal_x, p.y) < 0.02; };
  m.robot = {goal_x - 0.4, 0.0, 0.0};
  m.nav->setGoal(m.key(4));
  m.run(20.0);
  EXPECT_FALSE(m.sawPhase(NavigationPhase::kRegaining));
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kRelocalizing));
  bool relocalized = false;
  for (const auto& r : m.log) {
    relocalized |= r.phase == NavigationPhase::kRelocalizing;
    if (relocalized) EXPECT_EQ(r.command.v, 0.0) << r.event;
  }
}

TEST(NavigatorStates, ABlockedRobotStops) {
  Mission m(NavigatorOptions{});
  m.robot = {0.0, 0.0, 0.0};
  m.wheels = false;
  m.nav->setGoal(m.key(4));
  m.run(20.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kBlocked);
  EXPECT_NEAR(m.t, 5.0, 0.5);
  EXPECT_EQ(m.log.back().phase, NavigationPhase::kFailed);
}

TEST(NavigatorStates, AnUnknownViewIsNotLocalized) {
  Mission m(NavigatorOptions{});
  m.nav->setGoal(m.key(4));
  for (int i = 0; i < 400 && !m.nav->finished(); ++i) {
    const NavigationStepReport& r = m.step(/*noisy=*/true);
    EXPECT_EQ(r.command.v, 0.0);
  }
  EXPECT_EQ(m.nav->stopReason(), StopReason::kNotLocalized);
  EXPECT_NEAR(m.t, 8.0, 0.2);  // relocalize_timeout
}

namespace {

/// A catadioptric view of the key image at the robot's position, turned by the
/// robot's yaw: its camera axis is the robot's z axis, so a yaw rotates the
/// image about the principal point. `sign` is the image angle per azimuth of a
/// direction in the robot frame (+1 or -1), from the camera model.
cv::Mat turnedView(const cv::Mat& key_image, const CameraRig& rig, double yaw) {
  const Eigen::Matrix3d K = rig.camera.K();
  const double cx = K(0, 2), cy = K(1, 2);
  auto imageAngle = [&](double azimuth) {
    // A direction of the robot frame at this azimuth, 20 deg below the horizon.
    const vpColVector d_r(std::vector<double>{std::cos(azimuth), std::sin(azimuth), -0.36, 0.0});
    const vpColVector d_c = rig.rMc.inverse() * d_r;
    const auto px = rig.camera.project(Eigen::Vector3d(d_c[0], d_c[1], d_c[2]));
    return std::atan2(px->y() - cy, px->x() - cx);
  };
  const double sign = std::remainder(imageAngle(0.1) - imageAngle(0.0), 2 * M_PI) > 0 ? 1.0 : -1.0;
  // A world direction at azimuth a in the key frame is at a - yaw for the robot:
  // the query pixel at image angle phi shows the key pixel at phi + sign * yaw.
  cv::Mat map_x(key_image.size(), CV_32F), map_y(key_image.size(), CV_32F);
  const double c = std::cos(sign * yaw), s = std::sin(sign * yaw);
  for (int v = 0; v < key_image.rows; ++v)
    for (int u = 0; u < key_image.cols; ++u) {
      const double du = u - cx, dv = v - cy;
      map_x.at<float>(v, u) = static_cast<float>(cx + c * du - s * dv);
      map_y.at<float>(v, u) = static_cast<float>(cy + s * du + c * dv);
    }
  cv::Mat out;
  cv::remap(key_image, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

}  // namespace

TEST(NavigatorStates, LocalizedFacingAwayItTurnsOntoTheStartKeyImageFirst) {
  // An omnidirectional camera localizes the robot on key image 0 facing 2.6 rad
  // (149 deg) away from its heading, as after a relocalization onto a path
  // taught the other way: it turns in place onto the localizer's heading, then
  // follows (docs/design.md §2.10.15).
  Mission m(NavigatorOptions{}, "catadioptric");
  m.robot = {0.02, 0.03, 2.6};
  m.view = [&m](const PlanarPose& robot) {
    const int nearest = std::clamp(static_cast<int>(std::lround(robot.x / kSpacing)), 0, kKeys - 1);
    return turnedView(m.images.at(m.key(nearest)), m.rig, robot.yaw);
  };
  // The localizer measures the heading (the image model above is right).
  const Localizer localizer(m.memory);
  const LocalizationResult loc = localizer.localize(m.view(m.robot));
  ASSERT_TRUE(loc.found) << loc.reason;
  ASSERT_EQ(loc.key_id, m.key(0));
  ASSERT_TRUE(loc.candidates.front().heading_measured);
  ASSERT_NEAR(loc.candidates.front().heading, 2.6, 0.1);
  m.nav->setGoal(m.key(4));
  const NavigationStepReport& first = m.step();
  EXPECT_EQ(first.phase, NavigationPhase::kTurning) << first.event;
  EXPECT_NE(first.event.find("turning in place onto key image"), std::string::npos) << first.event;
  m.run(60.0);
  ASSERT_TRUE(m.sawPhase(NavigationPhase::kTurning));
  double turned_at = -1.0;
  for (std::size_t i = 0; i < m.log.size(); ++i) {
    const auto& r = m.log[i];
    if (r.phase == NavigationPhase::kTurning) {
      EXPECT_EQ(r.command.v, 0.0);
      EXPECT_LE(r.command.omega, 0.0);  // clockwise: the short way from +2.6 rad
    } else if (turned_at < 0 && i > 0 && m.log[i - 1].phase == NavigationPhase::kTurning) {
      turned_at = r.timestamp;
      EXPECT_NE(r.event.find("turned onto key image"), std::string::npos) << r.event;
    }
  }
  EXPECT_GT(turned_at, 0.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  EXPECT_LT(m.errorTo(4), 0.03);
  EXPECT_LT(std::abs(m.robot.yaw), 0.02);
}

TEST(NavigatorStates, WithoutTheStartHeadingItDoesNotTurnFirst) {
  NavigatorOptions o;
  setAddition(o, Addition::kStartHeading, false);
  Mission m(o, "catadioptric");
  m.robot = {0.02, 0.03, 2.6};
  m.view = [&m](const PlanarPose& robot) {
    const int nearest = std::clamp(static_cast<int>(std::lround(robot.x / kSpacing)), 0, kKeys - 1);
    return turnedView(m.images.at(m.key(nearest)), m.rig, robot.yaw);
  };
  m.nav->setGoal(m.key(4));
  m.run(5.0);
  EXPECT_FALSE(m.sawPhase(NavigationPhase::kTurning));
}

TEST(NavigatorStates, ThePapersMethodStopsRoughlyWithoutTurningOrChecking) {
  Mission m(NavigatorOptions::paper());
  m.robot = {-0.1, 0.05, 0.05};
  m.nav->setGoal(m.key(4));
  m.run(40.0);
  EXPECT_EQ(m.nav->stopReason(), StopReason::kGoalReached) << m.log.back().event;
  EXPECT_FALSE(m.sawPhase(NavigationPhase::kRetreating));
  // No in-place turn: the last frames before the stop drive at cruise speed.
  const auto& before = m.log[m.log.size() - 2];
  EXPECT_NEAR(before.command.v, 0.2, 1e-9);
  EXPECT_LT(m.errorTo(4), 0.05);
}

TEST(NavigatorStates, EveryAdditionCanBeSwitchedOffAndOnAlone) {
  for (Addition a : allAdditions()) {
    NavigatorOptions vmnav = NavigatorOptions::vmnav();
    setAddition(vmnav, a, false);
    EXPECT_NO_THROW(vmnav.validate()) << toString(a);
    EXPECT_EQ(vmnav.method, "vmnav-" + toString(a));
    NavigatorOptions paper = NavigatorOptions::paper();
    setAddition(paper, a, true);
    EXPECT_NO_THROW(paper.validate()) << toString(a);
    EXPECT_EQ(parseAddition(toString(a)), a);
  }
  EXPECT_THROW(parseAddition("magic"), InputError);
  // All additions on the paper's method give vmnav's method.
  NavigatorOptions p = NavigatorOptions::paper();
  for (Addition a : allAdditions()) setAddition(p, a, true);
  const NavigatorOptions v = NavigatorOptions::vmnav();
  EXPECT_EQ(p.route.follow_taught_curvature, v.route.follow_taught_curvature);
  EXPECT_EQ(p.estimator.prefer_floor_plane, v.estimator.prefer_floor_plane);
  EXPECT_EQ(p.gates.enabled, v.gates.enabled);
  EXPECT_EQ(p.goal.retries, v.goal.retries);
  EXPECT_EQ(p.control.decel_distance, v.control.decel_distance);
  EXPECT_EQ(p.route.switch_rule, v.route.switch_rule);
  EXPECT_EQ(p.regain.enabled, v.regain.enabled);
  EXPECT_FALSE(NavigatorOptions::paper().regain.enabled);
  EXPECT_EQ(p.start_heading.enabled, v.start_heading.enabled);
  EXPECT_FALSE(NavigatorOptions::paper().start_heading.enabled);
  EXPECT_EQ(p.wide_camera_epipolar, v.wide_camera_epipolar);
  EXPECT_FALSE(NavigatorOptions::paper().wide_camera_epipolar);
  // The epipolar refinement: for a catadioptric camera only, and off without the addition.
  const CameraRig cata = loadCameraRig("catadioptric"), persp = loadCameraRig("perspective");
  EXPECT_TRUE(v.estimatorOptions(cata.camera).refine_epipolar);
  EXPECT_FALSE(v.estimatorOptions(persp.camera).refine_epipolar);
  NavigatorOptions off = NavigatorOptions::vmnav();
  setAddition(off, Addition::kEpipolar, false);
  EXPECT_FALSE(off.estimatorOptions(cata.camera).refine_epipolar);
  // The estimate without a plane: opt-in (off in both presets), with a
  // catadioptric camera, and only with `epipolar` too.
  EXPECT_FALSE(v.wide_camera_epipolar_alone);
  EXPECT_FALSE(NavigatorOptions::paper().wide_camera_epipolar_alone);
  EXPECT_FALSE(v.estimatorOptions(cata.camera).epipolar_without_plane);
  NavigatorOptions alone = NavigatorOptions::vmnav();
  setAddition(alone, Addition::kEpipolarAlone, true);
  EXPECT_TRUE(alone.estimatorOptions(cata.camera).refine_epipolar);
  EXPECT_TRUE(alone.estimatorOptions(cata.camera).epipolar_without_plane);
  EXPECT_FALSE(alone.estimatorOptions(persp.camera).epipolar_without_plane);
  setAddition(alone, Addition::kEpipolar, false);
  EXPECT_FALSE(alone.estimatorOptions(cata.camera).epipolar_without_plane);
}
