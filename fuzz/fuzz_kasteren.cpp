// libFuzzer harness: the van Kasteren House A reader (recognition/kasteren.h).
//
// The bytes are a data file: the first byte picks the format (even: sensorData.txt, with its Val
// column; odd: activitiesData.txt), the rest is the file's text. A parsed sensor file is also
// discretised into slices (with its rows as the activities too, whose IDs then mostly stay idle)
// when it spans at most kMaxDays days: the real data spans 28, and a longer span only costs
// memory in proportion (days x 1440 slices x 14 sensors), which is no bug to find.
// kasteren::DataError is the reader's documented answer to a bad file and is normal, and so is
// std::invalid_argument from discretise() (an unknown sensor ID, documented there); a crash, a
// sanitizer report or any other exception is a finding.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "recognition/kasteren.h"

namespace {
constexpr std::int64_t kMaxDays = 60;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace k = cohabit::recognition::kasteren;
  if (size == 0) return 0;
  const bool activities = (data[0] & 1) != 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    int declared = 0;
    if (activities) {
      (void)k::parse_activity_file(text, "activitiesData.txt", &declared);
      return 0;
    }
    k::HouseData house;
    house.sensors = k::parse_sensor_file(text, "sensorData.txt", &declared);
    house.activities = house.sensors;
    if (house.sensors.empty()) return 0;
    std::int64_t first = house.sensors.front().start;
    std::int64_t last = first;
    for (const k::Interval& iv : house.sensors) {
      first = std::min(first, iv.start);
      last = std::max(last, iv.end);
    }
    if (last - first > kMaxDays * 86400) return 0;
    const k::Slices slices = k::discretise(house);
    (void)k::feature_matrix(slices, k::EvaluationOptions{});
  } catch (const k::DataError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
