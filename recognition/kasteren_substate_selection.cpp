// Two-stage nested selection of a class split; see the header for the loop.
#include "recognition/kasteren_substate_selection.h"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace cohabit::recognition::kasteren {

std::vector<std::vector<int>> substate_split_grid() {
  std::vector<std::vector<int>> grid;
  grid.emplace_back(kClasses, 1);
  for (int k = 0; k < kClasses; ++k) {
    std::vector<int> split(kClasses, 1);
    split[static_cast<std::size_t>(k)] = 2;
    grid.push_back(split);
  }
  grid.emplace_back(kClasses, 2);
  return grid;
}

std::string describe_split(const std::vector<int>& split) {
  const auto all = [&](int n) {
    for (const int c : split)
      if (c != n) return false;
    return !split.empty();
  };
  if (all(1)) return "1 substate per class";
  if (all(2)) return "2 for every class";
  int twos = 0;
  int which = -1;
  bool others_one = true;
  for (std::size_t k = 0; k < split.size(); ++k) {
    if (split[k] == 2) {
      ++twos;
      which = static_cast<int>(k);
    } else if (split[k] != 1) {
      others_one = false;
    }
  }
  if (split.size() == static_cast<std::size_t>(kClasses) && twos == 1 && others_one)
    return "2 for " + class_names()[static_cast<std::size_t>(which)];
  std::string s;
  for (std::size_t k = 0; k < split.size(); ++k) s += (k ? "," : "") + std::to_string(split[k]);
  return s;
}

NestedSubstateEvaluation nested_substates(const Slices& slices, const NestedSubstateOptions& options) {
  if (slices.days < 3) throw std::invalid_argument("nested selection needs at least three days");
  if (options.splits.empty()) throw std::invalid_argument("nested substate selection needs at least one split");
  for (const EvaluationOptions& c : options.features.grid)
    if (c.inference == Inference::HsmmViterbi)
      throw std::invalid_argument("nested substate selection takes no HSMM candidate");
  std::vector<SubstateOptions> splits;
  for (const std::vector<int>& s : options.splits) {
    SubstateOptions so;
    so.substates = s;
    so.iterations = options.iterations;
    (void)substate_counts(so);  // refuses a bad split or iteration count before any work
    splits.push_back(so);
  }
  const Inference inference = options.features.inference;
  if (inference == Inference::HsmmViterbi) throw std::invalid_argument("nested substate selection decodes no HSMM");

  NestedSubstateEvaluation out;
  out.features = nested_leave_one_day_out(slices, options.features);
  // Feature matrices by feature key: the folds mostly choose the same few configurations.
  std::map<FeatureKey, FeatureMatrix> matrices;
  const auto matrix = [&](const EvaluationOptions& c) -> const FeatureMatrix& {
    auto it = matrices.find(feature_key(c));
    if (it == matrices.end()) it = matrices.emplace(feature_key(c), feature_matrix(slices, c)).first;
    return it->second;
  };
  const auto infer = [&](const FeatureMatrix& x, const EvaluationOptions& c, const SubstateOptions& split,
                         const std::vector<int>& train, int day) {
    const SubstateModel model = train_substates(slices, x, train, c.counting, split);
    const auto first = static_cast<Eigen::Index>(slices.day_begin(day));
    const auto length = static_cast<Eigen::Index>(slices.day_length(day));
    return infer_classes(model, x.middleRows(first, length), inference);
  };

  std::vector<Eigen::MatrixXi> confusions;
  for (int outer = 0; outer < slices.days; ++outer) {
    const EvaluationOptions& chosen = out.features.chosen[static_cast<std::size_t>(outer)];
    const FeatureMatrix& x = matrix(chosen);
    const std::vector<int> pool = all_days_but(slices, outer);
    const auto [best, best_score] = best_by_inner_folds(
        slices, outer, pool, splits.size(), options.features.timeslice_weight, options.features.observer,
        [&](std::size_t k, const std::vector<int>& train, int inner) { return infer(x, chosen, splits[k], train, inner); });
    if (options.features.observer) options.features.observer(outer, outer, pool);
    confusions.push_back(day_confusion(slices, outer, infer(x, chosen, splits[best], pool, outer)));
    FoldResult r;
    r.day = outer;
    out.evaluation.folds.push_back(r);
    out.split.push_back(options.splits[best]);
    out.inner_score.push_back(best_score);
  }
  out.evaluation.options = out.features.evaluation.options;
  summarise(out.evaluation, confusions);
  return out;
}

}  // namespace cohabit::recognition::kasteren
