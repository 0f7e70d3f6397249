#include "app/viewer/viewer_app.h"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/viewer/gl/frame_capture.h"
#include "app/viewer/gl/renderer.h"
#include "app/viewer/gl/resource_paths.h"
#include "app/viewer/gl/window.h"
#include "app/viewer/interaction/shortcuts.h"
#include "app/viewer/panel/panel.h"
#include "app/viewer/session/demo_driver.h"
#include "app/viewer/session/frame_profile.h"
#include "app/viewer/session/scene.h"
#include "app/viewer/session/session.h"
#include "app/viewer/session/settings.h"
#include "app/viewer/session/sim_clock.h"
#include "engine/assets.h"

namespace fg::viewer {

namespace {

using SteadyClock = std::chrono::steady_clock;

double ms_since(SteadyClock::time_point& t) {
  const auto now = SteadyClock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

constexpr double kDoubleClickSeconds = 0.35;
constexpr double kDoubleClickPixels = 5.0;
constexpr int kDefaultScreenshotFrames = 60;
constexpr double kMessageSeconds = 6.0;

bool is_registered(const std::string& task) {
  for (const TaskEntry& t : registered_tasks()) {
    if (task == t.name) return true;
  }
  return false;
}

std::string timestamped_png(const std::string& task) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "fingergait-" + task + "-" + stamp + ".png";
}

enum class MouseMode { kNone, kOrbit, kPan, kGizmo, kPull };

class App {
 public:
  explicit App(const ViewOptions& o)
      : opts_(o), lockstep_(!o.screenshot.empty() || !o.record.empty()) {}
  ~App();
  int run();

 private:
  int open_window();
  void frame(bool last_frame, int& exit_code);
  void switch_task(const std::string& name);
  // Starts a new session the way the options ask (refinement, demo).
  void start_session(const std::optional<Goal>& goal);
  void choose_policy(const std::string& file);
  void apply(const PanelRequests& r);
  void set_goal(const Goal& g);
  void note(std::string text, bool error);
  void draw_overlay(float view_w);
  void draw_pull();
  bool write_screenshot(const std::string& path);
  // Screenshots and videos step in lockstep and must be deterministic: the planner is budgeted.
  PlannerClock planner_clock() const {
    return lockstep_ ? PlannerClock::kBudgeted : PlannerClock::kWallClock;
  }

  // Input, called from GLFW's callbacks (after ImGui's own, which chain to them).
  void on_key(int key, int action, int mods);
  void on_mouse_button(int button, int action, int mods);
  void on_cursor(double x, double y);
  void on_scroll(double dy);
  static App& of(GLFWwindow* w) { return *static_cast<App*>(glfwGetWindowUserPointer(w)); }

  double view_width() const;
  double window_height() const;
  Ray ray_at(double x, double y) const {
    return camera_.ray_through_pixel(x, y, view_width(), window_height());
  }
  double gizmo_metres_per_pixel() const;

  ViewOptions opts_;
  bool lockstep_;
  bool use_settings_ = false;
  std::string settings_file_;
  ViewerSettings settings_;
  std::string assets_dir_;
  std::unique_ptr<Session> session_;
  // Set with --demo: draws the goals.
  std::unique_ptr<DemoDriver> demo_;
  SimClock clock_{0.017};
  OrbitCamera camera_;
  Window window_;
  std::unique_ptr<Renderer> renderer_;
  Panel panel_;
  PanelStatus status_;
  // Last one-line message (screenshot saved, goal refused, task load failed), shown for a while.
  std::string message_;
  bool message_is_error_ = false;
  double message_time_ = -1e9;
  FrameProfile profile_;
  // Simulated seconds stepped and wall seconds of the render loop, for the real-time factor.
  RunTotals run_totals_;
  VideoRecorder recorder_;
  GizmoState gizmo_state_;
  MouseMode mouse_ = MouseMode::kNone;
  double mouse_x_ = 0, mouse_y_ = 0;
  double last_click_time_ = -1, last_click_x_ = 0, last_click_y_ = 0;
  bool show_panel_ = true;
  bool screenshot_requested_ = false;
  int frame_index_ = 0;
  double last_wall_ = -1;
  int framebuffer_w_ = 0, framebuffer_h_ = 0;
};

App::~App() {
  // GL objects go while the context still exists; the window (declared first) goes last.
  renderer_.reset();
}

double App::view_width() const {
  int w = 0, h = 0;
  window_.size(&w, &h);
  return std::max(1.0, w - (show_panel_ ? Panel::kWidth : 0.0));
}

double App::window_height() const {
  int w = 0, h = 0;
  window_.size(&w, &h);
  return std::max(1, h);
}

double App::gizmo_metres_per_pixel() const {
  const GoalGizmo& g = session_->gizmo();
  const Eigen::Vector3d at = g.frame().angle_goal
                                 ? g.frame().angle_ring.centre
                                 : g.ghost_pose(session_->episode().goal()).translation();
  return camera_.metres_per_pixel(at, window_height());
}

void App::note(std::string text, bool error) {
  message_ = std::move(text);
  message_is_error_ = error;
  message_time_ = glfwGetTime();
}

void App::set_goal(const Goal& g) {
  try {
    session_->set_goal(g);
  } catch (const std::invalid_argument& e) {
    note(std::string("goal refused: ") + e.what(), true);
  }
}

int App::run() {
  assets_dir_ = opts_.assets.empty() ? default_assets_dir() : opts_.assets;
  // Screenshots are deterministic: defaults only, nothing remembered.
  use_settings_ = opts_.screenshot.empty();
  if (use_settings_) {
    settings_file_ = settings_path();
    settings_ = load_settings(settings_file_, std::cerr);
  }
  std::string task = opts_.task;
  if (task.empty())
    task = use_settings_ && is_registered(settings_.last_task) ? settings_.last_task
                                                               : default_task_name();
  if (!opts_.record.empty() && !program_in_path("ffmpeg")) {
    std::cerr << "fingergait: --record needs ffmpeg, which is not installed (Debian: apt-get "
                 "install ffmpeg)\n";
    return 2;
  }
  // Asset and policy errors are reported before any window opens, with or without a display.
  session_ = std::make_unique<Session>(assets_dir_, task, planner_clock());
  if (opts_.use_policy) {
    PolicyFile policy =
        load_policy_or_shipped(opts_.policy, session_->assets(), session_->sections());
    session_->use_policy(std::move(policy), opts_.policy.empty()
                                                ? shipped_policy_path(session_->assets())
                                                : opts_.policy);
  }
  std::optional<Goal> goal;
  if (opts_.goal.given()) goal = opts_.goal.resolve(*session_->assets().task);
  if (!display_available()) return report_no_display();
  start_session(goal);
  clock_ = SimClock(session_->episode().sim().dt());
  clock_.set_lockstep(lockstep_);
  // A profile measures the machine at real time, not a remembered speed.
  if (use_settings_ && !opts_.profile) clock_.set_speed(settings_.speed);
  camera_ = use_settings_ && settings_.has_camera && settings_.last_task == task
                ? settings_.camera
                : default_camera(session_->episode().sim());
  settings_.last_task = task;
  if (opts_.screenshot.empty() == false && opts_.frames <= 0)
    opts_.frames = kDefaultScreenshotFrames;

  if (const int rc = open_window(); rc != 0) return rc;
  renderer_ = std::make_unique<Renderer>(default_shaders_dir());
  window_.framebuffer_size(&framebuffer_w_, &framebuffer_h_);
  if (!opts_.record.empty()) {
    std::string error;
    if (!recorder_.open(opts_.record, framebuffer_w_, framebuffer_h_,
                        1.0 / session_->episode().sim().dt(), &error)) {
      std::cerr << "fingergait: " << error << "\n";
      return 2;
    }
  }

  int exit_code = 0;
  const auto loop_start = SteadyClock::now();
  while (!glfwWindowShouldClose(window_.handle())) {
    const bool last = opts_.frames > 0 && frame_index_ + 1 >= opts_.frames;
    frame(last, exit_code);
    if (last || exit_code != 0) break;
  }
  run_totals_.wall_seconds = std::chrono::duration<double>(SteadyClock::now() - loop_start).count();
  if (recorder_.is_open()) {
    const int64_t frames = recorder_.frames();
    if (recorder_.close() != 0) {
      std::cerr << "fingergait: ffmpeg failed writing " << opts_.record << "\n";
      exit_code = 2;
    } else {
      std::cout << "fingergait: wrote " << frames << " frames to " << opts_.record << "\n";
    }
  }
  if (use_settings_) {
    window_.size(&settings_.window_width, &settings_.window_height);
    settings_.camera = camera_;
    settings_.has_camera = true;
    if (!opts_.profile) settings_.speed = clock_.speed();
    save_settings(settings_, settings_file_, std::cerr);
  }
  if (demo_) {
    std::cout << "demo: " << demo_->reached() << " goals reached, " << demo_->timed_out()
              << " timed out, " << demo_->drops() << " drops (" << session_->assets().task->name()
              << ")\n";
  }
  if (opts_.profile) profile_.print(std::cout, framebuffer_w_, framebuffer_h_, run_totals_);
  return exit_code;
}

void App::start_session(const std::optional<Goal>& goal) {
  if (opts_.no_refine) session_->set_refine_enabled(false);
  if (opts_.demo) {
    demo_ = std::make_unique<DemoDriver>(*session_);
    demo_->start(*session_, goal);
  } else if (goal) {
    session_->set_goal(*goal);
    session_->reset();  // the first cycle was chosen for the default goal
  }
}

int App::open_window() {
  WindowOptions w;
  w.width = opts_.width > 0 ? opts_.width : use_settings_ ? settings_.window_width : 1280;
  w.height = opts_.height > 0 ? opts_.height : use_settings_ ? settings_.window_height : 720;
  w.title = "fingergait - " + session_->assets().task->name();
  w.resizable = opts_.record.empty();  // a video needs every frame the same size
  w.msaa_on_software = lockstep_;      // screenshots and videos are about looks
  w.vsync = !(lockstep_ || opts_.profile);
  std::string error;
  if (!window_.open(w, &error)) {
    std::cerr << "fingergait: " << error
              << "; for headless runs use `fingergait run` (see fingergait run --help)\n";
    return 2;
  }
  GLFWwindow* win = window_.handle();
  glfwSetWindowUserPointer(win, this);
  // Installed before ImGui's backend, which calls them after its own handlers.
  glfwSetKeyCallback(win, [](GLFWwindow* h, int key, int, int action, int mods) {
    of(h).on_key(key, action, mods);
  });
  glfwSetMouseButtonCallback(win, [](GLFWwindow* h, int button, int action, int mods) {
    of(h).on_mouse_button(button, action, mods);
  });
  glfwSetCursorPosCallback(win, [](GLFWwindow* h, double x, double y) { of(h).on_cursor(x, y); });
  glfwSetScrollCallback(win, [](GLFWwindow* h, double, double dy) { of(h).on_scroll(dy); });
  window_.start_imgui();
  return 0;
}

void App::frame(bool last_frame, int& exit_code) {
  FrameTimes t;
  const auto frame_start = SteadyClock::now();
  auto mark = frame_start;
  glfwPollEvents();
  t.events = ms_since(mark);

  // Physics: whole fixed steps for the wall time that passed (or one per frame in lockstep).
  const double now = glfwGetTime();
  t.steps = clock_.advance(last_wall_ < 0 ? 0 : now - last_wall_);
  last_wall_ = now;
  for (int i = 0; i < t.steps; ++i) {
    session_->step();
    if (demo_) demo_->after_step(*session_);
  }
  run_totals_.sim_seconds += t.steps * session_->episode().sim().dt();
  t.physics = ms_since(mark);

  window_.framebuffer_size(&framebuffer_w_, &framebuffer_h_);
  int ww = 1, wh = 1;
  window_.size(&ww, &wh);
  if (framebuffer_w_ <= 0 || framebuffer_h_ <= 0) {
    glfwWaitEventsTimeout(0.05);  // minimised: nothing to draw, do not spin
    return;
  }
  const double scale = static_cast<double>(framebuffer_w_) / std::max(1, ww);
  const float view_w = static_cast<float>(view_width());

  const std::vector<DrawItem> items =
      build_scene(session_->episode(), session_->gizmo(), settings_.toggles, gizmo_state_);
  t.scene_build = ms_since(mark);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.105f, 0.115f, 0.135f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  Viewport vp;
  vp.width = std::max(1, static_cast<int>(view_w * scale + 0.5));
  vp.height = framebuffer_h_;
  renderer_->render(items, camera_, vp, settings_.toggles.shadows);
  if (opts_.profile) glFinish();  // attribute GL time to the part that queued it
  t.scene_render = ms_since(mark);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_overlay(view_w);
  status_.clock = &clock_;
  status_.times = &profile_.recent();
  status_.demo = demo_.get();
  PanelRequests req;
  if (show_panel_)
    req = panel_.draw(*session_, settings_.toggles, status_, static_cast<float>(ww),
                      static_cast<float>(wh));
  panel_.draw_help(settings_.toggles, view_w, static_cast<float>(wh));
  ImGui::Render();
  t.ui_build = ms_since(mark);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (opts_.profile) glFinish();
  t.ui_render = ms_since(mark);

  // Pixels are read before the swap, from the back buffer just drawn.
  if (last_frame && !opts_.screenshot.empty()) {
    if (!write_screenshot(opts_.screenshot)) exit_code = 2;
  }
  if (screenshot_requested_) {
    screenshot_requested_ = false;
    write_screenshot(timestamped_png(session_->assets().task->name()));
  }
  if (recorder_.is_open() && t.steps > 0) {
    if (!recorder_.write(read_framebuffer_rgb(framebuffer_w_, framebuffer_h_))) {
      std::cerr << "fingergait: ffmpeg stopped accepting frames for " << opts_.record << "\n";
      exit_code = 2;
    }
  }
  t.capture = ms_since(mark);
  glfwSwapBuffers(window_.handle());
  t.swap = ms_since(mark);
  t.total = std::chrono::duration<double, std::milli>(SteadyClock::now() - frame_start).count();
  profile_.add(t);
  ++frame_index_;
  apply(req);
}

bool App::write_screenshot(const std::string& path) {
  std::string error;
  const bool ok = write_png(path, read_framebuffer_rgb(framebuffer_w_, framebuffer_h_),
                            framebuffer_w_, framebuffer_h_, &error);
  if (ok) {
    note("saved " + path, false);
    if (!opts_.screenshot.empty()) std::cout << "fingergait: wrote " << path << "\n";
  } else {
    note(error, true);
    std::cerr << "fingergait: " << error << "\n";
  }
  return ok;
}

void App::draw_overlay(float view_w) {
  // Status over the 3D view, and labels next to the goal handles.
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  std::string line;
  if (clock_.paused()) line += "PAUSED  ";
  if (demo_) line += "DEMO  ";
  if (clock_.speed() != 1.0 && !lockstep_) {
    char s[32];
    std::snprintf(s, sizeof s, "speed x%g  ", clock_.speed());
    line += s;
  }
  if (recorder_.is_open())
    line += "REC " + opts_.record + " (" + std::to_string(recorder_.frames()) + " frames)  ";
  if (!line.empty()) dl->AddText(ImVec2(14, 12), IM_COL32(40, 40, 60, 255), line.c_str());
  const float bottom = static_cast<float>(window_height()) - 24;
  dl->AddText(ImVec2(14, bottom), IM_COL32(60, 66, 80, 200), "F1: help");
  // Messages fade out after a few seconds, so they do not shift the panel's layout.
  if (!message_.empty() && glfwGetTime() - message_time_ < kMessageSeconds) {
    dl->AddText(ImVec2(90, bottom),
                message_is_error_ ? IM_COL32(190, 30, 20, 255) : IM_COL32(20, 110, 40, 255),
                message_.c_str());
  }
  draw_pull();
  if (!settings_.toggles.goal_gizmo) return;
  const GoalGizmo& g = session_->gizmo();
  const Goal& goal = session_->episode().goal();
  const Eigen::Vector3d at = g.frame().angle_goal ? g.angle_marker(goal)
                                                  : g.ghost_pose(goal).translation() +
                                                        g.frame().hand_to_world.linear().col(2) *
                                                            g.frame().object_radius * 1.35;
  const auto px = camera_.project(at, view_width(), window_height());
  if (!px || px->x() < 0 || px->x() > view_w) return;
  char label[48];
  if (g.frame().angle_goal) {
    std::snprintf(label, sizeof label, "goal %.0f deg", goal.angle * 180 / M_PI);
  } else {
    std::snprintf(label, sizeof label, "goal");
  }
  const ImVec2 p(static_cast<float>(px->x()) + 10, static_cast<float>(px->y()) - 8);
  dl->AddText(ImVec2(p.x + 1, p.y + 1), IM_COL32(0, 0, 0, 160), label);
  dl->AddText(p, IM_COL32(255, 215, 40, 255), label);
}

void App::draw_pull() {
  // The spring of a pull, from the grab point on the object to the target under the cursor.
  const ObjectPull* pull = session_->pull();
  if (!pull) return;
  const Eigen::Vector3d grab = pull->grab_point(session_->episode().sim().object_pose());
  const auto a = camera_.project(grab, view_width(), window_height());
  const auto b = camera_.project(pull->target, view_width(), window_height());
  if (!a || !b) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImVec2 pa(static_cast<float>(a->x()), static_cast<float>(a->y()));
  const ImVec2 pb(static_cast<float>(b->x()), static_cast<float>(b->y()));
  dl->AddLine(pa, pb, IM_COL32(0, 0, 0, 140), 4.0f);
  dl->AddLine(pa, pb, IM_COL32(80, 220, 255, 255), 2.0f);
  dl->AddCircleFilled(pa, 4.0f, IM_COL32(80, 220, 255, 255));
  dl->AddCircle(pb, 5.0f, IM_COL32(80, 220, 255, 255), 0, 2.0f);
}

void App::switch_task(const std::string& name) {
  try {
    auto next = std::make_unique<Session>(assets_dir_, name, planner_clock());
    session_ = std::move(next);
    start_session(std::nullopt);
  } catch (const std::exception& e) {
    note(std::string("cannot load task ") + name + ": " + e.what(), true);
    return;
  }
  const bool paused = clock_.paused();
  const double speed = clock_.speed();
  clock_ = SimClock(session_->episode().sim().dt());
  clock_.set_lockstep(lockstep_);
  clock_.set_speed(speed);
  clock_.set_paused(paused);
  camera_ = default_camera(session_->episode().sim());
  settings_.last_task = name;
  mouse_ = MouseMode::kNone;
  gizmo_state_ = GizmoState{};
  panel_.forget_session();
  glfwSetWindowTitle(window_.handle(), ("fingergait - " + name).c_str());
  note("task " + name, false);
}

void App::choose_policy(const std::string& file) {
  // A refused file leaves the current driver running; the panel shows why.
  if (file.empty()) {
    session_->use_fixed_cycle();
  } else if (!session_->load_policy(session_->policy_file_path(file))) {
    note("policy " + file + " refused", true);
    return;
  }
  note("driving with " + session_->driver_label(), false);
}

void App::apply(const PanelRequests& r) {
  if (r.toggle_pause) clock_.toggle_pause();
  if (r.single_step) clock_.request_single_step();
  if (r.reset) session_->reset();
  if (r.slower) clock_.slower();
  if (r.faster) clock_.faster();
  if (r.random_goal) set_goal(session_->random_goal());
  if (r.screenshot) screenshot_requested_ = true;
  if (r.choose_policy) choose_policy(r.policy_file);
  if (r.toggle_refine) session_->set_refine_enabled(!session_->refine_enabled());
  if (!r.switch_task.empty()) switch_task(r.switch_task);
}

void App::on_key(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  if (window_.imgui_started() && ImGui::GetIO().WantCaptureKeyboard) return;
  PanelRequests r;
  ViewToggles& t = settings_.toggles;
  switch (key_action(key, mods, action == GLFW_REPEAT)) {
    case Action::kNone:
      return;
    case Action::kTogglePause:
      r.toggle_pause = true;
      break;
    case Action::kStep:
      r.single_step = true;
      break;
    case Action::kReset:
      r.reset = true;
      break;
    case Action::kSlower:
      r.slower = true;
      break;
    case Action::kFaster:
      r.faster = true;
      break;
    case Action::kRandomGoal:
      r.random_goal = true;
      break;
    case Action::kScreenshot:
      r.screenshot = true;
      break;
    case Action::kToggleContacts:
      t.contacts = !t.contacts;
      break;
    case Action::kToggleForces:
      t.forces = !t.forces;
      break;
    case Action::kToggleTransparent:
      t.transparent_hand = !t.transparent_hand;
      break;
    case Action::kToggleShadows:
      t.shadows = !t.shadows;
      break;
    case Action::kToggleGizmo:
      t.goal_gizmo = !t.goal_gizmo;
      break;
    case Action::kTogglePanel:
      show_panel_ = !show_panel_;
      break;
    case Action::kToggleHelp:
      t.help = !t.help;
      break;
    case Action::kCloseHelp:
      t.help = false;
      break;
    case Action::kQuit:
      glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
      break;
  }
  apply(r);
}

void App::on_mouse_button(int button, int action, int mods) {
  if (action == GLFW_RELEASE) {
    if (mouse_ == MouseMode::kGizmo) session_->gizmo().end_drag();
    // Any release lets go, whichever button was pressed since: the policy carries on.
    session_->end_pull();
    gizmo_state_.active = GizmoHandle::kNone;
    mouse_ = MouseMode::kNone;
    return;
  }
  if (window_.imgui_started() && ImGui::GetIO().WantCaptureMouse) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window_.handle(), &x, &y);
  mouse_x_ = x;
  mouse_y_ = y;
  if (x >= view_width()) return;
  // MuJoCo's perturbation: Ctrl+right-drag on the object pulls it; elsewhere it pans.
  if (button == GLFW_MOUSE_BUTTON_RIGHT && (mods & GLFW_MOD_CONTROL) &&
      session_->begin_pull(ray_at(x, y))) {
    if (mouse_ == MouseMode::kGizmo) session_->gizmo().end_drag();
    gizmo_state_.active = GizmoHandle::kNone;
    mouse_ = MouseMode::kPull;
    return;
  }
  if (button != GLFW_MOUSE_BUTTON_LEFT) {
    mouse_ = MouseMode::kPan;
    return;
  }
  const double now = glfwGetTime();
  if (now - last_click_time_ < kDoubleClickSeconds &&
      std::hypot(x - last_click_x_, y - last_click_y_) < kDoubleClickPixels) {
    // Double-click: centre the view on what is under the cursor.
    if (mouse_ == MouseMode::kGizmo) session_->gizmo().end_drag();
    if (const auto p = pick_surface(session_->episode(), ray_at(x, y))) camera_.target = *p;
    last_click_time_ = -1;
    mouse_ = MouseMode::kNone;
    return;
  }
  last_click_time_ = now;
  last_click_x_ = x;
  last_click_y_ = y;
  GoalGizmo& g = session_->gizmo();
  if (settings_.toggles.goal_gizmo &&
      g.begin_drag(ray_at(x, y), session_->episode().goal(), gizmo_metres_per_pixel())) {
    // The goal takes effect at once (the controller will read it at its next cycle).
    mouse_ = MouseMode::kGizmo;
    gizmo_state_.active = g.active();
    set_goal(g.drag_to(ray_at(x, y)));
  } else {
    mouse_ = MouseMode::kOrbit;
  }
}

void App::on_cursor(double x, double y) {
  const double dx = x - mouse_x_, dy = y - mouse_y_;
  mouse_x_ = x;
  mouse_y_ = y;
  switch (mouse_) {
    case MouseMode::kOrbit:
      camera_.orbit(dx, dy);
      break;
    case MouseMode::kPan:
      camera_.pan(dx, dy, window_height());
      break;
    case MouseMode::kGizmo:
      set_goal(session_->gizmo().drag_to(ray_at(x, y)));
      break;
    case MouseMode::kPull:
      session_->pull_to(ray_at(x, y));
      break;
    case MouseMode::kNone: {
      const bool over_view =
          x < view_width() && !(window_.imgui_started() && ImGui::GetIO().WantCaptureMouse);
      gizmo_state_.hovered = over_view && settings_.toggles.goal_gizmo
                                 ? session_->gizmo().pick(ray_at(x, y), session_->episode().goal(),
                                                          gizmo_metres_per_pixel())
                                 : GizmoHandle::kNone;
      break;
    }
  }
}

void App::on_scroll(double dy) {
  if (window_.imgui_started() && ImGui::GetIO().WantCaptureMouse) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window_.handle(), &x, &y);
  if (x >= view_width()) return;
  camera_.zoom(dy);
  // The cursor now points elsewhere in the pull's plane.
  if (mouse_ == MouseMode::kPull) session_->pull_to(ray_at(x, y));
}

}  // namespace

bool display_available() {
  for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* s = std::getenv(v);
    if (s && *s) return true;
  }
  return false;
}

int report_no_display() {
  std::cerr << "fingergait: no display (DISPLAY and WAYLAND_DISPLAY are unset), so no viewer; "
               "run headless with `fingergait run --task "
            << default_task_name() << "` (see fingergait run --help)\n";
  return 2;
}

int run_viewer(const ViewOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace fg::viewer
