source: x
exponent: 1
minimum_hold_ms: 60
rest_pause_ms: 300
running_speech: {reference_syllable_ms: 400, closure_share: 0.5, closure_minimum_ms: 30, closure_maximum_ms: 90, onset_ms: 50, release_ms: 10, jaw_speed_per_s: 5}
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
    target: {}
    dominance: {lips: [0.3, 0.02, 0.02], jaw: [0.3, 0.02, 0.02], tongue: [0.3, 0.02, 0.02]}
  BPM:
    target: {lip_close: 1, jaw_open: 0.05}
    dominance: {lips: [1.0, 0.035, 0.035], jaw: [0.6, 0.03, 0.03], tongue: [0.1, 0.03, 0.03]}
  F:
    target: {lip_adduct: 0.7, levator_labii_l: 0.35, levator_labii_r: 0.35, jaw_open: 0.12}
    dominance: {lips: [1.0, 0.035, 0.035], jaw: [0.5, 0.03, 0.03], tongue: [0.1, 0.03, 0.03]}
  DTN:
    target: {jaw_open: 0.15, tongue_tip_up: 0.8}
    dominance: {lips: [0.15, 0.03, 0.03], jaw: [0.5, 0.03, 0.03], tongue: [1.0, 0.04, 0.04]}
  L:
    target: {jaw_open: 0.22, tongue_tip_up: 1}
    dominance: {lips: [0.15, 0.03, 0.03], jaw: [0.5, 0.03, 0.03], tongue: [1.0, 0.04, 0.04]}
  GKH:
    target: {jaw_open: 0.2, tongue_back_up: 0.8}
    dominance: {lips: [0.12, 0.03, 0.03], jaw: [0.5, 0.03, 0.03], tongue: [1.0, 0.04, 0.04]}
  JQX:
    target: {jaw_open: 0.05, risorius_l: 0.4, risorius_r: 0.4, tongue_tip_up: 0.3}
    dominance: {lips: [0.6, 0.03, 0.03], jaw: [0.8, 0.03, 0.03], tongue: [0.9, 0.04, 0.04]}
  ZCS:
    target: {jaw_open: 0.05, risorius_l: 0.25, risorius_r: 0.25, tongue_tip_up: 0.5}
    dominance: {lips: [0.6, 0.03, 0.03], jaw: [0.8, 0.03, 0.03], tongue: [0.9, 0.04, 0.04]}
  ZHCHSH:
    target: {jaw_open: 0.08, lip_protrude: 0.35, lip_radial: 0.2, tongue_tip_up: 0.6}
    dominance: {lips: [0.7, 0.03, 0.03], jaw: [0.7, 0.03, 0.03], tongue: [0.9, 0.04, 0.04]}
  R:
    target: {jaw_open: 0.1, lip_protrude: 0.45, lip_radial: 0.3, tongue_tip_up: 0.5}
    dominance: {lips: [0.7, 0.03, 0.03], jaw: [0.7, 0.03, 0.03], tongue: [0.9, 0.04, 0.04]}
  A:
    target: {jaw_open: 0.75}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  O:
    target: {jaw_open: 0.4, lip_protrude: 0.55, lip_radial: 0.5}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  E:
    target: {jaw_open: 0.35}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  EH:
    target: {jaw_open: 0.3, risorius_l: 0.2, risorius_r: 0.2}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  I:
    target: {jaw_open: 0.1, risorius_l: 0.55, risorius_r: 0.55, zygomatic_major_l: 0.2, zygomatic_major_r: 0.2}
    dominance: {lips: [1.0, 0.025, 0.025], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  U:
    target: {jaw_open: 0.12, lip_protrude: 1, lip_radial: 0.8}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  UE:
    target: {jaw_open: 0.1, lip_protrude: 0.7, lip_radial: 0.7}
    dominance: {lips: [1.0, 0.012, 0.02], jaw: [1.0, 0.025, 0.025], tongue: [0.6, 0.025, 0.025]}
  ER:
    target: {jaw_open: 0.25, lip_protrude: 0.3, tongue_tip_up: 0.6}
    dominance: {lips: [0.9, 0.02, 0.025], jaw: [0.9, 0.025, 0.025], tongue: [0.8, 0.025, 0.025]}
  API:
    target: {jaw_open: 0.06, risorius_l: 0.15, risorius_r: 0.15, tongue_tip_up: 0.4}
    dominance: {lips: [0.9, 0.025, 0.025], jaw: [0.9, 0.025, 0.025], tongue: [0.8, 0.025, 0.025]}
