// Pinyin text: segmentation, tones, erhua, errors with columns.
#include <gtest/gtest.h>

#include "frontend/errors.h"
#include "test_data.h"

using kouxing::InputError;
using kouxing::test::frontend;
using kouxing::test::pinyin;

TEST(PinyinText, ToneNumbersJoinedOrSpaced) {
  EXPECT_EQ(pinyin("zhong1guo2"), "zhong1 guo2");
  EXPECT_EQ(pinyin("zhong1 guo2"), "zhong1 guo2");
  EXPECT_EQ(pinyin("Zhong1Guo2"), "zhong1 guo2");
}

TEST(PinyinText, ToneMarksNfcAndNfdGiveTheSameAsNumbers) {
  EXPECT_EQ(pinyin("zhōngguó"), "zhong1 guo2");
  EXPECT_EQ(pinyin("zho\u0304nggu\u00f3"), "zhong1 guo2");
  EXPECT_EQ(pinyin("zho\u0304nggu\u006f\u0301"), "zhong1 guo2");
  EXPECT_EQ(pinyin("Běijīng"), "bei3 jing1");
}

TEST(PinyinText, ApostropheRuleSeparatesXianFromXiAn) {
  EXPECT_EQ(pinyin("xian1"), "xian1");
  EXPECT_EQ(pinyin("xi1'an1"), "xi1 an1");
  EXPECT_EQ(pinyin("Xī'ān"), "xi1 an1");
  EXPECT_EQ(pinyin("xī’ān"), "xi1 an1");
  EXPECT_EQ(pinyin("pi'ao"), "pi5 ao5");
  EXPECT_EQ(pinyin("piao"), "piao5");
  // no apostrophe: a non-first syllable never starts with a, o, e
  EXPECT_EQ(pinyin("fangan"), "fan5 gan5");
  EXPECT_EQ(pinyin("fang'an"), "fang5 an5");
  EXPECT_EQ(pinyin("tiananmen"), "tian5 an5 men5");  // no other split exists
  EXPECT_EQ(pinyin("tian'anmen"), "tian5 an5 men5");
}

TEST(PinyinText, UmlautSpellings) {
  EXPECT_EQ(pinyin("nü3"), "nv3");
  EXPECT_EQ(pinyin("nv3"), "nv3");
  EXPECT_EQ(pinyin("nu:3"), "nv3");
  EXPECT_EQ(pinyin("lüè"), "lve4");
  EXPECT_EQ(pinyin("ju2"), "ju2");
}

TEST(PinyinText, NeutralToneAsFiveOrNoDigit) {
  EXPECT_EQ(pinyin("ma5"), "ma5");
  EXPECT_EQ(pinyin("ma"), "ma5");
  EXPECT_EQ(pinyin("ma0"), "ma5");
  EXPECT_EQ(pinyin("peng2you"), "peng2 you5");
}

TEST(PinyinText, Erhua) {
  EXPECT_EQ(pinyin("huār"), "hua1r");
  EXPECT_EQ(pinyin("hua1r"), "hua1r");
  EXPECT_EQ(pinyin("huar1"), "hua1r");
  EXPECT_EQ(pinyin("wanr2"), "wan2r");
  EXPECT_EQ(pinyin("hua1 r5"), "hua1r");  // CC-CEDICT style
  EXPECT_EQ(pinyin("er4"), "er4");        // er itself is a syllable
  EXPECT_EQ(pinyin("yidianr"), "yi5 dian5r");
}

TEST(PinyinText, SyllabicNasalsStandAlone) {
  EXPECT_EQ(pinyin("ng4"), "ng4");
  EXPECT_EQ(pinyin("m2"), "m2");
  EXPECT_EQ(pinyin("hm"), "hm5");
}

TEST(PinyinText, PunctuationBecomesPauses) {
  auto u = frontend().analyse("ni3 hao3, shi4jie4. zai4 jian4");
  ASSERT_EQ(u.syllables.size(), 6u);
  EXPECT_EQ(u.syllables[1].pauseAfter, kouxing::frontend::Pause::Comma);
  EXPECT_EQ(u.syllables[3].pauseAfter, kouxing::frontend::Pause::Sentence);
  EXPECT_EQ(u.syllables[5].pauseAfter, kouxing::frontend::Pause::None);
}

// An illegal syllable is an error naming it and its column.
TEST(PinyinText, IllegalSyllableErrorNamesItAndItsColumn) {
  try {
    frontend().analyse("zhong1 guo2 ja3 ren2");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 13);
    EXPECT_NE(std::string(e.what()).find("'ja'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("j, q, x"), std::string::npos) << e.what();
  }
  try {
    frontend().analyse("ni3\nhao3 xyz");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 6);
  }
  EXPECT_THROW(frontend().analyse("zhōng1guó"), InputError);  // a tone mark and a tone number
}

TEST(PinyinText, LatinWordsInHanTextAreSkippedWithAWarning) {
  auto u = frontend().analyse("我爱DNA和你");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written), "wo3 ai4 he2 ni3");
  ASSERT_EQ(u.warnings.size(), 1u);
  EXPECT_EQ(u.warnings[0].column, 3);
  EXPECT_NE(u.warnings[0].message.find("dna"), std::string::npos);
}

TEST(PinyinText, MixedHanAndPinyin) {
  EXPECT_EQ(pinyin("我爱Běijīng"), "wo3 ai4 bei3 jing1");
  EXPECT_EQ(pinyin("我爱bei3jing1"), "wo3 ai4 bei3 jing1");
}

TEST(PinyinText, ToneLessLatinThatSpellsPinyinIsAWordInHanText) {
  // English words that happen to spell pinyin (sentences of our own): skipped with a warning,
  // so that the syllable count does not depend on the spelling
  auto u = frontend().analyse("他喜欢banana和mango");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Neutral), "ta1 xi3 huan5 he2");
  EXPECT_EQ(u.warnings.size(), 2u);
  // without Han characters the same letters are toneless pinyin
  EXPECT_EQ(pinyin("banana"), "ba5 na5 na5");
}

TEST(PinyinText, LatinWordsInHanTextCanBeSpelled) {
  // --latin spell: each letter by its Mandarin name, a digit as its numeral (sentences of our own)
  using kouxing::frontend::Frontend;
  using kouxing::frontend::LatinWords;
  const Frontend speller(kouxing::frontend::Lexicon::fromBytes(
                             kouxing::test::readFile(std::string(KOUXING_TEST_DATA_DIR) + "/lexicon.bin")),
                         LatinWords::Spell);
  auto u = speller.analyse("他的USB坏了");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written),
            "ta1 de5 you1 ai2 si5 bi4 huai4 le5");
  EXPECT_TRUE(u.warnings.empty());
  EXPECT_EQ(u.syllables[2].text, "U");
  EXPECT_EQ(u.syllables[2].column, 3);
  // a Latin word that spells pinyin is spelled too: it is not pinyin in Han text
  u = speller.analyse("我买了mango和mp4");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written),
            "wo3 mai3 le5 ai2 mu5 ei1 en1 ji4 ou1 he2 ai2 mu5 pi4 si4");
  // skipping (the default) drops the same words with a warning each
  u = frontend().analyse("他的USB坏了");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written), "ta1 de5 huai4 le5");
  EXPECT_EQ(u.warnings.size(), 1u);
  // a letter with a diacritic, or one beyond the 26, is spelled as its plain letters, with a
  // warning at its place (issue 20: é and ß had been dropped without a word)
  u = speller.analyse("中café国");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written),
            "zhong1 xi1 ei1 ai2 fu5 yi4 guo2");
  ASSERT_EQ(u.warnings.size(), 1u);
  EXPECT_EQ(u.warnings[0].column, 5);
  EXPECT_EQ(u.syllables[5].text, "é");
  u = speller.analyse("中ß国");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, kouxing::frontend::ToneKind::Written),
            "zhong1 ai2 si5 ai2 si5 guo2");
  EXPECT_EQ(u.warnings.size(), 1u);
  // pinyin input is still pinyin, never spelled
  EXPECT_EQ(
      kouxing::frontend::formatPinyin(speller.analyse("ni3 hao3").syllables, kouxing::frontend::ToneKind::Written),
      "ni3 hao3");
}
