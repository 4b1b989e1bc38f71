// The lip gap at the midline of a mouth close-up (the camera aimed at the mouth's centre), in
// pixels, measured as tests/frame_sync.cpp measures kouxing's video: in each column within 1/80
// of the width either side of the middle, the longest run of between-the-lips pixels (dark:
// luma below 90 of 255, the cavity and the shaded line where the lips meet; or grey: teeth)
// between a fifth and four fifths of the height; the median over those columns. A closed mouth
// still shows a few pixels of line where the lips meet. (frame_sync.cpp counts luma below 100:
// here a little less, as three.js's shading leaves the lips' undersides darker than kouxing's
// wrapped diffuse does, and both pictures are measured alike.)
export function lipGap(rgba, width, height) {
  const half = Math.max(1, Math.floor(width / 80));
  const runs = [];
  for (let x = Math.floor(width / 2) - half; x <= Math.floor(width / 2) + half; ++x) {
    let best = 0, run = 0;
    for (let y = Math.floor(height / 5); y < Math.floor((height * 4) / 5); ++y) {
      const k = 4 * (y * width + x);
      const r = rgba[k], g = rgba[k + 1], b = rgba[k + 2];
      const luma = 0.299 * r + 0.587 * g + 0.114 * b;
      const chroma = Math.max(r, g, b) - Math.min(r, g, b);
      run = luma < 90 || chroma < 30 ? run + 1 : 0;
      best = Math.max(best, run);
    }
    runs.push(best);
  }
  runs.sort((a, b) => a - b);
  return runs[Math.floor(runs.length / 2)];
}
