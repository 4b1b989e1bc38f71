# Duration model for kouxing's frontend (format: docs/formats.md).
source: >
  Intrinsic durations: typical values for Mandarin initials and finals in connected read speech
  (unaspirated stops 40-80 ms, aspirated 80-130, affricates 60-150, fricatives 90-150,
  sonorants 50-80; the final 60-75 % of the syllable), as summarised in the design notes
  (MODELS.md section 4.4), mid-range values chosen by us. Tone factors: T3 > T2 > T1 > T4 with
  the neutral tone shortest (Wu & Kenstowicz 2015; Wu, Adda-Decker & Lamel, Interspeech 2020).
  Phrase-final lengthening x1.4 (within the x1.3-1.5 range of the same sources). Pause lengths
  are our own choice, ordered by the strength of the punctuation, at the reference rate.
  Utterance lead and tail: silence before the first sound and after the last, so that the face
  starts and ends at rest and moves before the voice (it leads by 100-300 ms at onset: LIPS.md
  section 3, MODELS.md 3.4); 200 and 300 ms are our choice within that.
reference_rate: 4.5          # syllables per second at which phone_ms and pause_ms hold
phone_ms:
  pause: 0
  unaspirated_stop: 55
  aspirated_stop: 100
  unaspirated_affricate: 75
  aspirated_affricate: 115
  fricative: 110
  sonorant: 65
  glide: 45
  vowel: 120
  offglide: 55
  nasal_coda: 60
  rhotic_coda: 60
tone_factor: {1: 1.0, 2: 1.05, 3: 1.15, 4: 0.9, 5: 0.6}
phrase_final_factor: 1.4
pause_ms: {short: 120, comma: 250, clause: 350, sentence: 500, long: 700}
pauses_scale_with_rate: true
utterance_lead_ms: 200       # silence before the first sound (not scaled with the rate)
utterance_tail_ms: 300       # and after the last, a sentence's final pause included
