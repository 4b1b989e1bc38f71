// The Python module `kouxing` over the public API (include/kouxing/kouxing.h): phones, curves and
// measures as NumPy arrays with their names, a rendered frame as an image array, and a sentence
// into a video. kouxing::Error becomes kouxing.Error (a ValueError) with its kind, input, line
// and column.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "kouxing/kouxing.h"

namespace py = pybind11;

namespace {

// The default assets, loaded on first use and kept (they are read-only and shared); a table,
// head or data folder of the caller's own loads its own.
std::shared_ptr<const kouxing::Assets> assetsFor(const std::string& table, const std::string& head,
                                                 const std::string& rig) {
  static std::mutex mutex;
  static std::shared_ptr<const kouxing::Assets> defaults;
  if (table.empty() && head.empty() && rig.empty()) {
    std::lock_guard lock(mutex);
    if (!defaults) defaults = std::make_shared<const kouxing::Assets>();
    return defaults;
  }
  kouxing::AssetOptions o;
  o.table = table, o.head = head, o.rig = rig;
  return std::make_shared<const kouxing::Assets>(o);
}

// The face beyond speech (blinks, gaze, head, brows): on unless `still`; `seed` picks its
// performance (the library's default 1).
struct Life {
  bool still = false;
  std::uint64_t seed = 1;
};

kouxing::Options optionsOf(std::optional<double> rate, int fps, std::optional<std::string> voice,
                           const std::string& coarticulation, Life life = {}) {
  kouxing::Options o;
  o.rate = rate, o.fps = fps, o.voice = std::move(voice), o.coarticulation = coarticulation;
  o.still = life.still, o.seed = life.seed;
  return o;
}

// Curves and measures: a frames × columns float32 array with the column names and frame times.
struct Table {
  std::vector<std::string> names;
  py::array_t<float> values;
  py::array_t<int> timesMs;
  int fps = 0;
};

Table tableOf(std::vector<std::string> names, const std::vector<int>& times, const std::vector<float>& values,
              int fps) {
  Table t;
  const auto frames = static_cast<py::ssize_t>(times.size()), columns = static_cast<py::ssize_t>(names.size());
  t.values = py::array_t<float>({frames, columns});
  std::copy(values.begin(), values.end(), t.values.mutable_data());
  t.timesMs = py::array_t<int>(frames);
  std::copy(times.begin(), times.end(), t.timesMs.mutable_data());
  t.names = std::move(names);
  t.fps = fps;
  return t;
}

py::array_t<std::uint8_t> imageArray(const kouxing::Image& image) {
  py::array_t<std::uint8_t> a({image.height, image.width, 4});
  std::copy(image.rgba.begin(), image.rgba.end(), a.mutable_data());
  return a;
}

kouxing::PictureOptions pictureOf(int width, int height, const std::string& view, const std::string& frame) {
  kouxing::PictureOptions p;
  p.width = width, p.height = height, p.view = view, p.frame = frame;
  return p;
}

}  // namespace

PYBIND11_MODULE(kouxing, m) {
  m.doc() = "kouxing (口型): Mandarin text to a speaking 3D head";
  m.attr("__version__") = kouxing::version();
  static py::exception<kouxing::Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const kouxing::Error& e) {
      static const char* kinds[] = {"input", "argument", "data", "voice", "limit", "internal"};
      auto value = py::reinterpret_steal<py::object>(PyObject_CallFunction(error.ptr(), "s", e.what()));
      value.attr("kind") = kinds[static_cast<int>(e.kind())];
      value.attr("input") = e.input();
      value.attr("line") = e.line();
      value.attr("column") = e.column();
      value.attr("message") = e.message();
      PyErr_SetObject(error.ptr(), value.ptr());
    }
  });

  py::class_<Table>(m, "Table", "Rows a frame; columns named. Acts as its NumPy array.")
      .def_readonly("names", &Table::names)
      .def_readonly("values", &Table::values)
      .def_readonly("times_ms", &Table::timesMs)
      .def_readonly("fps", &Table::fps)
      .def_property_readonly("shape", [](const Table& t) { return t.values.attr("shape"); })
      .def("__array__", [](const Table& t, py::args) { return t.values; })
      .def("__len__", [](const Table& t) { return t.values.shape(0); })
      .def("__getitem__",
           [](const Table& t, const std::string& name) -> py::object {
             for (std::size_t i = 0; i < t.names.size(); ++i)
               if (t.names[i] == name) return t.values[py::make_tuple(py::slice(0, t.values.shape(0), 1), i)];
             throw py::key_error(name);
           })
      .def("__repr__", [](const Table& t) {
        return "<kouxing.Table " + std::to_string(t.values.shape(0)) + " frames × " + std::to_string(t.names.size()) +
               " (" + (t.names.empty() ? "" : t.names.front()) + ", …)>";
      });

  m.def("controls", &kouxing::Assets::controlNames, "The face's controls, in the order of curves' columns.");
  m.def(
      "phones",
      [](const std::string& text, std::optional<double> rate, std::optional<std::string> voice) {
        py::list out;
        for (const auto& p : kouxing::phones(*assetsFor("", "", ""), text, optionsOf(rate, 30, voice, "cohen-massaro")))
          out.append(py::make_tuple(p.ipa, p.startMs, p.endMs, p.syllable, p.pinyin));
        return out;
      },
      py::arg("text"), py::arg("rate") = py::none(), py::arg("voice") = py::none(),
      "The timed phones: (ipa, start_ms, end_ms, syllable, pinyin) each; a pause has ipa ''.");
  m.def(
      "curves",
      [](const std::string& text, int fps, std::optional<double> rate, std::optional<std::string> voice,
         const std::string& table, const std::string& coarticulation, bool still, std::uint64_t seed) {
        const auto c = kouxing::curves(*assetsFor(table, "", ""), text,
                                       optionsOf(rate, fps, voice, coarticulation, {still, seed}));
        return tableOf(c.controls, c.timesMs, c.values, c.fps);
      },
      py::arg("text"), py::arg("fps") = 30, py::arg("rate") = py::none(), py::arg("voice") = py::none(),
      py::arg("table") = "", py::arg("coarticulation") = "cohen-massaro", py::arg("still") = false, py::arg("seed") = 1,
      "The control curves (frames × controls), as `kouxing curves` prints them: speech's, then the "
      "blinks', gaze's, brows' and head's (all 0 when still; seed picks another performance of them).");
  m.def(
      "measure",
      [](const std::string& text, int fps, std::optional<double> rate, std::optional<std::string> voice,
         const std::string& table, const std::string& head, const std::string& rig) {
        const auto r =
            kouxing::measure(*assetsFor(table, head, rig), text, optionsOf(rate, fps, voice, "cohen-massaro"));
        return tableOf(r.names, r.timesMs, r.values, fps);
      },
      py::arg("text"), py::arg("fps") = 30, py::arg("rate") = py::none(), py::arg("voice") = py::none(),
      py::arg("table") = "", py::arg("head") = "", py::arg("rig") = "",
      "The lips measured per frame in mm (aperture, width, protrusions, jaw), as `kouxing measure`.");
  m.def(
      "render",
      [](const std::string& text, std::optional<int> frame, std::optional<double> atMs, int width, int height,
         const std::string& view, const std::string& framing, bool still, std::uint64_t seed) {
        const auto& assets = *assetsFor("", "", "");
        const auto c =
            kouxing::curves(assets, text, optionsOf(std::nullopt, 30, std::nullopt, "cohen-massaro", {still, seed}));
        std::size_t index = c.frames() / 2;
        if (frame) index = static_cast<std::size_t>(std::max(0, *frame));
        if (atMs) index = static_cast<std::size_t>(std::max(0.0, *atMs) * c.fps / 1000);
        kouxing::Engine engine(assets, pictureOf(width, height, view, framing));
        return imageArray(engine.render(c, index));
      },
      py::arg("text"), py::arg("frame") = py::none(), py::arg("at_ms") = py::none(), py::arg("width") = 640,
      py::arg("height") = 480, py::arg("view") = "front", py::arg("frame_on") = "portrait", py::arg("still") = false,
      py::arg("seed") = 1,
      "One frame of the sentence (the middle one unless frame or at_ms says) as a height × width × 4 "
      "RGBA array.");
  m.def(
      "say",
      [](const std::string& text, const std::string& path, std::optional<double> rate, std::optional<std::string> voice,
         int fps, int width, int height, const std::string& view, const std::string& framing, bool still,
         std::uint64_t seed) {
        kouxing::Engine engine(*assetsFor("", "", ""), pictureOf(width, height, view, framing));
        py::gil_scoped_release release;
        engine.say(text, path, optionsOf(rate, fps, voice, "cohen-massaro", {still, seed}));
      },
      py::arg("text"), py::arg("path"), py::arg("rate") = py::none(), py::arg("voice") = py::none(),
      py::arg("fps") = 30, py::arg("width") = 640, py::arg("height") = 480, py::arg("view") = "front",
      py::arg("frame_on") = "portrait", py::arg("still") = false, py::arg("seed") = 1,
      "The sentence as a video with speech (.mp4) or a folder/ of PNG frames.");
}
