#include "sim/physics_internal.h"

#include <cmath>
#include <mutex>
#include <vector>

#include <ode/ode.h>

namespace vmnav {
namespace sim_internal {
namespace {

enum GeomKind : int { kGround = 0, kObstacle = 1, kChassis = 2, kWheel = 3, kCaster = 4 };

int kindStorage[] = {kGround, kObstacle, kChassis, kWheel, kCaster};
void* tag(GeomKind k) { return &kindStorage[k]; }
int kindOf(dGeomID g) { return *static_cast<int*>(dGeomGetData(g)); }

void ensureOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

double unwrapDelta(double now, double before) {
  double d = now - before;
  while (d > M_PI) d -= 2 * M_PI;
  while (d < -M_PI) d += 2 * M_PI;
  return d;
}

}  // namespace

struct RobotPhysics::Impl {
  RobotOptions opt;
  double step = 0.001;
  dWorldID world = nullptr;
  // Each world steps with its own (self-threaded) threading implementation: ODE's
  // global default one is shared by every world and breaks when worlds step in
  // parallel threads (the trials run one simulator per thread).
  dThreadingImplementationID threading = nullptr;
  dSpaceID statics = nullptr;
  dSpaceID robot_space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID chassis = nullptr, wheel_l = nullptr, wheel_r = nullptr;
  dGeomID chassis_geom = nullptr, caster_geom = nullptr, wheel_l_geom = nullptr, wheel_r_geom = nullptr;
  dJointID hinge_l = nullptr, hinge_r = nullptr;
  double last_l = 0.0, last_r = 0.0;
  bool touched = false;
  double chassis_z = 0.0;  // chassis centre height above the floor

  void destroyRobot() {
    if (hinge_l) dJointDestroy(hinge_l);
    if (hinge_r) dJointDestroy(hinge_r);
    for (dGeomID g : {chassis_geom, caster_geom, wheel_l_geom, wheel_r_geom})
      if (g) dGeomDestroy(g);
    for (dBodyID b : {chassis, wheel_l, wheel_r})
      if (b) dBodyDestroy(b);
    hinge_l = hinge_r = nullptr;
    chassis_geom = caster_geom = wheel_l_geom = wheel_r_geom = nullptr;
    chassis = wheel_l = wheel_r = nullptr;
  }

  void buildRobot(const Pose2D& p) {
    destroyRobot();
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    auto toWorld = [&](double x, double y, double z, dReal out[3]) {
      out[0] = p.x + c * x - s * y;
      out[1] = p.y + s * x + c * y;
      out[2] = z;
    };
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, p.yaw);
    dReal w[3];
    // Chassis with the caster attached as a second geom of the same body.
    chassis_z = opt.ground_clearance + opt.chassis_height / 2;
    chassis = dBodyCreate(world);
    toWorld(opt.chassis_offset, 0, chassis_z, w);
    dBodySetPosition(chassis, w[0], w[1], w[2]);
    dBodySetRotation(chassis, R);
    dMass m;
    dMassSetBoxTotal(&m, opt.chassis_mass, opt.chassis_length, opt.chassis_width, opt.chassis_height);
    dBodySetMass(chassis, &m);
    chassis_geom = dCreateBox(robot_space, opt.chassis_length, opt.chassis_width, opt.chassis_height);
    dGeomSetBody(chassis_geom, chassis);
    dGeomSetData(chassis_geom, tag(kChassis));
    caster_geom = dCreateSphere(robot_space, opt.caster_radius);
    dGeomSetBody(caster_geom, chassis);
    dGeomSetOffsetPosition(caster_geom, opt.caster_offset - opt.chassis_offset, 0, opt.caster_radius - chassis_z);
    dGeomSetData(caster_geom, tag(kCaster));
    // Wheels: spheres (robust contact with the plane), hinged about y_r.
    auto wheel = [&](double side, dBodyID& body, dGeomID& geom, dJointID& hinge) {
      body = dBodyCreate(world);
      toWorld(0, side * opt.axle_track / 2, opt.wheel_radius, w);
      dBodySetPosition(body, w[0], w[1], w[2]);
      dBodySetRotation(body, R);
      dMass wm;
      dMassSetSphereTotal(&wm, opt.wheel_mass, opt.wheel_radius);
      dBodySetMass(body, &wm);
      geom = dCreateSphere(robot_space, opt.wheel_radius);
      dGeomSetBody(geom, body);
      dGeomSetData(geom, tag(kWheel));
      hinge = dJointCreateHinge(world, nullptr);
      // Wheel first: the hinge rate is then the wheel's spin relative to the chassis
      // about +y_r, positive when rolling forward.
      dJointAttach(hinge, body, chassis);
      dJointSetHingeAnchor(hinge, w[0], w[1], w[2]);
      dJointSetHingeAxis(hinge, -s, c, 0);
      dJointSetHingeParam(hinge, dParamFMax, opt.motor_max_torque);
      dJointSetHingeParam(hinge, dParamVel, 0);
    };
    wheel(+1, wheel_l, wheel_l_geom, hinge_l);
    wheel(-1, wheel_r, wheel_r_geom, hinge_r);
    last_l = last_r = 0.0;
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    static_cast<Impl*>(data)->collide(a, b);
  }

  void collide(dGeomID a, dGeomID b) {
    int ka = kindOf(a), kb = kindOf(b);
    if (ka > kb) {
      std::swap(a, b);
      std::swap(ka, kb);
    }
    // a: ground or obstacle; b: a robot geom.
    if (kb < kChassis) return;
    constexpr int kMax = 4;
    dContact contact[kMax];
    const int n = dCollide(a, b, kMax, &contact[0].geom, sizeof(dContact));
    if (n == 0) return;
    if (ka == kObstacle) touched = true;
    for (int i = 0; i < n; ++i) {
      dSurfaceParameters& sp = contact[i].surface;
      sp.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      sp.soft_erp = 0.2;
      sp.soft_cfm = 1e-6;
      sp.bounce = 0;
      if (ka == kGround && kb == kWheel) {
        sp.mu = opt.wheel_friction;
        if (opt.wheel_slip > 0) {
          sp.mode |= dContactSlip1 | dContactSlip2 | dContactFDir1;
          sp.slip1 = sp.slip2 = opt.wheel_slip;
          const dReal* R = dBodyGetRotation(chassis);
          contact[i].fdir1[0] = R[0];
          contact[i].fdir1[1] = R[4];
          contact[i].fdir1[2] = 0;
          const double len = std::hypot(R[0], R[4]);
          contact[i].fdir1[0] /= len;
          contact[i].fdir1[1] /= len;
        }
      } else if (ka == kGround && kb == kCaster) {
        sp.mu = opt.caster_friction;
      } else {
        sp.mu = 0.3;
      }
      dJointID j = dJointCreateContact(world, contacts, &contact[i]);
      dJointAttach(j, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
    }
  }
};

RobotPhysics::RobotPhysics(const World& world, const RobotOptions& robot, double step)
    : impl_(std::make_unique<Impl>()) {
  ensureOde();
  Impl& m = *impl_;
  m.opt = robot;
  m.step = step;
  m.world = dWorldCreate();
  m.threading = dThreadingAllocateSelfThreadedImplementation();
  if (m.threading)
    dWorldSetStepThreadingImplementation(m.world, dThreadingImplementationGetFunctions(m.threading), m.threading);
  dWorldSetGravity(m.world, 0, 0, -9.81);
  dWorldSetERP(m.world, 0.2);
  dWorldSetCFM(m.world, 1e-6);
  dWorldSetAutoDisableFlag(m.world, 0);
  dWorldSetContactSurfaceLayer(m.world, 0.0002);
  m.statics = dSimpleSpaceCreate(nullptr);
  m.robot_space = dSimpleSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);
  dGeomID ground = dCreatePlane(m.statics, 0, 0, 1, 0);
  dGeomSetData(ground, tag(kGround));
  auto staticBox = [&](double cx, double cy, double cz, double lx, double ly, double lz, double yaw) {
    dGeomID g = dCreateBox(m.statics, lx, ly, lz);
    dGeomSetPosition(g, cx, cy, cz);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, yaw);
    dGeomSetRotation(g, R);
    dGeomSetData(g, tag(kObstacle));
  };
  for (const auto& w : world.walls) {
    const Eigen::Vector2d c = (w.a + w.b) / 2, d = w.b - w.a;
    staticBox(c.x(), c.y(), w.height / 2, d.norm(), w.thickness, w.height, std::atan2(d.y(), d.x()));
  }
  for (const auto& b : world.boxes)
    staticBox(b.center.x(), b.center.y(), b.size.z() / 2, b.size.x(), b.size.y(), b.size.z(), b.yaw);
  reset(world.spawn);
}

RobotPhysics::~RobotPhysics() {
  Impl& m = *impl_;
  ensureOde();
  m.destroyRobot();
  dJointGroupDestroy(m.contacts);
  dSpaceDestroy(m.robot_space);
  dSpaceDestroy(m.statics);
  dWorldDestroy(m.world);
  if (m.threading) dThreadingFreeImplementation(m.threading);
}

void RobotPhysics::reset(const Pose2D& wPr) {
  ensureOde();
  impl_->buildRobot(wPr);
  left_angle_ = right_angle_ = 0.0;
  touched_ = false;
  // Let the robot settle on its wheels and caster (contacts resolved, at rest).
  for (int i = 0; i < 5; ++i) {
    dSpaceCollide2(reinterpret_cast<dGeomID>(impl_->statics), reinterpret_cast<dGeomID>(impl_->robot_space),
                   impl_.get(), &Impl::nearCallback);
    dJointGroupEmpty(impl_->contacts);
  }
}

void RobotPhysics::setWheelSpeeds(double left, double right) {
  dJointSetHingeParam(impl_->hinge_l, dParamVel, left);
  dJointSetHingeParam(impl_->hinge_r, dParamVel, right);
}

void RobotPhysics::step() {
  ensureOde();
  Impl& m = *impl_;
  m.touched = false;
  dSpaceCollide2(reinterpret_cast<dGeomID>(m.statics), reinterpret_cast<dGeomID>(m.robot_space), &m,
                 &Impl::nearCallback);
  dWorldStep(m.world, m.step);
  dJointGroupEmpty(m.contacts);
  touched_ = m.touched;
  const double l = dJointGetHingeAngle(m.hinge_l), r = dJointGetHingeAngle(m.hinge_r);
  left_angle_ += unwrapDelta(l, m.last_l);
  right_angle_ += unwrapDelta(r, m.last_r);
  m.last_l = l;
  m.last_r = r;
}

vpHomogeneousMatrix RobotPhysics::wMr() const {
  const Impl& m = *impl_;
  const dReal* p = dBodyGetPosition(m.chassis);
  const dReal* R = dBodyGetRotation(m.chassis);  // row-major 3x4
  vpHomogeneousMatrix wMb;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) wMb[r][c] = R[r * 4 + c];
    wMb[r][3] = p[r];
  }
  vpHomogeneousMatrix bMr;
  bMr[0][3] = -m.opt.chassis_offset;
  bMr[2][3] = -m.chassis_z;
  return wMb * bMr;
}

double RobotPhysics::forwardSpeed() const {
  const dReal* v = dBodyGetLinearVel(impl_->chassis);
  const dReal* R = dBodyGetRotation(impl_->chassis);
  return v[0] * R[0] + v[1] * R[4] + v[2] * R[8];
}

}  // namespace sim_internal
}  // namespace vmnav
