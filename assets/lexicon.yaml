# Curated readings that the generated lexicon lacks or gets wrong. Merged over the words that
# tools/lexgen derives from Unihan + Rime luna_pinyin; a word here replaces the derived one.
source: >
  Readings follow the standard dictionary convention (Xiandai Hanyu Cidian, 7th edition, and
  the GB/T 16159 orthography): citation tones, neutral tone as 5, 一 as yi1 and 不 as bu4
  (their tone changes are applied at run time by frontend/sandhi.cpp), erhua written as a
  final r on the syllable it colours. Entries were chosen by the kouxing developers for the
  cases that the derived data gets wrong (found by tests/frontend_han_test.cpp and
  bench/pinyin_eval), not copied from any other converter.

# The letters' names as Mandarin speakers say them when they spell a Latin word (kouxing
# --latin spell: DNA → di4 en1 ei1). Written by the kouxing developers after the common
# approximations of the English letter names (F ài fu, W dà bu liu, Z zèi), each in syllables
# that Mandarin has.
letters:
  A: ei1
  B: bi4
  C: xi1
  D: di4
  E: yi4
  F: ai2 fu5
  G: ji4
  H: ai1 qi5
  I: ai4
  J: jie4
  K: kai4
  L: ai2 lu5
  M: ai2 mu5
  N: en1
  O: ou1
  P: pi4
  Q: qiu1
  R: a4 er5
  S: ai2 si5
  T: ti4
  U: you1
  V: wei1
  W: da1 bu5 liu5
  X: ai2 ke4 si5
  Y: wai4
  Z: zei4

# Neutral syllables (5) in words are light: spoken neutral, written (--tones written) with the
# character's own tone for that syllable (知道 zhi1 dao5 → dao4). Where that tone is not the
# character's most frequent one, the word says it after a middle dot: 头发 tou2 ·fa4.

# Single characters whose default reading is the neutral-tone particle.
particles: [的, 了, 着, 么, 们, 吗, 呢, 吧, 啊, 呀, 嘛, 啦, 哇, 咯, 喽, 哦]

# A multi-character word ending in one of these reads it in the neutral tone (桌子 zhuo1 zi5),
# except the words listed after.
neutral_suffixes: [们, 么, 子]
neutral_suffix_exceptions: [孔子, 孟子, 老子, 庄子, 墨子, 荀子, 男子, 女子, 君子, 王子, 太子, 天子,
  弟子, 学子, 游子, 赤子, 电子, 原子, 分子, 中子, 质子, 离子, 粒子, 量子, 因子, 光子, 精子, 卵子,
  瓜子, 莲子, 松子, 孢子, 棋子, 才子, 诸子, 独生子, 私生子, 长子, 次子, 父子, 母子, 虾子]

words:
  # polyphones in context
  银行: yin2 hang2
  行长: hang2 zhang3
  行走: xing2 zou3
  行人: xing2 ren2
  一行: yi1 hang2
  重庆: chong2 qing4
  重要: zhong4 yao4
  重新: chong2 xin1
  重复: chong2 fu4
  音乐: yin1 yue4
  快乐: kuai4 le4
  乐观: le4 guan1
  还书: huan2 shu1
  还是: hai2 shi4
  还有: hai2 you3
  还钱: huan2 qian2
  归还: gui1 huan2
  睡觉: shui4 jiao4
  觉得: jue2 de5
  感觉: gan3 jue2
  长大: zhang3 da4
  长城: chang2 cheng2
  长度: chang2 du4
  校长: xiao4 zhang3
  成长: cheng2 zhang3
  生长: sheng1 zhang3
  一会儿: yi1 hui4r
  会儿: hui4r
  一点儿: yi1 dian3r
  哪儿: na3r
  这儿: zhe4r
  那儿: na4r
  玩儿: wan2r
  地方: di4 fang5
  的确: di2 que4
  目的: mu4 di4
  为了: wei4 le5
  因为: yin1 wei4
  为什么: wei4 shen2 me5
  作为: zuo4 wei2
  认为: ren4 wei2
  成为: cheng2 wei2
  以为: yi3 wei2
  和平: he2 ping2
  暖和: nuan3 huo5
  和面: huo2 mian4
  便宜: pian2 yi5
  方便: fang1 bian4
  朝阳: zhao1 yang2
  朝代: chao2 dai4
  朝鲜: chao2 xian3
  了解: liao3 jie3
  好了: hao3 le5
  参差: cen1 ci1
  人参: ren2 shen1
  参加: can1 jia1
  什么: shen2 me5
  爱好: ai4 hao4
  好奇: hao4 qi2
  好客: hao4 ke4
  得到: de2 dao4
  得意: de2 yi4
  记得: ji4 de5
  还得: hai2 dei3
  数学: shu4 xue2
  数字: shu4 zi4
  着急: zhao2 ji2
  睡着: shui4 zhao2
  着想: zhuo2 xiang3
  着手: zhuo2 shou3
  看着: kan4 zhe5
  差不多: cha4 bu5 duo1
  出差: chu1 chai1
  差别: cha1 bie2
  教书: jiao1 shu1
  教育: jiao4 yu4
  教室: jiao4 shi4
  大夫: dai4 fu5
  都市: du1 shi4
  首都: shou3 du1
  调查: diao4 cha2
  空调: kong1 tiao2
  角色: jue2 se4
  发现: fa1 xian4
  头发: tou2 ·fa4
  理发: li3 fa4
  干净: gan1 jing5
  干部: gan4 bu4
  中国: zhong1 guo2
  中奖: zhong4 jiang3
  处理: chu3 li3
  到处: dao4 chu4
  少年: shao4 nian2
  多少: duo1 shao5
  传记: zhuan4 ji4
  背包: bei1 bao1
  兴趣: xing4 qu4
  高兴: gao1 xing4
  似的: shi4 de5
  模样: mu2 yang4
  # 模 is mó (模范, 模型) except in the mould words, mú (luna and terra list both for 一模一样)
  模子: mu2 zi5
  模具: mu2 ju4
  模板: mu2 ban3
  一模一样: yi1 mu2 yi1 yang4
  装模作样: zhuang1 mu2 zuo4 yang4
  人模狗样: ren2 mu2 gou3 yang4
  一样: yi1 yang4
  喜欢: xi3 huan5
  觉悟: jue2 wu4
  # neutral tones
  朋友: peng2 you5
  东西: dong1 xi5
  时候: shi2 hou5
  先生: xian1 sheng5
  衣服: yi1 fu5
  认识: ren4 shi5
  知道: zhi1 dao5
  明白: ming2 bai5
  事情: shi4 qing5
  意思: yi4 si5
  关系: guan1 xi5
  漂亮: piao4 liang5
  聪明: cong1 ming5
  舒服: shu1 fu5
  客气: ke4 qi5
  休息: xiu1 xi5
  告诉: gao4 su5
  消息: xiao1 xi5
  眼睛: yan3 jing5
  耳朵: er3 duo5
  月亮: yue4 liang5
  脑袋: nao3 dai5
  窗户: chuang1 hu5
  豆腐: dou4 fu5
  学生: xue2 sheng5
  麻烦: ma2 fan5
  热闹: re4 nao5
  打扮: da3 ban5
  打算: da3 suan5
  商量: shang1 ·liang2
  尾巴: wei3 ba5
  嘴巴: zui3 ba5
  葡萄: pu2 tao5
  萝卜: luo2 bo5
  姑娘: gu1 niang5
  丈夫: zhang4 fu5
  妈妈: ma1 ma5
  爸爸: ba4 ba5
  哥哥: ge1 ge5
  姐姐: jie3 jie5
  弟弟: di4 di5
  妹妹: mei4 mei5
  奶奶: nai3 nai5
  爷爷: ye2 ye5
  宝宝: bao3 bao5
  谢谢: xie4 xie5
  看看: kan4 kan5
  想想: xiang3 xiang5
  怎么: zen3 me5
  这么: zhe4 me5
  那么: na4 me5
  多么: duo1 me5
  我们: wo3 men5
  你们: ni3 men5
  他们: ta1 men5
  咱们: zan2 men5
  出来: chu1 lai5
  起来: qi3 lai5
  回来: hui2 lai5
  上去: shang4 qu5
  里头: li3 tou5
  外头: wai4 tou5
  石头: shi2 tou5
  木头: mu4 tou5
  骨头: gu3 tou5
  馒头: man2 tou5
  舌头: she2 tou5
  地下: di4 xia4
  底下: di3 xia5
  晚上: wan3 shang5
  早上: zao3 shang5
  身上: shen1 shang5
  脸上: lian3 shang5
  # characters whose commonest reading the data ranks low
  了: le5
  的: de5
  地: di4
  得: de2
  着: zhe5
  和: he2
  还: hai2
  长: chang2
  行: xing2
  重: zhong4
  觉: jiao4
  为: wei4
  乐: le4
  便: bian4
  朝: chao2
  参: can1
  差: cha4
  都: dou1
  一: yi1
  〇: ling2
  不: bu4
  个: ge4
  么: me5
  哪: na3
  那: na4
  这: zhe4
  谁: shei2
  给: gei3
  儿: er2
  会: hui4
  少: shao3
  好: hao3
  种: zhong3
  只: zhi3
  大: da4
  说: shuo1
  要: yao4
  看: kan4
  没: mei2
  发: fa1
  干: gan4
  分: fen1
  中: zhong1
  教: jiao1
  相: xiang1
  当: dang1
  处: chu4
  传: chuan2
  调: diao4
  数: shu4
  将: jiang1
  更: geng4
