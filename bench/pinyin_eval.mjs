// Pinyin accuracy of kouxing beside pinyin-pro on bench/pinyin_corpus.tsv, from one run.
// usage: node bench/pinyin_eval.mjs CORPUS.tsv KOUXING_OUTPUT.txt
// KOUXING_OUTPUT holds `kouxing pinyin -` of the corpus sentences, one line each.
// Each sentence is compared character by character over its Han characters; an erhua 儿
// counts as "r" for both systems (pinyin-pro writes it as a syllable "er").
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(process.cwd() + "/build/node/");
const { pinyin } = require('pinyin-pro');

const [corpusPath, kouxingPath] = process.argv.slice(2);
const rows = readFileSync(corpusPath, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'))
  .map((l) => l.split('\t'));
const ours = readFileSync(kouxingPath, 'utf8').split('\n');

const isHan = (c) => /\p{Script=Han}/u.test(c);
const norm = (t) => t.replace(/ü/g, 'v').replace(/0$/, '5').replace(/^([a-z]+)$/, '$15');
// Expand "hui4r" to ["hui4", "r"] so that tokens align with characters.
const expand = (tokens) => tokens.flatMap((t) => (/^[a-z]+[1-5]r$/.test(t) ? [t.slice(0, -1), 'r'] : [t]));
const toneless = (t) => t.replace(/[1-5]$/, '');

function score(name, outputs) {
  let syl = 0, sylToneless = 0, total = 0, sent = 0, sentToneless = 0;
  const errors = [];
  rows.forEach(([sentence, gold], i) => {
    const han = [...sentence].filter(isHan);
    const want = expand(gold.split(' '));
    let got = outputs[i];
    if (got.length !== han.length || want.length !== han.length) got = han.map(() => '?');
    got = got.map((t, k) => (want[k] === 'r' && /^er[1-5]?$/.test(t) ? 'r' : t));
    let allTone = true, allBase = true;
    han.forEach((c, k) => {
      const tone = got[k] === want[k], base = toneless(got[k]) === toneless(want[k]);
      syl += tone; sylToneless += base; total += 1;
      allTone &&= tone; allBase &&= base;
      if (!tone) errors.push(`${c} ${want[k]}→${got[k]} (${sentence})`);
    });
    sent += allTone; sentToneless += allBase;
  });
  const pct = (a, b) => (100 * a / b).toFixed(1).padStart(5) + ' %';
  console.log(`${name.padEnd(12)} ${pct(syl, total)}   ${pct(sylToneless, total)}   ${pct(sent, rows.length)}   ${pct(sentToneless, rows.length)}`);
  return errors;
}

const kouxing = rows.map((_, i) => expand((ours[i] || '').replace(/[,.;!?]+/g, ' ').trim().split(/\s+/).filter(Boolean)));
const peer = rows.map(([sentence]) => {
  const all = pinyin(sentence, { toneType: 'num', type: 'array' });
  return [...sentence].map((c, k) => [c, all[k]]).filter(([c]) => isHan(c)).map(([, p]) => norm(p));
});
console.log(`${rows.length} sentences, ${rows.reduce((n, [s]) => n + [...s].filter(isHan).length, 0)} syllables`);
console.log('system       syllables  (toneless)  sentences  (toneless)');
const ourErrors = score('kouxing', kouxing);
const peerErrors = score('pinyin-pro', peer);
if (process.env.SHOW_ERRORS) {
  console.log('\nkouxing errors:\n  ' + ourErrors.join('\n  '));
  console.log('\npinyin-pro errors:\n  ' + peerErrors.join('\n  '));
}
