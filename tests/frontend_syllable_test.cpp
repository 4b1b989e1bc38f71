// The syllable inventory and single-syllable parsing.
#include <gtest/gtest.h>

#include <set>

#include "frontend/phones.h"
#include "frontend/syllable.h"

using namespace kouxing::frontend;

TEST(Inventory, HasAboutFourHundredTenBasesAllLegalAndDistinct) {
  auto inv = syllableInventory();
  EXPECT_GE(inv.size(), 405u);
  EXPECT_LE(inv.size(), 425u);
  std::set<std::string> spellings;
  for (const auto& b : inv) {
    EXPECT_TRUE(isLegal(b.initial, b.final));
    EXPECT_TRUE(spellings.insert(spell(b.initial, b.final)).second) << spell(b.initial, b.final);
  }
}

TEST(Inventory, EverySyllableRoundTripsWithEveryToneAndErhua) {
  int checked = 0;
  for (const auto& b : syllableInventory()) {
    for (std::uint8_t tone = 1; tone <= 5; ++tone) {
      for (bool erhua : {false, true}) {
        // e + r would read as the syllable er; er and the syllabic nasals take no r-colouring
        if (erhua && (b.final == Final::ER || b.final == Final::M || b.final == Final::N || b.final == Final::NG ||
                      (b.initial == Initial::None && b.final == Final::E)))
          continue;
        Syllable s{b.initial, b.final, tone, erhua};
        for (const std::string& text : {toNumbered(s, true), toNumbered(s, false), toMarked(s)}) {
          auto back = parseSyllable(text);
          ASSERT_TRUE(back.has_value()) << text;
          EXPECT_EQ(*back, s) << text;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(Inventory, ToneMarksAndToneNumbersAgree) {
  EXPECT_EQ(parseSyllable("zhōng"), parseSyllable("zhong1"));
  EXPECT_EQ(parseSyllable("lǜ"), parseSyllable("lv4"));
  EXPECT_EQ(parseSyllable("lǜ"), parseSyllable("lu:4"));
  EXPECT_EQ(parseSyllable("lǜ"), parseSyllable("lü4"));
  EXPECT_EQ(parseSyllable("guò"), parseSyllable("guo4"));
  EXPECT_EQ(parseSyllable("ma"), parseSyllable("ma5"));
  EXPECT_EQ(parseSyllable("ma0"), parseSyllable("ma5"));
  EXPECT_EQ(parseSyllable("ZHŌNG"), parseSyllable("zhong1"));
  // NFD: o + combining macron
  EXPECT_EQ(parseSyllable("zho\u0304ng"), parseSyllable("zhong1"));
  EXPECT_EQ(parseSyllable("lu\u0308\u0300"), parseSyllable("lv4"));
  EXPECT_EQ(parseSyllable("huār"), parseSyllable("hua1r"));
  EXPECT_EQ(parseSyllable("huār"), parseSyllable("huar1"));
}

TEST(Inventory, MarkPlacementFollowsTheOrthography) {
  EXPECT_EQ(toMarked({Initial::L, Final::IOU, 4, false}), "liù");
  EXPECT_EQ(toMarked({Initial::G, Final::UEI, 4, false}), "guì");
  EXPECT_EQ(toMarked({Initial::H, Final::AO, 3, false}), "hǎo");
  EXPECT_EQ(toMarked({Initial::D, Final::OU, 1, false}), "dōu");
  EXPECT_EQ(toMarked({Initial::N, Final::VE, 4, false}), "nüè");
  EXPECT_EQ(toMarked({Initial::J, Final::V, 1, false}), "jū");
}

// One example of every class of illegal combination, with the reason named.
TEST(Inventory, EveryClassOfIllegalCombinationIsRejected) {
  struct Case {
    const char* text;
    const char* reason;
  };
  const Case cases[] = {
      {"ja1", "j, q, x"},
      {"qong2", "j, q, x"},
      {"xe4", "j, q, x"},  // palatals need i/ü
      {"gi1", "g, k, h"},
      {"kü4", "g, k, h"},
      {"hian2", "g, k, h"},  // velars never before i/ü
      {"zia1", "medials i or ü"},
      {"shü1", "medials i or ü"},
      {"rian2", "medials i or ü"},
      {"bü4", "b, p, m, f"},
      {"fua1", "b, p, m, f"},
      {"muo2", "b, p, m, f"},  // labials
      {"dü4", "d, t"},
      {"tüe2", "d, t"},
      {"ber2", "er takes no initial"},
      {"bm1", "syllabic nasals"},
      {"xyz", "not a pinyin"},
      {"zhong7", "1 to 5"},
      {"zho1ng", "end"},
  };
  for (const auto& c : cases) {
    std::string why;
    EXPECT_FALSE(parseSyllable(c.text, &why).has_value()) << c.text;
    EXPECT_NE(why.find(c.reason), std::string::npos) << c.text << ": " << why;
  }
}

TEST(Inventory, SpellingRules) {
  EXPECT_EQ(spell(Initial::None, Final::IOU), "you");
  EXPECT_EQ(spell(Initial::None, Final::UEI), "wei");
  EXPECT_EQ(spell(Initial::None, Final::VAN), "yuan");
  EXPECT_EQ(spell(Initial::L, Final::IOU), "liu");
  EXPECT_EQ(spell(Initial::D, Final::UEN), "dun");
  EXPECT_EQ(spell(Initial::Q, Final::VN), "qun");
  EXPECT_EQ(spell(Initial::N, Final::V), "nü");
  EXPECT_EQ(spell(Initial::N, Final::V, true), "nv");
  // lue and nue are accepted as ASCII stand-ins for lüe and nüe
  EXPECT_EQ(parseSyllable("lue4"), parseSyllable("lüe4"));
}

TEST(Phones, DecompositionWithIpaAndApicalVowels) {
  auto names = [](const char* text) {
    std::string out;
    for (const auto& p : syllablePhones(*parseSyllable(text))) out += std::string(ipa(p.phone)) + " ";
    return out;
  };
  EXPECT_EQ(names("zhong1"), "ʈʂ ʊ ŋ ");
  EXPECT_EQ(names("guo2"), "k w o ");
  EXPECT_EQ(names("zi3"), "ts ɿ ");
  EXPECT_EQ(names("shi4"), "ʂ ʅ ");
  EXPECT_EQ(names("xi1"), "ɕ i ");
  EXPECT_EQ(names("jiao4"), "tɕ j ɑ u̯ ");
  EXPECT_EQ(names("yue4"), "ɥ ɛ ");
  EXPECT_EQ(names("er2"), "ɚ ");
  EXPECT_EQ(names("wan2r"), "w a ɚ̯ ");  // erhua drops the coda n
  EXPECT_EQ(names("kuai4"), "kʰ w a i̯ ");
}

TEST(Phones, RolesAreInitialMedialNucleusCoda) {
  auto p = syllablePhones(*parseSyllable("xiang3"));
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].role, PhoneRole::Initial);
  EXPECT_EQ(p[1].role, PhoneRole::Medial);
  EXPECT_EQ(p[2].role, PhoneRole::Nucleus);
  EXPECT_EQ(p[3].role, PhoneRole::Coda);
}
