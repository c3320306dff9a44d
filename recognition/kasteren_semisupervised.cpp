// Counting on a few annotated days, then Baum-Welch on the rest (recognition/kasteren_semisupervised.h).
#include "recognition/kasteren_semisupervised.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "recognition/kasteren_discriminative.h"
#include "recognition/kasteren_selection.h"

namespace cohabit::recognition::kasteren {

SemiSupervisedEvaluation semi_supervised_leave_one_day_out(const Slices& slices, const SemiSupervisedOptions& options) {
  if (slices.days < 2) throw std::invalid_argument("leave one day out needs at least two days");
  if (options.labelled_days < 1 || options.labelled_days > slices.days - 1)
    throw std::invalid_argument("the labelled days must number from 1 to " + std::to_string(slices.days - 1));
  if (options.iterations < 0 || options.iterations > 1000)
    throw std::invalid_argument("the Baum-Welch iterations must number from 0 to 1000");
  if (options.inference == Inference::HsmmViterbi) throw std::invalid_argument("only Viterbi and forward filtering");
  const DayCounts counts(slices, options.features);
  SemiSupervisedEvaluation out;
  std::vector<Eigen::MatrixXi> counted, refined;
  for (int test = 0; test < slices.days; ++test) {
    std::vector<int> labelled;
    std::vector<FeatureMatrix> sequences;
    for (int k = 1; k < slices.days; ++k) {
      const int d = (test + k) % slices.days;
      if (static_cast<int>(labelled.size()) < options.labelled_days) labelled.push_back(d);
      sequences.push_back(counts.day(d));  // every training day, its label unused by EM
    }
    BernoulliHmm model = counts.model(labelled, options.features.counting);
    const auto confusion = [&](const BernoulliHmm& m) {
      return day_confusion(slices, test, counts.infer(m, test, options.inference));
    };
    counted.push_back(confusion(model));
    if (options.iterations > 0 && options.labelled_days < slices.days - 1) {
      BaumWelchOptions bw;
      bw.max_iterations = options.iterations;
      bw.prior = options.features.counting;
      baum_welch(model.hmm, model.emission, sequences, bw);
    }
    refined.push_back(confusion(model));
    FoldResult r;
    r.day = test;
    out.counted.folds.push_back(r);
    out.refined.folds.push_back(r);
  }
  out.counted.options = out.refined.options = options.features;
  out.counted.options.inference = out.refined.options.inference = options.inference;
  summarise(out.counted, counted);
  summarise(out.refined, refined);
  return out;
}

}  // namespace cohabit::recognition::kasteren
