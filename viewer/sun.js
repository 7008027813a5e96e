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

// The sun's position at every frame: {x, y} Float64Arrays, NaN where there is no sun. Frames
// and changes are both in time order, so one walk along both does it.
export function sunTrack(meta, times) {
  const x = new Float64Array(times.length).fill(NaN), y = new Float64Array(times.length).fill(NaN);
  const sun = meta.sun;
  if (!sun || !sun.positions.length) return { x, y };
  const changes = sun.changes;
  let next = 0, sx = NaN, sy = NaN;
  for (let i = 0; i < times.length; i++) {
    while (next < changes.length && changes[next][0] <= times[i]) {
      const position = sun.positions[changes[next][1]];
      sx = position[0];
      sy = position[1];
      next++;
    }
    x[i] = sx;
    y[i] = sy;
  }
  return { x, y };
}
