# kouxing scripted regression (docs/formats.md): run with `kouxing check tests/cases/regression.yaml`.
# Every viseme class and every coarticulation rule has cases; goldens under goldens/ (--update rewrites).
source: written by the kouxing developers from the phonetics of each class and rule (MODELS.md 3-5)
cases:
  - name: "BPM: 八 ba"
    text: "八"
    expect: [{visemes: ["BPM", "A"]}]
  - name: "BPM: 妈 ma"
    text: "妈"
    expect: [{visemes: ["BPM", "A"]}]
  - name: "BPM: 怕 pa"
    text: "怕"
    expect: [{visemes: ["BPM", "A"]}]
  - name: "F: 发 fa"
    text: "发"
    expect: [{visemes: ["F", "A"]}]
  - name: "DTN: 大 da"
    text: "大"
    expect: [{visemes: ["DTN", "A"]}]
  - name: "DTN: 你 ni"
    text: "你"
    expect: [{visemes: ["DTN", "I"]}]
  - name: "DTN: 他 ta"
    text: "他"
    expect: [{visemes: ["DTN", "A"]}]
  - name: "L: 拉 la"
    text: "拉"
    expect: [{visemes: ["L", "A"]}]
  - name: "GKH: 哥 ge"
    text: "哥"
    expect: [{visemes: ["GKH", "E"]}]
  - name: "GKH: 喝 he"
    text: "喝"
    expect: [{visemes: ["GKH", "E"]}]
  - name: "GKH + coda: 看 kan"
    text: "看"
    expect: [{visemes: ["GKH", "A", "DTN"]}]
  - name: "JQX: 鸡 ji"
    text: "鸡"
    expect: [{visemes: ["JQX", "I"]}]
  - name: "JQX + UE: 去 qu"
    text: "去"
    expect: [{visemes: ["JQX", "UE"]}]
  - name: "JQX: 西 xi"
    text: "西"
    expect: [{visemes: ["JQX", "I"]}]
  - name: "ZCS: 三 san"
    text: "三"
    expect: [{visemes: ["ZCS", "A", "DTN"]}]
  - name: "ZCS + API: 字 zi"
    text: "字"
    expect: [{visemes: ["ZCS", "API"]}]
  - name: "API: 四 si"
    text: "四"
    expect: [{visemes: ["ZCS", "API"]}]
  - name: "ZHCHSH: 书 shu"
    text: "书"
    expect: [{visemes: ["ZHCHSH", "U"]}]
  - name: "ZHCHSH + API: 知 zhi"
    text: "知"
    expect: [{visemes: ["ZHCHSH", "API"]}]
  - name: "R: 热 re"
    text: "热"
    expect: [{visemes: ["R", "E"]}]
  - name: "R + API: 日 ri"
    text: "日"
    expect: [{visemes: ["R", "API"]}]
  - name: "A: 啊 a"
    text: "啊"
    expect: [{visemes: ["A"]}]
  - name: "O: 我 wo (medial u)"
    text: "我"
    expect: [{visemes: ["U", "O"]}]
  - name: "O: 波 bo"
    text: "波"
    expect: [{visemes: ["BPM", "O"]}]
  - name: "E: 饿 e"
    text: "饿"
    expect: [{visemes: ["E"]}]
  - name: "E: 门 men"
    text: "门"
    expect: [{visemes: ["BPM", "E", "DTN"]}]
  - name: "EH: 谢 xie"
    text: "谢"
    expect: [{visemes: ["JQX", "I", "EH"]}]
  - name: "EH: 月 yue"
    text: "月"
    expect: [{visemes: ["UE", "EH"]}]
  - name: "EH + I: 北 bei"
    text: "北"
    expect: [{visemes: ["BPM", "EH", "I"]}]
  - name: "I: 一 yi"
    text: "一"
    expect: [{visemes: ["I"]}]
  - name: "U: 五 wu"
    text: "五"
    expect: [{visemes: ["U"]}]
  - name: "UE: 鱼 yu"
    text: "鱼"
    expect: [{visemes: ["UE"]}]
  - name: "ER: 二 er"
    text: "二"
    expect: [{visemes: ["ER"]}]
  - name: "erhua: 玩儿 wanr"
    text: "玩儿"
    expect: [{visemes: ["U", "A", "ER"]}]
  - name: "diphthong: 好 hao"
    text: "好"
    expect: [{visemes: ["GKH", "A", "U"]}]
  - name: "triphthong: 要 yao"
    text: "要"
    expect: [{visemes: ["I", "A", "U"]}]
  - name: "triphthong: 快 kuai"
    text: "快"
    expect: [{visemes: ["GKH", "U", "A", "I"]}]
  - name: "triphthong: 对 dui"
    text: "对"
    expect: [{visemes: ["DTN", "U", "EH", "I"]}]
  - name: "triphthong: 六 liu"
    text: "六"
    expect: [{visemes: ["L", "I", "O", "U"]}]
  - name: "pinyin input: zhong1guo2"
    text: "zhong1guo2"
    expect: [{visemes: ["ZHCHSH", "U", "GKH", "GKH", "U", "O"]}]
  - name: "closure: 爸爸 at 2 syll/s"
    text: "爸爸"
    options: {rate: 2}
    expect: [{closes: ["p"]}]
  - name: "closure: 爸爸 at 4.5 syll/s"
    text: "爸爸"
    options: {rate: 4.5}
    expect: [{closes: ["p"]}]
  - name: "closure: 爸爸 at 7 syll/s"
    text: "爸爸"
    options: {rate: 7}
    expect: [{closes: ["p"]}]
  - name: "closure: 爸爸 at 9 syll/s"
    text: "爸爸"
    options: {rate: 9}
    expect: [{closes: ["p"]}]
  - name: "closure: 不怕麻烦 at 24 fps"
    text: "不怕麻烦"
    options: {fps: 24, rate: 7}
    expect: [{closes: ["p", "pʰ", "m"]}]
  - name: "closure: 不怕麻烦 at 25 fps"
    text: "不怕麻烦"
    options: {fps: 25, rate: 7}
    expect: [{closes: ["p", "pʰ", "m"]}]
  - name: "closure: 不怕麻烦 at 60 fps"
    text: "不怕麻烦"
    options: {fps: 60, rate: 7}
    expect: [{closes: ["p", "pʰ", "m"]}]
  - name: "closure on the face: 不怕 (aperture <= 0)"
    text: "不怕"
    expect: [{closed: ["p", "pʰ"]}]
  - name: "closure on the face: 买面包 at 8 syll/s"
    text: "买面包"
    options: {rate: 8}
    expect: [{closed: ["m", "p"]}]
  - name: "f: 飞机 brings the lower lip in"
    text: "飞机"
    expect: [{range: {control: "lip_adduct", phone: "f", min: 0.6}}]
  - name: "f: 发 at 8 syll/s"
    text: "发"
    options: {rate: 8}
    expect: [{range: {control: "lip_adduct", phone: "f", min: 0.6}}]
  - name: "rounding leads: 苦 ku"
    text: "苦"
    expect: [{leads: {control: "lip_protrude", phone: "u", min: 0.4}}]
  - name: "rounding leads: 出 chu"
    text: "出"
    expect: [{leads: {control: "lip_protrude", phone: "u", min: 0.4}}]
  - name: "rounding leads: 女 nü"
    text: "女"
    expect: [{leads: {control: "lip_protrude", phone: "y", min: 0.3}}]
  - name: "rounding leads: 图书 tushu"
    text: "图书"
    expect: [{leads: {control: "lip_protrude", phone: "u", min: 0.4}}]
  - name: "width: i wider than u (一五)"
    text: "一五"
    expect: [{wider: {at: "i", than: "u"}}]
  - name: "width: i wider than u (鸡鱼 ji yu)"
    text: "鸡鱼"
    expect: [{wider: {at: "i", than: "y"}}]
  - name: "jaw: 八 opens for a"
    text: "八"
    expect: [{range: {control: "jaw_open", phone: "a", min: 0.5}}]
  - name: "jaw: 一 stays nearly closed"
    text: "一"
    expect: [{range: {control: "jaw_open", phone: "i", max: 0.3}}]
  - name: "tongue: l raises the tip"
    text: "拉"
    expect: [{range: {control: "tongue_tip_up", phone: "l", min: 0.6}}]
  - name: "tongue: k raises the back"
    text: "哥哥"
    expect: [{range: {control: "tongue_back_up", phone: "k", min: 0.5}}]
  - name: "strength: --jaw 0.3 mumbles"
    text: "八"
    options: {jaw: 0.3}
    expect: [{range: {control: "jaw_open", phone: "a", max: 0.3}}]
  - name: "strength: --lips 0.3 keeps closure"
    text: "爸爸"
    options: {lips: 0.3}
    expect: [{closes: ["p"]}]
  - name: "rest: 你好。我走了。"
    text: "你好。我走了。"
    expect: [{rest: 0.05}]
  - name: "rest: 好……走"
    text: "好……走"
    expect: [{rest: 0.05}]
  - name: "linear: the paper's method reaches a's jaw target"
    text: "啊"
    options: {coart: "linear", rate: 2}
    expect: [{range: {control: "jaw_open", phone: "a", min: 0.7}}]
  - name: "cohen-massaro: long a reaches its target"
    text: "啊"
    options: {rate: 2}
    expect: [{range: {control: "jaw_open", phone: "a", min: 0.7}}]
  - name: "golden curves: 中国科大"
    text: "中国科大"
    options: {rate: 4.5}
    expect: [{golden: {file: "goldens/zhongguokeda.csv", tolerance: 0.0001}}]
  - name: "golden curves: 不怕麻烦 at 2 syll/s"
    text: "不怕麻烦"
    options: {rate: 2}
    expect: [{golden: {file: "goldens/bupamafan-slow.csv", tolerance: 0.0001}}]
  # Measured lips (docs/lips-measured.md section 2): every class as a sustained syllable at
  # 2 syllables/s, measured on the posed default head at the phone's centre, in fractions of
  # the rest mouth width W0 (unit: mm for millimetres).
  - name: "lips: rest, lips together and corners sealed"
    text: "八"
    expect: [{lips: {time: 0, width: [0.999, 1.001], aperture: [-0.02, 0], protrusion: [-0.001, 0.001], largest_gap_mm: [null, 0.5]}}]
  - name: "lips: A 啊 open, jaw 10-18 mm"
    text: "a1"
    options: {rate: 2}
    expect: [{lips: {phone: "a", width: [0.95, 1.08], aperture: [0.20, null], protrusion: [null, 0.04]}},
             {lips: {phone: "a", unit: mm, jaw: [10, 18]}}]
  - name: "lips: O 哦 rounded mid"
    text: "o1"
    options: {rate: 2}
    expect: [{lips: {phone: "o", width: [null, 0.88], aperture: [0.06, 0.20], protrusion: [0.09, null]}}]
  - name: "lips: E 饿 neutral width"
    text: "e4"
    options: {rate: 2}
    expect: [{lips: {phone: "ɤ", width: [0.95, 1.05], aperture: [0.08, 0.20], protrusion: [null, 0.04]}}]
  - name: "lips: I 一 spread, teeth nearly together"
    text: "yi1"
    options: {rate: 2}
    expect: [{lips: {phone: "i", width: [1.06, null], aperture: [0.03, 0.12], protrusion: [null, 0.02], jaw: [null, 0.093]}}]
  - name: "lips: U 五 rounded, protruded, a round opening"
    text: "wu3"
    options: {rate: 2}
    expect: [{lips: {phone: "u", width: [null, 0.80], aperture: [0.03, 0.10], protrusion: [0.12, null], round_ratio: [null, 3]}}]
  - name: "lips: UE 鱼 rounded, protruded"
    text: "yu2"
    options: {rate: 2}
    expect: [{lips: {phone: "y", width: [null, 0.84], aperture: [0.03, 0.10], protrusion: [0.10, null]}}]
  - name: "lips: BPM 八 pressed past contact, sealed corner to corner"
    text: "ba1"
    options: {rate: 2}
    expect: [{lips: {phone: "p", aperture: [null, -0.01], largest_gap_mm: [null, 0.5]}}, {sealed: {phones: ["p"]}}]
  - name: "lips: F 发 lower lip on the upper incisors, lips a little apart"
    text: "fa1"
    options: {rate: 2}
    expect: [{lips: {phone: "f", width: [0.95, 1.05], aperture: [0.02, 0.08], protrusion_lower: [null, 0], lip_teeth_mm: [null, 1.5]}}]
  - name: "lips: ZHCHSH 沙 protruded above the a, lips apart"
    text: "sha1"
    options: {rate: 2}
    expect: [{lips: {phone: "ʂ", reference_phone: "a", width: [null, 0.95], aperture: [0.05, null], protrusion_gain: [0.04, null]}}]
  - name: "lips: R 热 protruded above the e, lips apart"
    text: "re4"
    options: {rate: 2}
    expect: [{lips: {phone: "ɻ", reference_phone: "ɤ", width: [null, 0.95], aperture: [0.05, null], protrusion_gain: [0.04, null]}}]
  - name: "lips: ZCS 撒 teeth within 4 mm"
    text: "sa1"
    options: {rate: 2}
    expect: [{lips: {phone: "s", unit: mm, jaw: [null, 4]}}]
  - name: "lips: JQX 虾 teeth within 4 mm"
    text: "xia1"
    options: {rate: 2}
    expect: [{lips: {phone: "ɕ", unit: mm, jaw: [null, 4]}}]
  - name: "order: width i > e, a > o > u, ü"
    text: "yi1 e4 a1 o1 wu3 yu2"
    options: {rate: 2}
    expect: [{ordered: {quantity: width, order: [["i"], ["ɤ", "a"], ["o"], ["u", "y"]]}}]
  - name: "order: aperture a > e, o > i, u, ü"
    text: "a1 e4 o1 yi1 wu3 yu2"
    options: {rate: 2}
    expect: [{ordered: {quantity: aperture, order: [["a"], ["ɤ", "o"], ["i", "u", "y"]]}}]
  - name: "order: protrusion u, ü > o > a, e, i"
    text: "wu3 yu2 o1 a1 e4 yi1"
    options: {rate: 2}
    expect: [{ordered: {quantity: protrusion, order: [["u", "y"], ["o"], ["a", "ɤ", "i"]]}}]
  # Closures that seal: every bilabial of running speech, at 2 to 6 syllables per second.
  - name: "sealed: 爸爸 at 2 syll/s"
    text: "爸爸"
    options: {rate: 2}
    expect: [{sealed: {phones: ["p"]}}]
  - name: "sealed: 不怕麻烦，慢慢来 at the default rate"
    text: "不怕麻烦，慢慢来"
    expect: [{sealed: {phones: ["p", "pʰ", "m"]}}]
  - name: "sealed: 爸爸妈妈不怕 at 6 syll/s"
    text: "爸爸妈妈不怕"
    options: {rate: 6}
    expect: [{sealed: {phones: ["p", "pʰ", "m"]}}]
