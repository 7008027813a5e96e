// The distance of every robot to the sun over time, binned into a density map.
//
// A pure function over the decoded arrays: counts[timeBin * distanceBins + distanceBin] is how
// many (robot, frame) samples fall in that cell. Frame i goes to time bin
// floor(i * timeBins / frames); distance d to bin floor(d / maxDistance * distanceBins), the
// last bin holding everything beyond. Frames without a sun (NaN position) are left out.

export function distanceDensity({ x, y, robots, frames, sunX, sunY, timeBins, distanceBins,
                                  maxDistance }) {
  timeBins = Math.max(1, Math.min(timeBins, frames));
  const counts = new Uint32Array(timeBins * distanceBins);
  const rowOfFrame = new Int32Array(frames);
  for (let i = 0; i < frames; i++) {
    rowOfFrame[i] = Number.isNaN(sunX[i]) ? -1 : Math.floor((i * timeBins) / frames) * distanceBins;
  }
  const perUnit = distanceBins / maxDistance, lastBin = distanceBins - 1;
  for (let r = 0; r < robots; r++) {
    const base = r * frames;
    for (let i = 0; i < frames; i++) {
      const row = rowOfFrame[i];
      if (row < 0) continue;
      const dx = x[base + i] - sunX[i], dy = y[base + i] - sunY[i];
      const bin = Math.floor(Math.sqrt(dx * dx + dy * dy) * perUnit);
      counts[row + (bin < lastBin ? bin : lastBin)]++;
    }
  }
  let max = 0;
  for (let k = 0; k < counts.length; k++) if (counts[k] > max) max = counts[k];
  return { counts, timeBins, distanceBins, maxDistance, max };
}

// The time bin that frame `frame` falls in (for the cursor over the map).
export function timeBinOfFrame(density, frame, frames) {
  return Math.floor((frame * density.timeBins) / frames);
}
