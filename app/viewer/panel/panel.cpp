#include "app/viewer/panel/panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <imgui.h>

#include "app/viewer/interaction/shortcuts.h"
#include "app/viewer/session/scene.h"

namespace fg::viewer {

namespace {

constexpr double kDeg = 180.0 / M_PI;

ImVec4 phase_color(Phase p) {
  switch (p) {
    case Phase::kApproach:
      return ImVec4(0.40f, 0.68f, 1.00f, 1);
    case Phase::kActuate:
      return ImVec4(1.00f, 0.62f, 0.22f, 1);
    case Phase::kRelease:
      return ImVec4(0.45f, 0.86f, 0.50f, 1);
  }
  return ImVec4(1, 1, 1, 1);
}

ImU32 to_u32(const Eigen::Vector4f& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3]));
}

const ImVec4 kDim(0.62f, 0.64f, 0.68f, 1);
const ImVec4 kErrorColor(1.0f, 0.45f, 0.40f, 1);
const ImVec4 kOkColor(0.55f, 0.90f, 0.55f, 1);
const ImVec4 kGoalColor(1.0f, 0.82f, 0.10f, 1);
const ImVec4 kCurrentColor(0.95f, 0.30f, 0.25f, 1);

// Grasp quality over the last seconds: the line, Qbar dashed, the phases as a strip below.
void quality_plot(const Session& s) {
  const auto& h = s.history();
  const double qbar = s.episode().controller_params().quality_target;
  double qmax = qbar * 1.6;
  for (const Sample& x : h) qmax = std::max(qmax, x.quality * 1.1);
  const float w = ImGui::GetContentRegionAvail().x, ht = 58.0f, strip = 6.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + w, p0.y + ht);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(24, 27, 33, 255), 3.0f);
  const double now = s.episode().sim().time();
  const double t0 = now - Session::kHistorySeconds;
  const auto X = [&](double t) {
    return p0.x + static_cast<float>((t - t0) / Session::kHistorySeconds) * w;
  };
  const auto Y = [&](double q) {
    return p1.y - strip - 3 - static_cast<float>(q / qmax) * (ht - strip - 8);
  };
  // Phase strip.
  for (size_t i = 0; i + 1 < h.size(); ++i) {
    const ImVec4 c = phase_color(h[i].phase);
    dl->AddRectFilled(ImVec2(X(h[i].time), p1.y - strip), ImVec2(X(h[i + 1].time) + 1, p1.y),
                      ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 0.8f)));
  }
  // Qbar, dashed.
  const float yq = Y(qbar);
  for (float x = p0.x; x < p1.x; x += 10)
    dl->AddLine(ImVec2(x, yq), ImVec2(std::min(x + 6, p1.x), yq), IM_COL32(255, 210, 30, 220),
                1.5f);
  std::vector<ImVec2> pts;
  pts.reserve(h.size());
  for (const Sample& x : h) pts.emplace_back(X(x.time), Y(x.quality));
  if (pts.size() >= 2)
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(120, 220, 255, 255), 0,
                    2.0f);
  char label[64];
  std::snprintf(label, sizeof label, "Qbar %.2f", qbar);
  dl->AddText(ImVec2(p1.x - ImGui::CalcTextSize(label).x - 4, yq - ImGui::GetTextLineHeight() - 1),
              IM_COL32(255, 210, 30, 255), label);
  std::snprintf(label, sizeof label, "%.2f", qmax);
  dl->AddText(ImVec2(p0.x + 4, p0.y + 2), IM_COL32(150, 155, 165, 255), label);
  ImGui::Dummy(ImVec2(w, ht));
}

// One horizontal bar per finger (and the palm) with its summed contact force.
void force_bars(const Session& s) {
  const Simulation& sim = s.episode().sim();
  const auto forces = sim.finger_forces();
  double palm = 0;
  for (const Contact& c : sim.contacts()) {
    if (c.finger == kPalm) palm += c.force.norm();
  }
  double fmax = 5.0;
  for (double f : forces) fmax = std::max(fmax, f);
  fmax = std::max(fmax, palm);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float w = ImGui::GetContentRegionAvail().x, row = ImGui::GetTextLineHeight() + 2,
              label_w = 62, value_w = 62;
  for (int f = 0; f <= kNumFingers; ++f) {
    const bool is_palm = f == kNumFingers;
    const double v = is_palm ? palm : forces[f];
    const ImVec2 p = ImGui::GetCursorScreenPos();
    dl->AddText(p, IM_COL32(210, 212, 218, 255), is_palm ? "palm" : kFingerNames[f]);
    const float bx = p.x + label_w, bw = w - label_w - value_w;
    dl->AddRectFilled(ImVec2(bx, p.y + 2), ImVec2(bx + bw, p.y + row - 3),
                      IM_COL32(40, 44, 52, 255), 2);
    const float fill = static_cast<float>(std::clamp(v / fmax, 0.0, 1.0)) * bw;
    if (fill > 0.5f)
      dl->AddRectFilled(ImVec2(bx, p.y + 2), ImVec2(bx + fill, p.y + row - 3),
                        to_u32(finger_color(is_palm ? kPalm : f)), 2);
    char text[32];
    std::snprintf(text, sizeof text, "%6.2f N", v);
    dl->AddText(ImVec2(bx + bw + 6, p.y), IM_COL32(210, 212, 218, 255), text);
    ImGui::Dummy(ImVec2(w, row));
  }
}

// The demo's progress: goals so far and how they ended, the time on this goal against the
// limit, and how long the object has been inside the success tolerance.
void demo_section(const Session& s, const DemoDriver& d) {
  const EvalParams& p = d.params();
  ImGui::Text("demo: goal %d", d.goals());
  ImGui::SameLine(120);
  ImGui::TextColored(kOkColor, "%d reached", d.reached());
  ImGui::SameLine();
  ImGui::TextColored(kDim, "%d timed out, %d drops", d.timed_out(), d.drops());
  ImGui::TextColored(kDim, "previous goal: %s", demo_event_name(d.last_event()));
  if (d.last_rotation_error() >= 0) {
    ImGui::SameLine();
    if (s.assets().task->goal_kind() == GoalKind::kAngle)
      ImGui::TextColored(kDim, "%.1f deg off", d.last_rotation_error() * kDeg);
    else
      ImGui::TextColored(kDim, "%.1f deg, %.1f mm off", d.last_rotation_error() * kDeg,
                         d.last_position_error() * 1e3);
  }
  char overlay[48];
  std::snprintf(overlay, sizeof overlay, "%.1f / %.0f s on this goal", d.seconds_on_goal(),
                p.seconds);
  ImGui::ProgressBar(static_cast<float>(std::clamp(d.seconds_on_goal() / p.seconds, 0.0, 1.0)),
                     ImVec2(-1, 0), overlay);
  if (d.seconds_held() > 0) {
    ImGui::TextColored(kOkColor, "inside the tolerance for %.2f / %.2f s", d.seconds_held(),
                       p.hold_seconds);
  } else if (s.assets().task->goal_kind() == GoalKind::kAngle) {
    ImGui::TextColored(kDim, "reached after %.2f s within %.1f deg", p.hold_seconds,
                       p.success_rotation * kDeg);
  } else {
    ImGui::TextColored(kDim, "reached after %.2f s within %.0f deg and %.0f mm", p.hold_seconds,
                       p.success_rotation * kDeg, p.success_position * 1e3);
  }
}

// The controller's phase: colour, time against T, why the last phase ended, cycles, holding.
void phase_section(const Session& s) {
  const Episode& ep = s.episode();
  const ControllerState& c = ep.controller();
  const ControllerParams& params = ep.controller_params();
  const Task& task = *s.assets().task;
  const ImVec4 pc = phase_color(c.phase);
  ImGui::TextColored(pc, "%s", phase_name(c.phase));
  ImGui::SameLine(84);
  // Time against T; holding (in release) has no time limit, so the bar just stays full.
  char overlay[48];
  if (c.holding) {
    std::snprintf(overlay, sizeof overlay, "holding %.2f s", c.time_in_phase);
  } else {
    std::snprintf(overlay, sizeof overlay, "%.2f / %.2f s", c.time_in_phase, params.max_phase_time);
  }
  const double fraction =
      c.holding ? 1.0 : std::clamp(c.time_in_phase / params.max_phase_time, 0.0, 1.0);
  // A darker fill of the phase colour keeps the light overlay text readable on both parts.
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImVec4(pc.x * 0.6f, pc.y * 0.6f, pc.z * 0.6f, 1));
  ImGui::ProgressBar(static_cast<float>(fraction), ImVec2(-1, 0), overlay);
  ImGui::PopStyleColor();
  ImGui::Text("ended by: %s",
              c.last_reason == TransitionReason::kNone ? "-" : reason_name(c.last_reason));
  ImGui::SameLine(220);
  ImGui::Text("cycles: %d", c.cycles);
  if (c.holding) {
    // Where the hand stopped: what a person compares with the ghost.
    const ObjectState now = s.episode().sim().object_state();
    const Goal& goal = s.episode().goal();
    if (task.goal_kind() == GoalKind::kAngle)
      ImGui::TextColored(kOkColor, "holding at goal, %.1f deg off",
                         task.rotation_error(now, goal) * kDeg);
    else
      ImGui::TextColored(kOkColor, "holding at goal, %.1f deg and %.1f mm off",
                         task.rotation_error(now, goal) * kDeg,
                         task.position_error(now, goal) * 1e3);
  } else if (const AngleGoalSpec* angle = task.angle_goal()) {
    ImGui::TextColored(kDim, "holds within %.1f deg of the goal", angle->tolerance * kDeg);
  } else if (const PoseGoalSpec* pose = task.pose_goal()) {
    ImGui::TextColored(kDim, "holds within %.0f deg and %.1f mm of the goal",
                       pose->tolerance_rotation * kDeg, pose->tolerance_position * 1e3);
  }
  if (ep.stats().dropped) {
    ImGui::TextColored(kErrorColor, "object dropped at %.2f s (Backspace resets)",
                       ep.stats().drop_time);
  }
  ImGui::TextColored(kDim, "driven by %s; Qbar %.2f", s.driver_label().c_str(),
                     params.quality_target);
}

}  // namespace

PanelRequests Panel::draw(Session& session, ViewToggles& toggles, const PanelStatus& st,
                          float window_width, float window_height) {
  PanelRequests req;
  ImGui::SetNextWindowPos(ImVec2(window_width - kWidth, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kWidth, window_height), ImGuiCond_Always);
  ImGui::Begin("fingergait", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
  const Simulation& sim = session.episode().sim();
  const SimClock& clock = *st.clock;
  const FrameTimes& ft = *st.times;

  ImGui::Text("fingergait");
  ImGui::SameLine();
  ImGui::TextColored(kDim, "%s task, %.2f s simulated", session.assets().task->name().c_str(),
                     sim.time());

  // Simulation controls: every button names its key.
  if (ImGui::Button(clock.paused() ? "Run (Space)" : "Pause (Space)", ImVec2(112, 0)))
    req.toggle_pause = true;
  ImGui::SameLine();
  if (ImGui::Button("Step (Right)")) req.single_step = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (Bksp)")) req.reset = true;
  if (ImGui::Button("Slower (-)")) req.slower = true;
  ImGui::SameLine();
  if (ImGui::Button("Faster (=)")) req.faster = true;
  ImGui::SameLine();
  ImGui::Text("x%g", clock.speed());
  ImGui::SameLine();
  ImGui::TextColored(kDim, "real time x%.2f", clock.real_time_factor());
  ImGui::TextColored(kDim, "frame %.1f ms: physics %.2f, scene %.1f, ui %.1f", ft.total, ft.physics,
                     ft.scene_build + ft.scene_render, ft.ui_build + ft.ui_render);

  if (ImGui::CollapsingHeader("Task and policy", ImGuiTreeNodeFlags_DefaultOpen)) {
    const std::string& current = session.assets().task->name();
    ImGui::SetNextItemWidth(80);
    if (ImGui::BeginCombo("task", current.c_str())) {
      for (const TaskEntry& t : registered_tasks()) {
        if (ImGui::Selectable(t.name, current == t.name) && current != t.name)
          req.switch_task = t.name;
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    policy_chooser(session, req);
  }

  if (ImGui::CollapsingHeader("Goal", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (goal_section(session)) req.random_goal = true;
    if (st.demo) demo_section(session, *st.demo);
  }

  if (ImGui::CollapsingHeader("Phase", ImGuiTreeNodeFlags_DefaultOpen)) phase_section(session);

  if (ImGui::CollapsingHeader("Grasp quality", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("Q %.3f", sim.grasp_quality());
    ImGui::SameLine(84);
    ImGui::TextColored(kDim, "max %.3f, %zu contacts, last 5 s",
                       session.episode().stats().max_grasp_quality, sim.contacts().size());
    quality_plot(session);
  }

  if (ImGui::CollapsingHeader("Contact forces", ImGuiTreeNodeFlags_DefaultOpen))
    force_bars(session);

  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("Contacts (C)", &toggles.contacts);
    ImGui::SameLine(142);
    ImGui::Checkbox("Forces (F)", &toggles.forces);
    ImGui::SameLine(256);
    ImGui::Checkbox("Gizmo (G)", &toggles.goal_gizmo);
    ImGui::Checkbox("Transparent (T)", &toggles.transparent_hand);
    ImGui::SameLine(142);
    ImGui::Checkbox("Shadows (S)", &toggles.shadows);
    ImGui::SameLine(256);
    ImGui::Checkbox("Help (F1)", &toggles.help);
    float scale_mm = static_cast<float>(toggles.force_scale * 1000);
    ImGui::SetNextItemWidth(110);
    if (ImGui::SliderFloat("mm/N", &scale_mm, 0.5f, 20.0f, "%.1f"))
      toggles.force_scale = scale_mm / 1000;
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (Ctrl+P)")) req.screenshot = true;
    const SimWarnings& w = sim.warnings();
    if (w.nan_resets || w.solver_messages || clock.dropped_steps()) {
      ImGui::TextColored(kDim, "warnings: %d NaN resets, %d solver msgs, %lld steps dropped",
                         w.nan_resets, w.solver_messages,
                         static_cast<long long>(clock.dropped_steps()));
    }
  }
  ImGui::End();
  return req;
}

void Panel::policy_chooser(Session& session, PanelRequests& req) {
  // The rest of the row, so the label stays visible when a scroll bar takes some width.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("policy").x -
                          ImGui::GetStyle().ItemInnerSpacing.x);
  const bool open = ImGui::BeginCombo("policy", session.driver_label().c_str());
  if (open) {
    // Training may have written a policy since the list was read.
    if (!policy_combo_open_) session.refresh_policy_files();
    if (ImGui::Selectable(Session::kFixedCycleLabel, !session.has_policy()) &&
        session.has_policy()) {
      req.choose_policy = true;
      req.policy_file.clear();
    }
    for (const std::string& name : session.policy_files()) {
      const bool running =
          session.has_policy() && session.policy_path() == session.policy_file_path(name);
      if (ImGui::Selectable(name.c_str(), running) && !running) {
        req.choose_policy = true;
        req.policy_file = name;
      }
    }
    if (session.policy_files().empty()) ImGui::TextDisabled("no files in <assets>/policies/");
    ImGui::EndCombo();
  }
  policy_combo_open_ = open;
  if (const PolicyFile* p = session.policy()) {
    ImGui::TextColored(kDim, "k-NN policy: %d states, k = %d, asks it every cycle",
                       p->policy.size(), p->policy.k());
    if (session.can_refine()) {
      // The planner searches the next cycle while this one runs; the view never waits for it.
      bool on = session.refine_enabled();
      if (ImGui::Checkbox("refine online", &on)) req.toggle_refine = true;
      ImGui::SameLine();
      const RefineParams& r = session.refine_params();
      ImGui::TextColored(kDim, "up to %d neighbours + %d x %d rollouts per cycle", r.neighbours,
                         r.generations, r.lambda);
      if (const CyclePlanner* planner = session.planner()) {
        const PlannerStats s = planner->stats();
        ImGui::Text("planner: %s, %.0f rollouts/s", s.planning ? "planning" : "ready",
                    s.rollouts_per_second);
        ImGui::Text("last plan %.3f vs stored %.3f (predicted objective)", s.planned_objective,
                    s.stored_objective);
        ImGui::Text("cycles %d: planned %d, stored better %d, fell back %d", s.cycles, s.planned,
                    s.stored_better, s.fell_back);
      }
    }
  }
  if (!session.policy_error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("policy not loaded: %s", session.policy_error().c_str());
    ImGui::PopStyleColor();
  }
}

bool Panel::goal_section(Session& session) {
  Episode& ep = session.episode();
  const Task& task = *session.assets().task;
  const Goal& goal = ep.goal();
  const ObjectState state = ep.sim().object_state();
  const AngleGoalSpec* angle_goal = task.angle_goal();
  const PoseGoalSpec* pose_goal = task.pose_goal();
  // Refresh the fields from the goal unless the user is typing in one.
  if (!editing_) {
    angle_deg_ = goal.angle * kDeg;
    const Eigen::AngleAxisd aa(goal.rotation);
    const Eigen::Vector3d rv = aa.axis() * aa.angle() * kDeg;
    for (int i = 0; i < 3; ++i) {
      pose_rotation_deg_[i] = static_cast<float>(rv[i]);
      pose_offset_mm_[i] = static_cast<float>(goal.offset[i] * 1000);
    }
  }
  Goal wanted = goal;
  bool apply = false;
  const double err = ep.task_error();
  if (angle_goal) {
    ImGui::TextColored(kGoalColor, "goal");
    ImGui::SameLine(84);
    ImGui::SetNextItemWidth(150);
    apply |= ImGui::InputDouble("deg##goal", &angle_deg_, 5, 45, "%.1f",
                                ImGuiInputTextFlags_EnterReturnsTrue);
    editing_ = ImGui::IsItemActive();
    wanted.angle = angle_deg_ / kDeg;
    ImGui::TextColored(kCurrentColor, "current");
    ImGui::SameLine(84);
    ImGui::Text("%.1f deg   error %.1f deg", state.angle * kDeg, err * kDeg);
    // A goal range of more than a turn (a jar lid) is easier to follow in turns.
    if (angle_goal->max - angle_goal->min > 2 * M_PI + 1e-9) {
      ImGui::SetCursorPosX(84);
      ImGui::TextColored(kDim, "goal %+.2f turns, current %+.2f turns", goal.angle / (2 * M_PI),
                         state.angle / (2 * M_PI));
    }
  } else {
    ImGui::TextColored(kGoalColor, "goal");
    ImGui::SameLine(84);
    ImGui::SetNextItemWidth(180);
    apply |= ImGui::InputFloat3("rot (deg)", pose_rotation_deg_, "%.1f",
                                ImGuiInputTextFlags_EnterReturnsTrue);
    const bool active = ImGui::IsItemActive();
    ImGui::SetCursorPosX(84);
    ImGui::SetNextItemWidth(180);
    apply |= ImGui::InputFloat3("offset (mm)", pose_offset_mm_, "%.1f",
                                ImGuiInputTextFlags_EnterReturnsTrue);
    editing_ = active || ImGui::IsItemActive();
    const Eigen::Vector3d rv(pose_rotation_deg_[0] / kDeg, pose_rotation_deg_[1] / kDeg,
                             pose_rotation_deg_[2] / kDeg);
    wanted.rotation = rv.norm() > 1e-12
                          ? Eigen::Quaterniond(Eigen::AngleAxisd(rv.norm(), rv.normalized()))
                          : Eigen::Quaterniond::Identity();
    wanted.offset =
        Eigen::Vector3d(pose_offset_mm_[0], pose_offset_mm_[1], pose_offset_mm_[2]) / 1000;
    // A face asked for by its label (Task::face_goal), as `--goal-face` does.
    if (task.face_count() > 0) {
      ImGui::TextColored(kGoalColor, "show face");
      for (int face = 1; face <= task.face_count(); ++face) {
        ImGui::SameLine(face == 1 ? 84.0f : 0.0f);
        const std::string label = std::to_string(face) + "##face";
        if (ImGui::Button(label.c_str())) {
          wanted.rotation = task.face_goal(face).rotation;
          apply = true;
        }
      }
    }
    ImGui::TextColored(kCurrentColor, "error");
    ImGui::SameLine(84);
    ImGui::Text("%.3f: %.1f deg, %.1f mm", err, task.rotation_error(state, goal) * kDeg,
                task.position_error(state, goal) * 1000);
  }
  if (apply) {
    try {
      session.set_goal(wanted);
      goal_message_ = "goal set";
      goal_error_ = false;
    } catch (const std::invalid_argument& e) {
      goal_message_ = std::string("goal refused: ") + e.what();
      goal_error_ = true;
    }
    editing_ = false;
  }
  const bool random = ImGui::Button("Random goal (R)");
  ImGui::SameLine();
  if (angle_goal) {
    ImGui::TextColored(kDim, "%.0f..%.0f deg; drag the marker", angle_goal->min * kDeg,
                       angle_goal->max * kDeg);
  } else if (pose_goal) {
    ImGui::TextColored(kDim, "hand frame, max %.0f deg, %.0f mm", pose_goal->max_rotation * kDeg,
                       pose_goal->max_offset * 1000);
  }
  if (!goal_message_.empty() && goal_error_) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", goal_message_.c_str());
    ImGui::PopStyleColor();
  }
  return random;
}

void Panel::forget_session() {
  goal_message_.clear();
  goal_error_ = false;
  editing_ = false;
  policy_combo_open_ = false;
}

void Panel::draw_help(ViewToggles& toggles, float view_width, float window_height) {
  if (!toggles.help) return;
  ImGui::SetNextWindowPos(ImVec2(view_width / 2, window_height / 2), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin("Shortcuts (F1 to close)", &toggles.help,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const Shortcut& s : shortcuts()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(kGoalColor, "%s", s.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.action);
    }
    ImGui::EndTable();
  }
  ImGui::TextColored(kDim, "Shortcuts are ignored while the panel has the keyboard or mouse.");
  ImGui::End();
}

}  // namespace fg::viewer
