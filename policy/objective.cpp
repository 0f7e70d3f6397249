#include "policy/objective.h"

#include "engine/json_reader.h"

namespace fg {

ObjectiveParams load_objective_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader o = root.at("objective");
  ObjectiveParams p;
  const JsonReader s = o.at("scales");
  p.approach = s.at("approach").number_in(0, 1e6);
  p.task = s.at("task").number_in(0, 1e6);
  p.quality = s.at("quality").number_in(0, 1e6);
  p.participation = s.at("participation").number_in(0, 1e6);
  p.release_wrench = s.at("release_wrench").number_in(0, 1e6);
  p.value = s.at("value").number_in(0, 1e6);
  p.effort = s.at("effort").number_in(0, 1e6);
  p.back_contact = s.at("back_contact").number_in(0, 1e6);
  p.drop = s.at("drop").number_in(0, 1e6);
  const JsonReader mask = o.at("participating_fingers");
  mask.expect_array_size(kNumFingers);
  for (int f = 0; f < kNumFingers; ++f) {
    if (!mask.at(f).raw().is_boolean()) mask.at(f).fail("expected true or false");
    p.participating[f] = mask.at(f).boolean();
  }
  p.force_epsilon = o.at("force_epsilon").number_in(1e-6, 100);
  return p;
}

double ObjectiveTerms::total() const {
  return approach + task + quality + participation + release_wrench + value + effort +
         back_contact + drop;
}

std::array<std::pair<const char*, double>, 9> ObjectiveTerms::named() const {
  return {{{"L0_approach", approach},
           {"LT_task", task},
           {"LQ_quality", quality},
           {"LP_participation", participation},
           {"Lw_release_wrench", release_wrench},
           {"LV_value", value},
           {"Lg_effort", effort},
           {"Lg_back_contact", back_contact},
           {"drop", drop}}};
}

}  // namespace fg
