#pragma once
// Everything a rollout needs to continue exactly: a plain, trivially copyable struct. Restore
// then step reproduces a trajectory bit for bit, in the same world, a fresh one, or another
// thread (the contact order is sorted and dWorldStep keeps no hidden solver state).

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "engine/hand_model.h"
#include "engine/json_reader.h"

namespace fg {

/// The 64-bit FNV-1a offset basis and prime, of snapshot_hash and the hashes built on it.
constexpr uint64_t kFnv1aOffsetBasis = 1469598103934665603ull;
constexpr uint64_t kFnv1aPrime = 1099511628211ull;

/// Position, orientation (w, x, y, z) and velocities of one rigid body, world frame.
struct BodyState {
  std::array<double, 3> position{};
  std::array<double, 4> quaternion{1, 0, 0, 0};
  std::array<double, 3> linear_velocity{};
  std::array<double, 3> angular_velocity{};
};

/// What a task's object keeps beside its bodies, as plain numbers whose meaning its task defines
/// (a hinge: the unwrapped angle and the last raw reading used to unwrap it).
using ObjectSnapshot = std::array<double, 2>;

/// The full simulation state. Saving or restoring costs a copy of ~17 bodies.
struct SimSnapshot {
  static constexpr int kMaxBodies = kNumSegments + 1;
  /// Hand segments in finger-major order, then the object.
  std::array<BodyState, kMaxBodies> bodies{};
  /// PD targets being tracked (rad).
  std::array<double, kNumJoints> targets{};
  double time = 0;
  int64_t steps = 0;
  /// The task's object's own numbers (ObjectBody::save), e.g. a hinge's unwrapped angle.
  ObjectSnapshot object{};
};

static_assert(std::is_trivially_copyable<SimSnapshot>::value, "snapshots are copied as bytes");

/// 64-bit FNV-1a hash of the snapshot's bytes (golden values in tests).
uint64_t snapshot_hash(const SimSnapshot& s);

/// The snapshot as JSON {"bodies" (13 numbers per body), "targets", "object"}, exact doubles.
nlohmann::json snapshot_json(const SimSnapshot& s);
/// The inverse of snapshot_json; throws AssetError naming the field (a wrong count, a
/// non-number; JSON holds no NaN or infinity).
SimSnapshot snapshot_from_json(const JsonReader& r);

}  // namespace fg
