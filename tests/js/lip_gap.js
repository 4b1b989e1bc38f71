// The lip gap at the midline of a mouth close-up (the camera aimed at the mouth's centre), in
// pixels, measured as tests/frame_sync.cpp measures kouxing's video: in each column within 1/80
// of the width either side of the middle, the longest run of between-the-lips pixels (dark:
// luma below 90 of 255, the cavity and the shaded line where the lips meet; or grey: teeth)
// between a fifth and four fifths of the height; the median over those columns. A closed mouth
// still shows a few pixels of line where the lips meet. (frame_sync.cpp counts luma below 100:
// here a little less, as three.js's shading leaves the lips' undersides darker than kouxing's
// wrapped diffuse does, and both pictures are measured alike.)
const between = (rgba, k) => {
  const r = rgba[k], g = rgba[k + 1], b = rgba[k + 2];
  return 0.299 * r + 0.587 * g + 0.114 * b < 90 || Math.max(r, g, b) - Math.min(r, g, b) < 30;
};

export function lipGap(rgba, width, height) {
  const half = Math.max(1, Math.floor(width / 80));
  const runs = [];
  for (let x = Math.floor(width / 2) - half; x <= Math.floor(width / 2) + half; ++x) {
    let best = 0, run = 0;
    for (let y = Math.floor(height / 5); y < Math.floor((height * 4) / 5); ++y) {
      run = between(rgba, 4 * (y * width + x)) ? run + 1 : 0;
      best = Math.max(best, run);
    }
    runs.push(best);
  }
  runs.sort((a, b) => a - b);
  return runs[Math.floor(runs.length / 2)];
}

// Where the mouth is: the centre of the between-the-lips pixels (as lipGap tells them) in the
// middle half of the width and between a fifth and four fifths of the height (the background
// stays out of it in a mouth close-up).
export function mouthCentre(rgba, width, height) {
  let n = 0, sx = 0, sy = 0;
  for (let y = Math.floor(height / 5); y < Math.floor((height * 4) / 5); ++y)
    for (let x = Math.floor(width / 4); x < Math.floor((width * 3) / 4); ++x)
      if (between(rgba, 4 * (y * width + x))) ++n, sx += x, sy += y;
  return { x: sx / Math.max(n, 1), y: sy / Math.max(n, 1) };
}
