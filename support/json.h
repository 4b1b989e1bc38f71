// kouxing's one JSON writer: documents built as nlohmann::ordered_json (Debian's
// nlohmann-json3-dev; members keep their order) and written in kouxing's layout, which every JSON
// output shares (phones, visemes, curves, the check report):
//   {
//     "scalar": 1,
//     "records": [
//       {"a": 1, "b": [0.5, 1]},
//       {"a": 2, "b": []}
//     ]
//   }
// The top-level object's members one a line; a member that is a list of objects (or empty) one
// object a line; everything else on one line with ", " and ": ". Strings are escaped by
// nlohmann-json (ill-formed UTF-8 becomes U+FFFD); numbers stored as floats print as the
// shortest text that reads back as the same float (as the CSV outputs print them), and NaN or
// infinity as null.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace kouxing::support {

using Json = nlohmann::ordered_json;

// One string as a JSON string literal.
std::string jsonString(std::string_view text);

// The document in kouxing's layout, ending in a newline.
std::string writeJson(const Json& document);

}  // namespace kouxing::support
