// Sentences for bench/pinyin-compare, drawn from text that no one on this project wrote:
// Debian's fortunes-zh (modern prose: the "chinese" file; classical verse: tang300, song100)
// and the phrases of Rime's essay word list (rime-essay), the most frequent first.
// usage: node bench/pinyin_sentences.mjs FORTUNES_DIR ESSAY.txt > sentences.txt
// A sentence is kept when it is Han characters and Chinese punctuation only (no digits or
// Latin, so that every system reads the same characters; a sentence with a command or a Latin
// word in it gives its Han stretches), 6–40 characters of Han, and new.
import { readFileSync } from 'node:fs';

const [fortunesDir, essayPath] = process.argv.slice(2);
const han = /\p{Script=Han}/u;
const punctuation = /[，、：；“”‘’《》〈〉（）「」『』—…·　]/u;
const hanCount = (s) => [...s].filter((c) => han.test(c)).length;
const acceptable = (s) => s.length > 0 && [...s].every((c) => han.test(c) || punctuation.test(c));

// Verse is a line per couplet, under a title and an author line that are not verse.
function linesOf(path) {
  const text = readFileSync(path, 'utf8').replace(/\x1b\[[0-9;]*m/g, '');
  return text.split('\n').map((l) => l.trim().replace(/[。！？]$/u, '')).filter((l) => acceptable(l));
}

function sentencesOf(path) {
  const text = readFileSync(path, 'utf8').replace(/\x1b\[[0-9;]*m/g, '');
  const out = [];
  for (const record of text.split(/\n%\n/)) {
    // lines wrap inside sentences; a blank line ends a paragraph
    for (const paragraph of record.split(/\n\s*\n/)) {
      const joined = paragraph.split('\n').map((l) => l.trim()).join('');
      for (const piece of joined.split(/(?<=[。！？；!?])/u)) {
        if (acceptable(piece.trim())) {
          out.push(piece.trim());
          continue;
        }
        for (const run of piece.match(/[\p{Script=Han}，、：；“”‘’《》（）—…·]+/gu) || []) {
          const s = run.replace(/^[，、：；”’》）」』—…·]+|[，、：；“‘《（「『—·]+$/gu, '');
          if (s) out.push(s);
        }
      }
    }
  }
  return out;
}

const seen = new Set();
const picked = [];
function take(list, limit, minHan = 6, maxHan = 40) {
  let n = 0;
  for (const s of list) {
    const k = hanCount(s);
    if (n >= limit || k < minHan || k > maxHan || seen.has(s)) continue;
    seen.add(s);
    picked.push(s);
    n += 1;
  }
}
take(sentencesOf(`${fortunesDir}/chinese`), 3300);
take(linesOf(`${fortunesDir}/tang300`), 450);
take(linesOf(`${fortunesDir}/song100`), 250);
const essay = readFileSync(essayPath, 'utf8').split('\n').map((l) => l.split('\t'))
  .filter(([w, f]) => w && f && [...w].length >= 4 && [...w].every((c) => han.test(c)))
  .sort((a, b) => Number(b[1]) - Number(a[1]) || (a[0] < b[0] ? -1 : 1)).map(([w]) => w);
take(essay, 1000, 4, 40);
process.stdout.write(picked.join('\n') + '\n');
