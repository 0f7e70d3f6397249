#pragma once
// The hand as data (paper §5, Fig. 3): a static palm box and 15 capsule phalanges, four fingers
// with MCP flexion + abduction, PIP and DIP, and a thumb with CMC flexion + abduction, MCP and
// IP — 20 joint angles. Read from assets/hand.json; see assets/README.md for every field.
//
// Joint order (index into a JointVector), finger-major:
//   f*4 + 0  MCP flexion   (thumb: CMC flexion)
//   f*4 + 1  MCP abduction (thumb: CMC abduction)
//   f*4 + 2  PIP flexion   (thumb: MCP flexion)
//   f*4 + 3  DIP flexion   (thumb: IP flexion)
// with f = 0 index, 1 middle, 2 ring, 3 little, 4 thumb.
//
// Hand frame: origin at the palm centre, +x toward the fingertips, +y toward the thumb side,
// +z out of the palm (the side the fingers flex toward). Angles are 0 with the fingers straight.

#include <array>
#include <string>

#include <Eigen/Core>

#include "engine/check.h"

namespace fg {

constexpr int kNumFingers = 5;
constexpr int kSegmentsPerFinger = 3;
constexpr int kJointsPerFinger = 4;
constexpr int kNumJoints = kNumFingers * kJointsPerFinger;
constexpr int kNumSegments = kNumFingers * kSegmentsPerFinger;
constexpr int kThumb = 4;

/// Vector of the 20 joint angles (or per-joint quantities) in the documented order.
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

/// One capsule phalanx: joint-to-tip length (the capsule's end caps included), radius, mass.
struct SegmentSpec {
  double length = 0;
  double radius = 0;
  double mass = 0;
};

/// One joint angle: name, limits (rad), PD stiffness (N·m/rad) and damping (N·m·s/rad).
struct JointSpec {
  std::string name;
  double lower = 0;
  double upper = 0;
  double stiffness = 0;
  double damping = 0;
};

/// One finger: where its base joint sits on the palm (hand frame) and how its chain is oriented.
struct FingerSpec {
  std::string name;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  /// Base frame orientation as yaw (about z), pitch (about y), roll (about x), radians, z-y-x.
  Eigen::Vector3d base_ypr = Eigen::Vector3d::Zero();
  std::array<SegmentSpec, kSegmentsPerFinger> segments;
  std::array<JointSpec, kJointsPerFinger> joints;
};

/// The whole hand, validated.
struct HandModel {
  std::string source_file;
  Eigen::Vector3d palm_half_extents = Eigen::Vector3d::Zero();
  double friction = 1.0;
  /// A contact is "on the back" of a segment when the force direction on the object makes a
  /// cosine above this with the segment's dorsal direction (paper §4.5).
  double back_contact_cos = 0.5;
  /// Whether segments of different fingers collide with each other (neighbours never do).
  bool self_collision = true;
  std::array<FingerSpec, kNumFingers> fingers;

  /// The spec of joint i in the documented order.
  const JointSpec& joint(int i) const {
    FG_ASSERT(i >= 0 && i < kNumJoints);
    return fingers[i / kJointsPerFinger].joints[i % kJointsPerFinger];
  }
  /// Lower joint limits.
  JointVector lower_limits() const;
  /// Upper joint limits.
  JointVector upper_limits() const;
  /// Per-joint PD stiffness K (diagonal of paper Eq. 1).
  JointVector stiffness() const;
  /// Per-joint PD damping D (diagonal of paper Eq. 1).
  JointVector damping() const;
  /// q clamped component-wise to the joint limits.
  JointVector clamp(const JointVector& q) const;
};

/// Canonical names of the fingers, in order.
extern const std::array<const char*, kNumFingers> kFingerNames;

/// Name of joint i ("index_mcp_flex", ..., "thumb_ip").
std::string joint_name(int i);

/// Reads and validates a hand file; throws AssetError naming file and field on any problem.
HandModel load_hand_model(const std::string& file);

}  // namespace fg
