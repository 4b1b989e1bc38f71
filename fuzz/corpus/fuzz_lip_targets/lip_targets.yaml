# kouxing lip targets (docs/formats.md): the measured mouth shapes a head's muscle-core maxima
# are calibrated to (`kouxing rig HEAD.glb --calibrate`) and that `kouxing check` can test.
# Each target is a sustained syllable at `rate`, measured at the centre of `phone` on the posed
# mesh. Ranges are [lo, hi] (null: open) as fractions of the head's rest mouth width W0, except
# the *_mm quantities (millimetres) and round_ratio (the opening's inner width over its height).
source: >
  docs/lips-measured.md section 2 (targets) and section 1 (the measurements behind them:
  VocalTractLab speaker JD3 for protrusion, lip opening, the postalveolar fricative and the
  labiodental; Löfqvist & Gracco for bilabial closure; Burnett et al. for sibilant jaw opening;
  the Mandarin key-frame study for width as the rounding cue). The jaw limit for z c s and
  j q x is 4 mm on the 43 mm default mouth (0.093 W0). The fitted values are our choice inside
  each range (its middle, or the measured value where LIPS.md gives one: u protruded about
  8-9 mm on a 55 mm mouth, 0.15 W0; f with the lower lip's inner edge on the incisors).
rate: 2
targets:
  - name: rest
    width: [0.999, 1.001]
    aperture: [-0.02, 0]
    protrusion: [-0.001, 0.001]
    largest_gap_mm: [null, 0.5]
  - name: A
    syllable: a1
    phone: a
    width: [0.95, 1.08]
    aperture: [0.20, null]
    protrusion: [null, 0.04]
    jaw: [0.23, 0.42]
  - name: O
    syllable: o1
    phone: o
    width: [null, 0.88]
    aperture: [0.06, 0.20]
    protrusion: [0.09, null]
  - name: E
    syllable: e4
    phone: ɤ
    width: [0.95, 1.05]
    aperture: [0.08, 0.20]
    protrusion: [null, 0.04]
  - name: I
    syllable: yi1
    phone: i
    width: [1.06, null]
    aperture: [0.03, 0.12]
    protrusion: [null, 0.02]
    jaw: [null, 0.093]
  - name: U
    syllable: wu3
    phone: u
    width: [null, 0.80]
    aperture: [0.03, 0.10]
    protrusion: [0.12, null]
    round_ratio: [null, 3]
  - name: UE
    syllable: yu2
    phone: y
    width: [null, 0.84]
    aperture: [0.03, 0.10]
    protrusion: [0.10, null]
  - name: BPM
    syllable: ba1
    phone: p
    aperture: [null, -0.01]
    largest_gap_mm: [null, 0.5]
  - name: F
    syllable: fa1
    phone: f
    width: [0.95, 1.05]
    aperture: [0.02, 0.08]
    protrusion_lower: [null, 0]
    lip_teeth_mm: [null, 1.5]
  - name: ZHCHSH
    syllable: sha1
    phone: ʂ
    reference_phone: a
    width: [null, 0.95]
    aperture: [0.05, null]
    protrusion_gain: [0.04, null]
  - name: R
    syllable: re4
    phone: ɻ
    reference_phone: ɤ
    width: [null, 0.95]
    aperture: [0.05, null]
    protrusion_gain: [0.04, null]
  - name: ZCS
    syllable: sa1
    phone: s
    jaw: [null, 0.093]
  - name: JQX
    syllable: xia1
    phone: ɕ
    jaw: [null, 0.093]
# Each fit solves one amplitude of the rig (or the contraction of a muscle, both sides) so that
# one quantity of one target takes `value`, searching the amplitude within `search`.
fits:
  - {amplitude: jaw_rad, target: A, quantity: jaw, value: 0.32, search: [0.05, 0.6]}
  - {amplitude: radial_contraction_w, target: U, quantity: width, value: 0.72, search: [0, 0.3]}
  - {amplitude: protrude_shift_w, target: U, quantity: protrusion, value: 0.15, search: [0, 0.4]}
  - {amplitude: risorius, target: I, quantity: width, value: 1.10, search: [0, 0.5]}
  - {amplitude: adduct_lower_rad, target: F, quantity: lip_teeth_mm, value: 0.5, search: [0, 1]}
  - {amplitude: levator_labii, target: F, quantity: aperture, value: 0.05, search: [0, 0.5]}
  - {amplitude: press_depth_w, target: BPM, quantity: aperture, value: -0.02, search: [0, 0.05]}
# LIPS.md §2: width i > e ≈ a > o > u ≈ ü; aperture a > e ≈ o > i ≈ u ≈ ü; protrusion
# u ≈ ü > o > a ≈ e ≈ i. Each group must measure above every target of the next.
orderings:
  - {quantity: width, order: [[I], [E, A], [O], [U, UE]]}
  - {quantity: aperture, order: [[A], [E, O], [I, U, UE]]}
  - {quantity: protrusion, order: [[U, UE], [O], [A, E, I]]}
