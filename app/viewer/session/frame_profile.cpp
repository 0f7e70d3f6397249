#include "app/viewer/session/frame_profile.h"

#include <cstdio>
#include <ostream>

namespace fg::viewer {

namespace {

template <class F>
void each(FrameTimes& a, const FrameTimes& b, F f) {
  f(a.events, b.events);
  f(a.physics, b.physics);
  f(a.scene_build, b.scene_build);
  f(a.scene_render, b.scene_render);
  f(a.ui_build, b.ui_build);
  f(a.ui_render, b.ui_render);
  f(a.capture, b.capture);
  f(a.swap, b.swap);
  f(a.total, b.total);
}

}  // namespace

double real_time_factor(const RunTotals& run) {
  return run.wall_seconds > 0 ? run.sim_seconds / run.wall_seconds : 0;
}

void FrameProfile::add(const FrameTimes& t) {
  ++frames_;
  const double k = frames_ == 1 ? 1.0 : 0.05;
  each(recent_, t, [k](double& r, double v) { r += k * (v - r); });
  recent_.steps = t.steps;
  if (frames_ <= kWarmupFrames) return;
  if (t.total > worst_.total || worst_frame_ < 0) {
    worst_ = t;
    worst_frame_ = frames_ - 1;
  }
  ++counted_;
  each(sum_, t, [](double& s, double v) { s += v; });
  sum_.steps += t.steps;
}

FrameTimes FrameProfile::average() const {
  FrameTimes a;
  if (counted_ == 0) return a;
  const double n = counted_;
  each(a, sum_, [n](double& out, double s) { out = s / n; });
  a.steps = sum_.steps;
  return a;
}

void FrameProfile::print(std::ostream& out, int width, int height, const RunTotals& run) const {
  const FrameTimes a = average();
  const double per_step = a.steps > 0 ? a.physics * counted_ / a.steps : 0;
  char line[200];
  std::snprintf(line, sizeof line,
                "profile: %d frames at %dx%d (first %d skipped), %.2f ms/frame (%.1f fps)\n",
                counted_, width, height, kWarmupFrames, a.total,
                a.total > 0 ? 1000.0 / a.total : 0.0);
  out << line;
  const auto row = [&](const char* name, double ms) {
    std::snprintf(line, sizeof line, "  %-22s %8.3f ms  %5.1f %%\n", name, ms,
                  a.total > 0 ? 100 * ms / a.total : 0.0);
    out << line;
  };
  row("events", a.events);
  row("physics", a.physics);
  row("scene build", a.scene_build);
  row("scene render (GL)", a.scene_render);
  row("ImGui build", a.ui_build);
  row("ImGui render (GL)", a.ui_render);
  row("capture", a.capture);
  row("swap", a.swap);
  std::snprintf(line, sizeof line, "  physics steps: %d (%.2f per frame, %.3f ms per step)\n",
                a.steps, counted_ ? static_cast<double>(a.steps) / counted_ : 0.0, per_step);
  out << line;
  // The worst frame says whether the view ever froze (a blocking refinement shows up here).
  std::snprintf(line, sizeof line,
                "worst frame %.1f ms (frame %d: %d physics steps in %.1f ms, scene %.1f ms, ImGui "
                "%.1f ms, swap %.1f ms)\n",
                worst_.total, worst_frame_, worst_.steps, worst_.physics,
                worst_.scene_build + worst_.scene_render, worst_.ui_build + worst_.ui_render,
                worst_.swap);
  out << line;
  std::snprintf(line, sizeof line, "  %.2f s simulated in %.2f s of render loop\n", run.sim_seconds,
                run.wall_seconds);
  out << line;
  std::snprintf(line, sizeof line, "real-time factor %.2f\n", real_time_factor(run));
  out << line;
}

}  // namespace fg::viewer
