// Cost of one 17 ms step with the hand in contact, and where it goes.
//
//   BM_EngineStep/<task>   Simulation::step() (targets, collision, contact joints sorted and
//                          with feedback, dWorldStep, contact read-out, finite check).
//   BM_BareOdeStep/<task>  the same world stepped by bare ODE calls: dSpaceCollide with a
//                          minimal near callback that creates the contact joints the same way,
//                          dWorldStep, dJointGroupEmpty.
//   BM_Breakdown/<task>    both on the same state in one loop, timed part by part; counters:
//                          engine_us, collide_us (dSpaceCollide + contact joints), solver_us
//                          (dWorldStep), empty_us (dJointGroupEmpty), bare_us (the whole bare
//                          step, timed once more in one interval), collide_share = collide /
//                          (collide + solver), engine_over_bare = engine / bare, and the number
//                          of contact joints. Timed with the thread's CPU clock, its own cost
//                          (clock_read_us) subtracted.
//
// Scenes: knob and jar with targets "power" after 1 s, ball with "cup" after 1 s; every batch of
// steps restarts from that saved snapshot so the hand stays in contact. Run a Release build:
//   build/engine/simulation_bench --benchmark_min_time=2 --benchmark_repetitions=3

#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <string>

#include "engine/assets.h"
#include "engine/simulation.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

// Steps between restores of the in-contact snapshot (0.5 s of simulated time).
constexpr int kBatch = 30;

// Where a body sits in the hand (segment bodies only).
struct Segment {
  int finger;
  int segment;
};

// Everything a bare ODE step of the engine's world needs to create contacts as the engine does.
struct BareContext {
  dJointGroupID group = nullptr;
  dWorldID world = nullptr;
  dBodyID object = nullptr;
  std::map<dBodyID, Segment> segments;
  int max_per_pair = 4;
  double hand_mu = 1;
  double hand_object_mu = 1;
  double soft_erp = 0.2;
  double soft_cfm = 1e-5;
  int joints = 0;
  dContactGeom scratch[16];
};

// Minimal near callback: the engine's pair rules (no static-static pairs, nothing within one
// finger, no palm against a finger's base segment, which is jointed to it) and the same soft,
// frictional contact joints; no sorting, no feedback.
void bare_near_callback(void* data, dGeomID a, dGeomID b) {
  auto* ctx = static_cast<BareContext*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (!ba && !bb) return;
  if (!ba) {
    std::swap(a, b);
    std::swap(ba, bb);
  }
  const auto sa = ctx->segments.find(ba), sb = ctx->segments.find(bb);
  const bool seg_a = sa != ctx->segments.end(), seg_b = sb != ctx->segments.end();
  const bool palm_b = !bb && dGeomGetClass(b) == dBoxClass;
  if (seg_a && seg_b && sa->second.finger == sb->second.finger) return;
  if (seg_a && palm_b && sa->second.segment == 0) return;
  const bool hand_object = (ba == ctx->object && (seg_b || palm_b)) || (bb == ctx->object && seg_a);
  const int n = dCollide(a, b, ctx->max_per_pair, ctx->scratch, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.geom = ctx->scratch[i];
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    c.surface.mu = hand_object ? ctx->hand_object_mu : ctx->hand_mu;
    c.surface.soft_erp = ctx->soft_erp;
    c.surface.soft_cfm = ctx->soft_cfm;
    dJointID j = dJointCreateContact(ctx->world, ctx->group, &c);
    dJointAttach(j, ba, bb);
    ++ctx->joints;
  }
}

// One task's scene in contact, its simulation, and the bare-ODE context on the same world.
struct Scene {
  std::unique_ptr<Assets> assets;
  std::unique_ptr<Simulation> sim;
  SimSnapshot in_contact;
  BareContext bare;
  Simulation::OdeHandles ode{};

  void restore() { sim->restore(in_contact); }
  void bare_collide() {
    bare.joints = 0;
    dSpaceCollide(ode.space, &bare, &bare_near_callback);
  }
  void bare_step() {
    bare_collide();
    dWorldStep(ode.world, sim->dt());
    dJointGroupEmpty(ode.contact_group);
  }
};

Scene& scene(const std::string& task) {
  static std::map<std::string, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[task];
  if (s) return *s;
  s = std::make_unique<Scene>();
  s->assets = std::make_unique<Assets>(load_assets(kAssets, task));
  const Assets& a = *s->assets;
  s->sim = std::make_unique<Simulation>(a.hand, a.world, *a.task, a.start_pose());
  // The hand closes on a dial or lid in "power" and cups a ball.
  s->sim->set_targets(a.poses.get(a.task->goal_kind() == GoalKind::kAngle ? "power" : "cup"));
  for (int i = 0; i < static_cast<int>(std::lround(1.0 / a.world.dt)); ++i) s->sim->step();
  s->in_contact = s->sim->save();
  s->ode = s->sim->ode_handles();

  // Identify the bodies by their saved positions (finger-major order, then the object).
  BareContext& b = s->bare;
  b.world = s->ode.world;
  b.group = s->ode.contact_group;
  b.max_per_pair = a.world.max_contacts_per_pair;
  b.hand_mu = a.hand.friction;
  b.hand_object_mu = std::sqrt(a.hand.friction * a.task->config().object_friction);
  const double h = a.world.dt, kc = a.world.contact_stiffness, dc = a.world.contact_damping;
  b.soft_erp = h * kc / (h * kc + dc);
  b.soft_cfm = 1.0 / (h * kc + dc);
  for (int i = 0; i < dSpaceGetNumGeoms(s->ode.space); ++i) {
    dBodyID body = dGeomGetBody(dSpaceGetGeom(s->ode.space, i));
    if (!body) continue;
    const dReal* p = dBodyGetPosition(body);
    for (int k = 0; k < SimSnapshot::kMaxBodies; ++k) {
      const auto& q = s->in_contact.bodies[k].position;
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
        if (k == kNumSegments) {
          b.object = body;
        } else {
          b.segments[body] = Segment{k / kSegmentsPerFinger, k % kSegmentsPerFinger};
        }
      }
    }
  }
  return *s;
}

void BM_EngineStep(benchmark::State& state, const char* task) {
  Scene& s = scene(task);
  s.restore();
  int64_t n = 0, contacts = 0;
  for (auto _ : state) {
    if (n % kBatch == 0) {
      state.PauseTiming();
      s.restore();
      state.ResumeTiming();
    }
    s.sim->step();
    contacts += static_cast<int64_t>(s.sim->contacts().size());
    ++n;
  }
  state.counters["hand_object_contacts"] = static_cast<double>(contacts) / static_cast<double>(n);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}

void BM_BareOdeStep(benchmark::State& state, const char* task) {
  Scene& s = scene(task);
  s.restore();
  int64_t n = 0, joints = 0;
  for (auto _ : state) {
    if (n % kBatch == 0) {
      state.PauseTiming();
      s.restore();
      state.ResumeTiming();
    }
    s.bare_step();
    joints += s.bare.joints;
    ++n;
  }
  state.counters["contact_joints"] = static_cast<double>(joints) / static_cast<double>(n);
}

// CPU time of the calling thread (µs): on shared cores wall time includes other jobs.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// Engine step and bare step from the same state, each part timed on its own (thread CPU time).
void BM_Breakdown(benchmark::State& state, const char* task) {
  Scene& s = scene(task);
  // Cost of one clock read, subtracted from every interval.
  double overhead = thread_cpu_us();
  for (int i = 0; i < 1000; ++i) thread_cpu_us();
  overhead = (thread_cpu_us() - overhead) / 1001;
  double engine = 0, collide = 0, solver = 0, empty = 0, bare = 0;
  int64_t n = 0, joints = 0;
  for (auto _ : state) {
    // A restore re-applies the PD stops on the next step; take one step first so the timed
    // engine step is a steady-state one, and start the bare steps from the same state.
    s.sim->restore(s.in_contact);
    s.sim->step();
    const SimSnapshot start = s.sim->save();
    const double t0 = thread_cpu_us();
    s.sim->step();
    const double t1 = thread_cpu_us();
    s.sim->restore(start);
    const double t2 = thread_cpu_us();
    s.bare_collide();
    const double t3 = thread_cpu_us();
    dWorldStep(s.ode.world, s.sim->dt());
    const double t4 = thread_cpu_us();
    dJointGroupEmpty(s.ode.contact_group);
    const double t5 = thread_cpu_us();
    // The whole bare step once more in one interval, for the ratio.
    s.sim->restore(start);
    const double t6 = thread_cpu_us();
    s.bare_step();
    const double t7 = thread_cpu_us();
    engine += t1 - t0 - overhead;
    collide += t3 - t2 - overhead;
    solver += t4 - t3 - overhead;
    empty += t5 - t4 - overhead;
    bare += t7 - t6 - overhead;
    joints += s.bare.joints;
    ++n;
  }
  const double k = 1.0 / static_cast<double>(n);
  state.counters["engine_us"] = engine * k;
  state.counters["collide_us"] = collide * k;
  state.counters["solver_us"] = solver * k;
  state.counters["empty_us"] = empty * k;
  state.counters["bare_us"] = bare * k;
  state.counters["collide_share"] = collide / (collide + solver);
  state.counters["engine_over_bare"] = engine / bare;
  state.counters["contact_joints"] = static_cast<double>(joints) * k;
  state.counters["clock_read_us"] = overhead;
}

BENCHMARK_CAPTURE(BM_EngineStep, knob, "knob")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EngineStep, ball, "ball")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BareOdeStep, knob, "knob")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BareOdeStep, ball, "ball")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Breakdown, knob, "knob")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Breakdown, ball, "ball")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EngineStep, jar, "jar")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BareOdeStep, jar, "jar")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Breakdown, jar, "jar")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fg

BENCHMARK_MAIN();
