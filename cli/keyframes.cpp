// kouxing keyframes: a sheet like Zhou & Wang's (2008) figure 7 (pipeline/keyframes.h): its
// options, the limits said in the options' terms, the PNG written.
#include "pipeline/keyframes.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "cli/common.h"
#include "export/solve.h"
#include "render/png.h"

namespace kouxing::cli {

namespace {

const char* kKeyframesHelp =
    "usage: kouxing keyframes TEXT|- -o SHEET.png [--size WxH] [--frame mouth|face|head]\n"
    "                        [--background RRGGBB] [--coart METHOD] [--table F.yaml] [--jaw A] [--lips A]\n"
    "                        [--head HEAD.glb] [--rig RIG.yaml] [--compare arkit|vrm]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "Key frames of a sentence, as in the paper's figure 7: one column per syllable, at the moment\n"
    "in its vowel where the lips are least like rest (the largest sum of the changes in aperture,\n"
    "mouth width and upper-lip protrusion, in mm, sampled every 5 ms); the front view above the\n"
    "side view, the syllable (tone-numbered pinyin) and the phone at that moment with its time\n"
    "underneath. --size is one view's size (default 240x180); --frame mouth (default) frames\n"
    "the lips. `kouxing keyframes 中国科大 --rate 2` is the paper's figure. A sheet holds at most\n"
    "100 syllables and 16384 px across.\n"
    "  --compare S  the front view as kouxing poses it above the front view as S's named shapes\n"
    "              show it (arkit: ARKit's 52, vrm: VRM's vowels; assets/shapes.yaml), their weights\n"
    "              solved from the posed head as `kouxing export` solves them, and what they miss\n"
    "              at the lip and jaw landmarks (mm, root mean square) under each column\n";

}  // namespace

int cmdKeyframes(const Args& a) {
  if (a.help) return std::cout << kKeyframesHelp, 0;
  const auto out = option(a, "-o");
  if (!out) throw UsageError("keyframes needs -o SHEET.png");
  requirePng(*out);
  if (option(a, "--view")) throw UsageError("keyframes always shows the front view above the side view");
  Args withSize = a;
  if (!option(a, "--size")) withSize.options["--size"] = "240x180";
  pipeline::Picture picture = pictureOptions(withSize, "mouth");
  const auto options = coartOptions(a);
  const auto table = loadVisemeTable(a);
  const auto phones = voicedTrack(a);
  if (phones.syllables.empty()) throw BadInput("keyframes: the input has no syllable");
  // A sheet is a column a syllable: a limit on both, said before any picture is drawn.
  const long long sheetWidth =
      static_cast<long long>(picture.options.size.width) * static_cast<long long>(phones.syllables.size());
  if (phones.syllables.size() > pipeline::kMaxSheetSyllables || sheetWidth > pipeline::kMaxSheetWidth)
    throw BadInput("keyframes: a sheet holds at most " + std::to_string(pipeline::kMaxSheetSyllables) +
                   " syllables and " + std::to_string(pipeline::kMaxSheetWidth) + " px across; the input has " +
                   std::to_string(phones.syllables.size()) + " syllables (" + std::to_string(sheetWidth) +
                   " px at --size " + std::to_string(picture.options.size.width) + "x" +
                   std::to_string(picture.options.size.height) + "): split the text or make --size smaller");
  const muscle::FaceModel model = loadFaceModel(a);
  const auto keys = pipeline::keyFrames(phones, table, options, model);
  std::vector<pipeline::SheetRow> rows;
  std::optional<exporting::ShapeSolver> solver;
  if (const auto compare = option(a, "--compare")) {
    const auto set = exporting::shapeSetNamed(*compare);
    if (!set || *set == exporting::ShapeSet::Oculus) throw UsageError("--compare takes arkit or vrm");
    const exporting::ShapeTable shapes = pipeline::loadShapeTable(assetPaths(a), table);
    solver.emplace(model, shapes[*set]);
    const std::string name = *set == exporting::ShapeSet::Arkit ? "ARKit" : "VRM";
    rows.push_back({render::View::Front, [&](const pipeline::KeyFrame& k) { return model.deform(k.controls); }, {}});
    rows.push_back({render::View::Front,
                    [&](const pipeline::KeyFrame& k) {
                      return exporting::offsetHead(model.rest(), solver->offsetsOf(solver->solve(k.controls).weights));
                    },
                    [&, name](const pipeline::KeyFrame& k) {
                      return name + " misses " + support::fixed3(solver->solve(k.controls).rmsMm).substr(0, 4) + " mm";
                    }});
  }
  render::Image sheet;
  try {
    sheet = pipeline::keyframeSheet(keys, model, picture, rows);
  } catch (const Error& e) {
    throw BadInput("keyframes: " + e.message());
  }
  emit(out, render::encodePng(sheet));
  std::cerr << "kouxing: " << shown(*out) << ": " << keys.size() << " key frames\n";
  return 0;
}

}  // namespace kouxing::cli
