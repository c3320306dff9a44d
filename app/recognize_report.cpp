// Printing the House A figures beside the published ones (app/recognize_report.h).
#include "app/recognize_report.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "recognition/kasteren_published.h"

namespace cohabit::app {

namespace {

namespace ka = recognition::kasteren;

const std::vector<std::string>& short_names() {
  static const std::vector<std::string> names{"idle", "leave", "toilet", "shower", "bed", "breakf", "dinner", "drink"};
  return names;
}

std::string published_percent(double p) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%5.1f%%", p);
  return buf;
}

std::string signed_points(double points) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%+.2f", points);
  return buf;
}

std::string pair_cells(const ka::Evaluation* ev) {
  // Two decimals: one slice of the 40 004 is 0.0025 points, and some margins are a few hundredths.
  const auto two = [](double fraction) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * fraction);
    return std::string(buf);
  };
  if (ev == nullptr) return pad("-", 10, true) + pad("-", 8, true);
  return pad(two(ev->timeslice_accuracy), 10, true) + pad(two(ev->class_accuracy), 8, true);
}

}  // namespace

std::string percent(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%5.1f%%", 100.0 * fraction);
  return buf;
}

std::string pad(const std::string& s, std::size_t width, bool right) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

void print_published_comparison(std::ostream& out, const std::vector<OfflineOnline>& ours) {
  constexpr std::size_t kLabel = 54;
  out << "\nagainst the published figures (van Kasteren et al., UbiComp 2008, Tables 3 and 6; change point + last):\n"
      << pad("", kLabel) << pad("offline (Viterbi)", 18, true) << "   " << pad("online (forward filtering)", 26, true)
      << '\n'
      << pad("", kLabel) << pad("timeslice", 10, true) << pad("class", 8, true) << "   " << pad("timeslice", 18, true)
      << pad("class", 8, true) << '\n';
  for (const char* model : {"HMM", "CRF"}) {
    const auto off = ka::published(model, ka::Representation::ChangePointLast, ka::Inference::Viterbi);
    const auto on = ka::published(model, ka::Representation::ChangePointLast, ka::Inference::Forward);
    out << pad(std::string("published ") + model, kLabel) << pad(published_percent(off->timeslice), 10, true)
        << pad(published_percent(off->class_accuracy), 8, true) << "   " << pad(published_percent(on->timeslice), 18, true)
        << pad(published_percent(on->class_accuracy), 8, true) << '\n';
  }
  for (const OfflineOnline& o : ours)
    out << pad("ours: " + o.label, kLabel) << pair_cells(o.offline) << "   " << pad("", 8) << pair_cells(o.online) << '\n';
  // The verdict on each figure, against the published HMM, for every row of ours.
  const auto hmm_off = *ka::published("HMM", ka::Representation::ChangePointLast, ka::Inference::Viterbi);
  const auto hmm_on = *ka::published("HMM", ka::Representation::ChangePointLast, ka::Inference::Forward);
  out << "points against the published HMM (offline timeslice, class; online timeslice, class):\n";
  for (const OfflineOnline& o : ours) {
    out << "  " << pad(o.label, kLabel - 2);
    bool all = o.offline != nullptr && o.online != nullptr;
    const auto cell = [&](const ka::Evaluation* ev, double ts, double cl) {
      if (ev == nullptr) {
        out << "      -      -";
        return;
      }
      const double dts = 100.0 * ev->timeslice_accuracy - ts;
      const double dcl = 100.0 * ev->class_accuracy - cl;
      all = all && dts >= 0.0 && dcl >= 0.0;
      out << pad(signed_points(dts), 7, true) << pad(signed_points(dcl), 7, true);
    };
    cell(o.offline, hmm_off.timeslice, hmm_off.class_accuracy);
    out << "   ";
    cell(o.online, hmm_on.timeslice, hmm_on.class_accuracy);
    out << (all ? "   all four at or above" : "   not all four") << '\n';
  }
}

void print_recall_table(std::ostream& out, const std::vector<OfflineOnline>& ours) {
  constexpr std::size_t kLabel = 54;
  out << "\nper-class recall (slices of each annotated class inferred correctly), beside the paper's Table 2:\n"
      << pad("", kLabel);
  for (const std::string& s : short_names()) out << pad(s, 7, true);
  out << pad("class", 8, true) << '\n' << pad("published HMM, offline (Table 2)", kLabel);
  double mean = 0.0;
  for (const double r : ka::kPublishedHmmRecall) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f", r);
    out << pad(buf, 7, true);
    mean += r / static_cast<double>(ka::kPublishedHmmRecall.size());
  }
  out << pad(published_percent(mean), 8, true) << '\n';
  const auto row = [&](const std::string& label, const ka::Evaluation& ev) {
    out << pad(label, kLabel);
    for (const double r : ev.per_class) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.1f", 100.0 * r);
      out << pad(std::isnan(r) ? "-" : buf, 7, true);
    }
    out << pad(percent(ev.class_accuracy), 8, true) << '\n';
  };
  for (const OfflineOnline& o : ours) {
    if (o.offline != nullptr) row(o.label + ", offline", *o.offline);
    if (o.online != nullptr) row(o.label + ", online", *o.online);
  }
}

void print_confusion(std::ostream& out, const ka::Evaluation& ev, const std::string& title) {
  out << "\nconfusion matrix, " << title << " (rows: annotated, columns: inferred; slices of all " << ev.folds.size()
      << " test days)\n";
  std::string line = pad("", 18);
  for (const std::string& s : short_names()) line += pad(s, 7, true);
  out << line << pad("slices", 8, true) << pad("accuracy", 10, true) << '\n';
  for (int c = 0; c < ka::kClasses; ++c) {
    line = pad(ka::class_names()[static_cast<std::size_t>(c)], 18);
    for (int p = 0; p < ka::kClasses; ++p) line += pad(std::to_string(ev.confusion(c, p)), 7, true);
    const double acc = ev.per_class[static_cast<std::size_t>(c)];
    out << line << pad(std::to_string(ev.confusion.row(c).sum()), 8, true)
        << pad(std::isnan(acc) ? "-" : percent(acc), 10, true) << '\n';
  }
  out << "timeslice accuracy " << percent(ev.timeslice_accuracy) << ", class accuracy " << percent(ev.class_accuracy)
      << '\n';
}

}  // namespace cohabit::app
