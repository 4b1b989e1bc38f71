# kouxing's alive table (docs/formats.md): what the face does besides speaking. Blinks, gaze,
# head motion and brows, made by alive/animate.cpp from the sentence's phones, its speech curves
# and its voice. Times in milliseconds, angles in degrees.
source: >
  Each group names its sources. Where a source gives a range, the value is our choice inside it;
  where it gives a rule but no number, the number is ours and says so. kouxing says (and the
  default video shows) a speaker reading aloud to the camera: rates between a person at rest and
  one in conversation.
blink:
  source: >
    Rate: spontaneous blinking averages about 17 a minute at rest, 26 in conversation and 4.5
    while reading silently (Bentivoglio et al. 1997, Movement Disorders 12:1028-1034); 18 is
    our choice for reading aloud to a listener, inside the 15-30 of conversation the design
    asks for. Time course: the lid comes down faster than it goes up, the down phase about
    70-100 ms and the up phase two to three times longer, a spontaneous blink lasting 200-400
    ms in all (VanderWerf et al. 2003, J Neurophysiol 89:2784-2796); 90 + 40 + 190 = 320 ms.
    Placement: speakers' blinks fall at the breaks of their speech (Nakano & Kitazawa 2010,
    Exp Brain Res 205:577-581); the window and preference are our choice. The minimum interval
    and the jitter are ours.
  per_minute: 18
  min_interval_ms: 800
  close_ms: 90
  closed_ms: 40
  open_ms: 190
  jitter: 0.2
  pause_window_ms: 1200
  pause_preference: 0.8
  first_after_ms: 300
gaze:
  source: >
    The eyes hold on the camera (the listener) with small saccades about it; saccade duration
    grows with amplitude along the main sequence, about 2.2 ms a degree plus 21 ms (Carpenter
    1988, Movements of the Eyes); the spread of the small saccades and their interval are
    ours, of the order Lee, Badler & Badler (2002, Eyes Alive, SIGGRAPH) model for a speaking
    face. Speakers look away as they begin an utterance and back toward its end (Kendon 1967,
    Acta Psychologica 26:22-63); how often, how far and how long are our choice.
  saccade_interval_ms: 1500
  saccade_degrees: 1.2
  saccade_base_ms: 21
  saccade_ms_per_degree: 2.2
  away_chance: 0.35
  away_degrees: 7
  away_hold_ms: 900
head:
  source: >
    Head movements accompany stressed syllables and the junctures between phrases (Hadar,
    Steiner, Grant & Rose 1983, Language and Speech 26:117-129), a few degrees in size; the
    head's motion correlates with the voice's F0 (Yehia, Kuratate & Vatikiotis-Bateson 2002,
    J Phonetics 30:555-568). Nod sizes, their share, the F0 gain and the slow turn's spread are
    our choice within a few degrees. The head moves only while syllables sound: within 100 ms of a
    silence it holds (settle_ms draws it toward rest after the last word for those 100 ms).
  nod_degrees: 2.5
  phrase_end_nod_degrees: 3
  nod_ms: 420
  nod_share: 0.15
  min_nod_gap_ms: 900
  pitch_per_octave: 2
  yaw_degrees: 3
  roll_degrees: 1.5
  drift_ms: 900
  settle_ms: 800
brows:
  source: >
    Rapid brow raises go with F0 rises on accented words, though not every rise has one (Cavé
    et al. 1996, ICSLP, About the relationship between eyebrow movements and F0 variations);
    the share, height and length here are our choice.
  raise: 0.5
  share: 0.35
  raise_ms: 500
