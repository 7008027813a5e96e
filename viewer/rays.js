// A robot's 8 proximity rays (docs/model.md, as the engine's sensors cast them): at 0, 45, ...,
// 315 degrees from the heading, from the body's edge, up to sensor_range, against the border
// walls (the lines x = 0, x = width, y = 0, y = height), obstacle capsules (centre segment and
// half the thickness) and the other robots' discs. Returns each ray's hit distance from its
// origin (sensor_range when it sees nothing).

export const RAY_COUNT = 8;

// Smallest t in [0, maxT] where origin + t * dir enters the disc, or -1. Inside: 0.
export function rayVsDisc(ox, oy, dx, dy, maxT, cx, cy, radius) {
  const mx = cx - ox, my = cy - oy;
  if (mx * mx + my * my <= radius * radius) return 0;
  const along = mx * dx + my * dy;
  if (along < 0) return -1;
  const p = Math.abs(dx * my - dy * mx);
  if (p > radius) return -1;
  const t = Math.max(0, along - Math.sqrt((radius - p) * (radius + p)));
  return t <= maxT ? t : -1;
}

// The same for a capsule around segment a-b: the strip beside the segment, else an end disc.
export function rayVsCapsule(ox, oy, dx, dy, maxT, ax, ay, bx, by, halfWidth) {
  const ex = bx - ax, ey = by - ay;
  const len2 = ex * ex + ey * ey;
  if (len2 === 0) return rayVsDisc(ox, oy, dx, dy, maxT, ax, ay, halfWidth);
  const wx = ox - ax, wy = oy - ay;
  const c0 = ex * wy - ey * wx;               // offset from the line, scaled by |e|
  const reach = halfWidth * Math.sqrt(len2);
  const proj0 = wx * ex + wy * ey;            // along the segment, scaled by |e|^2
  const side = Math.abs(c0);
  const endDisc = (proj) => proj < 0 ? rayVsDisc(ox, oy, dx, dy, maxT, ax, ay, halfWidth)
                                     : rayVsDisc(ox, oy, dx, dy, maxT, bx, by, halfWidth);
  if (side <= reach) return proj0 < 0 || proj0 > len2 ? endDisc(proj0) : 0;
  const cd = ex * dy - ey * dx;
  const closing = c0 < 0 ? cd : -cd;
  if (closing <= 0) return -1;
  const gap = side - reach;
  if (gap > maxT * closing) return -1;
  const t = gap / closing;
  const proj = proj0 + t * (dx * ex + dy * ey);
  if (proj < 0 || proj > len2) return endDisc(proj);
  return t <= maxT ? t : -1;
}

// world: {width, height, radius, range, obstacles: [{ax, ay, bx, by, thickness}]};
// robots: {x, y (per robot, this frame), n}. Robot `self` at its heading.
// Returns {origins: Float64Array(16), directions: Float64Array(16), hits: Float64Array(8)}.
export function castRays(world, robots, self, heading) {
  const { width, height, radius, range, obstacles } = world;
  const px = robots.x[self], py = robots.y[self];
  const origins = new Float64Array(2 * RAY_COUNT), directions = new Float64Array(2 * RAY_COUNT);
  const hits = new Float64Array(RAY_COUNT).fill(range);
  for (let k = 0; k < RAY_COUNT; k++) {
    const angle = heading + (k * Math.PI) / 4;
    const dx = Math.cos(angle), dy = Math.sin(angle);
    const ox = px + radius * dx, oy = py + radius * dy;
    origins[2 * k] = ox; origins[2 * k + 1] = oy;
    directions[2 * k] = dx; directions[2 * k + 1] = dy;
    let best = range;
    const keep = (t) => { if (t >= 0 && t < best) best = t; };
    keep((dx < 0 ? ox : width - ox) / Math.abs(dx));
    keep((dy < 0 ? oy : height - oy) / Math.abs(dy));
    for (const o of obstacles) {
      keep(rayVsCapsule(ox, oy, dx, dy, best, o.ax, o.ay, o.bx, o.by, o.thickness / 2));
    }
    for (let j = 0; j < robots.n; j++) {
      if (j === self) continue;
      const cx = robots.x[j], cy = robots.y[j];
      // Discs beyond the ray's reach are skipped before the exact test.
      if (Math.abs(cx - ox) > best + radius || Math.abs(cy - oy) > best + radius) continue;
      keep(rayVsDisc(ox, oy, dx, dy, best, cx, cy, radius));
    }
    hits[k] = best;
  }
  return { origins, directions, hits };
}
