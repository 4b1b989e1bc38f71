// Han → pinyin: polyphones in context, neutral tones, erhua, normalisation, numbers, sandhi.
#include <gtest/gtest.h>

#include "frontend/errors.h"
#include "frontend/simplify.h"
#include "test_data.h"

using kouxing::frontend::ToneKind;
using kouxing::test::frontend;
using kouxing::test::pinyin;

TEST(Han, TheMustShowSentence) { EXPECT_EQ(pinyin("中国科大"), "zhong1 guo2 ke1 da4"); }

// The polyphones the issue names, each in context (written tones).
TEST(Han, PolyphonesInContext) {
  const std::pair<const char*, const char*> cases[] = {
      {"银行", "yin2 hang2"},
      {"行走", "xing2 zou3"},
      {"行长", "hang2 zhang3"},
      {"银行行长在行走", "yin2 hang2 hang2 zhang3 zai4 xing2 zou3"},
      {"重庆", "chong2 qing4"},
      {"重要", "zhong4 yao4"},
      {"音乐", "yin1 yue4"},
      {"快乐", "kuai4 le4"},
      {"还书", "huan2 shu1"},
      {"还是", "hai2 shi4"},
      {"我去图书馆还书", "wo3 qu4 tu2 shu1 guan3 huan2 shu1"},
      {"睡觉", "shui4 jiao4"},
      {"觉得", "jue2 de5"},
      {"长大", "zhang3 da4"},
      {"长城", "chang2 cheng2"},
      {"一会儿", "yi2 hui4r"},
      {"地方", "di4 fang5"},
      {"的确", "di2 que4"},
      {"目的", "mu4 di4"},
      {"为了", "wei4 le5"},
      {"因为", "yin1 wei4"},
      {"和平", "he2 ping2"},
      {"暖和", "nuan3 huo5"},
      {"便宜", "pian2 yi5"},
      {"方便", "fang1 bian4"},
      {"朝阳", "zhao1 yang2"},
      {"朝代", "chao2 dai4"},
      {"了解", "liao3 jie3"},
      {"好了", "hao3 le5"},
      {"参差", "cen1 ci1"},
      {"什么", "shen2 me5"},
      {"这个地方的确是目的地", "zhe4 ge4 di4 fang5 di2 que4 shi4 mu4 di4 di4"},
      {"他长大了想去长城", "ta1 zhang3 da4 le5 xiang3 qu4 chang2 cheng2"},
  };
  for (auto [text, expected] : cases) EXPECT_EQ(pinyin(text), expected) << text;
}

TEST(Han, NeutralTonesAndParticles) {
  EXPECT_EQ(pinyin("朋友"), "peng2 you5");
  EXPECT_EQ(pinyin("东西"), "dong1 xi5");
  EXPECT_EQ(pinyin("时候"), "shi2 hou5");
  EXPECT_EQ(pinyin("我们的桌子"), "wo3 men5 de5 zhuo1 zi5");
  EXPECT_EQ(pinyin("电子"), "dian4 zi3");  // not a suffix: listed exception
  EXPECT_EQ(pinyin("他跑得很快"), "ta1 pao3 de5 hen3 kuai4");
  EXPECT_EQ(pinyin("慢慢地走"), "man4 man4 de5 zou3");
  EXPECT_EQ(pinyin("看着我"), "kan4 zhe5 wo3");
}

TEST(Han, Erhua) {
  EXPECT_EQ(pinyin("玩儿"), "wan2r");
  EXPECT_EQ(pinyin("一点儿"), "yi4 dian3r");
  EXPECT_EQ(pinyin("女儿"), "nv3 er2");  // a real syllable, not erhua
  auto u = frontend().analyse("哪儿");
  ASSERT_EQ(u.syllables.size(), 1u);
  EXPECT_TRUE(u.syllables[0].syllable.erhua);
  EXPECT_EQ(u.syllables[0].text, "哪儿");
}

TEST(Han, TraditionalAndFullWidthAreNormalised) {
  EXPECT_EQ(pinyin("銀行"), "yin2 hang2");
  EXPECT_EQ(pinyin("中國科學技術大學"), "zhong1 guo2 ke1 xue2 ji4 shu4 da4 xue2");
  EXPECT_EQ(pinyin("ｚｈｏｎｇ１ｇｕｏ２"), "zhong1 guo2");
  EXPECT_EQ(pinyin("你好，世界！"), "ni3 hao3, shi4 jie4.");
}

TEST(Han, TraditionalTextIsReadAsItsOwnCharactersSay) {
  // OpenCC's phrases (與時俱進, not ICU's 与时具进) and characters (爲, which Unihan gives no
  // simplified variant); a character that simplification merges keeps its own reading (sentences
  // of our own)
  EXPECT_EQ(pinyin("我們要與時俱進"), "wo3 men5 yao4 yu3 shi2 ju4 jin4");
  EXPECT_EQ(pinyin("他們以服務爲本"), "ta1 men5 yi3 fu2 wu4 wei2 ben3");
  EXPECT_EQ(pinyin("儘管下雨，他還是盡力了"), "jin3 guan3 xia4 yu3, ta1 hai2 shi4 jin4 li4 le5");
  EXPECT_EQ(pinyin("她的頭髮很長"), "ta1 de5 tou2 fa5 hen3 chang2");
  // readings of the 2013 standard, not older ones (迹 ji4, not the 1983 dictionary's ji1)
  EXPECT_EQ(pinyin("紙上的筆跡"), "zhi3 shang4 de5 bi3 ji4");
  EXPECT_EQ(pinyin("他甚至不知道"), "ta1 shen4 zhi4 bu4 zhi1 dao5");
}

TEST(Han, NumbersThroughIcuSpellOut) {
  EXPECT_EQ(pinyin("2008年"), "er4 ling2 ling2 ba1 nian2");
  EXPECT_EQ(pinyin("2008"), "liang3 qian1 ling2 ba1");
  EXPECT_EQ(pinyin("3.14"), "san1 dian3 yi1 si4");
  EXPECT_EQ(pinyin("50%"), "bai3 fen1 zhi1 wu3 shi2");
  EXPECT_EQ(pinyin("第2名"), "di4 er4 ming2");
  EXPECT_EQ(pinyin("2个"), "liang3 ge4");
  EXPECT_EQ(pinyin("110"), "yi4 bai3 yi1 shi2");
  EXPECT_EQ(pinyin("1,000"), "yi4 qian1");
}

TEST(Han, SandhiOfYiAndBu) {
  EXPECT_EQ(pinyin("一个"), "yi2 ge4");
  EXPECT_EQ(pinyin("一天"), "yi4 tian1");
  EXPECT_EQ(pinyin("一年"), "yi4 nian2");
  EXPECT_EQ(pinyin("一起"), "yi4 qi3");
  EXPECT_EQ(pinyin("第一"), "di4 yi1");
  EXPECT_EQ(pinyin("十一"), "shi2 yi1");
  EXPECT_EQ(pinyin("一"), "yi1");
  EXPECT_EQ(pinyin("看一看"), "kan4 yi5 kan4");
  EXPECT_EQ(pinyin("不是"), "bu2 shi4");
  EXPECT_EQ(pinyin("不好"), "bu4 hao3");
  EXPECT_EQ(pinyin("是不是"), "shi4 bu5 shi4");
  EXPECT_EQ(pinyin("一个", ToneKind::Citation), "yi1 ge4");
  EXPECT_EQ(pinyin("不是", ToneKind::Citation), "bu4 shi4");
}

TEST(Han, YiAsAnOrdinalNameKeepsItsTone) {
  // a number naming a place in an order: yī (sentences of our own)
  EXPECT_EQ(pinyin("他在上海一中读书"), "ta1 zai4 shang4 hai3 yi1 zhong1 du2 shu1");
  EXPECT_EQ(pinyin("一月三号"), "yi1 yue4 san1 hao4");
  EXPECT_EQ(pinyin("一月份很冷"), "yi1 yue4 fen4 hen3 leng3");
  EXPECT_EQ(pinyin("坐一号线"), "zuo4 yi1 hao4 xian4");
  EXPECT_EQ(pinyin("一楼有商店"), "yi1 lou2 you3 shang1 dian4");
  EXPECT_EQ(pinyin("他上一年级"), "ta1 shang4 yi1 nian2 ji2");
  EXPECT_EQ(pinyin("一审判决"), "yi1 shen3 pan4 jue2");
  // a count keeps its sandhi, also before a word that starts with a head's character
  EXPECT_EQ(pinyin("一年"), "yi4 nian2");
  EXPECT_EQ(pinyin("等了一中午"), "deng3 le5 yi4 zhong1 wu3");
  EXPECT_EQ(pinyin("一个月"), "yi2 ge4 yue4");
  // channels and entrances (sentences of our own)
  EXPECT_EQ(pinyin("晚上看中央一台"), "wan3 shang5 kan4 zhong1 yang1 yi1 tai2");
  EXPECT_EQ(pinyin("家里有一台电视"), "jia1 li3 you3 yi4 tai2 dian4 shi4");
  EXPECT_EQ(pinyin("换到一频道"), "huan4 dao4 yi1 pin2 dao4");
  EXPECT_EQ(pinyin("我家在一单元"), "wo3 jia1 zai4 yi1 dan1 yuan2");
}

TEST(Han, IterationMarksRepeatTheCharacterBefore) {
  EXPECT_EQ(pinyin("人々"), "ren2 ren2");
  EXPECT_EQ(pinyin("时々刻刻"), "shi2 shi2 ke4 ke4");
  EXPECT_EQ(pinyin("年〻"), "nian2 nian2");
}

TEST(Han, ThirdToneSandhiOnTheSurface) {
  EXPECT_EQ(pinyin("你好", ToneKind::Surface), "ni2 hao3");
  EXPECT_EQ(pinyin("你好", ToneKind::Written), "ni3 hao3");
  EXPECT_EQ(pinyin("很好", ToneKind::Surface), "hen2 hao3");
  EXPECT_EQ(pinyin("展览馆", ToneKind::Surface), "zhan2 lan2 guan3");
  EXPECT_EQ(pinyin("我想买五把雨伞", ToneKind::Surface), "wo2 xiang3 mai2 wu3 ba2 yu2 san3");
  EXPECT_EQ(pinyin("ni3 hao3", ToneKind::Surface), "ni2 hao3");
  // a pause blocks sandhi
  EXPECT_EQ(pinyin("好，好", ToneKind::Surface), "hao3, hao3");
  // each syllable keeps its citation tone too
  auto u = frontend().analyse("你好");
  EXPECT_EQ(u.syllables[0].syllable.tone, 3);
  EXPECT_EQ(u.syllables[0].surfaceTone, 2);
}

TEST(Han, SymbolsAndEmojiAreSkippedWithWarnings) {
  auto u = frontend().analyse("你😀好★");
  EXPECT_EQ(kouxing::frontend::formatPinyin(u.syllables, ToneKind::Written), "ni3 hao3");
  ASSERT_EQ(u.warnings.size(), 2u);
  EXPECT_EQ(u.warnings[0].column, 2);
  EXPECT_EQ(u.warnings[1].column, 4);
}

TEST(Han, InvalidUtf8IsAnErrorWithItsColumn) {
  try {
    frontend().analyse("你好\xff世界");
    FAIL();
  } catch (const kouxing::InputError& e) {
    EXPECT_EQ(e.column(), 3);
  }
  EXPECT_THROW(frontend().analyse("\xe4\xbd"), kouxing::InputError);      // cut short
  EXPECT_THROW(frontend().analyse("\xc0\xaf"), kouxing::InputError);      // overlong
  EXPECT_THROW(frontend().analyse("\xed\xa0\x80"), kouxing::InputError);  // surrogate
}

TEST(Han, EmptyAndLargeInput) {
  EXPECT_TRUE(frontend().analyse("").syllables.empty());
  std::string big;
  while (big.size() < 1'000'000) big += "我们在银行门口等了一会儿，";
  auto u = frontend().analyse(big);
  EXPECT_GT(u.syllables.size(), 250'000u);
}

TEST(Han, WordTonesComeFromTheWordNotTheCharacterAlone) {
  // terra pinyin's toned words settle tone-only polyphones (sentences of our own)
  EXPECT_EQ(pinyin("这件事让他很为难"), "zhe4 jian4 shi4 rang4 ta1 hen3 wei2 nan2");
  EXPECT_EQ(pinyin("请先更新软件"), "qing3 xian1 geng1 xin1 ruan3 jian4");
  EXPECT_EQ(pinyin("她获得了奖学金"), "ta1 huo4 de2 le5 jiang3 xue2 jin1");
  EXPECT_EQ(pinyin("他把书当作枕头"), "ta1 ba3 shu1 dang4 zuo4 zhen3 tou2");
  EXPECT_EQ(pinyin("这种行为不对"), "zhe4 zhong3 xing2 wei2 bu2 dui4");
  // terra's word reading of an essay phrase keeps its parts' syllables (都会 all will, not dū huì)
  EXPECT_EQ(pinyin("明天大家都会来"), "ming2 tian1 da4 jia1 dou1 hui4 lai2");
  // a word listed with two syllables for a character, weighed by the characters' shares
  EXPECT_EQ(pinyin("把它写在括号里"), "ba3 ta1 xie3 zai4 kuo4 hao4 li3");
  EXPECT_EQ(pinyin("她喜欢这个颜色"), "ta1 xi3 huan5 zhe4 ge4 yan2 se4");
  // 模 mú in the mould words, mó elsewhere
  EXPECT_EQ(pinyin("两张照片一模一样"), "liang3 zhang1 zhao4 pian4 yi4 mu2 yi2 yang4");
  EXPECT_EQ(pinyin("工厂做了新模具"), "gong1 chang3 zuo4 le5 xin1 mu2 ju4");
  EXPECT_EQ(pinyin("他是劳动模范"), "ta1 shi4 lao2 dong4 mo2 fan4");
}

TEST(Han, WrittenTonesKeepALightSyllablesOwnTone) {
  // --tones written prints what pinyin-pro and python-pinyin print; neutral and surface say it light
  EXPECT_EQ(pinyin("我知道那个地方", ToneKind::Written), "wo3 zhi1 dao4 na4 ge4 di4 fang1");
  EXPECT_EQ(pinyin("我知道那个地方", ToneKind::Neutral), "wo3 zhi1 dao5 na4 ge4 di4 fang5");
  EXPECT_EQ(pinyin("我知道那个地方", ToneKind::Surface), "wo3 zhi1 dao5 na4 ge4 di4 fang5");
  EXPECT_EQ(pinyin("孩子们都回来了", ToneKind::Written), "hai2 zi5 men5 dou1 hui2 lai2 le5");
  EXPECT_EQ(pinyin("这是什么东西", ToneKind::Written), "zhe4 shi4 shen2 me5 dong1 xi1");
  // particles and a final neutral suffix have no full tone to write
  EXPECT_EQ(pinyin("桌子上的书", ToneKind::Written), "zhuo1 zi5 shang4 de5 shu1");
  const auto u = kouxing::test::frontend().analyse("你知道");
  ASSERT_EQ(u.syllables.size(), 3u);
  EXPECT_TRUE(u.syllables[2].light);
  EXPECT_EQ(u.syllables[2].syllable.tone, 4);
  EXPECT_EQ(u.syllables[2].writtenTone, 4);
  EXPECT_EQ(u.syllables[2].surfaceTone, 5);  // what the duration model shortens
}

// Without OpenCC's dictionary traditional text is refused with what is missing, never passed on
// unsimplified in silence (issue 21's table).
TEST(Han, AMissingOpenCcDictionaryIsAnError) {
  kouxing::frontend::Simplifier missing("no-such-opencc-config.json");
  try {
    missing("與時俱進");
    FAIL() << "no error";
  } catch (const kouxing::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-opencc-config.json cannot be opened"), std::string::npos) << e.what();
  }
  kouxing::frontend::Simplifier t2s;
  EXPECT_EQ(t2s("與時俱進"), "与时俱进");
}
