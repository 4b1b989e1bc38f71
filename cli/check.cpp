// kouxing check: the scripted regression over phoneme cases (pipeline/check.h; docs/formats.md):
// its options, the report printed, the JSON and JUnit reports and updated goldens written.
#include "pipeline/check.h"

#include <iostream>

#include "cli/common.h"

namespace kouxing::cli {

namespace {

const char* kCheckHelp =
    "usage: kouxing check CASES.yaml [--update] [--table F.yaml] [--head HEAD.glb] [--rig RIG.yaml]\n"
    "                     [--rate S] [--voice espeak[+VARIANT]] [--json REPORT.json] [--junit REPORT.xml]\n"
    "\n"
    "Scripted regression over phoneme cases. Each case has an input (text, syllables FILE or\n"
    "textgrid FILE), options (rate, coart, fps, jaw, lips) and expectations: visemes (the class\n"
    "sequence without pauses), closes (lip_close reaches 0.95 inside every listed phone), closed\n"
    "(the posed lips touch, aperture <= 0, inside every listed phone), leads (a control already at a\n"
    "value at a phone's onset), range (a control within [min, max] at a phone's centre), wider (the\n"
    "mouth wider at one phone than at another), rest (every control back near 0 in long pauses),\n"
    "golden (curves equal a CSV file within a tolerance; --update rewrites it), lips (measures of the\n"
    "posed lips at a phone's centre within ranges, in W0 or mm: width, aperture, protrusion,\n"
    "protrusion_lower, jaw, protrusion_gain, largest_gap_mm, lip_teeth_mm, round_ratio), sealed (the\n"
    "lips sealed corner to corner on at least two frames), ordered (a measure ordered across phones).\n"
    "Prints PASS/FAIL per case with the reason, exits 1 when a case fails. Format: docs/formats.md.\n"
    "  --rate S    the pace of the cases that set none (default 4.5 syllables a second)\n"
    "  --voice espeak[+VARIANT]  text cases timed as espeak-ng speaks them (as phones --voice\n"
    "              espeak), at each case's pace; a golden holds the duration model's timing, so\n"
    "              its case is skipped (SKIP). A case the voice cannot speak fails.\n";

}  // namespace

int cmdCheck(const Args& a) {
  if (a.help) return std::cout << kCheckHelp, 0;
  if (a.positional.size() != 1) throw UsageError("check takes one cases file");
  const std::string casesPath = a.positional[0];
  pipeline::CheckOptions options;
  options.rate = rateOption(a);
  options.voice = voiceOptions(a, "none");
  options.assets = assetPaths(a);
  options.update = a.options.count("--update") > 0;
  pipeline::CheckReport report;
  try {
    report = pipeline::runChecks(casesPath, options);
  } catch (const speech::UnknownVoice& e) {
    throw UsageError(std::string("--voice: ") + e.what());
  }
  for (const auto& [path, text] : report.goldens) emit(path, text);
  for (const auto& r : report.cases) {
    std::cout << (!r.skipped.empty() ? "SKIP  " : r.failures.empty() ? "PASS  " : "FAIL  ") << r.name << "\n";
    if (!r.skipped.empty()) std::cout << "        " << r.skipped << "\n";
    for (const auto& f : r.failures) std::cout << "        " << f << "\n";
  }
  const int skipped = report.skipped();
  std::cout << report.passed() << " passed, " << report.failed() << " failed"
            << (skipped ? ", " + std::to_string(skipped) + " skipped" : "") << "\n";
  if (auto json = option(a, "--json")) emit(json, pipeline::checkReportJson(report));
  if (auto junit = option(a, "--junit")) emit(junit, pipeline::checkReportJunit(report, casesPath));
  return report.failed() ? kExitSomeFailed : 0;
}

}  // namespace kouxing::cli
