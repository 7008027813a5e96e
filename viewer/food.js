// Food items present or regrowing at a moment. Each item's away intervals (harvest -> regrowth)
// never overlap, so per item they are sorted by start and one binary search answers.

export const FOOD_NONE = 0, FOOD_PRESENT = 1, FOOD_AWAY = 2;

export class FoodTimeline {
  constructor(meta, intervals) {
    this.fromTime = meta.food.from_time ?? 0;
    const items = meta.food.items.length;
    const perItem = Array.from({ length: items }, () => []);
    for (let k = 0; k < intervals.item.length; k++) {
      perItem[intervals.item[k]].push([intervals.from[k], intervals.to[k]]);
    }
    this.starts = perItem.map((list) => Float64Array.from(list.sort((a, b) => a[0] - b[0]), (v) => v[0]));
    this.ends = perItem.map((list) => Float64Array.from(list, (v) => v[1]));
    this.status = new Uint8Array(items);
  }

  // Fills and returns this.status: FOOD_PRESENT or FOOD_AWAY per item, FOOD_NONE before the
  // energy phase of the run.
  at(t) {
    const status = this.status;
    for (let item = 0; item < status.length; item++) {
      if (t < this.fromTime) { status[item] = FOOD_NONE; continue; }
      const starts = this.starts[item];
      let lo = 0, hi = starts.length - 1, last = -1;
      while (lo <= hi) {
        const mid = (lo + hi) >> 1;
        if (starts[mid] <= t) { last = mid; lo = mid + 1; } else hi = mid - 1;
      }
      status[item] = last >= 0 && t < this.ends[item][last] ? FOOD_AWAY : FOOD_PRESENT;
    }
    return status;
  }
}
