#include "engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ode/ode.h>

#include "engine/grasp_quality.h"
#include "engine/hand_kinematics.h"
#include "engine/ode_math.h"
#include "engine/ode_runtime.h"
#include "engine/pd_control.h"

namespace fg {

namespace {

// Stable identity of a geom, so contact joints are created in the same order whatever order
// ODE's space hands the pairs over in (it moves moved geoms to the front of its list).
struct GeomTag {
  enum Kind { kPalmGeom, kFloorGeom, kObjectGeom, kSegmentGeom, kSceneryGeom } kind;
  int finger;
  int segment;
  int order;
};

struct Candidate {
  int order1;
  int order2;
  int index;
  dGeomID g1;
  dGeomID g2;
  dContactGeom geom;
  bool hand_object;
};

constexpr int kMaxContacts = 512;
// ODE aborts (an assertion in its quaternion update) when an angular velocity overflows, before
// any check of ours could run; capping it far above anything a hand does keeps a blow-up finite
// so the NaN/blow-up check after the step can reset it.
constexpr double kMaxAngularSpeed = 1000.0;
// Beyond these a hand-sized scene has blown up, even while the numbers are still finite: a body
// this far from the origin (m, each coordinate) or this fast (m/s, each component).
constexpr double kMaxBodyCoordinate = 1e3;
constexpr double kMaxBodySpeed = 1e2;

Eigen::Vector3d vec(const dReal* v) { return from_ode_vector(v); }

// Rotation taking a capsule's local z (ODE's capsule axis) onto the body's +x.
const Eigen::Matrix3d kZToX =
    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();

}  // namespace

struct Simulation::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  dThreadingImplementationID threading = nullptr;
  dGeomID palm = nullptr;
  dGeomID floor = nullptr;
  std::unique_ptr<ObjectBody> object_body;
  dGeomID object_geom = nullptr;
  dBodyID object = nullptr;
  Eigen::Matrix3d object_start_rotation = Eigen::Matrix3d::Identity();
  std::array<dBodyID, kNumSegments> bodies{};
  std::array<dJointID, kNumSegments> joints{};  // per segment: universal (s = 0) or hinge
  std::array<GeomTag, kNumSegments + 3> tags{};
  std::vector<GeomTag> scenery_tags;
  std::vector<Candidate> candidates;
  std::vector<dContactGeom> scratch;
  std::array<dJointFeedback, kMaxContacts> feedback{};
  std::array<int, kMaxContacts> feedback_candidate{};
  int feedback_count = 0;
  JointVector stop_erp = JointVector::Zero();
  JointVector stop_cfm = JointVector::Zero();
  double contact_erp = 0.2;
  double contact_cfm = 1e-5;
  double hand_object_mu = 1;
  double rolling_resistance = 0, spinning_resistance = 0;
  bool self_collision = true;
  bool targets_dirty = true;
};

namespace {

bool should_collide(const GeomTag& a, const GeomTag& b, bool self_collision) {
  using K = GeomTag;
  const bool a_static = a.kind == K::kPalmGeom || a.kind == K::kFloorGeom;
  const bool b_static = b.kind == K::kPalmGeom || b.kind == K::kFloorGeom;
  if (a_static && b_static) return false;
  // A task's scenery (a jar under its lid) meets the fingers only: the object is jointed to it.
  if (a.kind == K::kSceneryGeom || b.kind == K::kSceneryGeom)
    return a.kind == K::kSegmentGeom || b.kind == K::kSegmentGeom;
  if (a.kind == K::kSegmentGeom && b.kind == K::kSegmentGeom) {
    // Segments of one finger are jointed neighbours or too close to meet; skip them.
    if (a.finger == b.finger) return false;
    return self_collision;
  }
  // The base segment of each finger is jointed to the palm.
  if (a.kind == K::kPalmGeom && b.kind == K::kSegmentGeom) return b.segment != 0;
  if (b.kind == K::kPalmGeom && a.kind == K::kSegmentGeom) return a.segment != 0;
  return true;
}

void near_callback(void* data, dGeomID a, dGeomID b) {
  auto* impl = static_cast<Simulation::Impl*>(data);
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  if (!should_collide(*ta, *tb, impl->self_collision)) return;
  // Fixed pair order: the object first (so its contact normal is the push on the object),
  // otherwise by tag order.
  bool swap = false;
  if (tb->kind == GeomTag::kObjectGeom)
    swap = true;
  else if (ta->kind != GeomTag::kObjectGeom && tb->order < ta->order)
    swap = true;
  if (swap) {
    std::swap(a, b);
    std::swap(ta, tb);
  }
  const int n = dCollide(a, b, static_cast<int>(impl->scratch.size()), impl->scratch.data(),
                         sizeof(dContactGeom));
  for (int i = 0; i < n && impl->candidates.size() < kMaxContacts; ++i) {
    impl->candidates.push_back(
        Candidate{ta->order, tb->order, i, a, b, impl->scratch[i],
                  ta->kind == GeomTag::kObjectGeom &&
                      (tb->kind == GeomTag::kSegmentGeom || tb->kind == GeomTag::kPalmGeom)});
  }
}

}  // namespace

Simulation::Simulation(const HandModel& hand, const WorldConfig& world, const Task& task,
                       const JointVector& start_pose)
    : hand_(hand), world_config_(world), task_(task), impl_(std::make_unique<Impl>()) {
  ensure_ode_initialized();
  ensure_ode_thread_data();
  build();
  set_hand_pose(start_pose);
  // Start from the restored form of the state, so a fresh world and a restored one agree.
  initial_ = save();
  restore(initial_);
}

Simulation::~Simulation() {
  ensure_ode_thread_data();
  dJointGroupDestroy(impl_->contact_group);
  dSpaceDestroy(impl_->space);
  dWorldSetStepThreadingImplementation(impl_->world, nullptr, nullptr);
  dWorldDestroy(impl_->world);
  dThreadingFreeImplementation(impl_->threading);
}

void Simulation::build() {
  Impl& m = *impl_;
  const double h = world_config_.dt;
  const Eigen::Isometry3d& H = task_.config().hand_to_world;

  m.world = dWorldCreate();
  // A threading object of its own: worlds sharing ODE's default one abort when stepped in
  // parallel (docs/engine-notes.md §2).
  m.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(m.world, dThreadingImplementationGetFunctions(m.threading),
                                       m.threading);
  dWorldSetGravity(m.world, 0, 0, -world_config_.gravity);
  dWorldSetContactSurfaceLayer(m.world, world_config_.surface_layer);
  dWorldSetAutoDisableFlag(m.world, 0);
  m.space = dSimpleSpaceCreate(nullptr);
  m.contact_group = dJointGroupCreate(0);
  m.candidates.reserve(kMaxContacts);
  m.scratch.resize(world_config_.max_contacts_per_pair);
  m.self_collision = hand_.self_collision;
  const double kc = world_config_.contact_stiffness, dc = world_config_.contact_damping;
  m.contact_erp = h * kc / (h * kc + dc);
  m.contact_cfm = 1.0 / (h * kc + dc);
  m.hand_object_mu = std::sqrt(hand_.friction * task_.config().object_friction);
  const ContactResistance resistance = task_.contact_resistance();
  m.rolling_resistance = resistance.rolling;
  m.spinning_resistance = resistance.spinning;

  // Implicit PD (paper Eq. 1) as a spring-damper on the joint stops (docs/engine-notes.md §2).
  for (int i = 0; i < kNumJoints; ++i) {
    const StopParams p = implicit_pd_stop(hand_.joint(i).stiffness, hand_.joint(i).damping, h);
    m.stop_erp[i] = p.erp;
    m.stop_cfm[i] = p.cfm;
  }

  int order = 0;
  auto tag = [&](int slot, GeomTag::Kind kind, int finger, int segment) -> GeomTag* {
    m.tags[slot] = GeomTag{kind, finger, segment, order++};
    return &m.tags[slot];
  };

  // Static palm box (the wrist is fixed) and the floor.
  m.palm = dCreateBox(m.space, 2 * hand_.palm_half_extents.x(), 2 * hand_.palm_half_extents.y(),
                      2 * hand_.palm_half_extents.z());
  dMatrix3 r;
  to_ode(H.linear(), r);
  dGeomSetPosition(m.palm, H.translation().x(), H.translation().y(), H.translation().z());
  dGeomSetRotation(m.palm, r);
  dGeomSetData(m.palm, tag(0, GeomTag::kPalmGeom, kPalm, -1));
  m.floor = dCreatePlane(m.space, 0, 0, 1, world_config_.floor_height);
  dGeomSetData(m.floor, tag(1, GeomTag::kFloorGeom, kPalm, -1));

  // The object, built by its task.
  ObjectBuildContext context;
  context.world = m.world;
  context.space = m.space;
  context.hand_to_world = H;
  context.max_angular_speed = kMaxAngularSpeed;
  context.floor_height = world_config_.floor_height;
  m.object_body = task_.build_object(context);
  m.object = m.object_body->body();
  m.object_geom = m.object_body->geom();
  m.object_start_rotation = m.object_body->start_rotation();
  dGeomSetData(m.object_geom, tag(2, GeomTag::kObjectGeom, kPalm, -1));

  // Phalanges, built straight (q = 0) so every joint's zero is the straight finger.
  const JointVector zero = JointVector::Zero();
  for (int f = 0; f < kNumFingers; ++f) {
    const FingerFrames frames = finger_frames(hand_, f, zero);
    for (int s = 0; s < kSegmentsPerFinger; ++s) {
      const int k = f * kSegmentsPerFinger + s;
      const SegmentSpec& seg = hand_.fingers[f].segments[s];
      const Eigen::Isometry3d frame = H * frames.segment[s];
      dBodyID body = dBodyCreate(m.world);
      const Eigen::Vector3d center = frame * Eigen::Vector3d(seg.length / 2, 0, 0);
      dBodySetPosition(body, center.x(), center.y(), center.z());
      to_ode(frame.linear(), r);
      dBodySetRotation(body, r);
      const double cylinder = seg.length - 2 * seg.radius;
      dMass mass;
      dMassSetCapsuleTotal(&mass, seg.mass, kOdeAxisZ, seg.radius, cylinder);
      to_ode(kZToX, r);
      dMassRotate(&mass, r);
      dBodySetMass(body, &mass);
      dBodySetMaxAngularSpeed(body, kMaxAngularSpeed);
      dGeomID geom = dCreateCapsule(m.space, seg.radius, cylinder);
      dGeomSetBody(geom, body);
      dGeomSetOffsetRotation(geom, r);
      dGeomSetData(geom, tag(3 + k, GeomTag::kSegmentGeom, f, s));
      m.bodies[k] = body;

      const Eigen::Vector3d anchor = frame.translation();
      const Eigen::Vector3d flex_axis = frame.linear() * -Eigen::Vector3d::UnitY();
      dJointID joint;
      if (s == 0) {
        // Universal joint: axis 1 (on the phalanx) flexes, axis 2 (on the palm) abducts.
        const Eigen::Vector3d abd_axis =
            H.linear() * frames.base.linear() * Eigen::Vector3d::UnitZ();
        joint = dJointCreateUniversal(m.world, nullptr);
        dJointAttach(joint, body, nullptr);
        dJointSetUniversalAnchor(joint, anchor.x(), anchor.y(), anchor.z());
        dJointSetUniversalAxis1(joint, flex_axis.x(), flex_axis.y(), flex_axis.z());
        dJointSetUniversalAxis2(joint, abd_axis.x(), abd_axis.y(), abd_axis.z());
      } else {
        joint = dJointCreateHinge(m.world, nullptr);
        dJointAttach(joint, body, m.bodies[k - 1]);
        dJointSetHingeAnchor(joint, anchor.x(), anchor.y(), anchor.z());
        dJointSetHingeAxis(joint, flex_axis.x(), flex_axis.y(), flex_axis.z());
      }
      m.joints[k] = joint;
    }
  }

  // Tagged last, so the tags of the hand and the object are the same for every task.
  const std::vector<dGeomID> scenery = m.object_body->scenery();
  m.scenery_tags.resize(scenery.size());
  for (size_t i = 0; i < scenery.size(); ++i) {
    m.scenery_tags[i] = GeomTag{GeomTag::kSceneryGeom, kPalm, -1, order++};
    dGeomSetData(scenery[i], &m.scenery_tags[i]);
  }
}

void Simulation::set_targets(const JointVector& q) {
  const JointVector clamped = hand_.clamp(q);
  if (clamped != targets_) {
    targets_ = clamped;
    impl_->targets_dirty = true;
  }
}

void Simulation::apply_targets() {
  Impl& m = *impl_;
  if (!m.targets_dirty) return;
  // Both stops at the target make a two-sided spring-damper row (ODE ignores the motor then).
  auto set_stop = [&](dJointID j, bool universal, int axis, int i) {
    const double t = targets_[i];
    if (!universal) {
      dJointSetHingeParam(j, dParamLoStop, -dInfinity);
      dJointSetHingeParam(j, dParamHiStop, t);
      dJointSetHingeParam(j, dParamLoStop, t);
      dJointSetHingeParam(j, dParamStopERP, m.stop_erp[i]);
      dJointSetHingeParam(j, dParamStopCFM, m.stop_cfm[i]);
    } else {
      const int off = axis == 0 ? 0 : dParamGroup;
      dJointSetUniversalParam(j, dParamLoStop + off, -dInfinity);
      dJointSetUniversalParam(j, dParamHiStop + off, t);
      dJointSetUniversalParam(j, dParamLoStop + off, t);
      dJointSetUniversalParam(j, dParamStopERP + off, m.stop_erp[i]);
      dJointSetUniversalParam(j, dParamStopCFM + off, m.stop_cfm[i]);
    }
  };
  for (int f = 0; f < kNumFingers; ++f) {
    const int j0 = f * kJointsPerFinger;
    const int k0 = f * kSegmentsPerFinger;
    set_stop(m.joints[k0], true, 0, j0);      // flexion
    set_stop(m.joints[k0], true, 1, j0 + 1);  // abduction
    set_stop(m.joints[k0 + 1], false, 0, j0 + 2);
    set_stop(m.joints[k0 + 2], false, 0, j0 + 3);
  }
  m.targets_dirty = false;
}

void Simulation::collide() {
  Impl& m = *impl_;
  m.candidates.clear();
  dSpaceCollide(m.space, &m, &near_callback);
  std::sort(m.candidates.begin(), m.candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.order1 != b.order1) return a.order1 < b.order1;
    if (a.order2 != b.order2) return a.order2 < b.order2;
    return a.index < b.index;
  });
  m.feedback_count = 0;
  object_on_floor_ = false;
  for (int c = 0; c < static_cast<int>(m.candidates.size()); ++c) {
    const Candidate& cand = m.candidates[c];
    dContact contact{};
    contact.geom = cand.geom;
    contact.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    contact.surface.mu = cand.hand_object ? m.hand_object_mu : hand_.friction;
    contact.surface.soft_erp = m.contact_erp;
    contact.surface.soft_cfm = m.contact_cfm;
    if (cand.hand_object && (m.rolling_resistance > 0 || m.spinning_resistance > 0)) {
      // Soft skin: a deformed fingertip or palm resists rolling and spinning of the object
      // (the "soft finger contacts" of the paper's §6). With Approx1_N the limit is rho * N.
      contact.surface.mode |= dContactRolling | dContactAxisDep;
      contact.surface.mu2 = contact.surface.mu;
      contact.surface.rho = contact.surface.rho2 = m.rolling_resistance;
      contact.surface.rhoN = m.spinning_resistance;
    }
    dJointID j = dJointCreateContact(m.world, m.contact_group, &contact);
    dJointAttach(j, dGeomGetBody(cand.g1), dGeomGetBody(cand.g2));
    if (cand.hand_object) {
      m.feedback_candidate[m.feedback_count] = c;
      dJointSetFeedback(j, &m.feedback[m.feedback_count]);
      ++m.feedback_count;
    }
    if (cand.g1 == m.object_geom && cand.g2 == m.floor) object_on_floor_ = true;
  }
}

void Simulation::read_contacts() {
  Impl& m = *impl_;
  contacts_.clear();
  for (int k = 0; k < m.feedback_count; ++k) {
    const Candidate& cand = m.candidates[m.feedback_candidate[k]];
    const auto* tag = static_cast<const GeomTag*>(dGeomGetData(cand.g2));
    Contact c;
    c.position = vec(cand.geom.pos);
    c.normal = vec(cand.geom.normal);
    c.depth = cand.geom.depth;
    c.force = vec(m.feedback[k].f1);
    c.finger = tag->finger;
    c.segment = tag->segment;
    Eigen::Vector3d dorsal;
    if (tag->kind == GeomTag::kPalmGeom) {
      dorsal = hand_to_world().linear() * -Eigen::Vector3d::UnitZ();
    } else {
      dorsal = from_ode(dBodyGetRotation(dGeomGetBody(cand.g2))) * -Eigen::Vector3d::UnitZ();
    }
    c.on_back = c.normal.dot(dorsal) > hand_.back_contact_cos;
    contacts_.push_back(c);
  }
}

bool Simulation::state_is_finite() const {
  auto finite_body = [](dBodyID b) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      if (!(std::abs(p[i]) < kMaxBodyCoordinate) || !(std::abs(v[i]) < kMaxBodySpeed) ||
          !std::isfinite(w[i]))
        return false;
    }
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(q[i])) return false;
    }
    return true;
  };
  for (dBodyID b : impl_->bodies) {
    if (!finite_body(b)) return false;
  }
  return finite_body(impl_->object);
}

StepStatus Simulation::step() {
  ensure_ode_thread_data();
  Impl& m = *impl_;
  apply_targets();
  m.object_body->before_step(world_config_.dt);
  collide();
  const int messages_before = ode_messages_on_this_thread();
  dWorldStep(m.world, world_config_.dt);
  warnings_.solver_messages += ode_messages_on_this_thread() - messages_before;
  read_contacts();
  dJointGroupEmpty(m.contact_group);
  ++steps_;
  time_ += world_config_.dt;
  m.object_body->after_step();
  if (!state_is_finite()) {
    ++warnings_.nan_resets;
    restore(initial_);
    return StepStatus::kResetAfterNaN;
  }
  return StepStatus::kOk;
}

void Simulation::set_hand_pose(const JointVector& q_in) {
  const JointVector q = hand_.clamp(q_in);
  const Eigen::Isometry3d& H = hand_to_world();
  dMatrix3 r;
  for (int f = 0; f < kNumFingers; ++f) {
    const FingerFrames frames = finger_frames(hand_, f, q);
    for (int s = 0; s < kSegmentsPerFinger; ++s) {
      dBodyID body = impl_->bodies[f * kSegmentsPerFinger + s];
      const Eigen::Isometry3d frame = H * frames.segment[s];
      const Eigen::Vector3d center =
          frame * Eigen::Vector3d(hand_.fingers[f].segments[s].length / 2, 0, 0);
      dBodySetPosition(body, center.x(), center.y(), center.z());
      to_ode(frame.linear(), r);
      dBodySetRotation(body, r);
      dBodySetLinearVel(body, 0, 0, 0);
      dBodySetAngularVel(body, 0, 0, 0);
    }
  }
  targets_ = q;
  impl_->targets_dirty = true;
  contacts_.clear();
}

JointVector Simulation::joint_angles() const {
  JointVector q;
  for (int f = 0; f < kNumFingers; ++f) {
    const int j0 = f * kJointsPerFinger, k0 = f * kSegmentsPerFinger;
    q[j0] = dJointGetUniversalAngle1(impl_->joints[k0]);
    q[j0 + 1] = dJointGetUniversalAngle2(impl_->joints[k0]);
    q[j0 + 2] = dJointGetHingeAngle(impl_->joints[k0 + 1]);
    q[j0 + 3] = dJointGetHingeAngle(impl_->joints[k0 + 2]);
  }
  return q;
}

JointVector Simulation::joint_velocities() const {
  JointVector v;
  for (int f = 0; f < kNumFingers; ++f) {
    const int j0 = f * kJointsPerFinger, k0 = f * kSegmentsPerFinger;
    v[j0] = dJointGetUniversalAngle1Rate(impl_->joints[k0]);
    v[j0 + 1] = dJointGetUniversalAngle2Rate(impl_->joints[k0]);
    v[j0 + 2] = dJointGetHingeAngleRate(impl_->joints[k0 + 1]);
    v[j0 + 3] = dJointGetHingeAngleRate(impl_->joints[k0 + 2]);
  }
  return v;
}

ObjectState Simulation::object_state() const {
  const Eigen::Isometry3d& H = hand_to_world();
  const Eigen::Matrix3d RT = H.linear().transpose();
  ObjectState s;
  s.position = H.inverse() * vec(dBodyGetPosition(impl_->object)) - task_.config().object_position;
  const Eigen::Matrix3d world_rotation =
      from_ode(dBodyGetRotation(impl_->object)) * impl_->object_start_rotation.transpose();
  s.orientation = Eigen::Quaterniond(RT * world_rotation * H.linear()).normalized();
  s.linear_velocity = RT * vec(dBodyGetLinearVel(impl_->object));
  s.angular_velocity = RT * vec(dBodyGetAngularVel(impl_->object));
  s.angle = impl_->object_body->angle();
  return s;
}

void Simulation::push_object(const Eigen::Vector3d& impulse, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d R = hand_to_world().linear();
  const Eigen::Vector3d force = R * impulse / world_config_.dt;
  const Eigen::Vector3d at = vec(dBodyGetPosition(impl_->object)) + R * offset;
  // ODE accumulates forces until the next dWorldStep and clears them after it.
  dBodyAddForceAtPos(impl_->object, force.x(), force.y(), force.z(), at.x(), at.y(), at.z());
}

double Simulation::grasp_quality() const {
  thread_local std::vector<GraspContact> gc;
  gc.clear();
  for (const Contact& c : contacts_) gc.push_back(GraspContact{c.position, c.normal});
  GraspQualityParams p;
  p.friction = impl_->hand_object_mu;
  p.cone_edges = task_.config().friction_cone_edges;
  p.characteristic_length = task_.config().characteristic_length;
  return fg::grasp_quality(gc, vec(dBodyGetPosition(impl_->object)), p);
}

std::array<double, kNumFingers> Simulation::finger_forces() const {
  std::array<double, kNumFingers> f{};
  for (const Contact& c : contacts_) {
    if (c.finger >= 0) f[c.finger] += c.force.norm();
  }
  return f;
}

SimSnapshot Simulation::save() const {
  SimSnapshot s;
  auto save_body = [](dBodyID b, BodyState& out) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      out.position[i] = p[i];
      out.linear_velocity[i] = v[i];
      out.angular_velocity[i] = w[i];
    }
    for (int i = 0; i < 4; ++i) out.quaternion[i] = q[i];
  };
  for (int k = 0; k < kNumSegments; ++k) save_body(impl_->bodies[k], s.bodies[k]);
  save_body(impl_->object, s.bodies[kNumSegments]);
  for (int i = 0; i < kNumJoints; ++i) s.targets[i] = targets_[i];
  s.time = time_;
  s.steps = steps_;
  s.object = impl_->object_body->save();
  return s;
}

void Simulation::restore(const SimSnapshot& s) {
  // A non-finite snapshot would make ODE abort in its next step; refuse it as bad input.
  auto finite = [](const auto& a) {
    for (double v : a) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  };
  for (int k = 0; k < SimSnapshot::kMaxBodies; ++k) {
    const BodyState& b = s.bodies[k];
    if (!finite(b.position) || !finite(b.quaternion) || !finite(b.linear_velocity) ||
        !finite(b.angular_velocity)) {
      throw std::invalid_argument("snapshot has a non-finite value in body " + std::to_string(k));
    }
  }
  if (!finite(s.targets) || !finite(s.object)) {
    throw std::invalid_argument("snapshot has a non-finite target or object value");
  }
  auto restore_body = [](dBodyID b, const BodyState& in) {
    const dQuaternion q = {in.quaternion[0], in.quaternion[1], in.quaternion[2], in.quaternion[3]};
    dBodySetQuaternion(b, q);
    // dBodySetQuaternion renormalises, which changes the last bits; put the saved quaternion
    // back, with the rotation matrix dWorldStep itself derives from it, so that restore then
    // save is the identity and a restored run continues exactly like the original.
    dReal* internal_q = const_cast<dReal*>(dBodyGetQuaternion(b));
    for (int i = 0; i < 4; ++i) internal_q[i] = q[i];
    dQtoR(internal_q, const_cast<dReal*>(dBodyGetRotation(b)));
    // Setting the position last marks the body's geoms as moved.
    dBodySetPosition(b, in.position[0], in.position[1], in.position[2]);
    dBodySetLinearVel(b, in.linear_velocity[0], in.linear_velocity[1], in.linear_velocity[2]);
    dBodySetAngularVel(b, in.angular_velocity[0], in.angular_velocity[1], in.angular_velocity[2]);
  };
  for (int k = 0; k < kNumSegments; ++k) restore_body(impl_->bodies[k], s.bodies[k]);
  restore_body(impl_->object, s.bodies[kNumSegments]);
  for (int i = 0; i < kNumJoints; ++i) targets_[i] = s.targets[i];
  impl_->targets_dirty = true;
  time_ = s.time;
  steps_ = s.steps;
  impl_->object_body->restore(s.object);
  contacts_.clear();
  object_on_floor_ = false;
}

Eigen::Isometry3d Simulation::segment_pose(int f, int s) const {
  dBodyID b = impl_->bodies[f * kSegmentsPerFinger + s];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = from_ode(dBodyGetRotation(b));
  t.translation() = vec(dBodyGetPosition(b)) -
                    t.linear() * Eigen::Vector3d(hand_.fingers[f].segments[s].length / 2, 0, 0);
  return t;
}

std::vector<SceneryCylinder> Simulation::scenery_cylinders() const {
  std::vector<SceneryCylinder> out;
  for (dGeomID g : impl_->object_body->scenery()) {
    if (dGeomGetClass(g) != dCylinderClass) continue;
    SceneryCylinder c;
    dGeomCylinderGetParams(g, &c.radius, &c.length);
    c.pose.linear() = from_ode(dGeomGetRotation(g));
    c.pose.translation() = vec(dGeomGetPosition(g));
    out.push_back(c);
  }
  return out;
}

std::vector<SceneryCylinder> Simulation::decoration_cylinders() const {
  return impl_->object_body->decoration();
}

Simulation::OdeHandles Simulation::ode_handles() const {
  return OdeHandles{impl_->world, impl_->space, impl_->contact_group};
}

Eigen::Isometry3d Simulation::object_pose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = from_ode(dBodyGetRotation(impl_->object));
  t.translation() = vec(dBodyGetPosition(impl_->object));
  return t;
}

}  // namespace fg
