// kouxing's JSON layout over nlohmann::ordered_json (support/json.h).
#include "support/json.h"

#include <cmath>

#include "support/numbers.h"

namespace kouxing::support {

std::string jsonString(std::string_view text) {
  return Json(std::string(text)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

namespace {

std::string inlineValue(const Json& v) {
  if (v.is_object()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      out += (first ? "" : ", ") + jsonString(key) + ": " + inlineValue(value);
      first = false;
    }
    return out + "}";
  }
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + inlineValue(v[i]);
    return out + "]";
  }
  if (v.is_string()) return jsonString(v.get_ref<const std::string&>());
  if (v.is_number_float()) {
    // kouxing's numbers are floats: the double holds one exactly, printed as the float's shortest
    const double d = v.get<double>();
    return std::isfinite(d) ? shortest(static_cast<float>(d)) : "null";
  }
  return v.dump();  // integers, booleans, null
}

bool oneALine(const Json& v) {
  if (!v.is_array()) return false;
  for (const auto& item : v)
    if (!item.is_object()) return false;
  return true;  // a list of records, or an empty list
}

}  // namespace

std::string writeJson(const Json& document) {
  if (!document.is_object()) return inlineValue(document) + "\n";
  std::string out = "{";
  bool first = true;
  for (const auto& [key, value] : document.items()) {
    out += std::string(first ? "" : ",") + "\n  " + jsonString(key) + ": ";
    first = false;
    if (oneALine(value)) {
      out += "[";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += std::string(i ? "," : "") + "\n    " + inlineValue(value[i]);
      out += "\n  ]";
    } else {
      out += inlineValue(value);
    }
  }
  return out + "\n}\n";
}

}  // namespace kouxing::support
