// NavigationSession on a synthetic stream, without any middleware: a memory of
// one straight path, a correspondence source that projects a scene of wall and
// floor points from the true key and robot poses, a perfect unicycle, images
// and odometry fed as callbacks would. Fresh inputs drive; a silent image or
// odometry stream, stale odometry, stop(), a bad image and a failing tracker
// give zero commands with a named reason; restart() starts again; bad options
// are named; an image that comes before its odometry waits for it
// (odometry_wait) and steps as if it had come after; the status line reads back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vmnav/camera/camera_rig.h"
#include "vmnav/control/unicycle.h"
#include "vmnav/core/error.h"
#include "vmnav/navigate/navigation_session.h"
#include "vmnav/navigate/session_status.h"
#include "vmnav/tracking/feature_detector.h"
#include "synthetic_path.h"

using namespace vmnav;

namespace {

constexpr int kKeys = 4;          // key images 0.6 m apart along x, heading 0
constexpr double kSpacing = 0.6;  // (m)
constexpr double kDt = 1.0 / 30;  // (s) camera period

/// The robot, the memory, the session and the two input streams. `now` is
/// both the receive and the stamp clock unless a test shifts the stamps.
struct Rig {
  CameraRig rig = loadCameraRig("perspective");
  test::Scene scene;
  VisualMemory memory;
  std::map<int, cv::Mat> images;
  PlanarPose robot{-0.1, 0.05, 0.05};
  test::SourceFaults faults;  // fail: the tracker throws
  double now = 0.0;
  std::unique_ptr<NavigationSession> session;

  explicit Rig(const NavigationSessionOptions& options = {}) {
    test::addStraightPath(rig, kKeys, kSpacing, 200, memory, scene, images);
    session = std::make_unique<NavigationSession>(memory, rig, NavigatorOptions{}, options, [this] {
      return std::make_unique<test::SyntheticSource>(scene, rig, robot, faults);
    });
  }
  int key(int index) const { return memory.path(0).key_ids[index]; }
  cv::Mat view() const {
    const int nearest = std::clamp(static_cast<int>(std::lround(robot.x / kSpacing)), 0, kKeys - 1);
    return images.at(key(nearest));
  }
  void odometry(double stamp_offset = 0.0) { session->onOdometry(now, Odometry{now + stamp_offset, robot}); }
  /// One camera period: odometry, then the image; the robot moves on the command.
  SessionOutput frame(bool with_image = true, bool with_odometry = true) {
    if (with_odometry) odometry();
    SessionOutput out;
    if (with_image) out = session->onImage(now, Frame{0, now, view()});
    if (out.send) last = out.command;
    robot = integrateUnicycle(robot, last, kDt);
    now += kDt;
    return out;
  }
  VelocityCommand last;
};

bool isZero(const VelocityCommand& c) { return c.v == 0.0 && c.omega == 0.0; }

}  // namespace

TEST(NavigationSessionOptions, DefaultsAreValidAndBadFieldsAreNamed) {
  EXPECT_NO_THROW(NavigationSessionOptions{}.validate());
  NavigationSessionOptions o;
  o.image_timeout = 0.0;
  o.odometry_timeout = -1.0;
  o.stop_repeat = std::nan("");
  o.max_odometry_lag = -0.1;
  try {
    o.validate();
    FAIL() << "bad options accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* field : {"image_timeout", "odometry_timeout", "stop_repeat", "max_odometry_lag"})
      EXPECT_NE(what.find(field), std::string::npos) << field << " not named in: " << what;
    EXPECT_EQ(what.find("odometry_history"), std::string::npos) << what;
  }
  CameraRig rig = loadCameraRig("perspective");
  VisualMemory memory(rig);
  EXPECT_THROW({ NavigationSession session(memory, rig, {}, o); }, InputError);
  EXPECT_THROW({ NavigationSession session(memory, rig); }, InputError);  // empty memory
}

TEST(NavigationSession, IdleSendsNothingAndABadGoalIsRefused) {
  Rig r;
  EXPECT_EQ(r.session->state(), SessionState::kIdle);
  const SessionOutput out = r.frame();
  EXPECT_FALSE(out.send);
  EXPECT_EQ(out.reason, "no_goal");
  EXPECT_FALSE(r.session->tick(r.now + 5.0).send);
  EXPECT_THROW(r.session->setGoal(12345, r.now), InputError);
  EXPECT_EQ(r.session->state(), SessionState::kIdle);
  EXPECT_FALSE(r.session->restart(r.now).send);  // no goal to restart
  EXPECT_FALSE(r.session->stop(r.now).send);
}

TEST(NavigationSession, DrivesWithFreshInputsAndReachesTheGoal) {
  Rig r;
  r.odometry();
  const SessionOutput start = r.session->setGoal(r.key(kKeys - 1), r.now);
  EXPECT_TRUE(start.send);
  EXPECT_TRUE(isZero(start.command));
  bool moved = false;
  for (int i = 0; i < 30 * 40 && r.session->state() == SessionState::kRunning; ++i) {
    const SessionOutput out = r.frame();
    ASSERT_TRUE(out.send);
    ASSERT_NE(out.report, nullptr);
    moved |= out.command.v > 0.0;
    EXPECT_FALSE(r.session->tick(r.now).send);  // fresh inputs: nothing from the timer
  }
  EXPECT_TRUE(moved);
  EXPECT_EQ(r.session->state(), SessionState::kFinished);
  EXPECT_EQ(r.session->reason(), "goal_reached");
  EXPECT_TRUE(isZero(r.last));
  EXPECT_LT(std::hypot(r.robot.x - kSpacing * (kKeys - 1), r.robot.y), 0.02);
  const std::string json = r.session->statusJson();
  for (const char* field : {"\"state\":\"finished\"", "\"reason\":\"goal_reached\"", "\"phase\":\"goal_reached\"",
                            "\"target_key\":", "\"theta\":", "\"route\":["})
    EXPECT_NE(json.find(field), std::string::npos) << field << " not in " << json;
  EXPECT_FALSE(r.frame().send);  // finished: nothing more
}

TEST(NavigationSession, ASilentImageStreamStopsTheRobotWithinTheTimeout) {
  NavigationSessionOptions o;
  o.image_timeout = 0.3;
  o.stop_repeat = 0.2;
  Rig r(o);
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  for (int i = 0; i < 30; ++i) r.frame();
  ASSERT_EQ(r.session->state(), SessionState::kRunning);
  ASSERT_GT(r.last.v, 0.0);
  const double silent_since = r.now - kDt;  // the last image
  // Odometry goes on, images stop; a 20 Hz timer.
  double stopped_at = -1.0;
  int zeros = 0;
  for (double t = r.now; t < silent_since + 1.0; t += 0.05) {
    r.now = t;
    r.odometry();
    const SessionOutput out = r.session->tick(t);
    if (out.send) {
      EXPECT_TRUE(isZero(out.command));
      EXPECT_EQ(out.reason, "image_timeout");
      EXPECT_EQ(out.state, SessionState::kWaiting);
      if (stopped_at < 0) stopped_at = t;
      ++zeros;
    }
  }
  ASSERT_GT(stopped_at, 0.0);
  EXPECT_GT(stopped_at - silent_since, o.image_timeout);
  EXPECT_LE(stopped_at - silent_since, o.image_timeout + 0.05 + 1e-9);
  EXPECT_GE(zeros, 3);  // repeated every 0.2 s while waiting
  EXPECT_LE(zeros, 5);
  // Images come back: the mission goes on.
  r.now += kDt;
  const SessionOutput back = r.frame();
  EXPECT_TRUE(back.send);
  EXPECT_EQ(back.state, SessionState::kRunning);
  EXPECT_TRUE(back.reason.empty());
  ASSERT_NE(back.report, nullptr);
}

TEST(NavigationSession, NoImageAfterTheGoalIsATimeoutToo) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(1), r.now);
  EXPECT_FALSE(r.session->tick(r.now + 0.2).send);
  r.odometry();
  const SessionOutput out = r.session->tick(r.now + 0.35);
  EXPECT_TRUE(out.send);
  EXPECT_EQ(out.reason, "image_timeout");
}

TEST(NavigationSession, SilentOrStaleOdometryGivesZeroCommands) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  for (int i = 0; i < 20; ++i) r.frame();
  ASSERT_EQ(r.session->state(), SessionState::kRunning);
  // Odometry stops: the images get zeros once it is older than the timeout.
  bool timed_out = false;
  for (int i = 0; i < 15; ++i) {
    const SessionOutput out = r.frame(true, false);
    if (out.reason == "odometry_timeout") {
      timed_out = true;
      EXPECT_TRUE(out.send);
      EXPECT_TRUE(isZero(out.command));
      EXPECT_EQ(out.report, nullptr);
    }
  }
  EXPECT_TRUE(timed_out);
  EXPECT_EQ(r.session->state(), SessionState::kWaiting);
  // Odometry received on time but stamped 1 s in the past: stale.
  Rig s;
  s.session->setGoal(s.key(kKeys - 1), s.now);
  s.session->onOdometry(s.now, Odometry{s.now - 1.0, s.robot});
  s.session->onOdometry(s.now, Odometry{s.now - 0.9, s.robot});
  const SessionOutput out = s.session->onImage(s.now, Frame{0, s.now + 1.0, s.view()});
  EXPECT_TRUE(out.send);
  EXPECT_TRUE(isZero(out.command));
  EXPECT_EQ(out.reason, "odometry_stale");
}

TEST(NavigationSession, BadOdometryIsIgnoredAndCounted) {
  Rig r;
  r.session->onOdometry(0.0, Odometry{1.0, {0.0, 0.0, 0.0}});
  r.session->onOdometry(0.0, Odometry{0.5, {0.0, 0.0, 0.0}});          // out of order
  r.session->onOdometry(0.0, Odometry{2.0, {std::nan(""), 0.0, 0.0}});  // not finite
  EXPECT_EQ(r.session->rejectedOdometry(), 2);
}

TEST(NavigationSession, WithoutOdometryItDrivesOnImagesAlone) {
  NavigationSessionOptions o;
  o.require_odometry = false;
  Rig r(o);
  r.session->setGoal(r.key(kKeys - 1), r.now);
  bool moved = false;
  for (int i = 0; i < 30; ++i) moved |= r.frame(true, false).command.v > 0.0;
  EXPECT_TRUE(moved);
  EXPECT_EQ(r.session->state(), SessionState::kRunning);
}

TEST(NavigationSession, StopHaltsAndRestartStartsANewMission) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  for (int i = 0; i < 20; ++i) r.frame();
  ASSERT_GT(r.last.v, 0.0);
  const SessionOutput stopped = r.session->stop(r.now);
  EXPECT_TRUE(stopped.send);
  EXPECT_TRUE(isZero(stopped.command));
  EXPECT_EQ(stopped.reason, "stopped");
  r.last = stopped.command;
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(r.frame().send);  // stopped: images do not step
  EXPECT_FALSE(r.session->tick(r.now + 10.0).send);
  EXPECT_FALSE(r.session->stop(r.now).send);  // already stopped
  EXPECT_EQ(r.session->frames(), 20);
  const SessionOutput restarted = r.session->restart(r.now);
  EXPECT_TRUE(restarted.send);
  EXPECT_EQ(restarted.state, SessionState::kRunning);
  EXPECT_EQ(r.session->frames(), 0);
  const SessionOutput first = r.frame();
  ASSERT_NE(first.report, nullptr);
  EXPECT_TRUE(first.report->route_planned);  // localized again
  EXPECT_EQ(r.session->goal(), r.key(kKeys - 1));
}

TEST(NavigationSession, EveryFailureStopsTheRobot) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  for (int i = 0; i < 10; ++i) r.frame();
  ASSERT_GT(r.last.v, 0.0);
  // An image of the wrong size.
  r.odometry();
  const SessionOutput bad = r.session->onImage(r.now, Frame{0, r.now, cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))});
  EXPECT_TRUE(bad.send);
  EXPECT_TRUE(isZero(bad.command));
  EXPECT_EQ(bad.state, SessionState::kError);
  EXPECT_EQ(bad.reason.rfind("error: image 10x10", 0), 0u) << bad.reason;
  r.now += kDt;
  EXPECT_FALSE(r.frame().send);  // stays stopped
  // A color image is refused as well, after a restart.
  r.session->restart(r.now);
  r.odometry();
  cv::Mat color(r.rig.camera.height(), r.rig.camera.width(), CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_EQ(r.session->onImage(r.now, Frame{0, r.now, color}).state, SessionState::kError);
  // The tracker throws.
  r.session->restart(r.now);
  for (int i = 0; i < 5; ++i) r.frame();
  r.faults.fail = true;
  const SessionOutput failed = r.frame();
  EXPECT_TRUE(failed.send);
  EXPECT_TRUE(isZero(failed.command));
  EXPECT_EQ(failed.reason, "error: tracker failure");
  EXPECT_NE(r.session->statusJson().find("\"state\":\"error\""), std::string::npos);
  // The caller's own failure.
  r.faults.fail = false;
  r.session->restart(r.now);
  for (int i = 0; i < 5; ++i) r.frame();
  const SessionOutput own = r.session->fail(r.now, "cannot convert the image");
  EXPECT_TRUE(own.send);
  EXPECT_TRUE(isZero(own.command));
  EXPECT_EQ(own.reason, "error: cannot convert the image");
  EXPECT_FALSE(r.session->fail(r.now, "again").send);  // no mission runs
}

TEST(NavigationSession, ImagesOutOfOrderAreIgnored) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  r.frame();
  const SessionOutput old = r.session->onImage(r.now, Frame{0, r.now - 1.0, r.view()});
  EXPECT_FALSE(old.send);
  EXPECT_EQ(r.session->frames(), 1);
}

TEST(NavigationSession, AnImageBeforeItsOdometryWaitsForItAndStepsTheSame) {
  // Two sessions on the same inputs: one gets each frame's odometry before its
  // image, the other after it (odometry_wait). Their commands are identical.
  NavigationSessionOptions o;
  o.odometry_wait = 0.1;
  Rig a, b(o);
  a.session->setGoal(a.key(kKeys - 1), a.now);
  b.session->setGoal(b.key(kKeys - 1), b.now);
  for (int i = 0; i < 60; ++i) {
    a.session->onOdometry(a.now, Odometry{a.now, a.robot});
    const SessionOutput oa = a.session->onImage(a.now, Frame{0, a.now, a.view()});
    const SessionOutput held = b.session->onImage(b.now, Frame{0, b.now, b.view()});
    EXPECT_FALSE(held.send) << "frame " << i << ": the image waits for its odometry";
    const SessionOutput ob = b.session->onOdometry(b.now, Odometry{b.now, b.robot});
    ASSERT_EQ(oa.send, ob.send) << "frame " << i;
    ASSERT_NE(ob.report, nullptr) << "frame " << i;
    EXPECT_EQ(oa.command.v, ob.command.v) << "frame " << i;
    EXPECT_EQ(oa.command.omega, ob.command.omega) << "frame " << i;
    if (oa.send) a.last = oa.command;
    if (ob.send) b.last = ob.command;
    a.robot = integrateUnicycle(a.robot, a.last, kDt);
    b.robot = integrateUnicycle(b.robot, b.last, kDt);
    a.now += kDt;
    b.now += kDt;
    if (a.session->state() == SessionState::kFinished) break;
  }
  // No odometry comes: the image steps on the tick after the wait, with the
  // newest odometry (within max_odometry_lag).
  EXPECT_FALSE(b.session->onImage(b.now, Frame{0, b.now, b.view()}).send);
  EXPECT_FALSE(b.session->tick(b.now + 0.05).send);
  if (b.session->state() != SessionState::kFinished) {
    const SessionOutput late = b.session->tick(b.now + 0.1);
    EXPECT_TRUE(late.send);
    EXPECT_NE(late.report, nullptr);
  }
  NavigationSessionOptions bad;
  bad.odometry_wait = -1.0;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(SessionStatus, TheStatusLineReadsBack) {
  Rig r;
  r.odometry();
  r.session->setGoal(r.key(kKeys - 1), r.now);
  SessionOutput out;
  for (int i = 0; i < 5; ++i) out = r.frame();
  const SessionStatus s = parseSessionStatus(r.session->statusJson());
  EXPECT_EQ(s.state, "running");
  EXPECT_EQ(s.goal, r.key(kKeys - 1));
  EXPECT_EQ(s.frames, 5);
  EXPECT_TRUE(s.has_navigator);
  EXPECT_TRUE(s.has_step);
  EXPECT_EQ(s.tracker, "features");
  EXPECT_EQ(s.method, "vmnav");
  EXPECT_FALSE(s.route.empty());
  EXPECT_EQ(s.stamp, r.session->lastReport()->timestamp);  // every digit
  EXPECT_EQ(s.target_key, r.session->lastReport()->target_key);
  EXPECT_EQ(s.frame_ms, -1.0);
  EXPECT_FALSE(s.finished());
  EXPECT_THROW(parseSessionStatus("not json", "t"), InputError);
  EXPECT_THROW(parseSessionStatus("[1]", "t"), InputError);
  EXPECT_THROW(parseSessionStatus("{\"goal\":\"x\"}", "t"), InputError);
}
