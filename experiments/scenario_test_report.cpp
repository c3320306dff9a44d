// What `cohabit test` prints and the JUnit XML it writes (experiments/scenario_tests.h).
//
// The JUnit shape is the one CI systems (Jenkins, GitLab, GitHub actions) read: <testsuites>
// with the totals, a <testsuite> per file, a <testcase> per check, <failure message=...> on the
// failed ones and <skipped/> for a scenario without expectations, so that it shows in the CI's
// list rather than vanish.
#include <cstdio>
#include <string>

#include "experiments/scenario_tests.h"

namespace cohabit::experiments {

namespace {

/// `text` fit for XML text and attribute values: the five special characters escaped, and the
/// control characters XML 1.0 forbids replaced (a figure or a path could hold one).
std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += '?';
        else out += c;
    }
  }
  return out;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

std::string where(const ScenarioTestFile& file, const Check& c) {
  return file.path + ":" + std::to_string(c.bound.line) + ":" + std::to_string(c.bound.col);
}

/// "[agenda A1 seed 1] success-degree >= 0.999": a check's name, the same in every report.
std::string check_name(const ScenarioTestFile& file, const Check& c) {
  return "[" + file.runs[c.run].label + "] " + c.bound.figure + " " + c.verdict.bound;
}

}  // namespace

std::string check_line(const ScenarioTestFile& file, const Check& c) {
  std::string line = std::string(c.verdict.passed ? "PASS " : "FAIL ") + file.path + " [" + file.runs[c.run].label + "] " +
                     c.bound.figure + " " + c.verdict.measured + " " + c.verdict.bound;
  if (!c.verdict.passed && c.bound.line > 0) line += "  (expected at " + where(file, c) + ")";
  return line;
}

std::string junit_xml(const ScenarioTestReport& report) {
  std::size_t tests = 0;
  std::size_t skipped = 0;
  for (const ScenarioTestFile& f : report.files) {
    if (f.kind == ScenarioUnderTest::Kind::with_expectations) tests += f.checks.size();
    if (f.kind == ScenarioUnderTest::Kind::no_expectations) ++tests, ++skipped;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"cohabit test\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
         std::to_string(report.failed) + "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
         seconds_text(report.wall_seconds) + "\">\n";
  for (const ScenarioTestFile& f : report.files) {
    if (f.kind == ScenarioUnderTest::Kind::not_a_scenario) continue;
    const std::string suite = xml_escape(f.path);
    const std::string classname = xml_escape(f.name);
    if (f.kind == ScenarioUnderTest::Kind::no_expectations) {
      out += "  <testsuite name=\"" + suite + "\" tests=\"1\" failures=\"0\" skipped=\"1\" time=\"0.000\">\n";
      out += "    <testcase classname=\"" + classname + "\" name=\"no expectations\">\n";
      out += "      <skipped message=\"the scenario has no expect: section\"/>\n";
      out += "    </testcase>\n  </testsuite>\n";
      continue;
    }
    std::size_t failures = 0;
    for (const Check& c : f.checks) failures += c.verdict.passed ? 0 : 1;
    out += "  <testsuite name=\"" + suite + "\" tests=\"" + std::to_string(f.checks.size()) + "\" failures=\"" +
           std::to_string(failures) + "\" skipped=\"0\" time=\"" + seconds_text(f.seconds) + "\">\n";
    for (const Check& c : f.checks) {
      out += "    <testcase classname=\"" + classname + "\" name=\"" + xml_escape(check_name(f, c)) + "\"";
      if (c.verdict.passed) {
        out += "/>\n";
        continue;
      }
      const std::string message = c.bound.figure + " " + c.verdict.measured + ", expected " + c.verdict.bound;
      out += ">\n      <failure type=\"expectation\" message=\"" + xml_escape(message) + "\">" +
             xml_escape(where(f, c) + ": " + c.bound.figure + " measured " + c.verdict.measured + ", bound " +
                        c.verdict.bound + " [" + f.runs[c.run].label + "]") +
             "</failure>\n    </testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace cohabit::experiments
