// The one JSON writer and the one XML escaper (support/json.h, support/xml.h).
#include <gtest/gtest.h>

#include "support/json.h"
#include "support/xml.h"

namespace kouxing {
namespace {

TEST(Support, JsonInKouxingsLayout) {
  support::Json doc{{"fps", 30}, {"names", {"a", "b"}}, {"rows", support::Json::array()}, {"none", nullptr}};
  doc["rows"].push_back({{"t", 0}, {"v", {0.15f, 1.0f, 1e-05f}}, {"ok", true}});
  doc["rows"].push_back({{"t", 33}, {"v", support::Json::array()}, {"ok", false}});
  EXPECT_EQ(support::writeJson(doc),
            "{\n  \"fps\": 30,\n  \"names\": [\"a\", \"b\"],\n  \"rows\": [\n"
            "    {\"t\": 0, \"v\": [0.15, 1, 1e-05], \"ok\": true},\n    {\"t\": 33, \"v\": [], \"ok\": false}\n  ],\n"
            "  \"none\": null\n}\n");
  support::Json empty{{"cases", support::Json::array()}, {"nan", std::nan("")}};
  EXPECT_EQ(support::writeJson(empty), "{\n  \"cases\": [\n  ],\n  \"nan\": null\n}\n");
}

TEST(Support, JsonStringsAreEscapedAndIllFormedBytesReplaced) {
  EXPECT_EQ(support::jsonString("a\"b\\c\nd\te\x01"), "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
  EXPECT_EQ(support::jsonString("中\xff"), "\"中\xef\xbf\xbd\"");  // U+FFFD
}

TEST(Support, XmlEscapesWhatXmlCannotHold) {
  EXPECT_EQ(support::escapeXml("<a & \"b\">\n"), "&lt;a &amp; &quot;b&quot;&gt;&#10;");
  EXPECT_EQ(support::escapeXml("x\x01y\xffz中"), "x\xef\xbf\xbdy\xef\xbf\xbdz中");
}

}  // namespace
}  // namespace kouxing
