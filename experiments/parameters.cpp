#include "experiments/parameters.h"

#include <charconv>
#include <nlohmann/json.hpp>

namespace cohabit::experiments {

std::string parameter_difference(const Parameters& here, const Parameters& there) {
  const auto value_in = [](const Parameters& list, const std::string& name) -> std::string {
    for (const Parameter& p : list)
      if (p.name == name) return p.value;
    return "(none)";
  };
  for (const Parameter& p : here)
    if (const std::string other = value_in(there, p.name); other != p.value)
      return p.name + ": " + p.value + " here, " + other + " in the folder";
  for (const Parameter& p : there)
    if (value_in(here, p.name) == "(none)") return p.name + ": (none) here, " + p.value + " in the folder";
  return "";
}

std::string parameter_text(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string parameter_text(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ",") + parameter_text(v);
  return out;
}

std::string parameter_text(const std::vector<std::string>& values) {
  std::string out;
  for (const std::string& v : values) out += (out.empty() ? "" : ",") + v;
  return out;
}

std::string parameters_json(const Parameters& parameters) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Parameter& p : parameters) j[p.name] = p.value;
  return j.dump(2) + "\n";
}

std::optional<Parameters> parse_parameters_json(const std::string& text, std::string& error) {
  try {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    if (!j.is_object()) throw nlohmann::json::type_error::create(302, "expected an object", nullptr);
    Parameters out;
    for (const auto& [name, value] : j.items()) out.push_back({name, value.get<std::string>()});
    return out;
  } catch (const nlohmann::json::exception& e) {
    error = std::string("not a parameter file: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace cohabit::experiments
