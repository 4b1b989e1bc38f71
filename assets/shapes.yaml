# kouxing shape table (docs/formats.md): the named shapes other rigs expect, each a pose of
# kouxing's controls (`pose`, by the canonical names `kouxing controls` lists), a viseme class's
# target from the viseme table (`class`: the shape follows the table when it is edited), or
# `follows: CONTROL` (or `-CONTROL`) for the face beyond speech, whose weight is that control's
# value (blinks, gaze, brows: assets/alive.yaml), or `zero: true` where kouxing cannot make the
# shape yet (it is exported, always 0, and says why).
# A pose's offsets are from rest, or from `relative_to` (another pose) for a corrective shape.
# `kouxing export --shapes arkit,oculus` writes these as morph targets; the per-frame ARKit and
# VRM weights are solved against them (least squares on the lip and jaw landmarks, 0…1); and
# `kouxing visemes --format arkit` gives each viseme class the weights solved for its target.
source: >
  ARKit: Apple's ARFaceAnchor.BlendShapeLocation documentation says what each shape moves; each
  pose is the muscle of Waters (1987) or the sub-movement of Zhou & Wang (2008) that does that
  (docs/models.md: the controls), at the strength that moves the default head's lips by about
  the amount of a full ARKit shape on a tracked face. Oculus: the OVRLipSync viseme reference
  (sil PP FF TH DD kk CH SS nn RR aa E I O U, with its example phones), each given the Mandarin
  viseme class that shares its phones (docs/models.md 5.2). VRM: the VRM 1.0 preset expressions
  aa ih ou ee oh (the five Japanese vowels) as the classes of the vowels nearest them.
arkit:
  eyeBlinkLeft: {follows: blink_l, reason: "the left upper lid down over the eye (the lower lid a little up): the alive layer's blink"}
  eyeLookDownLeft: {follows: -eye_pitch, reason: "both eyes turn together in kouxing: eye_pitch below 0, 30° at 1"}
  eyeLookInLeft: {follows: -eye_yaw, reason: "the left eye toward the nose: the eyes turned to the face's right (eye_yaw below 0)"}
  eyeLookOutLeft: {follows: eye_yaw, reason: "the left eye away from the nose: the eyes turned to the face's left"}
  eyeLookUpLeft: {follows: eye_pitch, reason: "both eyes turned up (the lids follow)"}
  eyeSquintLeft: {zero: true, reason: "the lids blink but do not squint (no orbicularis oculi of its own)"}
  eyeWideLeft: {zero: true, reason: "the upper lid does not lift past rest (only with the gaze)"}
  eyeBlinkRight: {follows: blink_r, reason: "the right upper lid down over the eye: the alive layer's blink"}
  eyeLookDownRight: {follows: -eye_pitch, reason: "both eyes turned down"}
  eyeLookInRight: {follows: eye_yaw, reason: "the right eye toward the nose: the eyes turned to the face's left"}
  eyeLookOutRight: {follows: -eye_yaw, reason: "the right eye away from the nose: the eyes turned to the face's right"}
  eyeLookUpRight: {follows: eye_pitch, reason: "both eyes turned up"}
  eyeSquintRight: {zero: true, reason: "the lids blink but do not squint"}
  eyeWideRight: {zero: true, reason: "the upper lid does not lift past rest"}
  jawForward: {zero: true, reason: "kouxing's jaw only turns about its joints (no protrusion)"}
  jawLeft: {zero: true, reason: "kouxing's jaw only turns about its joints (no sideways movement)"}
  jawRight: {zero: true, reason: "kouxing's jaw only turns about its joints (no sideways movement)"}
  jawOpen: {pose: {jaw_open: 1}, reason: "the jaw turned open as far as the rig goes"}
  mouthClose: {pose: {jaw_open: 1, lip_close: 1}, relative_to: {jaw_open: 1}, reason: "ARKit's corrective closure: the lips brought together (D_Clo) over the open jaw, as offsets from jawOpen, so that jawOpen plus mouthClose is a closed mouth with the jaw down"}
  mouthFunnel: {pose: {jaw_open: 0.4, lip_protrude: 0.65, lip_radial: 0.5}, relative_to: {jaw_open: 0.4}, reason: "lips forward in an open O: protrusion D_Ptr with the ring half contracted, over the jaw as open as for o (the rounding opens the lips differently over an open jaw than over a closed one), as offsets from that jaw"}
  mouthPucker: {pose: {jaw_open: 0.16, lip_protrude: 1, lip_radial: 1}, relative_to: {jaw_open: 0.16}, reason: "lips gathered and pushed forward: the ring contracted fully (D_Rad) with protrusion, over the jaw as open as for u, as offsets from that jaw"}
  mouthLeft: {pose: {zygomatic_major_l: 0.3, risorius_l: 0.5, depressor_anguli_l: 0.2}, reason: "both lips toward the face's left: the left corner's pulls together (kouxing has no lateral shift of its own)"}
  mouthRight: {pose: {zygomatic_major_r: 0.3, risorius_r: 0.5, depressor_anguli_r: 0.2}, reason: "both lips toward the face's right: the right corner's pulls together"}
  mouthSmileLeft: {pose: {zygomatic_major_l: 1}, reason: "zygomaticus major raises and draws back the left corner"}
  mouthSmileRight: {pose: {zygomatic_major_r: 1}, reason: "zygomaticus major raises and draws back the right corner"}
  mouthFrownLeft: {pose: {depressor_anguli_l: 1}, reason: "depressor anguli oris pulls the left corner down"}
  mouthFrownRight: {pose: {depressor_anguli_r: 1}, reason: "depressor anguli oris pulls the right corner down"}
  mouthDimpleLeft: {pose: {buccinator_l: 1}, reason: "buccinator draws the left corner straight back, as a dimple"}
  mouthDimpleRight: {pose: {buccinator_r: 1}, reason: "buccinator draws the right corner straight back, as a dimple"}
  mouthStretchLeft: {pose: {risorius_l: 1}, reason: "risorius stretches the left corner sideways"}
  mouthStretchRight: {pose: {risorius_r: 1}, reason: "risorius stretches the right corner sideways"}
  mouthRollLower: {pose: {lip_adduct: 0.8, mentalis: 0.3}, reason: "the lower lip turned in over the teeth: adduction D_Add (both lips in kouxing) with the chin raising the lower lip"}
  mouthRollUpper: {pose: {lip_adduct: 0.8, levator_labii_l: 0.15, levator_labii_r: 0.15}, reason: "the upper lip turned in: adduction D_Add (both lips in kouxing) with the upper lip held up a little"}
  mouthShrugLower: {pose: {mentalis: 1}, reason: "mentalis pushes the lower lip up and out"}
  mouthShrugUpper: {pose: {levator_labii_l: 0.6, levator_labii_r: 0.6}, reason: "levator labii superioris raises the upper lip"}
  mouthPressLeft: {pose: {lip_adduct: 0.4, buccinator_l: 0.3}, reason: "the lips pressed together, tight at the left corner: adduction with the left buccinator"}
  mouthPressRight: {pose: {lip_adduct: 0.4, buccinator_r: 0.3}, reason: "the lips pressed together, tight at the right corner: adduction with the right buccinator"}
  mouthLowerDownLeft: {pose: {depressor_labii_l: 1}, reason: "depressor labii inferioris pulls the lower lip down on the left"}
  mouthLowerDownRight: {pose: {depressor_labii_r: 1}, reason: "depressor labii inferioris pulls the lower lip down on the right"}
  mouthUpperUpLeft: {pose: {levator_labii_l: 1}, reason: "levator labii superioris raises the upper lip on the left"}
  mouthUpperUpRight: {pose: {levator_labii_r: 1}, reason: "levator labii superioris raises the upper lip on the right"}
  browDownLeft: {zero: true, reason: "the brows only rise (no corrugator or depressor yet)"}
  browDownRight: {zero: true, reason: "the brows only rise"}
  browInnerUp: {follows: brow_raise_l, reason: "frontalis lifts the whole brow, inner part too: the left's (the alive layer raises both together)"}
  browOuterUpLeft: {follows: brow_raise_l, reason: "frontalis lifts the left brow"}
  browOuterUpRight: {follows: brow_raise_r, reason: "frontalis lifts the right brow"}
  cheekPuff: {zero: true, reason: "the cheeks do not fill with air (no pressure in the muscle model)"}
  cheekSquintLeft: {zero: true, reason: "the cheeks do not rise under the eyes yet"}
  cheekSquintRight: {zero: true, reason: "the cheeks do not rise under the eyes yet"}
  noseSneerLeft: {zero: true, reason: "the nose does not move yet"}
  noseSneerRight: {zero: true, reason: "the nose does not move yet"}
  tongueOut: {pose: {tongue_out: 1}, reason: "the tongue pushed out between the teeth"}
oculus:
  viseme_sil: {pose: {}, reason: "silence: the rest pose"}
  viseme_PP: {class: BPM, reason: "p b m: the bilabial closure"}
  viseme_FF: {class: F, reason: "f v: the lower lip against the upper teeth"}
  viseme_TH: {pose: {jaw_open: 0.1, tongue_tip_up: 0.5, tongue_out: 0.4}, reason: "th (Mandarin has none): the tongue tip between the teeth"}
  viseme_DD: {class: DTN, reason: "t d: the alveolar stops"}
  viseme_kk: {class: GKH, reason: "k g: the velars"}
  viseme_CH: {class: ZHCHSH, reason: "tS dZ S: the retroflex zh ch sh, lips slightly rounded as OVRLipSync's CH"}
  viseme_SS: {class: ZCS, reason: "s z: the dental sibilants z c s"}
  viseme_nn: {class: L, reason: "n l: the lateral (n itself is DTN's, as t and d)"}
  viseme_RR: {class: R, reason: "r: Mandarin r, rounded"}
  viseme_aa: {class: A, reason: "a"}
  viseme_E: {class: EH, reason: "e as in bed: Mandarin ê and the e of ie, üe"}
  viseme_I: {class: I, reason: "i: spread"}
  viseme_O: {class: O, reason: "o: rounded, half open"}
  viseme_U: {class: U, reason: "u: rounded and protruded"}
vrm:
  aa: {class: A, reason: "VRM aa (Japanese a): Mandarin a"}
  ih: {class: I, reason: "VRM ih (Japanese i): Mandarin i"}
  ou: {class: U, reason: "VRM ou (Japanese u, which rounds less): Mandarin u"}
  ee: {class: EH, reason: "VRM ee (Japanese e): Mandarin ê"}
  oh: {class: O, reason: "VRM oh (Japanese o): Mandarin o"}
  blink: {follows: blink_l, reason: "VRM blink: both lids (the alive layer blinks both together)"}
