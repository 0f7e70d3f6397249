#pragma once
// Growing a cycle library (policy/acting/cycle_library.h; `train --library BASE`, beyond the
// paper). Every cycle an episode runs is a true record of what those poses do from that state, so
// the library needs no teacher to label it: it starts from the cycles of the base policy's stored
// actions and of the pipelined planner, then runs rounds of episodes with the library itself,
// each adding its cycles where the library's own choices lead (as dataset aggregation does,
// Ross et al. 2011, but with the outcomes the episodes measured instead of searched labels).
//
// A run is a list of stages (base, planner, round 1 … round N); each stage's goals depend only
// on (seed, stage), and its records are in goal order whatever the thread count, so a run is
// deterministic and resumes after its last finished stage.

#include <cstdint>
#include <memory>
#include <string>

#include "engine/assets.h"
#include "policy/acting/cycle_library.h"
#include "policy/formats/policy_file.h"
#include "policy/measuring/evaluation.h"
#include "policy/task_sections.h"

namespace fg {

/// The outcome of one stage, for the log.
struct LibraryStage {
  std::string name;
  int goals = 0;
  /// Success over the goals not met at the start, and drops.
  double success_rate_nontrivial = -1;
  int drops = 0;
  /// Records the stage added, and wall seconds.
  int records = 0;
  double seconds = 0;
};

/// Runs the stages of growing a library on top of `base`'s k-NN stored actions (`base` must
/// have no library of its own).
class LibraryTrainer {
 public:
  /// `assets`, `base` must outlive the trainer; `refine` is the planner stage's search.
  /// The evaluation's settings, the controller and the planner's setup come from `sections`, the
  /// task's sections as loaded with the assets.
  LibraryTrainer(const Assets& assets, const TaskSections& sections, const PolicyFile& base,
                 LibraryTrainingParams params, RefineParams refine, int threads, uint64_t seed);
  /// As above, reading the task file's sections first (callers with only the assets).
  LibraryTrainer(const Assets& assets, const PolicyFile& base, LibraryTrainingParams params,
                 RefineParams refine, int threads, uint64_t seed);
  /// Number of stages: base, planner, the rounds, the sequential rounds, the tight ones, then
  /// the pushed ones.
  int stages() const {
    return 2 + params_.rounds + params_.sequential_rounds + params_.tight_rounds +
           params_.pushed_rounds;
  }
  /// "base", "planner", "round N", "sequential round N", "tight round N", "pushed round N".
  std::string stage_name(int stage) const;
  /// The policy a run starts from: the base with an empty library scored by `library`.
  PolicyFile start(const CycleLibraryParams& library) const;
  /// Runs stage `stage` and adds its records to `policy`'s library.
  LibraryStage run_stage(int stage, PolicyFile& policy) const;

 private:
  /// The stage's goals in sequences of goals_per_sequence on `assets` (the trainer's, or the
  /// tight rounds' copy), the sequences in parallel; each goal's cycles go to `recorded`, in
  /// goal order.
  std::vector<GoalResult> run_sequences(const Assets& assets, const std::vector<Goal>& goals,
                                        const PolicyFile& policy, const EvalParams& eval,
                                        std::vector<std::vector<CycleRecord>>& recorded) const;

  const Assets& assets_;
  /// The assets with the task's hold at tight_hold, for the tight rounds (null without any).
  std::shared_ptr<const Assets> tight_assets_;
  TaskSections sections_;
  const PolicyFile& base_;
  LibraryTrainingParams params_;
  RefineParams refine_;
  int threads_;
  uint64_t seed_;
};

/// One CSV row per stage: stage,goals,success_rate_nontrivial,drops,records,seconds.
std::string library_stages_csv(const std::vector<LibraryStage>& stages);

}  // namespace fg
