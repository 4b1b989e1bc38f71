// kouxing's readings beside two independent converters, the npm packages pinyin-pro and pinyin
// (hotoo, with its segmentit word segmentation), on sentences none of them was written for
// (bench/pinyin_sentences.mjs), and kouxing's accuracy on an adjudicated sample.
// usage: node bench/pinyin_compare.mjs SENTENCES.txt KOUXING.txt [BEFORE.txt] ADJUDICATED.tsv OUT_DIR
//   KOUXING.txt, BEFORE.txt: `kouxing pinyin -` of the sentences (now, and an earlier kouxing)
// Writes OUT_DIR/disagreements.tsv: every syllable where kouxing differs from both peers.
//
// Conventions, so that only readings are compared: ü as v; the neutral tone as 5 (pinyin-pro
// writes 0, pinyin none); an erhua 儿 that kouxing joins to its syllable ("hua1r") counts as
// "r", and the peers' "er" on that 儿 as "r" too. pinyin (hotoo) never writes the 一 and 不
// changes (yi2 ge4): on 一 and 不 its tone is not compared. Groups, from the readings at the
// place: "一/不"; "neutral" (the same syllable, one reading neutral); "tone" (the same syllable,
// two full tones); "syllable" (different syllables, a polyphone read another way).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(process.cwd() + '/build/node/');
const pinyinPro = require('pinyin-pro').pinyin;
const hotooModule = require('pinyin');
const hotoo = hotooModule.default || hotooModule;

const args = process.argv.slice(2);
const [sentencesPath, kouxingPath] = args;
const outDir = args[args.length - 1];
const adjudicatedPath = args[args.length - 2];
const beforePath = args.length === 5 ? args[2] : null;

const isHan = (c) => /\p{Script=Han}/u.test(c);
const sentences = readFileSync(sentencesPath, 'utf8').split('\n').filter(Boolean);
const hanOf = (s) => [...s].filter(isHan);

const norm = (t) => t.toLowerCase().replace(/ü|u:/g, 'v').replace(/0$/, '5').replace(/^([a-z]+)$/, '$15');
const toneless = (t) => t.replace(/[1-5]$/, '');
const expand = (tokens) => tokens.flatMap((t) => (/^[a-z]+[1-5]r$/.test(t) ? [t.slice(0, -1), 'r'] : [t]));

// One reading per Han character, or null when the counts do not line up.
function kouxingReadings(path) {
  const lines = readFileSync(path, 'utf8').split('\n');
  return sentences.map((s, i) => {
    const tokens = expand((lines[i] || '').replace(/[,.;:!?]+/g, ' ').trim().split(/\s+/).filter(Boolean));
    return tokens.length === hanOf(s).length ? tokens : null;
  });
}
const fromPinyinPro = sentences.map((s) => {
  const all = pinyinPro(s, { toneType: 'num', type: 'array' });
  const got = [...s].map((c, k) => [c, all[k]]).filter(([c]) => isHan(c)).map(([, p]) => norm(p));
  return got.length === hanOf(s).length ? got : null;
});
const fromHotoo = sentences.map((s) => {
  const got = hotoo(s, { style: hotoo.STYLE_TONE2, segment: 'segmentit' }).map(([p]) => p).filter((p) => /^[a-zü]+[1-5]?$/i.test(p));
  return got.length === hanOf(s).length ? got.map(norm) : null;
});

// Two readings of character c agree (erhua and hotoo's 一/不 as above).
function same(c, a, b, { ignoreTone = false, hotooSide = false } = {}) {
  if (a === 'r' || b === 'r') return c === '儿' && /^(r|er[1-5])$/.test(a) && /^(r|er[1-5])$/.test(b);
  if (ignoreTone || (hotooSide && (c === '一' || c === '不'))) return toneless(a) === toneless(b);
  return a === b;
}
function groupOf(c, readings) {
  if (c === '一' || c === '不') return '一/不';
  const bases = new Set(readings.map((r) => (r === 'r' ? 'er' : toneless(r))));
  if (bases.size > 1) return 'syllable';
  return readings.some((r) => r.endsWith('5')) ? 'neutral' : 'tone';
}

const now = kouxingReadings(kouxingPath);
const before = beforePath ? kouxingReadings(beforePath) : null;
const pct = (a, b) => (b ? ((100 * a) / b).toFixed(1) : '–').padStart(5) + ' %';

// Agreement per syllable over the sentences that every system lines up.
const usable = sentences.map((_, i) => now[i] && fromPinyinPro[i] && fromHotoo[i] && (!before || before[i]));
const countUsable = usable.filter(Boolean).length;
let syllables = 0;
const agree = {};
const bump = (key, ok) => {
  agree[key] ??= [0, 0];
  agree[key][0] += ok ? 1 : 0;
  agree[key][1] += 1;
};
const oddOneOut = [];  // kouxing differs from both peers
const candidates = [];  // now or before differs from both peers: where the sample was drawn
sentences.forEach((s, i) => {
  if (!usable[i]) return;
  hanOf(s).forEach((c, k) => {
    syllables += 1;
    const ko = now[i][k], pp = fromPinyinPro[i][k], ho = fromHotoo[i][k];
    const systems = [['kouxing', now[i][k]], ...(before ? [['before', before[i][k]]] : [])];
    for (const [name, r] of systems) {
      bump(`${name}|pinyin-pro|tone`, same(c, r, pp));
      bump(`${name}|pinyin-pro|toneless`, same(c, r, pp, { ignoreTone: true }));
      bump(`${name}|pinyin|tone`, same(c, r, ho, { hotooSide: true }));
      bump(`${name}|pinyin|toneless`, same(c, r, ho, { ignoreTone: true }));
    }
    bump('pinyin-pro|pinyin|tone', same(c, pp, ho, { hotooSide: true }));
    bump('pinyin-pro|pinyin|toneless', same(c, pp, ho, { ignoreTone: true }));
    const odd = (r) => !same(c, r, pp) && !same(c, r, ho, { hotooSide: true });
    if (odd(ko)) oddOneOut.push({ i, k, c, ko, pp, ho, group: groupOf(c, [ko, pp, ho]) });
    if (odd(ko) || (before && odd(before[i][k]))) candidates.push([s, k, c, ko, before ? before[i][k] : '', pp, ho]);
  });
});

console.log(`${sentences.length} sentences (${countUsable} read by all systems, character for character), ${syllables} syllables`);
console.log('\nagreement per syllable     with tones   toneless');
const pairs = [['kouxing', 'pinyin-pro'], ['kouxing', 'pinyin'], ...(before ? [['before', 'pinyin-pro'], ['before', 'pinyin']] : []), ['pinyin-pro', 'pinyin']];
for (const [a, b] of pairs)
  console.log(`  ${(a + ' – ' + b).padEnd(24)} ${pct(...agree[`${a}|${b}|tone`])}    ${pct(...agree[`${a}|${b}|toneless`])}`);
const byGroup = {};
for (const d of oddOneOut) byGroup[d.group] = (byGroup[d.group] || 0) + 1;
console.log(`\nkouxing differs from both peers at ${oddOneOut.length} syllables: ` +
  Object.entries(byGroup).sort().map(([g, n]) => `${g} ${n}`).join(', '));

mkdirSync(outDir, { recursive: true });
const context = (i, k) => {
  const chars = [...sentences[i]];
  let seen = -1;
  return chars.map((c) => (isHan(c) && ++seen === k ? `[${c}]` : c)).join('');
};
writeFileSync(`${outDir}/disagreements.tsv`, '# group\tcharacter\tkouxing\tpinyin-pro\tpinyin\tsentence\n' +
  oddOneOut.map((d) => [d.group, d.c, d.ko, d.pp, d.ho, context(d.i, d.k)].join('\t')).join('\n') + '\n');
writeFileSync(`${outDir}/candidates.tsv`, '# sentence\tplace\tcharacter\tkouxing\tbefore\tpinyin-pro\tpinyin\n' +
  candidates.map((c) => c.join('\t')).join('\n') + '\n');
console.log(`listed in ${outDir}/disagreements.tsv (and, with the earlier kouxing's, in candidates.tsv)`);

// The adjudicated sample: sentence, the character's place among its Han characters (from 0),
// the character, and the reading the dictionary gives (written tones; a|b when it gives both).
const sample = readFileSync(adjudicatedPath, 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).map((l) => l.split('\t'));
if (sample.length) {
  const index = new Map(sentences.map((s, i) => [s, i]));
  const scores = {};
  let placed = 0;
  for (const [sentence, place, c, gold] of sample) {
    const i = index.get(sentence), k = Number(place);
    if (i === undefined || hanOf(sentence)[k] !== c) {
      console.error(`adjudicated: not found in the sentences: ${sentence} ${place} ${c}`);
      process.exitCode = 1;
      continue;
    }
    placed += 1;
    const golds = gold.split('|');  // the dictionary gives each
    const group = groupOf(c, [golds[0], ...[now, fromPinyinPro, fromHotoo].map((r) => r[i]?.[k]).filter(Boolean)]);
    const systems = [['kouxing', now], ...(before ? [['before', before]] : []), ['pinyin-pro', fromPinyinPro], ['pinyin', fromHotoo]];
    for (const [name, readings] of systems) {
      const r = readings[i]?.[k] ?? '?';
      const tone = golds.some((g) => same(c, r, g, { hotooSide: name === 'pinyin' }));
      const base = golds.some((g) => same(c, r, g, { ignoreTone: true }));
      // a neutral tone where the dictionary writes a light syllable's full one (or the other way)
      // is the convention of `--tones neutral`, not a misreading
      const lenient = tone || (base && golds.some((g) => r.endsWith('5') !== g.endsWith('5')));
      for (const g of ['all', group]) {
        scores[`${name}|${g}`] ??= [0, 0, 0, 0];
        const s = scores[`${name}|${g}`];
        s[0] += tone; s[1] += lenient; s[2] += base; s[3] += 1;
      }
      if (!tone && name === 'kouxing' && process.env.SHOW_ERRORS) console.log(`  wrong: ${c} ${r} (${gold}) ${sentence}`);
    }
  }
  console.log(`\nadjudicated sample: ${placed} syllables where kouxing${before ? ' (now or before)' : ''} differs from both peers`);
  console.log('  group       system       right (tones)   (neutral = full)  (toneless)');
  const groups = ['all', ...new Set(Object.keys(scores).map((k) => k.split('|')[1]).filter((g) => g !== 'all'))].sort((a, b) => (a === 'all' ? -1 : b === 'all' ? 1 : a < b ? -1 : 1));
  for (const g of groups)
    for (const name of ['kouxing', ...(before ? ['before'] : []), 'pinyin-pro', 'pinyin']) {
      const s = scores[`${name}|${g}`];
      if (s) console.log(`  ${g.padEnd(10)}  ${name.padEnd(11)}  ${pct(s[0], s[3])} of ${String(s[3]).padStart(3)}   ${pct(s[1], s[3])}    ${pct(s[2], s[3])}`);
    }
}
