"""The alive layer measured on a sentence (bench/alive): blinks, head motion, nods and brows from
`kouxing curves` (every control per frame), the timed phones and the speech, beside what the
literature reports. Numbers are measured here, on the outputs; nothing is read from kouxing's
own plan.
    alive_report.py CURVES.csv PHONES.tsv SPEECH.wav STILL_CURVES.csv
"""
import csv
import sys
import wave

import numpy as np

curves_path, phones_path, wav_path, still_path = sys.argv[1:5]

with open(curves_path) as f:
    rows = list(csv.reader(f))
names = rows[0]
data = np.array([[float(x) for x in r] for r in rows[1:]])
col = {n: data[:, i] for i, n in enumerate(names)}
t = col["time_ms"]
fps = round(1000 / (t[1] - t[0])) if len(t) > 1 else 30
frame_ms = 1000 / fps

phones = []
with open(phones_path) as f:
    for r in csv.DictReader(f, delimiter="\t"):
        phones.append((int(r["start_ms"]), int(r["end_ms"]), r["phone"], r["syllable"]))
pauses = [(s, e) for s, e, p, _ in phones if p == "sil" and e - s >= 150]
# breaks between phrases: every silence row between the first and last sound, however short
# (espeak-ng runs sentences together: a 0 ms silence at a full stop, 150-200 ms at a comma)
first_sound = min(s for s, e, p, _ in phones if p != "sil")
last_sound = max(e for s, e, p, _ in phones if p != "sil")
breaks = [(s, e) for s, e, p, _ in phones if p == "sil" and first_sound < s and e < last_sound]
# syllables: runs of phones of one syllable, in order
syllables = []
current = None
for s, e, p, syl in phones:
    if p == "sil":
        current = None
        continue
    if current is None or current["name"] != syl or current["end"] != s:
        current = {"start": s, "end": e, "name": syl}
        syllables.append(current)
    else:
        current["end"] = e
final = set()
for i, syl in enumerate(syllables):
    after = [p for p in breaks if p[0] == syl["end"]]
    if after or i == len(syllables) - 1:
        final.add(i)


def in_pause(ms):
    return any(s <= ms < e for s, e in pauses)


duration_s = t[-1] / 1000
speech_start = min(s for s, e, p, _ in phones if p != "sil")
speech_end = max(e for s, e, p, _ in phones if p != "sil")

# --- blinks: runs of frames with the lid down --------------------------------------------------
lid = col["blink_l"]
blinks = []
k = 0
while k < len(lid):
    if lid[k] > 0:
        j = k
        while j < len(lid) and lid[j] > 0:
            j += 1
        closed = [i for i in range(k, j) if lid[i] >= 0.999]
        blinks.append({"from": t[k], "to": t[j - 1], "closed": closed, "frames": j - k, "peak": lid[k:j].max()})
        k = j
    else:
        k += 1
closure = col["lip_close"] > 0.05
over_closure = sum(1 for b in blinks for i in range(len(t)) if b["from"] <= t[i] <= b["to"] and closure[i])
durations = [b["to"] - b["from"] + frame_ms for b in blinks]
closing = []
opening = []
for b in blinks:
    if b["closed"]:
        first, last = b["closed"][0], b["closed"][-1]
        closing.append(t[first] - b["from"] + frame_ms)
        opening.append(b["to"] - t[last] + frame_ms)
def at_break(ms):
    return any(s - 150 <= ms < e + 150 for s, e in breaks)
paused = sum(1 for b in blinks if b["closed"] and at_break(t[b["closed"][len(b["closed"]) // 2]]))
# the share of the speech's time within 150 ms of a break: where blinks would fall by chance
speech_frames = [x for x in t if first_sound <= x < last_sound]
pause_share_of_time = sum(1 for x in speech_frames if at_break(x)) / max(1, len(speech_frames))
print(f"\nBlinks over {duration_s:.1f} s ({len(syllables)} syllables)")
print(f"  count {len(blinks)}, {len(blinks) / duration_s * 60:.1f} a minute"
      "   [rest 17, conversation 26, reading 4.5 a minute: Bentivoglio et al. 1997; 15-30 in conversation]")
if blinks:
    print(f"  duration (first to last frame with the lid down, + a frame) median {np.median(durations):.0f} ms,"
          f" range {min(durations):.0f}-{max(durations):.0f} ms   [200-400 ms: VanderWerf et al. 2003]")
    print(f"  closing {np.median(closing):.0f} ms, opening {np.median(opening):.0f} ms (medians, to and from the"
          " first and last closed frame)   [down faster than up, up 2-3x longer: VanderWerf et al. 2003]")
    print(f"  every blink shows closed on a frame: {all(b['closed'] for b in blinks)}")
print(f"  closed at a break between phrases (within 150 ms of it): {paused} of {len(blinks)}"
      f" ({100 * paused / max(1, len(blinks)):.0f} %), where {100 * pause_share_of_time:.0f} % of the speech's time is"
      f" that near one ({len(breaks)} breaks)   [speakers blink at breaks: Nakano & Kitazawa 2010]")
print(f"  frames with a blink over a bilabial closure: {over_closure}")

# --- head --------------------------------------------------------------------------------------
deg = 20.0
pitch, yaw, roll = col["head_pitch"] * deg, col["head_yaw"] * deg, col["head_roll"] * deg
print("\nHead (degrees; pitch + is down)")
for n, v in (("pitch", pitch), ("yaw", yaw), ("roll", roll)):
    print(f"  {n:5s} {v.min():+.1f} to {v.max():+.1f} (range {v.max() - v.min():.1f})")
print("  [a few degrees in speech: Hadar et al. 1983; Graf et al. 2002 report nods of a few degrees]")
speed = np.zeros(len(t))
speed[1:] = np.sqrt(np.diff(pitch) ** 2 + np.diff(yaw) ** 2 + np.diff(roll) ** 2) * fps
speaking = np.array([speech_start <= x < speech_end and not in_pause(x) for x in t])
silent_inside = np.array([in_pause(x) and speech_start < x < speech_end for x in t])
lead = t < speech_start - 50
tail = t > speech_end + 150
def mean_of(mask):
    return np.mean(speed[mask]) if mask.any() else float("nan")
print(f"  speed: {mean_of(speaking):.1f} deg/s in speech, {mean_of(silent_inside):.1f} in the silences of 150 ms or"
      f" more between phrases, {mean_of(lead):.2f} in the silence before the first word,"
      f" {mean_of(tail):.2f} from 150 ms after the last")

# nods: local peaks of pitch at least 1° above the lower of the neighbouring troughs
nods = []
for i in range(1, len(pitch) - 1):
    if pitch[i] >= pitch[i - 1] and pitch[i] > pitch[i + 1]:
        lo = i
        while lo > 0 and pitch[lo - 1] <= pitch[lo]:
            lo -= 1
        hi = i
        while hi + 1 < len(pitch) and pitch[hi + 1] <= pitch[hi]:
            hi += 1
        if pitch[i] - max(pitch[lo], pitch[hi]) >= 1.0:
            nods.append(i)

# stress measured on the audio: each syllable's RMS energy, the loudest 30 % "stressed"
with wave.open(wav_path) as w:
    rate = w.getframerate()
    audio = np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16).astype(np.float64)
lead = 200  # the video's audio starts at the duration model's lead (say places it there)
def rms(a, b):
    s, e = int((a - lead) * rate / 1000), int((b - lead) * rate / 1000)
    seg = audio[max(0, s):max(0, e)]
    return 20 * np.log10(np.sqrt(np.mean(seg ** 2)) + 1e-9) if len(seg) else -100
energy = np.array([rms(s["start"], s["end"]) for s in syllables])
stressed = set(np.argsort(-energy)[: int(round(0.3 * len(syllables)))])
def nearest(ms):
    return min(range(len(syllables)), key=lambda i: abs((syllables[i]["start"] + syllables[i]["end"]) / 2 - ms))
on_final = sum(1 for i in nods if nearest(t[i]) in final)
on_stressed = sum(1 for i in nods if nearest(t[i]) in stressed and nearest(t[i]) not in final)
others = len(nods) - on_final - on_stressed
in_syllable = sum(1 for i in nods if any(s["start"] <= t[i] <= s["end"] for s in syllables))
finals_with_nod = sum(1 for f in final if any(abs(t[i] - syllables[f]["end"]) < 400 for i in nods))
print(f"  nods (pitch peaks 1° or more above their troughs): {len(nods)}, {len(nods) / duration_s * 60:.0f} a minute")
print(f"    at a phrase's last syllable {on_final}, at a stressed syllable (the loudest 30 % on the audio) "
      f"{on_stressed}, elsewhere {others}; {in_syllable} peak inside a syllable")
print(f"    phrase ends with a nod within 400 ms: {finals_with_nod} of {len(final)}")
print("    [head movements come at stressed syllables and at junctures: Hadar et al. 1983]")

# F0 by autocorrelation, per frame, for the correlation the issue asks to report
def f0_at(ms):
    c = int((ms - lead) * rate / 1000)
    half = int(0.02 * rate)
    if c - half < 0 or c + half >= len(audio):
        return 0.0
    x = audio[c - half:c + half]
    x = x - x.mean()
    if np.sqrt(np.mean(x ** 2)) < 300:
        return 0.0
    ac = np.correlate(x, x, "full")[len(x) - 1:]
    lo, hi = int(rate / 400), int(rate / 70)
    lag = lo + int(np.argmax(ac[lo:hi]))
    return rate / lag if ac[lag] > 0.3 * ac[0] else 0.0
f0 = np.array([f0_at(x) for x in t])
voiced = f0 > 0
if voiced.sum() > 10:
    r = np.corrcoef(np.log2(f0[voiced]), -pitch[voiced])[0, 1]
    print(f"  correlation of head raise (−pitch) with log F0 over voiced frames: r = {r:.2f}"
          " (the motion is made from F0, so this shows the coupling, not a finding)")

# --- brows and gaze -----------------------------------------------------------------------------
brow = col["brow_raise_l"]
raises = sum(1 for i in range(1, len(brow) - 1) if brow[i] >= brow[i - 1] and brow[i] > brow[i + 1] and brow[i] > 0.2)
print(f"\nBrows: {raises} raises ({raises / duration_s * 60:.0f} a minute), highest {brow.max():.2f}")
eye = np.sqrt(col["eye_yaw"] ** 2 + col["eye_pitch"] ** 2) * 30
shifts = sum(1 for i in range(1, len(t)) if abs(col["eye_yaw"][i] - col["eye_yaw"][i - 1]) * 30 > 0.3 and
             abs(col["eye_yaw"][i - 1] - col["eye_yaw"][max(0, i - 2)]) * 30 <= 0.3)
print(f"Gaze: within {np.percentile(eye, 90):.1f}° of the camera 90 % of the time, at most {eye.max():.1f}°;"
      f" {shifts} saccades began")

# --- still: the speech controls are the same ----------------------------------------------------
with open(still_path) as f:
    srows = list(csv.reader(f))
still = np.array([[float(x) for x in r] for r in srows[1:]])
same = np.array_equal(still, data[:, : still.shape[1]])
print(f"\n--still: {still.shape[1] - 1} speech columns, equal to the alive run's: {same}")
