// The scripted regression: a cases file of phoneme cases (docs/formats.md, "Check cases") run
// against a viseme table and a head, case by case, with a report a test engineer reads, or a CI
// reads as JSON or JUnit XML.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/assets.h"
#include "speech/voice.h"

namespace kouxing::pipeline {

struct CheckOptions {
  double rate = 4.5;                          // the pace of the cases that set none
  std::optional<speech::VoiceOptions> voice;  // text cases in the voice's timing (goldens skipped)
  AssetPaths assets;    // the table (instead of the cases file's own), the head and rig the lips pose
  bool update = false;  // goldens are rewritten (CheckReport::goldens), not compared
};

struct CaseReport {
  std::string name;
  std::vector<std::string> failures;  // none: it passed
  std::string skipped;                // why it was not run (empty: it was)
};

struct CheckReport {
  std::vector<CaseReport> cases;
  // With `update`: each golden's path and its new contents, for the caller to write.
  std::vector<std::pair<std::string, std::string>> goldens;
  int passed() const;
  int failed() const;
  int skipped() const;
};

// Runs every case of the file at `casesPath`, whose inputs and goldens are found beside it. What
// the file gets wrong (its schema, an unknown phone or control, an input that does not parse) is
// an Error placed in it; a case whose expectations fail is a failure in the report, and a case
// the voice cannot speak too.
CheckReport runChecks(const std::string& casesPath, const CheckOptions& options);

// The report as JSON ({"cases": [{"name", "pass", "skipped"?, "failures"}], "passed", "failed",
// "skipped"}) and as a JUnit XML test suite (`casesPath`'s stem as the cases' class name).
std::string checkReportJson(const CheckReport& report);
std::string checkReportJunit(const CheckReport& report, const std::string& casesPath);

}  // namespace kouxing::pipeline
