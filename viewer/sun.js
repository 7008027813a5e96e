// The sun of the moment: meta.sun.changes lists (time, index into meta.sun.positions) in time
// order; the sun at time t is the last change at or before t (none before the first).

export function sunIndexAt(changes, t) {
  let lo = 0, hi = changes.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (changes[mid][0] <= t) { found = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return found < 0 ? -1 : changes[found][1];
}

// The sun's position at every frame: {x, y} Float64Arrays, NaN where there is no sun.
export function sunTrack(meta, times) {
  const x = new Float64Array(times.length).fill(NaN), y = new Float64Array(times.length).fill(NaN);
  const sun = meta.sun;
  if (!sun || !sun.positions.length) return { x, y };
  for (let i = 0; i < times.length; i++) {
    const k = sunIndexAt(sun.changes, times[i]);
    if (k >= 0) [x[i], y[i]] = sun.positions[k];
  }
  return { x, y };
}
