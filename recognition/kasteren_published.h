// The figures van Kasteren et al. published for House A (UbiComp 2008, Tables 2, 3 and 6, as the
// data's README gives them), so that every measurement can be printed beside the number it is
// compared with. Percent, 60 s slices, leave one day out, 8 classes with idle.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

/// One published pair of figures.
struct PublishedFigure {
  std::string_view model;  ///< "HMM" or "CRF"
  Representation representation;
  Inference inference;     ///< Viterbi = offline, Forward = online
  double timeslice;        ///< percent
  double class_accuracy;   ///< percent
};

/// Table 3 (offline) and Table 6 (online, change point + last only).
inline constexpr std::array<PublishedFigure, 10> kPublished{{
    {"HMM", Representation::Raw, Inference::Viterbi, 51.5, 49.2},
    {"HMM", Representation::ChangePoint, Inference::Viterbi, 80.0, 67.2},
    {"HMM", Representation::Last, Inference::Viterbi, 91.8, 71.2},
    {"HMM", Representation::ChangePointLast, Inference::Viterbi, 94.5, 79.4},
    {"HMM", Representation::ChangePointLast, Inference::Forward, 94.4, 73.3},
    {"CRF", Representation::Raw, Inference::Viterbi, 69.4, 44.6},
    {"CRF", Representation::ChangePoint, Inference::Viterbi, 89.4, 61.7},
    {"CRF", Representation::Last, Inference::Viterbi, 95.1, 63.2},
    {"CRF", Representation::ChangePointLast, Inference::Viterbi, 95.6, 70.8},
    {"CRF", Representation::ChangePointLast, Inference::Forward, 88.2, 61.0},
}};

/// Table 2: the HMM's per-class recall (change point + last, offline), in class order.
inline constexpr std::array<double, kClasses> kPublishedHmmRecall{60.9, 98.4, 83.9, 89.1, 99.4, 52.3, 78.4, 67.8};

/// The published figure of `model` for a representation and inference, if there is one.
[[nodiscard]] constexpr std::optional<PublishedFigure> published(std::string_view model, Representation r, Inference i) {
  for (const PublishedFigure& f : kPublished)
    if (f.model == model && f.representation == r && f.inference == i) return f;
  return std::nullopt;
}

}  // namespace cohabit::recognition::kasteren
