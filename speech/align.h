// Aligning what espeak-ng said with what kouxing asked it to say.
//
// kouxing sends the voice a script: its syllables as tone-numbered pinyin, with the pauses'
// punctuation. espeak-ng answers with phoneme events (consonants and vowels by its own names,
// "_|" at a syllable's end, "_:" and "_" for pauses) and word events that name a character
// position in the script. Counting word events is not enough: after a clause espeak-ng sends a
// word event with no sound, and it may merge or split a syllable. So the spoken stream is cut
// into sounded units (a word event's phonemes up to the next boundary), and the units are
// aligned to the script's syllables by dynamic programming (an edit distance, as in
// Needleman & Wunsch 1970) whose match cost weighs the word event's position in the script and
// whether the unit begins with the consonant the syllable's initial is spoken with. A syllable
// espeak-ng did not sound on its own shares the time of its neighbour; a unit that matches no
// syllable leaves its time to the pause or phone before it. The rest of the sentence keeps its
// timing either way.
#pragma once

#include <string>
#include <vector>

#include "frontend/utterance.h"
#include "speech/speech.h"

namespace kouxing::speech {

// What the voice is asked to say: `text` is sent to the helper; each syllable records where it
// starts in the text (in characters from 1, as espeak-ng's word events count) and what it is.
struct ScriptSyllable {
  int textPosition = 1;
  frontend::Syllable syllable;  // with the surface tone
};
struct Script {
  std::string text;
  std::vector<ScriptSyllable> syllables;
};

// The syllables as tone-numbered pinyin with their surface tones (sandhi, light syllables and
// erhua as kouxing reads them), separated by spaces, with a pause's punctuation after it.
Script makeScript(const std::vector<frontend::Spoken>& syllables);

// A sounded stretch of the speech: a word event's phonemes up to the next boundary.
struct SpokenUnit {
  int textPosition = 0;  // of its word event; 0 when no word event began it
  int startMs = 0, firstPhonemeEndMs = 0, endMs = 0;
  std::vector<std::string> phonemes;
};
std::vector<SpokenUnit> spokenUnits(const Speech& speech);

// Where each of the script's syllables was spoken. `sounded` is false for a syllable espeak-ng
// did not sound on its own: it shares its neighbour's time (and has no initial of its own).
struct AlignedSyllable {
  int startMs = 0, firstPhonemeEndMs = 0, endMs = 0;
  int phonemes = 0;
  bool sounded = true;
};
struct Alignment {
  std::vector<AlignedSyllable> syllables;  // one per script syllable, in order, times not decreasing
  int unsounded = 0;                       // syllables that share a neighbour's time
  int extraUnits = 0;                      // sounds that matched no syllable
};

// The script's syllables aligned to the speech. Throws AlignmentError when the speech is not
// the script's: no sound at all for a non-empty script, or more than a quarter of the syllables
// (and more than two) unsounded; its `syllable` names the first syllable of the longest run that
// was not spoken.
struct AlignmentError : SpeechError {
  AlignmentError(const std::string& message, int syllableIndex) : SpeechError(message), syllable(syllableIndex) {}
  int syllable;
};
Alignment alignSpeech(const Speech& speech, const Script& script);

}  // namespace kouxing::speech
