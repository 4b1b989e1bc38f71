# kouxing viseme table (docs/formats.md): Mandarin viseme classes, the phone → class mapping,
# each class's target (controls by their canonical names, 0…1 or −1…1) and its dominance for
# coarticulation (Cohen & Massaro 1993) per articulator group: lips, jaw, tongue.
source: >
  Classes and phone mapping: MODELS.md section 5.2 (after the CSTHead Mandarin table, with the
  rounding of consonants left to coarticulation). Targets: our own settings on the default head,
  from the articulation each class is named for (MODELS.md 4.1 and 5.2: bilabials close, f brings
  the lower lip to the upper teeth, j q x and i spread, u ü o round and protrude, a opens the jaw
  widest). Dominance: magnitudes after Cohen & Massaro (vowels about 1; consonants without a lip
  target 0.1-0.3 on the lips), time constants in the 0.02-0.05 per ms range they describe, with a
  wider anticipation for rounded vowels (MODELS.md 3.2 and 3.4: lip rounding starts early).
  Jaw: vowels alpha 0.6, theta 0.03; consonants with a jaw target alpha 0.6-1.0 (sibilants
  highest) with a fast decay, theta 0.05, so that they raise the jaw between open vowels and each
  syllable shows as an opening and closing (LIPS.md section 3) while a CV syllable's vowel still
  reaches 80 % or more of its target at the default rate (tests/coart_test.cpp). Lip sizes at
  the targets: the rig's maxima are calibrated so that these targets measure inside LIPS.md
  section 2 (assets/lip_targets.yaml). All of these are starting values to be fitted to
  measured lip data.
exponent: 1                 # c in D = alpha * exp(-theta * |tau|^c)
minimum_hold_ms: 60         # a segment's dominance has a plateau at least this long
rest_pause_ms: 300          # pauses at least this long return the mouth to rest
# Running speech (LIPS.md section 3 as docs/lips.md gives it): people keep their articulation at
# normal rates, vowels undershooting only moderately (Lindblom 1963) because the articulators
# speed up, and bilabial closure is obligatory (lips in contact 60-120 ms per stop or nasal),
# the seal ending at the burst. A syllable shorter than the calibration's (2 syllables a second)
# scales its segments' dominance distances and minimum hold by reference / its length; a
# bilabial seals for 0.3 of its syllable (45-100 ms: a frame at 24 fps and more; two at 30 fps
# up to 3 syllables a second) up to its phone's end, closing over 80 ms at the calibration's pace
# and parting within 20 ms (under a frame at 30 fps). The jaw moves at most 11 jaw_open a
# second: jaw and lips peak at 100-200 mm/s, and jaw_open 1 opens the default head's incisors
# about 18 mm, so 11 a second is about 200 mm/s; where the blend would be faster, the openings
# between the consonants are lowered (vowels undershoot; at 9 syllables a second /a/ keeps 75 %).
running_speech:
  reference_syllable_ms: 500
  closure_share: 0.3
  closure_minimum_ms: 45
  closure_maximum_ms: 100
  onset_ms: 80
  release_ms: 20
  jaw_speed_per_s: 11
phones:
  sil: SIL
  p: BPM
  pʰ: BPM
  m: BPM
  m̩: BPM
  f: F
  t: DTN
  tʰ: DTN
  n: DTN
  n̩: DTN
  l: L
  k: GKH
  kʰ: GKH
  x: GKH
  ŋ: GKH
  ŋ̍: GKH
  tɕ: JQX
  tɕʰ: JQX
  ɕ: JQX
  ts: ZCS
  tsʰ: ZCS
  s: ZCS
  ʈʂ: ZHCHSH
  ʈʂʰ: ZHCHSH
  ʂ: ZHCHSH
  ɻ: R
  a: A
  ɑ: A
  o: O
  ɤ: E
  ə: E
  ɛ: EH
  e: EH
  i: I
  j: I
  i̯: I
  u: U
  w: U
  u̯: U
  ʊ: U
  y: UE
  ɥ: UE
  ɚ: ER
  ɚ̯: ER
  ɿ: API
  ʅ: API
classes:
  SIL:
    source: "rest: every control 0; low, slow dominance so neighbours shape short pauses (MODELS.md 3.2; long pauses return to rest by the rule, rest_pause_ms)"
    target: {}
    dominance: {lips: [0.3, 0.02, 0.02], jaw: [0.3, 0.02, 0.02], tongue: [0.3, 0.02, 0.02]}
  BPM:
    source: "closure D_Clo with the jaw nearly closed (MODELS.md 5.2 BPM); lips alpha 1 for a consonant with a strong lip target (3.2); closure itself is also forced by the bilabial rule (3.2 practical rule, JALI 3.4); rounding co-articulates through the closure (JALI rule 4, MODELS.md 3.4), so protrusion and radial contraction have a low alpha here; jaw alpha 0.6 with a fast decay (theta 0.05): consonants raise the jaw between vowels but leave the vowels their targets (LIPS.md 3)"
    target: {lip_close: 1, jaw_open: 0.05}
    dominance: {lips: [1.0, 0.035, 0.035], jaw: [0.6, 0.05, 0.05], tongue: [0.1, 0.03, 0.03], lip_protrude: [0.2, 0.035, 0.035], lip_radial: [0.2, 0.035, 0.035]}
  F:
    source: "lower lip under the upper teeth: D_Add plus levator labii raising the upper lip, jaw slightly open (MODELS.md 5.2 F); lips alpha 1 as for BPM (3.2)"
    target: {lip_adduct: 0.7, levator_labii_l: 0.35, levator_labii_r: 0.35, jaw_open: 0.05}
    dominance: {lips: [1.0, 0.035, 0.035], jaw: [0.9, 0.05, 0.05], tongue: [0.1, 0.03, 0.03]}
  DTN:
    source: "tongue tip up, the jaw nearly closed: alveolar stops hold the jaw as high as the sibilants do (Keating, Lindblom, Lubker & Kreiman 1994, jaw height in VCVs: /t/ and /s/ highest), so 0.05 as ZCS (the ARKit column's 0.15 left close vowels beside t, d, n without an aperture peak of their own, LIPS.md 3); lips alpha 0.15: no lip target, lips follow the vowel (MODELS.md 5.2 DTN, 3.2)"
    target: {jaw_open: 0.05, tongue_tip_up: 0.8}
    dominance: {lips: [0.15, 0.03, 0.03], jaw: [0.8, 0.05, 0.05], tongue: [1.0, 0.04, 0.04]}
  L:
    source: "as DTN with the jaw about 0.2 and the tongue tip fully up (MODELS.md 5.2 L, 3.2)"
    target: {jaw_open: 0.15, tongue_tip_up: 1}
    dominance: {lips: [0.15, 0.03, 0.03], jaw: [0.7, 0.05, 0.05], tongue: [1.0, 0.04, 0.04]}
  GKH:
    source: "tongue back up, the jaw between the alveolars' and the close vowels' (Keating et al. 1994: velars lower than /t/, higher than vowels), 0.08 (MODELS.md 5.2 GKH's 0.2 is the ARKit column's, which left u and ü beside g, k without an aperture peak, LIPS.md 3); lips alpha 0.12: no lip target (3.2)"
    target: {jaw_open: 0.08, tongue_back_up: 0.8}
    dominance: {lips: [0.12, 0.03, 0.03], jaw: [0.8, 0.05, 0.05], tongue: [1.0, 0.04, 0.04]}
  JQX:
    source: "spread with the teeth close: risorius, jaw about 0.05 (MODELS.md 5.2 JQX); lips alpha 0.6: a weaker lip target than the vowels (3.2)"
    target: {jaw_open: 0.05, risorius_l: 0.4, risorius_r: 0.4, tongue_tip_up: 0.3}
    dominance: {lips: [0.6, 0.03, 0.03], jaw: [1.0, 0.05, 0.05], tongue: [0.9, 0.04, 0.04]}
  ZCS:
    source: "spread slightly, teeth close (MODELS.md 5.2 ZCS); dominance as JQX"
    target: {jaw_open: 0.05, risorius_l: 0.25, risorius_r: 0.25, tongue_tip_up: 0.5}
    dominance: {lips: [0.6, 0.03, 0.03], jaw: [1.0, 0.05, 0.05], tongue: [0.9, 0.04, 0.04]}
  ZHCHSH:
    source: "protrusion D_Ptr after the ARKit funnel's 0.3 (MODELS.md 5.2 ZHCHSH), 0.45 as R: at 0.35 the lips led the a of sha by 0.040 W0 in the voice's timing, at the edge of LIPS.md 2's 0.04; lips alpha 0.7: a rounded /ʃ/-type lip target (3.2)"
    target: {jaw_open: 0.12, lip_protrude: 0.45, lip_radial: 0.2, tongue_tip_up: 0.6}
    dominance: {lips: [0.7, 0.03, 0.03], jaw: [0.8, 0.05, 0.05], tongue: [0.9, 0.04, 0.04]}
  R:
    source: "as ZHCHSH with more rounding (MODELS.md 5.2 R)"
    target: {jaw_open: 0.14, lip_protrude: 0.45, lip_radial: 0.3, tongue_tip_up: 0.5}
    dominance: {lips: [0.7, 0.03, 0.03], jaw: [0.7, 0.05, 0.05], tongue: [0.9, 0.04, 0.04]}
  A:
    source: "jaw wide open, about 0.7 (MODELS.md 5.2 A: jawOpen ≈ 0.7); vowel alpha 1 (3.2)"
    target: {jaw_open: 0.75}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  O:
    source: "rounded mid: D_Rad + D_Ptr about 0.5, jaw about 0.35-0.4 (MODELS.md 5.2 O); lips anticipate early, theta_before 0.012 < theta_after 0.02 (3.2: anticipation wider than carry-over; 3.4 rounding starts early)"
    target: {jaw_open: 0.4, lip_protrude: 0.65, lip_radial: 0.5}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  E:
    source: "mid, unrounded, neutral width, jaw about 0.35 (MODELS.md 5.2 E); vowel alpha 1 (3.2)"
    target: {jaw_open: 0.35}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  EH:
    source: "mid, spread: jaw about 0.3, small risorius (MODELS.md 5.2 EH); vowel alpha 1 (3.2)"
    target: {jaw_open: 0.3, risorius_l: 0.2, risorius_r: 0.2}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  I:
    source: "spread, close: risorius + zygomatic, jaw about 0.1 (MODELS.md 5.2 I); vowel alpha 1 (3.2)"
    target: {jaw_open: 0.18, risorius_l: 0.55, risorius_r: 0.55, zygomatic_major_l: 0.2, zygomatic_major_r: 0.2}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  U:
    source: "rounded and protruded, close: D_Rad + D_Ptr, jaw about 0.12 (MODELS.md 5.2 U); wide anticipation as O (3.2, 3.4)"
    target: {jaw_open: 0.16, lip_protrude: 1, lip_radial: 1}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  UE:
    source: "rounded, close, less protruded than u (MODELS.md 5.2 UE); anticipation as U"
    target: {jaw_open: 0.14, lip_protrude: 0.8, lip_radial: 0.8}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [0.6, 0.03, 0.03], tongue: [0.6, 0.025, 0.025]}
  ER:
    source: "slightly rounded (funnel about 0.3), retroflex tongue, jaw about 0.25 (MODELS.md 5.2 ER); alpha 0.8-0.9 (3.2)"
    target: {jaw_open: 0.25, lip_protrude: 0.3, tongue_tip_up: 0.6}
    dominance: {lips: [0.9, 0.02, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.8, 0.025, 0.025]}
  API:
    source: "near-closed, jaw about 0.05, slight spread, tongue tip raised (MODELS.md 5.2 API); alpha 0.8-0.9 (3.2)"
    target: {jaw_open: 0.1, risorius_l: 0.15, risorius_r: 0.15, tongue_tip_up: 0.4}
    dominance: {lips: [0.9, 0.025, 0.025], jaw: [0.6, 0.03, 0.03], tongue: [0.8, 0.025, 0.025]}
